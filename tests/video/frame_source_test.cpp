#include "core/video/frame_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <thread>

#include "core/video/frame_cache.h"
#include "core/video/frame_loader.h"
#include "tests/support/scene.h"

namespace chiro::video {
namespace {

// A video whose every frame differs (moving noise and a frame counter bar),
// with a short keyframe interval so seeks land between keyframes.
std::string WriteVideo(const std::string& dir, const std::string& name, int frames, int fourcc) {
  const std::string path = dir + "/" + name;
  cv::VideoWriter writer(path, fourcc, 120, cv::Size(160, 96));
  EXPECT_TRUE(writer.isOpened()) << path;
  std::mt19937 rng(7);
  for (int f = 0; f < frames; ++f) {
    cv::Mat image(96, 160, CV_8UC3);
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(60));
    cv::rectangle(image, cv::Rect(0, 80, 2 * f + 1, 16), cv::Scalar(255, 255, 255), cv::FILLED);
    cv::circle(image, cv::Point(10 + f, 40), 6, cv::Scalar(0, 200, 255), cv::FILLED);
    writer.write(image);
  }
  return path;
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(VideoFileSource, RandomAccessReturnsExactlyTheSequentialFrames) {
  const std::string dir = test::MakeTempDir();
  for (int fourcc : {cv::VideoWriter::fourcc('a', 'v', 'c', '1'), cv::VideoWriter::fourcc('m', 'p', '4', 'v')}) {
    const std::string path = WriteVideo(dir, "v" + std::to_string(fourcc) + ".mp4", 70, fourcc);
    auto sequential = VideoFileSource::Open(path);
    ASSERT_TRUE(sequential) << sequential.error().message;
    ASSERT_EQ((*sequential)->frame_count(), 70);
    std::vector<cv::Mat> frames;
    for (int f = 0; f < 70; ++f) frames.push_back(*(*sequential)->Read(f));

    auto random = VideoFileSource::Open(path);
    ASSERT_TRUE(random);
    std::vector<int> order(70);
    for (int f = 0; f < 70; ++f) order[static_cast<size_t>(f)] = f;
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    for (int f : order) {
      auto image = (*random)->Read(f);
      ASSERT_TRUE(image) << image.error().message;
      EXPECT_TRUE(SameImage(*image, frames[static_cast<size_t>(f)])) << "frame " << f << " of " << path;
    }
    auto beyond = (*random)->Read(70);
    ASSERT_FALSE(beyond);
    EXPECT_NE(beyond.error().message.find("outside 0..69"), std::string::npos);
  }
}

TEST(VideoFileSource, MissingAndUndecodableFilesAreErrors) {
  const std::string dir = test::MakeTempDir();
  auto missing = VideoFileSource::Open(dir + "/none.mp4");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("no such video file"), std::string::npos);
  test::WriteFile(dir + "/text.mp4", "not a video");
  auto garbage = VideoFileSource::Open(dir + "/text.mp4");
  ASSERT_FALSE(garbage);
  EXPECT_NE(garbage.error().message.find("text.mp4"), std::string::npos);
}

TEST(ImageSequenceSource, ReadsFramesInNaturalOrder) {
  const std::string dir = test::MakeTempDir();
  for (int f : {10, 2, 1}) {
    cv::imwrite(dir + "/img" + std::to_string(f) + ".png", cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(f)));
  }
  auto source = ImageSequenceSource::Open(dir);
  ASSERT_TRUE(source) << source.error().message;
  ASSERT_EQ((*source)->frame_count(), 3);
  EXPECT_EQ((*(*source)->Read(0)).at<cv::Vec3b>(0, 0)[0], 1);
  EXPECT_EQ((*(*source)->Read(2)).at<cv::Vec3b>(0, 0)[0], 10) << "img10 after img2";
}

TEST(FrameCache, EvictsTheLeastRecentlyUsedBeyondTheBudget) {
  const cv::Mat frame(10, 10, CV_8UC3);  // 300 bytes
  FrameCache cache(900);
  for (int f = 0; f < 3; ++f) cache.Insert(0, f, frame.clone());
  ASSERT_TRUE(cache.Find(0, 0));  // 0 is now the most recent
  cache.Insert(1, 7, frame.clone());
  EXPECT_TRUE(cache.Contains(0, 0));
  EXPECT_FALSE(cache.Contains(0, 1)) << "the least recently used went";
  EXPECT_TRUE(cache.Contains(0, 2));
  EXPECT_TRUE(cache.Contains(1, 7));
  EXPECT_LE(cache.bytes(), 900u);
}

