#include "core/video/frame_allocator.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <opencv2/videoio.hpp>

#include "core/video/frame_source.h"
#include "tests/support/scene.h"

namespace chiro::video {
namespace {

constexpr uintptr_t kHugePage = uintptr_t{2} << 20;

bool Mapped(const void* address) {
  unsigned char resident = 0;
  const auto page = reinterpret_cast<uintptr_t>(address) & ~static_cast<uintptr_t>(getpagesize() - 1);
  return mincore(reinterpret_cast<void*>(page), 1, &resident) == 0 || errno != ENOMEM;
}

TEST(HugePageFrameAllocator, GivesAlignedFramesWithOpenCvsLayoutAndUnmapsTheLastRelease) {
  cv::Mat frame;
  frame.allocator = HugePageFrameAllocator();
  frame.create(720, 1280, CV_8UC3);
  ASSERT_EQ(frame.u->currAllocator, HugePageFrameAllocator());
  EXPECT_EQ(reinterpret_cast<uintptr_t>(frame.data) % kHugePage, 0u);
  EXPECT_TRUE(frame.isContinuous());
  EXPECT_EQ(frame.step[0], 1280u * 3);
  cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Mat copy = frame.clone();  // OpenCV's own allocator
  EXPECT_EQ(cv::norm(frame, copy, cv::NORM_INF), 0);
  const uchar* last = frame.data + frame.total() * frame.elemSize() - 1;
  EXPECT_TRUE(Mapped(last));

  cv::Mat shared = frame;
  frame.release();
  EXPECT_TRUE(Mapped(last)) << "another Mat still holds it";
  EXPECT_EQ(cv::norm(shared, copy, cv::NORM_INF), 0);
  shared.release();
  EXPECT_FALSE(Mapped(last));
}

// 720p, so a frame spans a huge page and ordinary ones; decoded into a new buffer, then into the same one again as
// the cache's spares are.
TEST(HugePageFrameAllocator, VideoFramesAreDecodedIntoItAsOpenCvDecodesThem) {
  const std::string path = test::MakeTempDir() + "/noise.mp4";
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 120, cv::Size(1280, 720));
    ASSERT_TRUE(writer.isOpened());
    cv::Mat image(720, 1280, CV_8UC3);
    for (int f = 0; f < 3; ++f) writer.write((cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256)), image));
  }
  auto source = VideoFileSource::Open(path);
  ASSERT_TRUE(source) << source.error().message;
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  cv::Mat reused;
  for (int f = 0; f < 3; ++f) {
    cv::Mat fresh, theirs;
    ASSERT_TRUE((*source)->ReadInto(f, fresh)) << f;
    ASSERT_TRUE(capture.read(theirs)) << f;
    EXPECT_EQ(fresh.u->currAllocator, HugePageFrameAllocator()) << f;
    ASSERT_EQ(fresh.size(), theirs.size());
    EXPECT_EQ(cv::norm(fresh, theirs, cv::NORM_INF), 0) << f;
    if (f == 0) {
      reused = fresh;
      continue;
    }
    const uchar* buffer = reused.data;
    ASSERT_TRUE((*source)->ReadInto(f, reused)) << f;
    EXPECT_EQ(reused.data, buffer) << "decoded into the buffer it was given, frame " << f;
    EXPECT_EQ(cv::norm(reused, theirs, cv::NORM_INF), 0) << f;
  }
}

}  // namespace
}  // namespace chiro::video
