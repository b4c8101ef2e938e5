#include "widgets/residual_scatter.h"

#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace chiro::widgets {

ResidualScatter::ResidualScatter(QWidget* parent) : QChartView(parent) {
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

void ResidualScatter::SetClouds(const QString& title, const std::vector<ResidualCloud>& clouds) {
  clouds_ = clouds;
  QChart* c = chart();
  c->removeAllSeries();
  c->setTitle(title);
  QValueAxis* x = x_;
  QValueAxis* y = y_;
  x->setTitleText(tr("x residual (px)"));
  y->setTitleText(tr("y residual (px)"));
  // Equal, symmetric axes hold every ellipse and all but the farthest 1% of points,
  // so one wild label does not shrink the clouds to dots.
  std::vector<double> extents;
  double ellipse_extent = 1;
  for (const ResidualCloud& cloud : clouds) {
    for (const QPointF& p : cloud.points) extents.push_back(std::max(std::abs(p.x()), std::abs(p.y())));
    for (const QPointF& p : cloud.ellipse) ellipse_extent = std::max({ellipse_extent, std::abs(p.x()), std::abs(p.y())});
  }
  double point_extent = 0;
  if (!extents.empty()) {
    const auto nth = extents.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(extents.size() - 1));
    std::nth_element(extents.begin(), nth, extents.end());
    point_extent = *nth;
  }
  half_range_ = 1.1 * std::max(ellipse_extent, point_extent);
  for (const ResidualCloud& cloud : clouds) {
    auto* scatter = new QScatterSeries(c);
    scatter->setName(tr("%1 (RMS %2 px)").arg(cloud.name).arg(cloud.rms, 0, 'f', 2));
    scatter->setMarkerSize(4);
    QColor fill = cloud.colour;
    fill.setAlpha(110);
    scatter->setColor(fill);
    scatter->setBorderColor(Qt::transparent);
    for (const QPointF& p : cloud.points) scatter->append(p);
    auto* ellipse = new QLineSeries(c);
    ellipse->setPen(QPen(cloud.colour.darker(130), 2));
    for (const QPointF& p : cloud.ellipse) ellipse->append(p);
    for (QAbstractSeries* added : {static_cast<QAbstractSeries*>(scatter), static_cast<QAbstractSeries*>(ellipse)}) {
      c->addSeries(added);
      added->attachAxis(x);
      added->attachAxis(y);
    }
    for (QLegendMarker* marker : c->legend()->markers(ellipse)) marker->setVisible(false);
  }
  x->setRange(-half_range_, half_range_);
  y->setRange(-half_range_, half_range_);
}

}  // namespace chiro::widgets
