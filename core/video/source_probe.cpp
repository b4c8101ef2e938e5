#include "core/video/source_probe.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/util/natural_sort.h"
#include "core/util/text.h"

namespace chiro::video {

using util::Error;
namespace fs = std::filesystem;

util::Expected<SourceInfo> ProbeVideo(const std::string& path) {
  if (!fs::is_regular_file(path)) return Error{path + ": no such video file"};
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  if (!capture.isOpened()) return Error{path + ": cannot decode this video (FFmpeg could not open it)"};
  SourceInfo info;
  info.frame_count = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT));
  info.fps = capture.get(cv::CAP_PROP_FPS);
  info.width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  info.height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (info.frame_count <= 0) return Error{path + ": the video reports no frames"};
  return info;
}

util::Expected<std::vector<std::string>> ListImageSequence(const std::string& folder) {
  if (!fs::is_directory(folder)) return Error{folder + ": no such image folder"};
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::string extension = util::ToLower(entry.path().extension().string());
    if (extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".tif" ||
        extension == ".tiff" || extension == ".bmp") {
      names.push_back(entry.path().filename().string());
    }
  }
  if (names.empty()) return Error{folder + ": no images (png, jpg, tif, bmp) in this folder"};
  util::NaturalSort(names);
  std::vector<std::string> paths;
  paths.reserve(names.size());
  for (const std::string& name : names) paths.push_back((fs::path(folder) / name).string());
  return paths;
}

util::Expected<SourceInfo> ProbeImageSequence(const std::string& folder) {
  auto images = ListImageSequence(folder);
  if (!images) return images.error();
  const cv::Mat first = cv::imread(images->front(), cv::IMREAD_UNCHANGED);
  if (first.empty()) return Error{images->front() + ": cannot read this image"};
  return SourceInfo{static_cast<int>(images->size()), 0, first.cols, first.rows};
}

}  // namespace chiro::video
