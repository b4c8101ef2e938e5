// Geometry of the tile overlays: confidence ellipses and the Mahalanobis gate.
//
// A 2-D Gaussian's p-confidence region is x' S^-1 x <= chi2_2(p); for p = 0.95,
// chi2_2 = 5.991 (= -2 ln 0.05). Its semi-axes are sqrt(chi2 * eigenvalue of S)
// along S's eigenvectors. Pixels: top-left origin, y down, angles in degrees
// clockwise on screen (Qt's rotate()).
#pragma once

#include <Eigen/Core>

namespace chiro::widgets {

inline constexpr double kChi2TwoDof95 = 5.991464547107979;
inline constexpr double kChi2TwoDof99 = 9.210340371976184;

struct EllipseShape {
  double semi_major_px = 0, semi_minor_px = 0;
  double angle_deg = 0;  // of the major axis from +x
};

EllipseShape ConfidenceEllipse(const Eigen::Matrix2d& cov_px2, double chi2 = kChi2TwoDof95);

// d' S^-1 d; infinite when S is singular.
double MahalanobisSquared(const Eigen::Vector2d& d, const Eigen::Matrix2d& cov_px2);

}  // namespace chiro::widgets
