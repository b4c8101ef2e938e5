#include "widgets/camera_residual_chart.h"

#include <QLineSeries>
#include <QScatterSeries>
#include <algorithm>
#include <cmath>

namespace chiro::widgets {
namespace {

// A bar as a closed outline on the chart's value axes (a QBarSeries would need a category axis of its own).
QLineSeries* Bar(double x, double half_width, double height, const QColor& colour, double pen) {
  auto* bar = new QLineSeries;
  bar->append({{x - half_width, 0}, {x - half_width, height}, {x + half_width, height}, {x + half_width, 0}});
  bar->setPen(QPen(colour, pen));
  return bar;
}

}  // namespace

CameraResidualChart::CameraResidualChart(QWidget* parent) : ChartPlot(parent) {}

void CameraResidualChart::SetBars(const QString& title, std::vector<CameraResidualBar> bars, double threshold_px) {
  bars_ = std::move(bars);
  Clear(title, tr("camera"), tr("reprojection error (px)"));
  double top = threshold_px > 0 ? threshold_px : 0;
  for (size_t k = 0; k < bars_.size(); ++k) {
    const CameraResidualBar& bar = bars_[k];
    const double x = static_cast<double>(k);
    const QColor mean = bar.dropped ? QColor(140, 140, 140) : QColor(60, 140, 230);
    const QColor p95 = bar.dropped ? QColor(180, 180, 180) : QColor(240, 150, 40);
    if (std::isfinite(bar.p95_px)) {
      Add(Bar(x, 0.35, bar.p95_px, p95, 1.5), Legend::kHidden);
      top = std::max(top, bar.p95_px);
    }
    if (std::isfinite(bar.mean_px)) Add(Bar(x, 0.2, bar.mean_px, mean, 3), Legend::kHidden);
  }
  // Legend entries, one point each outside the data.
  auto* mean_key = new QScatterSeries;
  mean_key->setName(tr("mean"));
  mean_key->setColor(QColor(60, 140, 230));
  auto* p95_key = new QScatterSeries;
  p95_key->setName(tr("95th percentile"));
  p95_key->setColor(QColor(240, 150, 40));
  Add(mean_key, Legend::kShown);
  Add(p95_key, Legend::kShown);
  if (threshold_px > 0) {
    auto* line = new QLineSeries;
    line->setName(tr("drop above %1 px").arg(threshold_px));
    line->append({{-0.5, threshold_px}, {static_cast<double>(bars_.size()) - 0.5, threshold_px}});
    line->setPen(QPen(QColor(220, 50, 50), 1.5, Qt::DashLine));
    Add(line, Legend::kShown);
  }
  x_axis()->setRange(-0.5, std::max(0.5, static_cast<double>(bars_.size()) - 0.5));
  x_axis()->setTickCount(std::clamp(static_cast<int>(bars_.size()) + 1, 2, 12));
  x_axis()->setLabelFormat("%.0f");
  y_axis()->setRange(0, top > 0 ? 1.1 * top : 1);
}

}  // namespace chiro::widgets
