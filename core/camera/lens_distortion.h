// Lens distortion in pixel space: the OpenCV / Brown-Conrady 5-parameter model.
//
// Pixel conventions for the whole camera module (docs/conventions.md):
//   * image origin at the top-left, x to the right, y down;
//   * pixel centres at integer coordinates, the top-left pixel's centre at (0, 0);
//   * "raw" pixels are where a marker appears in the recorded (distorted) image;
//     "linear" pixels are where an ideal pinhole with the same K would put it.
//
// With K the 3x3 intrinsic matrix and n = (x, y) = K^-1 * linear (normalised
// image coordinates), r^2 = x^2 + y^2:
//   radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   x_d = x * radial + 2 p1 x y + p2 (r^2 + 2 x^2)
//   y_d = y * radial + p1 (r^2 + 2 y^2) + 2 p2 x y
//   raw = K * (x_d, y_d, 1)
// (OpenCV's calib3d documentation, "Camera Calibration and 3D Reconstruction").
// Undistortion inverts this with Newton's method on the normalised point.
#pragma once

#include <Eigen/Core>

namespace chiro::camera {

struct DistortionCoefficients {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  bool IsZero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  // In OpenCV's order: k1 k2 p1 p2 k3.
  Eigen::Matrix<double, 5, 1> AsVector() const;
  static DistortionCoefficients FromVector(const Eigen::Matrix<double, 5, 1>& v);
};

// Normalised-coordinate distortion and its 2x2 Jacobian. Inline: the guidance distorts some 70 000 points a refresh.
inline Eigen::Vector2d DistortNormalized(const DistortionCoefficients& c, const Eigen::Vector2d& n) {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (c.k1 + r2 * (c.k2 + r2 * c.k3));
  return {x * radial + 2 * c.p1 * x * y + c.p2 * (r2 + 2 * x * x),
          y * radial + c.p1 * (r2 + 2 * y * y) + 2 * c.p2 * x * y};
}
Eigen::Matrix2d DistortNormalizedJacobian(const DistortionCoefficients& c, const Eigen::Vector2d& n);

class LensDistortion {
 public:
  LensDistortion(const Eigen::Matrix3d& K, const DistortionCoefficients& coefficients);

  const Eigen::Matrix3d& K() const { return K_; }
  const DistortionCoefficients& coefficients() const { return coefficients_; }

  Eigen::Vector2d Distort(const Eigen::Vector2d& linear_px) const;
  // d raw / d linear.
  Eigen::Matrix2d DistortJacobian(const Eigen::Vector2d& linear_px) const;
  // Returns NaN coordinates when Newton's method does not converge (a pixel
  // outside the region where the model is invertible).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& raw_px) const;

 private:
  Eigen::Matrix3d K_;
  Eigen::Matrix3d K_inverse_;
  DistortionCoefficients coefficients_;
};

}  // namespace chiro::camera
