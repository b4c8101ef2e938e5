#include "widgets/chart_plot.h"

#include <QAbstractSeries>
#include <QLegendMarker>

namespace chiro::widgets {

ChartPlot::ChartPlot(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  chart()->legend()->setAlignment(Qt::AlignBottom);
  setMinimumHeight(180);
  x_ = new QValueAxis(chart());
  y_ = new QValueAxis(chart());
  chart()->addAxis(x_, Qt::AlignBottom);
  chart()->addAxis(y_, Qt::AlignLeft);
}

void ChartPlot::Clear(const QString& title, const QString& x_title, const QString& y_title) {
  chart()->removeAllSeries();
  chart()->setTitle(title);
  x_->setTitleText(x_title);
  y_->setTitleText(y_title);
}

void ChartPlot::Add(QAbstractSeries* series, Legend legend) {
  chart()->addSeries(series);
  series->attachAxis(x_);
  series->attachAxis(y_);
  if (legend == Legend::kHidden)
    for (QLegendMarker* marker : chart()->legend()->markers(series)) marker->setVisible(false);
}

}  // namespace chiro::widgets
