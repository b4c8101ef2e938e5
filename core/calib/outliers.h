// Rejection of single observations by their reprojection error, with a threshold that shrinks between solves.
//
// The threshold starts at the projective start's tolerance and halves each pass down to a floor of
// `sigmas` standard deviations of the current inliers' noise (sigma estimated robustly from the median of the
// 2D error norms, which follow a Rayleigh law under Gaussian pixel noise: median = 1.1774 sigma), but never
// below min_px. At 4.5 sigma a Gaussian inlier is rejected with probability exp(-4.5^2 / 2) = 4e-5.
#pragma once

#include <vector>

namespace chiro::calib {

struct OutlierOptions {
  double start_px = 10;
  double shrink = 0.5;
  double sigmas = 4.5;
  double min_px = 1;

  double Next(double threshold_px, double floor_px) const;
};

// The per-axis pixel noise sigma of the observations with active set (norms of 2D errors); NaN if none.
double RobustNoiseSigma(const std::vector<double>& norms, const std::vector<char>& active);
// The rejection floor: max(min_px, sigmas * RobustNoiseSigma).
double RejectionFloor(const std::vector<double>& norms, const std::vector<char>& active, const OutlierOptions& options);
// Marks active every observation whose error is below threshold_px (so a rejected one comes back when the model
// improves); NaN norms become inactive. Returns how many changed state.
int ClassifyInliers(const std::vector<double>& norms, double threshold_px, std::vector<char>& active);

}  // namespace chiro::calib
