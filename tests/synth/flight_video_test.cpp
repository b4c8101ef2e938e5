#include "core/synth/flight_video.h"

#include <gtest/gtest.h>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/skeleton_file.h"
#include "core/synth/camera_rig.h"
#include "core/video/frame_source.h"
#include "tests/support/scene.h"

namespace chiro::synth {
namespace {

TEST(FlightVideo, SeenMarkersAreBrightDotsAtTheirDistortedPixelsOnADarkBackground) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  RigOptions rig;
  rig.num_cameras = 4;
  const std::vector<camera::Camera> cameras = MakeCameraRig(rig);
  FlightOptions options;
  options.seconds = 0.05;
  const Flight flight = SynthesiseFlight(bat, options);
  const Eigen::VectorXd q = flight.q.row(3).transpose();
  const Eigen::Matrix3Xd markers = kinematics::MarkerPositions(bat, q);
  for (const camera::Camera& camera : cameras) {
    const cv::Mat image = RenderFlightFrame(bat, q, camera, {}, 3);  // one pose, no motion blur
    ASSERT_EQ(image.cols, 1280);
    ASSERT_EQ(image.rows, 720);
    const std::vector<bool> seen = MarkersSeen(bat, flight, 3, camera, {});
    for (Eigen::Index m = 0; m < markers.cols(); ++m) {
      if (!seen[static_cast<size_t>(m)]) continue;
      const Eigen::Vector2d px = camera.Project(markers.col(m));
      const cv::Vec3b value =
          image.at<cv::Vec3b>(static_cast<int>(std::lround(px.y())), static_cast<int>(std::lround(px.x())));
      EXPECT_GT(value[0], 200) << camera.name() << " marker " << bat.markers()[static_cast<size_t>(m)].name;
    }
    EXPECT_LT(cv::mean(image(cv::Rect(0, 0, 200, 120)))[0], 40) << "the corner is background";
  }
}

TEST(FlightVideo, WritesAnH264VideoWithOneFramePerFlightFrame) {
  const std::string dir = test::MakeTempDir();
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  RigOptions rig;
  rig.num_cameras = 1;
  FlightOptions options;
  options.seconds = 0.1;
  const Flight flight = SynthesiseFlight(bat, options);
  ASSERT_TRUE(WriteFlightVideo(bat, flight, MakeCameraRig(rig)[0], options.fps, dir + "/cam1.mp4"));
  auto source = video::VideoFileSource::Open(dir + "/cam1.mp4");
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_EQ((*source)->frame_count(), flight.num_frames());
  EXPECT_TRUE((*source)->Read(flight.num_frames() - 1));
}

}  // namespace
}  // namespace chiro::synth
