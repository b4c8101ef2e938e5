#include "core/calib/outliers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/statistics.h"

namespace chiro::calib {

double OutlierOptions::Next(double threshold_px, double floor_px) const {
  return std::max(floor_px, threshold_px * shrink);
}

double RobustNoiseSigma(const std::vector<double>& norms, const std::vector<char>& active) {
  std::vector<double> used;
  for (size_t i = 0; i < norms.size(); ++i) {
    if (active[i] && !std::isnan(norms[i])) used.push_back(norms[i]);
  }
  if (used.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rayleigh_median = std::sqrt(2 * std::log(2.0));  // median of a unit-sigma Rayleigh variable
  return util::Median(std::move(used)) / rayleigh_median;
}

double RejectionFloor(const std::vector<double>& norms, const std::vector<char>& active,
                      const OutlierOptions& options) {
  const double sigma = RobustNoiseSigma(norms, active);
  return std::isnan(sigma) ? options.min_px : std::max(options.min_px, options.sigmas * sigma);
}

int ClassifyInliers(const std::vector<double>& norms, double threshold_px, std::vector<char>& active) {
  int changed = 0;
  for (size_t i = 0; i < norms.size(); ++i) {
    const char inlier = norms[i] < threshold_px;  // false for NaN
    changed += inlier != active[i];
    active[i] = inlier;
  }
  return changed;
}

}  // namespace chiro::calib
