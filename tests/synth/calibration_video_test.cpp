// The calibration light's path: in the box, filling it, smooth, and seen by the demo rig as a calibration needs.
#include "core/synth/calibration_video.h"

#include <gtest/gtest.h>

#include <iostream>

#include "core/synth/camera_rig.h"

namespace chiro::synth {
namespace {

TEST(CalibrationLightPath, StaysInTheBoxFillsItAndMovesSmoothly) {
  const CalibrationVideoOptions options{.frames = 3000};  // 25 s at 120 fps
  const Eigen::Matrix3Xd path = CalibrationLightPath(options);
  const Eigen::Vector3d low = options.box_centre - options.box_half_size,
                        high = options.box_centre + options.box_half_size;
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(path.row(i).minCoeff(), low(i));
    EXPECT_LE(path.row(i).maxCoeff(), high(i));
    // The sweep covers most of each axis: at least 70% of the box's width.
    EXPECT_GT(path.row(i).maxCoeff() - path.row(i).minCoeff(), 0.7 * 2 * options.box_half_size(i)) << "axis " << i;
  }
  const Eigen::VectorXd steps = (path.rightCols(2999) - path.leftCols(2999)).colwise().norm();
  EXPECT_LT(steps.maxCoeff() * options.fps, 3.0) << "m/s: a hand-held light, not a jump";
  EXPECT_GT(steps.mean() * options.fps, 0.3) << "m/s: it moves";
  std::cout << "light speed: mean " << steps.mean() * options.fps << " m/s, top " << steps.maxCoeff() * options.fps
            << " m/s\n";
  EXPECT_NE(CalibrationLightPath({.frames = 10, .seed = 2}).col(5), CalibrationLightPath({.frames = 10}).col(5));
}

TEST(CalibrationLightPixels, TheDemoRigSeesMostFramesAndMissesSome) {
  const std::vector<camera::Camera> rig = MakeCameraRig();
  const Eigen::Matrix3Xd path = CalibrationLightPath({.frames = 3000});
  Eigen::MatrixXd u, v;
  CalibrationLightPixels(rig, path, u, v);
  const Eigen::Index seen = (u.array() == u.array()).count();
  const double share = static_cast<double>(seen) / static_cast<double>(u.size());
  EXPECT_GT(share, 0.6);
  EXPECT_LT(share, 1.0) << "some frames are out of some views";
  for (Eigen::Index f = 0; f < u.cols(); ++f) {
    ASSERT_GE((u.col(f).array() == u.col(f).array()).count(), 2) << "frame " << f << " is seen twice at least";
  }
  std::cout << "the light is in view in " << 100 * share << "% of camera-frames\n";
}

}  // namespace
}  // namespace chiro::synth
