// The projective start: cameras and light positions up to a 3D homography, from normalised image coordinates,
// with no focal length assumed.
//
//   1. seed: of the 5 camera pairs sharing the most frames, the one whose F (8-point inside RANSAC) has the most
//      inliers; P1 = [I | 0], P2 = [[e']x F | e']; its inlier frames triangulated;
//   2. growth: the camera seeing the most reconstructed frames is resected (DLT, 6-point RANSAC), then every
//      frame seen by two registered cameras is triangulated; repeat until no camera sees 12 reconstructed frames;
//   3. refinement: rounds of re-triangulating every frame and re-resecting every camera on its inliers.
// After every step the frame is re-conditioned (the points' 4xN matrix whitened), so the linear fits stay
// well posed. The inlier tolerance is in pixels and must absorb the uncorrected lens distortion.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/calib/light_points.h"
#include "core/camera/camera.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::calib {

struct ProjectiveOptions {
  double tolerance_px = 10;  // inlier tolerance in raw pixels (MultiCamSelfCal's Initial-Tolerance)
  int ransac_iterations = 1000;
  int refinement_rounds = 3;
  int min_matches = 12;  // 2D-3D matches needed to register a camera
  unsigned seed = 1;     // RANSAC's random numbers: runs are reproducible
};

struct ProjectiveReconstruction {
  std::vector<std::optional<camera::Matrix34d>>
      cameras;                                         // per camera, on normalised coordinates; nullopt: unregistered
  std::vector<std::optional<Eigen::Vector4d>> points;  // per frame, homogeneous, unit norm
  Eigen::Matrix<char, Eigen::Dynamic, Eigen::Dynamic> inlier;  // cameras x frames: used by the start
};

// Fails when no camera pair shares 8 frames consistent with one F, or when cancelled.
util::Expected<ProjectiveReconstruction> ReconstructProjective(const LightPoints& points,
                                                               const ProjectiveOptions& options,
                                                               const util::CancelToken* cancel = nullptr);

}  // namespace chiro::calib
