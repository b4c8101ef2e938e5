#include "widgets/overlay_geometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace chiro::widgets {

EllipseShape ConfidenceEllipse(const Eigen::Matrix2d& cov_px2, double chi2) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(0.5 * (cov_px2 + cov_px2.transpose()));
  const Eigen::Vector2d values = eigen.eigenvalues().cwiseMax(0);  // ascending
  const Eigen::Vector2d major = eigen.eigenvectors().col(1);
  return {std::sqrt(chi2 * values(1)), std::sqrt(chi2 * values(0)), std::atan2(major.y(), major.x()) * 180 / M_PI};
}

double MahalanobisSquared(const Eigen::Vector2d& d, const Eigen::Matrix2d& cov_px2) {
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(cov_px2);
  if (!lu.isInvertible()) return std::numeric_limits<double>::infinity();
  return d.dot(lu.solve(d));
}

}  // namespace chiro::widgets
