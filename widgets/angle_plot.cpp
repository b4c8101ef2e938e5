#include "widgets/angle_plot.h"

#include <QAreaSeries>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>
#include <cmath>
#include <limits>

namespace chiro::widgets {
namespace {

// Runs of finite values as separate line pieces, so a gap stays a gap.
template <typename Add>
void ForEachPiece(const AngleSeries& s, Add add) {
  size_t f = 0;
  while (f < s.mean.size()) {
    while (f < s.mean.size() && !std::isfinite(s.mean[f])) ++f;
    const size_t begin = f;
    while (f < s.mean.size() && std::isfinite(s.mean[f])) ++f;
    if (f > begin) add(begin, f);
  }
}

}  // namespace

AnglePlot::AnglePlot(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  chart()->legend()->setAlignment(Qt::AlignBottom);
  setMinimumHeight(180);
  // The axes live as long as the plot: axes made anew with each data set left
  // their old labels drawn beneath the new ones.
  x_ = new QValueAxis(chart());
  y_ = new QValueAxis(chart());
  chart()->addAxis(x_, Qt::AlignBottom);
  chart()->addAxis(y_, Qt::AlignLeft);
}

void AnglePlot::SetSeries(const QString& title, const QString& unit, const std::vector<AngleSeries>& series) {
  series_ = series;
  QChart* c = chart();
  c->removeAllSeries();  // deletes them, the current-frame line too
  current_line_ = nullptr;
  c->setTitle(title);
  QValueAxis* x = x_;
  QValueAxis* y = y_;
  x->setTitleText(tr("frame"));
  y->setTitleText(unit);
  lo_ = std::numeric_limits<double>::infinity();
  hi_ = -lo_;
  size_t frames = 1;
  for (const AngleSeries& s : series) {
    frames = std::max(frames, s.mean.size());
    bool named = false;
    ForEachPiece(s, [&](size_t begin, size_t end) {
      auto* upper = new QLineSeries(c);
      auto* lower = new QLineSeries(c);
      auto* line = new QLineSeries(c);
      for (size_t f = begin; f < end; ++f) {
        const double sigma = std::isfinite(s.sigma[f]) ? s.sigma[f] : 0;
        upper->append(static_cast<double>(f), s.mean[f] + 2 * sigma);
        lower->append(static_cast<double>(f), s.mean[f] - 2 * sigma);
        line->append(static_cast<double>(f), s.mean[f]);
        lo_ = std::min(lo_, s.mean[f] - 2 * sigma);
        hi_ = std::max(hi_, s.mean[f] + 2 * sigma);
      }
      auto* band = new QAreaSeries(upper, lower);
      QColor fill = s.colour;
      fill.setAlpha(60);
      band->setBrush(fill);
      band->setPen(Qt::NoPen);
      line->setPen(QPen(s.colour, 2));
      line->setName(named ? QString() : s.name);
      for (QAbstractSeries* added : {static_cast<QAbstractSeries*>(band), static_cast<QAbstractSeries*>(line)}) {
        c->addSeries(added);
        added->attachAxis(x);
        added->attachAxis(y);
      }
      // Only the first piece of a run in the legend, and no band there.
      for (QLegendMarker* marker : c->legend()->markers(band)) marker->setVisible(false);
      if (named)
        for (QLegendMarker* marker : c->legend()->markers(line)) marker->setVisible(false);
      named = true;
    });
  }
  if (!(lo_ < hi_)) lo_ = -1, hi_ = 1;
  const double pad = 0.05 * (hi_ - lo_);
  lo_ -= pad;
  hi_ += pad;
  x->setRange(0, std::max(1.0, static_cast<double>(frames - 1)));  // an empty range has no nice numbers
  y->setRange(lo_, hi_);
  x->applyNiceNumbers();
  y->applyNiceNumbers();
  lo_ = y->min();  // the current-frame line spans the rounded range
  hi_ = y->max();
  current_line_ = new QLineSeries(c);
  current_line_->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
  c->addSeries(current_line_);
  current_line_->attachAxis(x);
  current_line_->attachAxis(y);
  for (QLegendMarker* marker : c->legend()->markers(current_line_)) marker->setVisible(false);
  DrawCurrentFrame();
}

void AnglePlot::SetCurrentFrame(int frame) {
  current_frame_ = frame;
  DrawCurrentFrame();
}

// Moves the dashed line: its two points only, no series made per frame.
void AnglePlot::DrawCurrentFrame() {
  if (current_line_) current_line_->replace({QPointF(current_frame_, lo_), QPointF(current_frame_, hi_)});
}

void AnglePlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && chart()->plotArea().contains(event->position())) {
    const QPointF value = chart()->mapToValue(event->position());
    emit frameClicked(static_cast<int>(std::lround(value.x())));
    return;
  }
  QChartView::mousePressEvent(event);
}

}  // namespace chiro::widgets
