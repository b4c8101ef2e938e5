#include "core/video/frame_source.h"

#include <opencv2/imgcodecs.hpp>

#include "core/video/frame_allocator.h"
#include "core/video/source_probe.h"

namespace chiro::video {

using util::Error;

util::Expected<cv::Mat> FrameSource::Read(int frame) {
  cv::Mat image;
  if (auto status = ReadInto(frame, image); !status) return status.error();
  return image;
}

util::Expected<std::unique_ptr<VideoFileSource>> VideoFileSource::Open(const std::string& path) {
  auto info = ProbeVideo(path);
  if (!info) return info.error();
  std::unique_ptr<VideoFileSource> source(new VideoFileSource(path, info->frame_count));
  if (!source->capture_.open(path, cv::CAP_FFMPEG)) return Error{path + ": cannot decode this video"};
  return source;
}

util::Status VideoFileSource::ReadInto(int frame, cv::Mat& image) {
  if (frame < 0 || frame >= frame_count_) {
    return Error{path_ + ": frame " + std::to_string(frame) + " is outside 0.." + std::to_string(frame_count_ - 1)};
  }
  if (frame != next_frame_) {
    capture_.set(cv::CAP_PROP_POS_FRAMES, frame);
    const int reported = static_cast<int>(capture_.get(cv::CAP_PROP_POS_FRAMES));
    if (reported != frame) {
      next_frame_ = -1;
      return Error{path_ + ": seeking to frame " + std::to_string(frame) + " landed on frame " +
                   std::to_string(reported)};
    }
  }
  if (image.empty()) image.allocator = HugePageFrameAllocator();  // the decoder's copy allocates with it
  if (!capture_.read(image) || image.empty()) {
    next_frame_ = -1;  // unknown: seek on the next read
    return Error{path_ + ": frame " + std::to_string(frame) + " could not be decoded"};
  }
  next_frame_ = frame + 1;
  return util::Ok{};
}

util::Expected<std::unique_ptr<ImageSequenceSource>> ImageSequenceSource::Open(const std::string& folder) {
  auto paths = ListImageSequence(folder);
  if (!paths) return paths.error();
  return std::unique_ptr<ImageSequenceSource>(new ImageSequenceSource(std::move(*paths)));
}

util::Status ImageSequenceSource::ReadInto(int frame, cv::Mat& image) {
  if (frame < 0 || frame >= frame_count()) {
    return Error{"image folder: frame " + std::to_string(frame) + " is outside 0.." +
                 std::to_string(frame_count() - 1)};
  }
  const std::string& path = paths_[static_cast<size_t>(frame)];
  image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) return Error{path + ": cannot read this image (frame " + std::to_string(frame) + ")"};
  return util::Ok{};
}

}  // namespace chiro::video
