// chiro calib selfcal on MultiCamSelfCal's own quick-test set (tests/data/mcsc), as a user compares the two:
// the target is the toolbox's published figure, 0.62 px mean over 522 points.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/camera/calibration.h"
#include "tests/cli/cli_run.h"
#include "tests/support/scene.h"
#include "tests/support/test_data.h"

namespace chiro {
namespace {

TEST(ChiroCliSelfcal, BeatsMultiCamSelfCalOnItsQuickTestSetAndSaysTheWorldIsUpToASimilarity) {
  const std::string dir = test::MakeTempDir();
  const std::string set = test::TestDataPath("mcsc/DATA20100906_134124/");
  const test::CliRun run =
      test::Chiro("calib selfcal --points " + set + "points.dat --idmat " + set + "IdMat.dat --res " + set +
                      "Res.dat --out " + dir + "/cal.toml --report " + dir + "/report.json",
                  dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(test::ReadFile(dir + "/report.json"));
  std::printf("mean %.3f px over %d observations of %d points\n", report["mean_px"].get<double>(),
              report["observations"].get<int>(), report["points"].get<int>());
  EXPECT_LT(report["mean_px"].get<double>(), 0.62);
  EXPECT_GE(report["points"].get<int>(), 522);
  ASSERT_EQ(report["cameras"].size(), 4u);
  for (const auto& camera : report["cameras"]) {
    EXPECT_FALSE(camera["dropped"].get<bool>()) << camera["name"];
    EXPECT_LT(camera["mean_all_px"].get<double>(), 1.0) << camera["name"] << ": outliers included";
  }
  EXPECT_FALSE(report["metric"].get<bool>()) << "no wand, floor or centres: no metres";
  EXPECT_NE(run.out.find("up to a similarity"), std::string::npos) << run.out;
  const auto calibration = camera::ReadCalibration({dir + "/cal.toml"});
  ASSERT_TRUE(calibration) << calibration.error().message;
  EXPECT_EQ(calibration->cameras.size(), 4u);
  EXPECT_TRUE(calibration->up_to_similarity) << "the file says so too";
}

TEST(ChiroCliSelfcal, RefusesAMissingOutputFolderBeforeSolving) {
  const std::string dir = test::MakeTempDir();
  const std::string set = test::TestDataPath("mcsc/DATA20100906_134124/");
  const test::CliRun run = test::Chiro("calib selfcal --points " + set + "points.dat --idmat " + set +
                                           "IdMat.dat --res " + set + "Res.dat --out " + dir + "/no/such/cal.toml",
                                       dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("does not exist"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("calibrating"), std::string::npos) << "refused before the work: " << run.err;
}

}  // namespace
}  // namespace chiro
