// Linear projective geometry on normalised image coordinates (ImageNormalisation): the building blocks of the
// projective start. Points in space are homogeneous 4-vectors, cameras 3x4 matrices, both up to scale
// (Hartley & Zisserman, "Multiple View Geometry", 2nd ed.: ch. 11 for F, ch. 7 for resection, ch. 12 for
// triangulation).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/camera/camera.h"

namespace chiro::calib {

using Points2 = std::vector<Eigen::Vector2d>;

// F with x2^T F x1 = 0, rank 2, unit Frobenius norm, from >= 8 correspondences (the 8-point algorithm).
Eigen::Matrix3d FundamentalEightPoint(const Points2& x1, const Points2& x2);
// The squared Sampson distance of one correspondence to F (first-order geometric error).
double SampsonDistanceSquared(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2);
// The canonical pair P1 = [I | 0], P2 = [[e']x F | e'] (H&Z result 9.14).
std::pair<camera::Matrix34d, camera::Matrix34d> CamerasFromFundamental(const Eigen::Matrix3d& F);

// The homogeneous point (unit norm) minimising the algebraic error of x_i ~ P_i X, >= 2 views.
Eigen::Vector4d TriangulateLinear(const std::vector<camera::Matrix34d>& cameras, const Points2& x);
// The camera (unit Frobenius norm) minimising the algebraic error of x_i ~ P X_i, >= 6 points.
camera::Matrix34d ResectLinear(const std::vector<Eigen::Vector4d>& points, const Points2& x);

// The image of a homogeneous point; NaN when it projects to infinity.
Eigen::Vector2d ProjectHomogeneous(const camera::Matrix34d& P, const Eigen::Vector4d& X);

}  // namespace chiro::calib
