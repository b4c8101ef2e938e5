#include "core/synth/camera_rig.h"

#include <cmath>
#include <numbers>

#include "core/math/rotation.h"
#include "core/util/check.h"

namespace chiro::synth {

util::Status RigOptions::Check() const {
  if (num_cameras < 2) return util::Error{"a rig needs at least 2 cameras, not " + std::to_string(num_cameras)};
  if (!(distance_m > 0) || !(focal_px > 0)) return util::Error{"the rig's distance and focal length must be positive"};
  if (!image_size.Known()) return util::Error{"the rig's image size must be positive"};
  return util::Ok{};
}

std::vector<camera::Camera> MakeCameraRig(const RigOptions& options) {
  CHIRO_CHECK(options.num_cameras >= 1, "a rig needs at least one camera");
  const double golden_angle = std::numbers::pi * (3 - std::sqrt(5.0));
  const Eigen::Matrix3d K = camera::MakeK(options.focal_px, options.focal_px, (options.image_size.width - 1) / 2.0,
                                          (options.image_size.height - 1) / 2.0);
  std::vector<camera::Camera> cameras;
  for (int i = 0; i < options.num_cameras; ++i) {
    const double fraction = options.num_cameras == 1 ? 0.5 : static_cast<double>(i) / (options.num_cameras - 1);
    const double elevation =
        (options.min_elevation_deg + fraction * (options.max_elevation_deg - options.min_elevation_deg)) *
        std::numbers::pi / 180;
    const double azimuth = i * golden_angle;
    const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                    std::sin(elevation));
    const Eigen::Vector3d eye = options.target_in_world + options.distance_m * direction;
    const Eigen::Isometry3d cam_from_world =
        math::CamFromWorldLookAt(eye, options.target_in_world, Eigen::Vector3d::UnitZ());
    cameras.push_back(camera::Camera::Pinhole("cam" + std::to_string(i + 1), K, options.distortion, options.image_size,
                                              cam_from_world));
  }
  return cameras;
}

}  // namespace chiro::synth
