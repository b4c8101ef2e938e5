#include "core/synth/h264_writer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/video/frame_source.h"
#include "tests/support/scene.h"

extern "C" {
#include <libavformat/avformat.h>
}

namespace chiro::synth {
namespace {

// The packets FFmpeg marks as keyframes, read back independently of the writer.
std::vector<int> KeyframePackets(const std::string& path) {
  AVFormatContext* input = nullptr;
  EXPECT_EQ(avformat_open_input(&input, path.c_str(), nullptr, nullptr), 0);
  std::vector<int> keys;
  AVPacket* packet = av_packet_alloc();
  for (int i = 0; av_read_frame(input, packet) >= 0; ++i) {
    if (packet->flags & AV_PKT_FLAG_KEY) keys.push_back(i);
    av_packet_unref(packet);
  }
  av_packet_free(&packet);
  avformat_close_input(&input);
  return keys;
}

cv::Mat Frame(int f) {
  cv::Mat image(96, 160, CV_8UC3, cv::Scalar::all(20));
  cv::rectangle(image, cv::Rect(0, 80, 2 * f + 1, 16), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::circle(image, cv::Point(10 + 2 * f, 40), 6, cv::Scalar(0, 200, 255), cv::FILLED);
  return image;
}

TEST(H264Writer, WritesEveryFrameWithAKeyframeAtEachInterval) {
  const std::string path = test::MakeTempDir() + "/clip.mp4";
  {
    auto writer = H264Writer::Open(path, cv::Size(160, 96), {120, 10, 23});
    ASSERT_TRUE(writer) << writer.error().message;
    for (int f = 0; f < 45; ++f) ASSERT_TRUE((*writer)->Write(Frame(f)));
    ASSERT_TRUE((*writer)->Finish());
  }
  EXPECT_EQ(KeyframePackets(path), (std::vector<int>{0, 10, 20, 30, 40}));

  auto sequential = video::VideoFileSource::Open(path);
  ASSERT_TRUE(sequential) << sequential.error().message;
  ASSERT_EQ((*sequential)->frame_count(), 45);
  std::vector<cv::Mat> frames;
  for (int f = 0; f < 45; ++f) frames.push_back(*(*sequential)->Read(f));
  // The bar grows by 2 px a frame: frame f's bar ends near x = 2f.
  EXPECT_GT(frames[30].at<cv::Vec3b>(88, 55)[0], 200);
  EXPECT_LT(frames[30].at<cv::Vec3b>(88, 70)[0], 100);
  auto random = video::VideoFileSource::Open(path);
  for (int f : {44, 3, 20, 29, 31, 0}) {
    const cv::Mat image = *(*random)->Read(f);
    EXPECT_EQ(cv::norm(image, frames[static_cast<size_t>(f)], cv::NORM_INF), 0) << "frame " << f;
  }
}

TEST(H264Writer, RefusesOddSizesAndWrongFrames) {
  const std::string dir = test::MakeTempDir();
  auto odd = H264Writer::Open(dir + "/odd.mp4", cv::Size(161, 96), {});
  ASSERT_FALSE(odd);
  EXPECT_NE(odd.error().message.find("even"), std::string::npos) << odd.error().message;
  auto writer = H264Writer::Open(dir + "/ok.mp4", cv::Size(160, 96), {});
  ASSERT_TRUE(writer);
  const auto wrong = (*writer)->Write(cv::Mat(96, 100, CV_8UC3));
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("160x96"), std::string::npos) << wrong.error().message;
}

}  // namespace
}  // namespace chiro::synth
