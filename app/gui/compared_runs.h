// The runs checked for comparison in the estimator dock, their angles read
// from the project once, each with the colour every view draws it in (the
// plots, the 3D view's overlaid skeletons). The first is "the current run",
// the one the residual strip and the GPDM dock use.
#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <cstdint>
#include <map>
#include <vector>

#include "app/gui/workbench_document.h"
#include "core/export/project_export.h"

namespace chiro::gui {

struct ComparedRun {
  std::int64_t id = 0;
  std::string name;
  QColor colour;
  const exporting::RunAngles* angles = nullptr;  // owned by ComparedRuns

  QString title() const { return QString("%1 '%2'").arg(id).arg(QString::fromStdString(name)); }
  // The run's mean pose at a frame; empty where it has none.
  Eigen::VectorXd PoseAt(int frame) const;
};

class ComparedRuns : public QObject {
  Q_OBJECT

 public:
  explicit ComparedRuns(QObject* parent = nullptr) : QObject(parent) {}
  void SetDocument(WorkbenchDocument* document);  // forgets the runs
  void SetRuns(const std::vector<std::int64_t>& ids);  // in order; a run that cannot be read is left out
  const std::vector<ComparedRun>& runs() const { return runs_; }

 signals:
  void changed();

 private:
  WorkbenchDocument* document_ = nullptr;
  std::vector<ComparedRun> runs_;
  std::map<std::int64_t, std::pair<std::string, exporting::RunAngles>> loaded_;
};

}  // namespace chiro::gui
