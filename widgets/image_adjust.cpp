#include "widgets/image_adjust.h"

#include <algorithm>
#include <cmath>

namespace chiro::widgets {

cv::Mat AdjustmentLut(const ImageAdjust& adjust) {
  cv::Mat lut(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) {
    double v = std::pow(i / 255.0, 1.0 / adjust.gamma);
    v = (v - 0.5) * adjust.contrast + 0.5 + adjust.brightness;
    lut.at<uchar>(i) = static_cast<uchar>(std::lround(255 * std::clamp(v, 0.0, 1.0)));
  }
  return lut;
}

cv::Mat ApplyAdjust(const cv::Mat& bgr, const ImageAdjust& adjust) {
  if (adjust.identity() || bgr.empty()) return bgr;
  cv::Mat out;
  cv::LUT(bgr, AdjustmentLut(adjust), out);
  return out;
}

}  // namespace chiro::widgets
