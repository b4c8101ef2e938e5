#include "core/math/confidence_ellipse.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "core/util/check.h"

namespace chiro::math {

double ChiSquareTwoDof(double probability) {
  CHIRO_CHECK(probability >= 0 && probability < 1, "a confidence level is a probability below 1");
  return -2 * std::log1p(-probability);
}

double MahalanobisSquared(const Eigen::Vector2d& d, const Eigen::Matrix2d& covariance) {
  // The inverse of a 2x2 in closed form: this runs per pixel when snapping.
  const double a = covariance(0, 0), b = 0.5 * (covariance(0, 1) + covariance(1, 0)), c = covariance(1, 1);
  const double det = a * c - b * b;
  if (!(det > 0) || !(a > 0)) return std::numeric_limits<double>::infinity();
  return (c * d.x() * d.x() - 2 * b * d.x() * d.y() + a * d.y() * d.y()) / det;
}

Eigen::Vector2d Ellipse2d::At(const Eigen::Vector2d& centre, double t) const {
  const Eigen::Vector2d major(std::cos(angle_rad), std::sin(angle_rad)), minor(-major.y(), major.x());
  return centre + semi_major * std::cos(t) * major + semi_minor * std::sin(t) * minor;
}

Ellipse2d ConfidenceEllipse(const Eigen::Matrix2d& covariance, double chi2) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d values = eigen.eigenvalues().cwiseMax(0);  // ascending
  const Eigen::Vector2d major = eigen.eigenvectors().col(1);
  return {std::sqrt(chi2 * values(1)), std::sqrt(chi2 * values(0)), std::atan2(major.y(), major.x())};
}

std::vector<Eigen::Vector2d> EllipseOutline(const Ellipse2d& ellipse, const Eigen::Vector2d& centre, int points) {
  CHIRO_CHECK(points >= 3, "an outline needs at least 3 points");
  std::vector<Eigen::Vector2d> outline;
  for (int i = 0; i <= points; ++i) outline.push_back(ellipse.At(centre, 2 * M_PI * (i % points) / points));
  return outline;
}

}  // namespace chiro::math
