// What the workbench's charts share: a Qt Charts view, antialiased, with the
// legend below and two value axes made once for the plot's life (axes made
// anew with each data set left their old labels drawn beneath the new ones),
// and series added on both axes, with or without a legend entry.
#pragma once

#include <QChartView>
#include <QString>
#include <QValueAxis>

class QAbstractSeries;

namespace chiro::widgets {

class ChartPlot : public QChartView {
  Q_OBJECT

 public:
  explicit ChartPlot(QWidget* parent = nullptr);

 protected:
  // Deletes every series and titles the chart and its axes, for a new data set.
  void Clear(const QString& title, const QString& x_title, const QString& y_title);
  enum class Legend { kShown, kHidden };
  void Add(QAbstractSeries* series, Legend legend);  // the chart takes it
  QValueAxis* x_axis() const { return x_; }
  QValueAxis* y_axis() const { return y_; }

 private:
  QValueAxis* x_;  // owned by the chart
  QValueAxis* y_;
};

}  // namespace chiro::widgets
