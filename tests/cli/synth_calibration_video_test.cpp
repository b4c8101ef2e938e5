// chiro synth --calibration-video: the light filmed by a small rig, its truth, and the light found back in the videos.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/calib/light_detection.h"
#include "core/calib/mcsc_points.h"
#include "core/camera/calibration.h"
#include "tests/cli/cli_run.h"
#include "tests/support/scene.h"

namespace chiro {
namespace {

using test::Chiro;

TEST(SynthCalibrationVideoCli, WritesVideosAndTheTruthTheLightIsFoundBackIn) {
  const std::string dir = test::MakeTempDir();
  const auto run = Chiro("synth --calibration-video " + dir + "/cal --cameras 3 --seconds 0.25 --fps 60", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("15 frames at 60 fps, 3 cameras"), std::string::npos) << run.err;
  const std::vector<std::vector<double>> path = test::ReadCsvRows(dir + "/cal/light_path.csv");
  ASSERT_EQ(path.size(), 15u);
  ASSERT_EQ(path[1].size(), 5u);  // frame, time, x, y, z
  EXPECT_DOUBLE_EQ(path[1][1], 1.0 / 60);
  const auto calibration = camera::ReadCalibration({dir + "/cal/calibration.toml"});
  ASSERT_TRUE(calibration.ok()) << calibration.error().message;
  ASSERT_EQ(calibration->cameras.size(), 3u);
  const std::string truth = dir + "/cal/truth/";
  const auto points = calib::ReadMcscPoints(truth + "points.dat", truth + "IdMat.dat", truth + "Res.dat", {});
  ASSERT_TRUE(points.ok()) << points.error().message;
  ASSERT_EQ(points->points.frame_count(), 15);
  for (int c = 0; c < 3; ++c) {
    const camera::Camera& camera = calibration->cameras[static_cast<size_t>(c)];
    const std::string video = dir + "/cal/videos/" + camera.name() + ".mp4";
    ASSERT_TRUE(std::filesystem::exists(video)) << video;
    for (int f = 0; f < 15; ++f) {
      if (!points->points.Seen(c, f)) continue;
      const Eigen::Vector3d x(path[f][2], path[f][3], path[f][4]);
      EXPECT_LT((camera.Project(x) - Eigen::Vector2d(points->points.u(c, f), points->points.v(c, f))).norm(), 1e-6)
          << "the truth's pixels are the calibration's projection of the path";
    }
  }
  std::vector<std::string> videos;
  for (const auto& camera : calibration->cameras) videos.push_back(dir + "/cal/videos/" + camera.name() + ".mp4");
  const auto found = calib::DetectLight(videos, {}, {});
  ASSERT_TRUE(found.ok()) << found.error().message;
  int compared = 0;
  for (int c = 0; c < 3; ++c) {
    for (int f = 0; f < 15; ++f) {
      if (!found->points.Seen(c, f) || !points->points.Seen(c, f)) continue;
      ++compared;
      EXPECT_LT(
          std::hypot(found->points.u(c, f) - points->points.u(c, f), found->points.v(c, f) - points->points.v(c, f)),
          0.5);
    }
  }
  EXPECT_GE(compared, 40) << "of 45 views";
}

TEST(SynthCalibrationVideoCli, WithoutAnOutputFolderSaysWhatIsExpected) {
  const std::string dir = test::MakeTempDir();
  const auto run = Chiro("synth --cameras 3", dir);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("expected --out DIR (a flight) or --calibration-video DIR"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace chiro
