#include "core/camera/lens_distortion.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace chiro::camera {

Eigen::Matrix<double, 5, 1> DistortionCoefficients::AsVector() const {
  Eigen::Matrix<double, 5, 1> v;
  v << k1, k2, p1, p2, k3;
  return v;
}

DistortionCoefficients DistortionCoefficients::FromVector(const Eigen::Matrix<double, 5, 1>& v) {
  return {v(0), v(1), v(2), v(3), v(4)};
}

Eigen::Matrix2d DistortNormalizedJacobian(const DistortionCoefficients& c, const Eigen::Vector2d& n) {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (c.k1 + r2 * (c.k2 + r2 * c.k3));
  const double d_radial_d_r2 = c.k1 + r2 * (2 * c.k2 + 3 * c.k3 * r2);
  Eigen::Matrix2d j;
  j(0, 0) = radial + 2 * x * x * d_radial_d_r2 + 2 * c.p1 * y + 6 * c.p2 * x;
  j(0, 1) = 2 * x * y * d_radial_d_r2 + 2 * c.p1 * x + 2 * c.p2 * y;
  j(1, 0) = 2 * x * y * d_radial_d_r2 + 2 * c.p1 * x + 2 * c.p2 * y;
  j(1, 1) = radial + 2 * y * y * d_radial_d_r2 + 6 * c.p1 * y + 2 * c.p2 * x;
  return j;
}

LensDistortion::LensDistortion(const Eigen::Matrix3d& K, const DistortionCoefficients& coefficients)
    : K_(K), K_inverse_(K.inverse()), coefficients_(coefficients) {}

Eigen::Vector2d LensDistortion::Distort(const Eigen::Vector2d& linear_px) const {
  const Eigen::Vector3d n = K_inverse_ * linear_px.homogeneous();
  const Eigen::Vector2d nd = DistortNormalized(coefficients_, n.head<2>() / n.z());
  return (K_ * nd.homogeneous()).hnormalized();
}

Eigen::Matrix2d LensDistortion::DistortJacobian(const Eigen::Vector2d& linear_px) const {
  // K is affine (last row 0 0 1), so raw = A * D(A^-1 (u - c)) + c with A its top-left 2x2.
  const Eigen::Vector3d n = K_inverse_ * linear_px.homogeneous();
  return K_.topLeftCorner<2, 2>() * DistortNormalizedJacobian(coefficients_, n.head<2>() / n.z()) *
         K_inverse_.topLeftCorner<2, 2>();
}

Eigen::Vector2d LensDistortion::Undistort(const Eigen::Vector2d& raw_px) const {
  if (coefficients_.IsZero()) return raw_px;
  const Eigen::Vector2d target = (K_inverse_ * raw_px.homogeneous()).hnormalized();
  Eigen::Vector2d n = target;
  // Newton's method; the distortion is a smooth local diffeomorphism inside the
  // image, and the start n = target is within a few percent of the answer.
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Eigen::Vector2d error = DistortNormalized(coefficients_, n) - target;
    if (error.norm() < 1e-15 * (1 + target.norm())) break;
    const Eigen::Matrix2d j = DistortNormalizedJacobian(coefficients_, n);
    if (std::abs(j.determinant()) < 1e-12) break;
    Eigen::Vector2d step = j.inverse() * error;
    // Damp steps that would jump far outside the image (past the fold of the model).
    const double limit = 0.5 * (1 + n.norm());
    if (step.norm() > limit) step *= limit / step.norm();
    n -= step;
  }
  if ((DistortNormalized(coefficients_, n) - target).norm() > 1e-10 * (1 + target.norm())) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return (K_ * n.homogeneous()).hnormalized();
}

}  // namespace chiro::camera
