// A similarity of the world frame, x' = scale * rotation * x + translation: what
// self-calibration leaves free (its cameras and points are right up to one) and
// what scale and axes (core/calib/metric_alignment.h) fix.
#pragma once

#include <Eigen/Core>

namespace chiro::camera {

struct Similarity {
  double scale = 1;                                        // > 0
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // proper: orthonormal, determinant +1
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d Apply(const Eigen::Vector3d& x) const { return scale * rotation * x + translation; }
  Eigen::Matrix3Xd Apply(const Eigen::Matrix3Xd& x) const { return ((scale * rotation) * x).colwise() + translation; }
  // This similarity applied after `first`.
  Similarity After(const Similarity& first) const {
    return {scale * first.scale, rotation * first.rotation, scale * rotation * first.translation + translation};
  }
};

}  // namespace chiro::camera
