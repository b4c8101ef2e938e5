#include "core/synth/dot_light.h"

#include <algorithm>
#include <cmath>

namespace chiro::synth {

void AddDotLight(cv::Mat& bgr, const std::vector<Eigen::Vector2d>& path_px, double radius_px, double psf_sigma_px,
                 double light_grey) {
  if (path_px.empty()) return;
  const double reach = radius_px + 4 * psf_sigma_px;  // erfc(4 / sqrt 2) / 2: 3e-5 of the light
  Eigen::Vector2d low = path_px.front(), high = path_px.front();
  for (const Eigen::Vector2d& c : path_px) {
    low = low.cwiseMin(c);
    high = high.cwiseMax(c);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(low.x() - reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(low.y() - reach)));
  const int x1 = std::min(bgr.cols - 1, static_cast<int>(std::ceil(high.x() + reach)));
  const int y1 = std::min(bgr.rows - 1, static_cast<int>(std::ceil(high.y() + reach)));
  const double edge = 1 / (std::sqrt(2.0) * psf_sigma_px);
  const double weight = light_grey / (2.0 * static_cast<double>(path_px.size()));
  for (int y = y0; y <= y1; ++y) {
    cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = x0; x <= x1; ++x) {
      double sum = 0;
      for (const Eigen::Vector2d& c : path_px) {
        const double d = std::hypot(x - c.x(), y - c.y());
        if (d < reach) sum += std::erfc((d - radius_px) * edge);
      }
      if (sum == 0) continue;
      for (int ch = 0; ch < 3; ++ch) row[x][ch] = cv::saturate_cast<uchar>(row[x][ch] + weight * sum);
    }
  }
}

}  // namespace chiro::synth
