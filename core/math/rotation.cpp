#include "core/math/rotation.h"

namespace chiro::math {

Eigen::Matrix3d RotationFromRodrigues(const Eigen::Vector3d& rodrigues) {
  const double angle = rodrigues.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rodrigues / angle).toRotationMatrix();
}

Eigen::Vector3d RodriguesFromRotation(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.axis() * aa.angle();
}

Eigen::Isometry3d CamFromWorldLookAt(const Eigen::Vector3d& eye_in_world, const Eigen::Vector3d& target_in_world,
                                     const Eigen::Vector3d& up_in_world) {
  const Eigen::Vector3d z = (target_in_world - eye_in_world).normalized();
  Eigen::Vector3d x = z.cross(up_in_world);  // right = forward x up, since image y points down
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d world_from_cam_rotation;
  world_from_cam_rotation << x, y, z;
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  cam_from_world.linear() = world_from_cam_rotation.transpose();
  cam_from_world.translation() = -world_from_cam_rotation.transpose() * eye_in_world;
  return cam_from_world;
}

}  // namespace chiro::math
