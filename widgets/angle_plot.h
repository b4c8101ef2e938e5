// One joint coordinate over time for one or more runs: each run's mean as a
// line and its ±2 sigma band shaded beneath it (paper figures 7-9), a marker
// line at the current frame; a click on the plot asks for that frame.
#pragma once

#include <QColor>
#include <QLineSeries>
#include <QString>
#include <vector>

#include "widgets/chart_plot.h"

namespace chiro::widgets {

struct AngleSeries {
  QString name;
  QColor colour;
  std::vector<double> mean, sigma;  // per frame, in the plot's unit; NaN where the run has none
};

class AnglePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit AnglePlot(QWidget* parent = nullptr);
  void SetSeries(const QString& title, const QString& unit, const std::vector<AngleSeries>& series);
  void SetCurrentFrame(int frame);
  const std::vector<AngleSeries>& series() const { return series_; }

 signals:
  void frameClicked(int frame);

 protected:
  void mousePressEvent(QMouseEvent* event) override;

 private:
  void AddRun(const AngleSeries& s);
  void AddCurrentFrameLine();
  void DrawCurrentFrame();

  std::vector<AngleSeries> series_;
  int current_frame_ = 0;
  QLineSeries* current_line_ = nullptr;  // owned by the chart; made again by SetSeries
  double lo_ = 0, hi_ = 1;
};

}  // namespace chiro::widgets
