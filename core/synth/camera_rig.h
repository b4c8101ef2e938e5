// Synthetic camera rigs: GoPro-class cameras around and above a flight volume.
//
// Cameras sit on a spherical cap around target_in_world (elevations between
// min and max, azimuths spread by the golden angle so any count covers the
// volume evenly), look at the target, and share one intrinsic model: 1280x720,
// a wide focal length and barrel distortion like a GoPro Hero 3+ in 720p mode.
// World frame: z up, metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/camera/camera.h"
#include "core/util/expected.h"

namespace chiro::synth {

struct RigOptions {
  int num_cameras = 21;
  Eigen::Vector3d target_in_world = Eigen::Vector3d(0, 0, 1.5);
  double distance_m = 2.5;
  double min_elevation_deg = 5;
  double max_elevation_deg = 70;
  camera::ImageSize image_size{1280, 720};
  double focal_px = 700;
  camera::DistortionCoefficients distortion{-0.25, 0.08, 0.0005, -0.0003, -0.01};

  // At least 2 cameras (a rig must triangulate), a positive distance, focal length and image size.
  util::Status Check() const;
};

std::vector<camera::Camera> MakeCameraRig(const RigOptions& options = {});

}  // namespace chiro::synth
