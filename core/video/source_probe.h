// What a camera's frames come from: a video file (OpenCV's FFmpeg backend) or
// a folder of images (one per frame, in natural order of their names).
#pragma once

#include <string>
#include <vector>

#include "core/util/expected.h"

namespace chiro::video {

struct SourceInfo {
  int frame_count = 0;
  double fps = 0;  // 0 when the source does not say (image folders)
  int width = 0, height = 0;
};

util::Expected<SourceInfo> ProbeVideo(const std::string& path);

// The image files of a folder (png, jpg, jpeg, tif, tiff, bmp), naturally sorted.
util::Expected<std::vector<std::string>> ListImageSequence(const std::string& folder);
util::Expected<SourceInfo> ProbeImageSequence(const std::string& folder);

}  // namespace chiro::video
