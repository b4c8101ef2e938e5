#include "core/video/blob_centroid.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/math/confidence_ellipse.h"
#include "core/util/field_check.h"
#include "core/video/grey_level.h"

namespace chiro::video {

util::Status SnapOptions::Check() const {
  return util::CheckFields({
      {"fraction", fraction >= 0 && fraction < 1, "must be in [0, 1)", fraction},
      {"min_contrast", min_contrast > 0, "must be positive", min_contrast},
  });
}

std::optional<Eigen::Vector2d> BlobCentroid(const cv::Mat& bgr, const Eigen::Vector2d& guess_px,
                                            const Eigen::Matrix2d& search_cov_px2, double chi2,
                                            const SnapOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  if (bgr.empty() || bgr.type() != CV_8UC3 || !guess_px.allFinite()) return std::nullopt;
  if (std::isinf(math::MahalanobisSquared(Eigen::Vector2d::Zero(), search_cov_px2))) return std::nullopt;
  const double reach = math::ConfidenceEllipse(search_cov_px2, chi2).semi_major;
  const int x0 = std::max(0, static_cast<int>(std::floor(guess_px.x() - reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(guess_px.y() - reach)));
  const int x1 = std::min(bgr.cols - 1, static_cast<int>(std::ceil(guess_px.x() + reach)));
  const int y1 = std::min(bgr.rows - 1, static_cast<int>(std::ceil(guess_px.y() + reach)));
  struct Sample {
    int x, y;
    double grey;
  };
  std::vector<Sample> region;
  for (int y = y0; y <= y1; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d d(x - guess_px.x(), y - guess_px.y());
      if (math::MahalanobisSquared(d, search_cov_px2) > chi2) continue;
      region.push_back({x, y, GreyLevel(row[x])});
    }
  }
  if (region.size() < 3) return std::nullopt;
  std::vector<double> greys;
  greys.reserve(region.size());
  for (const Sample& s : region) greys.push_back(s.grey);
  std::nth_element(greys.begin(), greys.begin() + greys.size() / 2, greys.end());
  const double median = greys[greys.size() / 2];
  const double max = *std::max_element(greys.begin(), greys.end());
  if (max - median < options.min_contrast) return std::nullopt;
  const double threshold = median + options.fraction * (max - median);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (const Sample& s : region) {
    if (s.grey <= threshold) continue;
    const double w = s.grey - threshold;
    sum += w * Eigen::Vector2d(s.x, s.y);
    weight += w;
  }
  return sum / weight;
}

}  // namespace chiro::video
