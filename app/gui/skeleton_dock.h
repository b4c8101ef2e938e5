// The "3D view" dock: the bat of the current frame (widgets::SkeletonView) with
// preset views, ghosts of the neighbouring frames and the compared runs'
// skeletons overlaid in their plot colours. It follows the frame,
// the labels and the current marker, and rebuilds only while it is shown; at
// most every kMinIntervalMs and after the events in hand, so that the camera
// tiles paint first and playback keeps the cores for them (a render costs
// about 8 ms under a software renderer).
#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>

#include "app/gui/compared_runs.h"
#include "app/gui/skeleton_scene_builder.h"

class QCheckBox;
class QLabel;
#include "widgets/skeleton_view.h"

namespace chiro::gui {

class SkeletonDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit SkeletonDock(QWidget* parent = nullptr);
  void SetDocument(WorkbenchDocument* document, const ComparedRuns* runs);  // nullptr: nothing shown
  widgets::SkeletonView* view() const { return view_; }
  void Refresh();     // soon: after the events in hand, at most every kMinIntervalMs
  void RefreshNow();  // for tests and screenshots
  // A pose from elsewhere (the GPDM dock's picked latent point), drawn in magenta; empty: none.
  void SetExtraPose(const Eigen::VectorXd& q);
  static constexpr int kMinIntervalMs = 50;

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  std::vector<OverlaidPose> Overlays();  // and their legend

  widgets::SkeletonView* view_ = nullptr;
  QCheckBox* runs_shown_ = nullptr;
  QLabel* legend_ = nullptr;
  WorkbenchDocument* document_ = nullptr;
  const ComparedRuns* runs_ = nullptr;
  Eigen::VectorXd extra_pose_;
  FlightTrajectory trajectory_;
  QTimer later_;
  QElapsedTimer since_refresh_;
};

}  // namespace chiro::gui