TEST(FrameLoader, DecodesTheCurrentFrameOfEveryCameraInTheBackground) {
  const std::string dir = test::MakeTempDir();
  std::vector<std::unique_ptr<FrameSource>> sources;
  std::vector<std::vector<cv::Mat>> truth;
  for (int k = 0; k < 3; ++k) {
    const std::string path =
        WriteVideo(dir, "c" + std::to_string(k) + ".mp4", 40 + k, cv::VideoWriter::fourcc('m', 'p', '4', 'v'));
    auto reader = VideoFileSource::Open(path);
    truth.emplace_back();
    for (int f = 0; f < (*reader)->frame_count(); ++f) truth.back().push_back(*(*reader)->Read(f));
    sources.push_back(VideoFileSource::Open(path).value());
  }
  FrameLoader loader(std::move(sources));
  std::atomic<int> ready{0};
  loader.on_ready([&](int, int) { ++ready; });
  EXPECT_FALSE(loader.Get(0, 30)) << "nothing is decoded before it is asked for";
  loader.WaitForFrame(30);
  for (int k = 0; k < 3; ++k) {
    const auto image = loader.Get(k, 30);
    ASSERT_TRUE(image) << "camera " << k;
    EXPECT_TRUE(SameImage(*image, truth[static_cast<size_t>(k)][30]));
  }
  loader.WaitForFrame(31);  // prefetched after 30: already there or decoded now
  EXPECT_TRUE(SameImage(*loader.Get(2, 31), truth[2][31]));
  // on_ready runs after the frame is in the cache: give the last calls a moment.
  for (int i = 0; i < 500 && ready.load() < 6; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GE(ready.load(), 6);
  loader.WaitForFrame(41);  // only camera 2 has a frame 41; the others settle at once
  EXPECT_TRUE(loader.Get(2, 41));
  for (const std::string& error : loader.errors()) EXPECT_TRUE(error.empty()) << error;
}

TEST(FrameLoader, PrefetchesAheadOfTheFirstFrameWithoutAnotherMove) {
  // The window needs the frame size, known only after the first decode; the
  // person who opens a project and looks should find the next frames ready.
  const std::string dir = test::MakeTempDir();
  std::vector<std::unique_ptr<FrameSource>> sources;
  sources.push_back(
      VideoFileSource::Open(WriteVideo(dir, "c.mp4", 20, cv::VideoWriter::fourcc('m', 'p', '4', 'v'))).value());
  FrameLoader loader(std::move(sources));
  loader.WaitForFrame(0);
  for (int i = 0; i < 500 && !loader.cache().Contains(0, 3); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(loader.cache().Contains(0, 3)) << "frame 3 is prefetched while frame 0 stays current";
}

TEST(FrameLoader, FrameOffsetsMapProjectFramesToEachCamerasOwn) {
  const std::string dir = test::MakeTempDir();
  const std::string path = WriteVideo(dir, "c.mp4", 20, cv::VideoWriter::fourcc('m', 'p', '4', 'v'));
  auto reader = VideoFileSource::Open(path);
  std::vector<std::unique_ptr<FrameSource>> sources;
  sources.push_back(VideoFileSource::Open(path).value());
  sources.push_back(VideoFileSource::Open(path).value());
  LoaderOptions options;
  options.frame_offsets = {0, 3};  // camera 1 started 3 frames earlier
  FrameLoader loader(std::move(sources), options);
  loader.WaitForFrame(5);
  EXPECT_TRUE(SameImage(*loader.Get(0, 5), *(*reader)->Read(5)));
  EXPECT_TRUE(SameImage(*loader.Get(1, 5), *(*reader)->Read(8)));
  loader.WaitForFrame(18);  // camera 1's video ended at project frame 16
  EXPECT_TRUE(loader.Get(0, 18));
  EXPECT_FALSE(loader.Get(1, 18));
}

std::vector<std::unique_ptr<FrameSource>> ThreeVideosOf30Frames() {
  const std::string dir = test::MakeTempDir();
  std::vector<std::unique_ptr<FrameSource>> sources;
  for (int k = 0; k < 3; ++k) {
    const std::string path =
        WriteVideo(dir, "c" + std::to_string(k) + ".mp4", 30, cv::VideoWriter::fourcc('m', 'p', '4', 'v'));
    sources.push_back(VideoFileSource::Open(path).value());
  }
  return sources;
}

TEST(FrameLoader, SettlesWhenTheCacheHoldsLessThanTheWholePrefetch) {
  std::vector<std::unique_ptr<FrameSource>> sources = ThreeVideosOf30Frames();
  LoaderOptions options;
  options.cache_budget_bytes = 12 * 160 * 96 * 3;  // 12 frames; the default window wants 3 x 11
  FrameLoader loader(std::move(sources), options);
  auto stepped = std::async(std::launch::async, [&] {
    for (int f = 0; f < 30; ++f) loader.WaitForFrame(f);
  });
  if (stepped.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    ADD_FAILURE() << "stepping never settled: the prefetch pushed the current frames out";
    std::_Exit(1);  // the loader's threads cannot be joined
  }
  EXPECT_LE(loader.cache().bytes(), options.cache_budget_bytes);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(loader.Get(k, 29));
}

// As the workbench waits: it never blocks, it polls IsSettled and asks again for what was pushed out.
TEST(FrameLoader, AFramePushedOutBeforeEveryCameraHadItIsAskedForAgain) {
  std::vector<std::unique_ptr<FrameSource>> sources = ThreeVideosOf30Frames();
  LoaderOptions options;
  // 24 frames, and jumps back and forth: a frame already cached when it became current can be pushed out before
  // the tiles take it, and is not asked for again by itself (without RequestUnsettled, frame 4 never settled).
  options.cache_budget_bytes = 24 * 160 * 96 * 3;
  FrameLoader loader(std::move(sources), options);
  const auto settled = [&](int f) {
    for (int k = 0; k < loader.num_cameras(); ++k)
      if (!loader.IsSettled(k, f)) return false;
    return true;
  };
  std::vector<int> visits;
  for (int f = 0; f < 10; ++f) visits.push_back(f);
  for (int f : {25, 4, 19, 8}) visits.push_back(f);
  for (int f = 9; f < 30; ++f) visits.push_back(f);
  for (int f : visits) {
    loader.SetCurrentFrame(f);
    int polls = 0;
    for (; !settled(f) && polls < 6000; ++polls) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (polls % 10 == 9) loader.RequestUnsettled(f);
    }
    ASSERT_LT(polls, 6000) << "frame " << f << " never settled";
    for (int k = 0; k < loader.num_cameras(); ++k) (void)loader.Get(k, f);  // the tiles show it
  }
}

}  // namespace
}  // namespace chiro::video
