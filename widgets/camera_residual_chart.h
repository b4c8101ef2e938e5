// Per-camera reprojection error of a calibration as bars: the mean and the 95th
// percentile of each camera, a dropped camera's bars in grey, and the drop
// threshold as a line, so a camera that stands out is seen before it is read.
#pragma once

#include <QString>
#include <vector>

#include "widgets/chart_plot.h"

namespace chiro::widgets {

struct CameraResidualBar {
  QString name;
  double mean_px = 0, p95_px = 0;
  bool dropped = false;
};

class CameraResidualChart : public ChartPlot {
  Q_OBJECT

 public:
  explicit CameraResidualChart(QWidget* parent = nullptr);
  // threshold_px <= 0: no line.
  void SetBars(const QString& title, std::vector<CameraResidualBar> bars, double threshold_px);
  const std::vector<CameraResidualBar>& bars() const { return bars_; }

 private:
  std::vector<CameraResidualBar> bars_;
};

}  // namespace chiro::widgets
