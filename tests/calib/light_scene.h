// A synthetic calibration recording for the solver's tests and measurements: a rig, one light at uniformly
// random positions in a cube around the rig's target, its raw-pixel images with Gaussian noise, some missing.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/calib/light_points.h"
#include "core/camera/calibration.h"
#include "core/camera/camera.h"

namespace chiro::test {

struct LightSceneOptions {
  int frames = 600;
  double noise_px = 0.5;          // per axis
  double missing_fraction = 0.3;  // observations dropped at random (besides those outside the image)
  double half_width_m = 1.0;      // of the cube the light moves in
  unsigned seed = 1;
};

struct LightScene {
  std::vector<camera::Camera> cameras;  // the truth
  std::vector<Eigen::Vector3d> light;   // the truth, one per frame
  calib::LightPoints points;
};

LightScene MakeLightScene(std::vector<camera::Camera> cameras, const LightSceneOptions& options = {});

// How far a calibration's cameras (matched by name) are from the truth once their centres are aligned by the
// best similarity (Eigen::umeyama): worst and median figures, centre errors in the truth's units.
struct RigErrors {
  int cameras = 0;
  double max_centre = 0, median_centre = 0;
  double max_angle_deg = 0, median_angle_deg = 0;
  double max_k1_relative = 0;  // |k1 - k1_true| / |k1_true|
  double max_focal_relative = 0;
};
RigErrors CompareRig(const camera::Calibration& calibration, const std::vector<camera::Camera>& truth);

// Rotation angle of a * b^-1 in degrees.
double AngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace chiro::test
