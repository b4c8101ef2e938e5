// RANSAC around the linear fits of projective_geometry.h: F from two views, a camera from 2D-3D matches.
// Inliers are within a tolerance that must absorb the lens distortion the projective model ignores.
#pragma once

#include <random>
#include <vector>

#include "core/calib/projective_geometry.h"

namespace chiro::calib {

struct RansacOptions {
  double threshold = 0.02;  // normalised image units: Sampson distance for F, reprojection error for resection
  int iterations = 500;     // upper bound; stops earlier once a sample is all-inlier with 99.9% confidence
};

struct FundamentalFit {
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  std::vector<char> inliers;
  int inlier_count = 0;
};
// Fails (inlier_count 0) with fewer than 8 correspondences.
FundamentalFit RansacFundamental(const Points2& x1, const Points2& x2, const RansacOptions& options, std::mt19937& rng);

struct ResectionFit {
  camera::Matrix34d P = camera::Matrix34d::Zero();
  std::vector<char> inliers;
  int inlier_count = 0;
};
// Fails (inlier_count 0) with fewer than 6 matches.
ResectionFit RansacResection(const std::vector<Eigen::Vector4d>& points, const Points2& x, const RansacOptions& options,
                             std::mt19937& rng);

}  // namespace chiro::calib
