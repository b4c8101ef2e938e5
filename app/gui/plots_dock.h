// The "Plots" dock: one joint coordinate of the runs checked in the estimator
// dock over time, each with its ±2 sigma band (degrees; mm for the body
// translations), with the current frame marked; a click jumps there.
#pragma once

#include <QDockWidget>
#include <cstdint>
#include <map>
#include <vector>

#include "app/gui/workbench_document.h"
#include "core/export/project_export.h"
#include "widgets/angle_plot.h"

class QComboBox;
class QLabel;

namespace chiro::gui {

class PlotsDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit PlotsDock(QWidget* parent = nullptr);
  void SetDocument(WorkbenchDocument* document);
  void SetRuns(const std::vector<std::int64_t>& ids);  // the runs to plot, in order
  void SetDof(int dof);
  widgets::AnglePlot* plot() const { return plot_; }

 private:
  void Redraw();

  WorkbenchDocument* document_ = nullptr;
  QComboBox* dof_ = nullptr;
  QLabel* note_ = nullptr;
  widgets::AnglePlot* plot_ = nullptr;
  std::vector<std::int64_t> ids_;
  std::map<std::int64_t, std::pair<std::string, exporting::RunAngles>> runs_;  // loaded once: name and angles
};

}  // namespace chiro::gui
