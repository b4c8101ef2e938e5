// Decoded frames of one camera, by index, from a video file or an image folder.
//
// Random access returns exactly the frame sequential decoding returns
// (tests/video/frame_source_test.cpp checks it on generated videos): a read
// of the next frame decodes on; any other index seeks, and the position the
// decoder reports after the seek is checked.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace chiro::video {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual int frame_count() const = 0;
  // BGR, 8 bits per channel; an error names the file and the frame. Decodes
  // into image's buffer when it has the right size (no allocation: fresh
  // 2.7 MB buffers per frame made the grid's decoding 4x slower).
  virtual util::Status ReadInto(int frame, cv::Mat& image) = 0;
  util::Expected<cv::Mat> Read(int frame);
};

class VideoFileSource final : public FrameSource {
 public:
  static util::Expected<std::unique_ptr<VideoFileSource>> Open(const std::string& path);
  int frame_count() const override { return frame_count_; }
  util::Status ReadInto(int frame, cv::Mat& image) override;

 private:
  VideoFileSource(std::string path, int frame_count) : path_(std::move(path)), frame_count_(frame_count) {}
  std::string path_;
  cv::VideoCapture capture_;
  int frame_count_;
  int next_frame_ = 0;  // what the decoder returns on the next read
};

class ImageSequenceSource final : public FrameSource {
 public:
  static util::Expected<std::unique_ptr<ImageSequenceSource>> Open(const std::string& folder);
  int frame_count() const override { return static_cast<int>(paths_.size()); }
  util::Status ReadInto(int frame, cv::Mat& image) override;

 private:
  explicit ImageSequenceSource(std::vector<std::string> paths) : paths_(std::move(paths)) {}
  std::vector<std::string> paths_;
};

}  // namespace chiro::video
