// The confidence region of a 2-D Gaussian: its ellipse, the Mahalanobis
// distance that bounds it, and the chi-square level of a probability.
//
// The p-region of N(mean, S) is d' S^-1 d <= chi2 with d = x - mean; for 2
// degrees of freedom the chi-square quantile has the closed form
// chi2 = -2 ln(1 - p) (5.991 for 95%, 9.210 for 99%). The region's semi-axes
// are sqrt(chi2 * eigenvalue of S) along S's eigenvectors.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace chiro::math {

double ChiSquareTwoDof(double probability);  // probability in [0, 1)

// d' S^-1 d; infinite when S is not positive definite.
double MahalanobisSquared(const Eigen::Vector2d& d, const Eigen::Matrix2d& covariance);

struct Ellipse2d {
  double semi_major = 0, semi_minor = 0;
  double angle_rad = 0;  // of the major axis from +x, towards +y

  // The point at parameter t (radians) of the ellipse centred at `centre`.
  Eigen::Vector2d At(const Eigen::Vector2d& centre, double t) const;
};

// The chi2-level ellipse of a covariance (its symmetric part; negative
// eigenvalues count as zero).
Ellipse2d ConfidenceEllipse(const Eigen::Matrix2d& covariance, double chi2);

// `points` + 1 points around the ellipse, the last equal to the first (a closed outline).
std::vector<Eigen::Vector2d> EllipseOutline(const Ellipse2d& ellipse, const Eigen::Vector2d& centre, int points);

}  // namespace chiro::math
