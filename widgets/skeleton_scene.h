// What the 3D view shows, as plain geometry in world metres: the skeleton of
// one frame (bones, joints, the filter's markers, in the colours the caller
// gives: the workbench colours them by estimation group, as in its marker
// list), the labelled markers triangulated beside them, ghosts of the
// neighbouring frames, other skeletons overlaid (the workbench: the compared
// runs, a GPDM pose), the flight trajectory and the cameras.
#pragma once

#include <Eigen/Core>
#include <QColor>
#include <string>
#include <vector>

namespace chiro::widgets {

struct ScenePoint {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  QColor colour = Qt::white;
};

struct SceneSegment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  QColor colour = Qt::white;
};

struct SceneCamera {
  std::string name;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> corners;  // the image corners, back-projected to a drawing depth
};

struct SkeletonScene {
  std::vector<SceneSegment> bones;
  std::vector<Eigen::Vector3d> joints;
  std::vector<ScenePoint> markers;          // the filter's, in skeleton order
  int current_marker = -1;                  // highlighted; an index into markers
  std::vector<Eigen::Vector3d> labelled;    // triangulated from this frame's labels
  std::vector<SceneSegment> ghost_bones;    // the previous and the next frame
  std::vector<SceneSegment> overlay_bones;  // other skeletons to compare, in their colours
  std::vector<Eigen::Vector3d> trajectory;  // one point per frame that has one
  std::vector<SceneCamera> cameras;
};

}  // namespace chiro::widgets
