#include "widgets/angle_plot.h"

#include <QAreaSeries>
#include <QLineSeries>
#include <QMouseEvent>
#include <cmath>
#include <limits>

namespace chiro::widgets {
namespace {

// Runs of finite values as separate line pieces, so a gap stays a gap.
template <typename OnPiece>
void ForEachPiece(const AngleSeries& s, OnPiece add) {
  size_t f = 0;
  while (f < s.mean.size()) {
    while (f < s.mean.size() && !std::isfinite(s.mean[f])) ++f;
    const size_t begin = f;
    while (f < s.mean.size() && std::isfinite(s.mean[f])) ++f;
    if (f > begin) add(begin, f);
  }
}

}  // namespace

AnglePlot::AnglePlot(QWidget* parent) : ChartPlot(parent) {}

void AnglePlot::SetSeries(const QString& title, const QString& unit, const std::vector<AngleSeries>& series) {
  series_ = series;
  Clear(title, tr("frame"), unit);  // the current-frame line too
  current_line_ = nullptr;
  lo_ = std::numeric_limits<double>::infinity();
  hi_ = -lo_;
  size_t frames = 1;
  for (const AngleSeries& s : series) {
    frames = std::max(frames, s.mean.size());
    AddRun(s);
  }
  if (!(lo_ < hi_)) lo_ = -1, hi_ = 1;
  const double pad = 0.05 * (hi_ - lo_);
  x_axis()->setRange(0, std::max(1.0, static_cast<double>(frames - 1)));  // an empty range has no nice numbers
  y_axis()->setRange(lo_ - pad, hi_ + pad);
  x_axis()->applyNiceNumbers();
  y_axis()->applyNiceNumbers();
  lo_ = y_axis()->min();  // the current-frame line spans the rounded range
  hi_ = y_axis()->max();
  AddCurrentFrameLine();
}

// A run's pieces, each a line over its band; only the first piece in the legend, and no band there.
void AnglePlot::AddRun(const AngleSeries& s) {
  bool named = false;
  ForEachPiece(s, [&](size_t begin, size_t end) {
    auto* upper = new QLineSeries(chart());
    auto* lower = new QLineSeries(chart());
    auto* line = new QLineSeries(chart());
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
    Add(band, Legend::kHidden);
    Add(line, named ? Legend::kHidden : Legend::kShown);
    named = true;
  });
}

void AnglePlot::AddCurrentFrameLine() {
  current_line_ = new QLineSeries(chart());
  current_line_->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
  Add(current_line_, Legend::kHidden);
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
