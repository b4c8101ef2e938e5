// The linear Euclidean upgrade of a projective reconstruction (MultiCamSelfCal's euclidize; Pollefeys et al.'s
// absolute dual quadric with known principal point).
//
// On normalised coordinates (ImageNormalisation: principal point at the origin, square pixels) and with zero
// skew, every camera satisfies P Q P^T ~ diag(f^2, f^2, 1) for the absolute dual quadric Q (4x4, symmetric,
// rank 3). With p1, p2, p3 the rows of P that gives four linear equations in Q's 10 entries:
//   p1 Q p2^T = 0,  p1 Q p3^T = 0,  p2 Q p3^T = 0,  p1 Q p1^T - p2 Q p2^T = 0,
// so three cameras suffice. Q = A A^T (its three positive eigenpairs) and H = [A  B], with B the point that
// projects onto every camera's image centroid of the light, takes the reconstruction to a Euclidean one
// (up to a similarity): P_e = P H, X_e = H^-1 X. The mirror image also fits Q; the one with the light in front
// of the cameras is kept.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/calib/projective_reconstruction.h"
#include "core/util/expected.h"

namespace chiro::calib {

struct EuclideanCamera {
  double focal = 0;  // normalised units (pixels / ImageNormalisation::scale)
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
};

struct EuclideanReconstruction {
  std::vector<std::optional<EuclideanCamera>> cameras;  // per camera; nullopt where the projective one is
  std::vector<std::optional<Eigen::Vector3d>> points;   // per frame
};

// Fails with fewer than 3 registered cameras or when Q is not close to rank 3 positive semi-definite.
util::Expected<EuclideanReconstruction> UpgradeToEuclidean(const ProjectiveReconstruction& projective);

}  // namespace chiro::calib
