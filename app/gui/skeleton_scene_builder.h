// The 3D view's scene for the document's current frame: the filter's pose
// (its bones, joints and markers), the labels triangulated, the filter's poses
// of the frame before and the next one as ghosts, other poses overlaid, the
// flight path and the cameras.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "app/gui/workbench_document.h"
#include "widgets/skeleton_scene.h"

namespace chiro::gui {

// The body's path: per frame, the centroid of the triangulated body markers
// (estimation group 1), computed once per frame and forgotten when its labels change.
class FlightTrajectory {
 public:
  void Invalidate(int frame) {
    if (frame >= 0 && frame < static_cast<int>(points_.size())) points_[static_cast<size_t>(frame)].reset();
  }
  void Clear() { points_.clear(); }
  std::vector<Eigen::Vector3d> Points(const WorkbenchDocument& doc);

 private:
  std::vector<std::optional<std::optional<Eigen::Vector3d>>> points_;  // outer: computed; inner: has a point
};

// A skeleton drawn over the filter's, in one colour (a compared run's pose, a GPDM pose).
struct OverlaidPose {
  Eigen::VectorXd q;
  QColor colour;
};

// The cameras as the 3D view draws them: centres and image corners back-projected to frustum_depth (world units).
std::vector<widgets::SceneCamera> SceneCameras(const std::vector<camera::Camera>& cameras, double frustum_depth);

widgets::SkeletonScene BuildSkeletonScene(const WorkbenchDocument& doc, FlightTrajectory& trajectory,
                                          const std::vector<OverlaidPose>& overlays = {});

}  // namespace chiro::gui
