// The light in one frame: thresholding, the components, the checks and the centroid (light_detection.h).
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/calib/light_detection.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::calib {
namespace {

// Ratio of the eigenvalues of the pixels' second moments, each pixel a unit square (so a one-pixel line is finite).
double Elongation(const cv::Mat& labels, int label) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < labels.rows; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] != label) continue;
      n += 1, sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
  }
  const double cxx = sxx / n - (sx / n) * (sx / n) + 1.0 / 12;
  const double cyy = syy / n - (sy / n) * (sy / n) + 1.0 / 12;
  const double cxy = sxy / n - (sx / n) * (sy / n);
  const double mean = (cxx + cyy) / 2, spread = std::sqrt((cxx - cyy) * (cxx - cyy) / 4 + cxy * cxy);
  return (mean + spread) / (mean - spread);
}

int SaturatedPixels(const cv::Mat& grey, const cv::Mat& labels, int label, double saturation_grey) {
  int count = 0;
  for (int y = 0; y < labels.rows; ++y) {
    const int* row = labels.ptr<int>(y);
    const uchar* g = grey.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) count += row[x] == label && g[x] >= saturation_grey;
  }
  return count;
}

// Centroid of the background-subtracted grey levels over the window.
Eigen::Vector2d WeightedCentroid(const cv::Mat& difference, const cv::Rect& window) {
  double sum = 0, sx = 0, sy = 0;
  for (int y = window.y; y < window.y + window.height; ++y) {
    const uchar* d = difference.ptr<uchar>(y);
    for (int x = window.x; x < window.x + window.width; ++x) {
      sum += d[x], sx += static_cast<double>(d[x]) * x, sy += static_cast<double>(d[x]) * y;
    }
  }
  return {sx / sum, sy / sum};
}

// The one blob's checks, in the order the header lists them, then its centroid. labels and local are in the frame
// of the lit pixels' bounds, whose top-left corner in the image is origin.
FrameLight CheckBlob(const cv::Mat& grey, const cv::Mat& difference, const cv::Mat& labels, int label,
                     const cv::Rect& local, cv::Point origin, int area, const LightDetectionOptions& o) {
  const cv::Rect blob = local + origin;
  const bool at_edge =
      blob.x == 0 || blob.y == 0 || blob.x + blob.width == grey.cols || blob.y + blob.height == grey.rows;
  if (at_edge) return {LightVerdict::kTouchesBorder};
  if (area > o.max_area_px) return {LightVerdict::kTooLarge};
  const cv::Mat blob_labels = labels(local);
  if (SaturatedPixels(grey(blob), blob_labels, label, o.saturation_grey) > o.max_saturated_px) {
    return {LightVerdict::kSaturated};
  }
  if (Elongation(blob_labels, label) > o.max_elongation) return {LightVerdict::kStreaked};
  const cv::Rect grown(blob.x - o.margin_px, blob.y - o.margin_px, blob.width + 2 * o.margin_px,
                       blob.height + 2 * o.margin_px);
  return {LightVerdict::kFound, WeightedCentroid(difference, grown & cv::Rect(0, 0, grey.cols, grey.rows))};
}

}  // namespace

util::Status LightDetectionOptions::Check() const {
  return util::CheckFields({
      {"min_contrast", min_contrast > 0 && min_contrast < 255, "must be in (0, 255)", min_contrast},
      {"min_area_px", min_area_px >= 1, "must be at least 1", min_area_px},
      {"max_area_px", max_area_px >= min_area_px, "must be at least min_area_px", max_area_px},
      {"saturation_grey", saturation_grey > 0 && saturation_grey <= 255, "must be in (0, 255]", saturation_grey},
      {"max_saturated_px", max_saturated_px >= 0, "must be at least 0", max_saturated_px},
      {"max_elongation", max_elongation >= 1, "must be at least 1", max_elongation},
      {"margin_px", margin_px >= 0, "must be at least 0", margin_px},
      {"background_samples", background_samples >= 1 && background_samples <= 99, "must be in [1, 99]",
       background_samples},
      {"threads", threads >= 0, "must be at least 0", threads},
  });
}

int LightRejections::Total() const {
  return no_light + several_lights + touches_border + saturated + streaked + too_large + outside_video;
}

const char* LightVerdictName(LightVerdict verdict) {
  switch (verdict) {
    case LightVerdict::kFound: return "found";
    case LightVerdict::kNoLight: return "no light";
    case LightVerdict::kSeveralLights: return "several lights";
    case LightVerdict::kTouchesBorder: return "touches the border";
    case LightVerdict::kSaturated: return "saturated";
    case LightVerdict::kStreaked: return "streaked";
    case LightVerdict::kTooLarge: return "too large";
  }
  return "unknown";
}

FrameLight FindLightInFrame(const cv::Mat& grey, const cv::Mat& background, const LightDetectionOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  CHIRO_CHECK(grey.type() == CV_8UC1 && background.type() == CV_8UC1 && grey.size() == background.size(),
              "grey and background must be 8-bit single-channel images of one size");
  cv::Mat difference, mask;
  cv::subtract(grey, background, difference);  // saturates: darker than the background counts as 0
  cv::threshold(difference, mask, std::ceil(options.min_contrast) - 1, 255, cv::THRESH_BINARY);
  std::vector<cv::Point> lit;
  cv::findNonZero(mask, lit);
  if (lit.empty()) return {LightVerdict::kNoLight};
  const cv::Rect bounds = cv::boundingRect(lit);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask(bounds), labels, stats, centroids, 8, CV_32S);
  int found = 0, label = 0;
  for (int k = 1; k < count; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < options.min_area_px) continue;
    ++found;
    label = k;
  }
  if (found == 0) return {LightVerdict::kNoLight};
  if (found > 1) return {LightVerdict::kSeveralLights};
  const cv::Rect local(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                       stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
  return CheckBlob(grey, difference, labels, label, local, bounds.tl(), stats.at<int>(label, cv::CC_STAT_AREA),
                   options);
}

}  // namespace chiro::calib
