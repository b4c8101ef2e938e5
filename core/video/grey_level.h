// The grey level of a BGR pixel (ITU-R BT.601 luma, OpenCV's own BGR2GRAY weights), as snapping and the blob
// search both measure brightness.
#pragma once

#include <opencv2/core.hpp>

namespace chiro::video {

inline double GreyLevel(const cv::Vec3b& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]; }

}  // namespace chiro::video
