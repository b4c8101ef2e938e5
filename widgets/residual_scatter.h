// One camera's reprojection residuals (label minus reprojection, pixels) for
// one or more runs, each a cloud of points with its 95% confidence ellipse
// (paper figure 11), on equal axes centred on zero.
#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <vector>

#include "widgets/chart_plot.h"

namespace chiro::widgets {

struct ResidualCloud {
  QString name;  // shown in the legend with its RMS
  QColor colour;
  std::vector<QPointF> points;
  std::vector<QPointF> ellipse;  // closed outline; empty: fewer than two points
  double rms = 0;
};

class ResidualScatter : public ChartPlot {
  Q_OBJECT

 public:
  explicit ResidualScatter(QWidget* parent = nullptr);
  void SetClouds(const QString& title, const std::vector<ResidualCloud>& clouds);
  const std::vector<ResidualCloud>& clouds() const { return clouds_; }
  double half_range() const { return half_range_; }  // of both axes, pixels

 private:
  void AddCloud(const ResidualCloud& cloud);

  std::vector<ResidualCloud> clouds_;
  double half_range_ = 1;
};

}  // namespace chiro::widgets
