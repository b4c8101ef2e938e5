// Rotation helpers.
//
// Rodrigues vectors (axis * angle, radians) as used by OpenCV and Anipose:
// R = exp([r]x). Rotations are proper (det R = +1) and act on column vectors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace chiro::math {

Eigen::Matrix3d RotationFromRodrigues(const Eigen::Vector3d& rodrigues);
Eigen::Vector3d RodriguesFromRotation(const Eigen::Matrix3d& rotation);

// cam_from_world for a camera at eye_in_world looking at target_in_world, with
// the image's "up" (-y in camera) as close as possible to up_in_world.
// Camera axes: x right, y down, z forward (OpenCV).
Eigen::Isometry3d CamFromWorldLookAt(const Eigen::Vector3d& eye_in_world, const Eigen::Vector3d& target_in_world,
                                     const Eigen::Vector3d& up_in_world);

}  // namespace chiro::math
