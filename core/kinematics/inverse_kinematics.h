// Fits a pose to 3D marker positions: min_q sum_m |FK_m(q) - target_m|^2, by
// Levenberg-Marquardt on the marker Jacobian, with q kept inside the joint
// limits. Used to start a filter on real data from one triangulated frame.
#pragma once

#include <Eigen/Core>

#include "core/kinematics/skeleton.h"

namespace chiro::kinematics {

struct PoseFit {
  Eigen::VectorXd q;
  double rms_m = 0;  // over the markers with a target
  int markers_used = 0;
};

// targets: 3 x markers, NaN columns are unknown. The start's translation is
// moved so the known markers' centroid matches before iterating.
PoseFit FitPose(const Skeleton& skeleton, const Eigen::Matrix3Xd& targets, Eigen::VectorXd q_start,
                int max_iterations = 200);

}  // namespace chiro::kinematics
