// Runs the chiro executable the way a user does, end to end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/camera/calibration.h"
#include "core/io/csv_matrix.h"
#include "core/io/dltdv_points.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/skeleton_file.h"
#include "core/util/text.h"
#include "core/video/frame_source.h"
#include "tests/cli/cli_run.h"
#include "tests/io/c3d_reader.h"
#include "tests/support/label_key.h"
#include "tests/support/scene.h"

namespace chiro {
namespace {

using test::Chiro;
using test::CliRun;
using test::ReadCsvRows;
using test::WriteVideos;

// Writes a rig and the pixels of some points (some unseen) to dir.
std::vector<Eigen::Vector3d> WriteScene(const std::string& dir, const std::vector<camera::Camera>& cameras) {
  const auto points = test::RandomPointsInVolume(5, 31);
  io::PointTracks2d tracks =
      io::PointTracks2d::Empty({"pt1", "pt2", "pt3", "pt4", "pt5"}, static_cast<int>(cameras.size()), 3);
  for (int f = 0; f < 3; ++f)
    for (int p = 0; p < 5; ++p)
      for (int k = 0; k < static_cast<int>(cameras.size()); ++k) {
        const Eigen::Vector3d x = points[static_cast<size_t>(p)] + Eigen::Vector3d(0.1 * f, 0, 0);
        if (p == 4 && k > 0) continue;  // point 5 is seen by one camera only
        tracks.Set(test::Key(f, p, k), cameras[static_cast<size_t>(k)].Project(x));
      }
  EXPECT_TRUE(io::WriteXypts(dir + "/xypts.csv", tracks).ok());
  return points;
}

TEST(ChiroCli, TriangulateEndToEnd) {
  const std::string dir = test::MakeTempDir();
  const auto cameras = test::MakeTestRig(10);
  std::vector<std::string> notes;
  test::WriteFile(dir + "/calibration.toml", *camera::FormatAniposeToml({cameras, {}}, notes));
  const auto points = WriteScene(dir, cameras);
  const CliRun run = Chiro(
      "triangulate --calibration " + dir + "/calibration.toml --points " + dir + "/xypts.csv --out " + dir + "/trial",
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("3 frames x 5 points: 12 reconstructed, 3 missing"), std::string::npos) << run.err;
  const auto xyz = ReadCsvRows(dir + "/trial-xyzpts.csv");
  const auto res = ReadCsvRows(dir + "/trial-xyzres.csv");
  ASSERT_EQ(xyz.size(), 3u);
  ASSERT_EQ(res.size(), 3u);
  EXPECT_EQ(util::SplitLines(test::ReadFile(dir + "/trial-xyzpts.csv"))[0].substr(0, 23), "pt1_X,pt1_Y,pt1_Z,pt2_X");
  for (int f = 0; f < 3; ++f) {
    for (int p = 0; p < 4; ++p) {
      const Eigen::Vector3d truth = points[static_cast<size_t>(p)] + Eigen::Vector3d(0.1 * f, 0, 0);
      const Eigen::Vector3d got(xyz[f][3 * p], xyz[f][3 * p + 1], xyz[f][3 * p + 2]);
      EXPECT_LT((got - truth).norm(), 1e-9);
      EXPECT_LT(res[f][p], 1e-6);
    }
    EXPECT_TRUE(std::isnan(xyz[f][12]) && std::isnan(res[f][4])) << "a point in one camera must be missing";
  }
}

TEST(ChiroCli, TriangulateBottomLeftPointsWithAPinholeCalibration) {
  const std::string dir = test::MakeTempDir();
  const auto cameras = test::MakeTestRig(4);
  std::vector<std::string> notes;
  test::WriteFile(dir + "/calibration.toml", *camera::FormatAniposeToml({cameras, {}}, notes));
  const auto points = WriteScene(dir, cameras);
  auto tracks = *io::ReadXypts(dir + "/xypts.csv");
  ASSERT_TRUE(io::ConvertOrigin(tracks, cameras, camera::PixelOrigin::kTopLeft, camera::PixelOrigin::kBottomLeft).ok());
  ASSERT_TRUE(io::WriteXypts(dir + "/xypts_bl.csv", tracks).ok());
  const std::string base =
      "triangulate --calibration " + dir + "/calibration.toml --points " + dir + "/xypts_bl.csv --out " + dir + "/bl";
  ASSERT_EQ(Chiro(base + " --origin bottom-left", dir).exit_code, 0);
  const auto xyz = ReadCsvRows(dir + "/bl-xyzpts.csv");
  EXPECT_LT((Eigen::Vector3d(xyz[0][0], xyz[0][1], xyz[0][2]) - points[0]).norm(), 1e-9);
  // Without --origin the flipped points do not fit: large residuals, not silence.
  ASSERT_EQ(Chiro(base, dir).exit_code, 0);
  EXPECT_GT(ReadCsvRows(dir + "/bl-xyzres.csv")[0][0], 10);
}

TEST(ChiroCli, DltdvMethodWithDltCoefficients) {
  const std::string dir = test::MakeTempDir();
  const auto pinhole = test::MakeTestRig(3);
  std::vector<camera::Camera> cameras;
  for (const auto& c : pinhole)
    cameras.push_back(camera::Camera::Dlt(c.name(), *c.ToDlt11(), std::nullopt, {}, camera::PixelFrame::kAsDigitised));
  test::WriteFile(dir + "/coefficients.csv", test::DltCoefficientsCsv(pinhole));
  const auto points = WriteScene(dir, cameras);
  const CliRun run = Chiro("triangulate --calibration " + dir + "/coefficients.csv --points " + dir +
                               "/xypts.csv --method dltdv --out " + dir + "/dlt",
                           dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto xyz = ReadCsvRows(dir + "/dlt-xyzpts.csv");
  EXPECT_LT((Eigen::Vector3d(xyz[2][3], xyz[2][4], xyz[2][5]) - points[1] - Eigen::Vector3d(0.2, 0, 0)).norm(), 1e-9);
}

TEST(ChiroCli, FailuresAreMessagesNotCrashes) {
  const std::string dir = test::MakeTempDir();
  test::WriteFile(dir + "/bad.csv", "1,2\n3,oops\n");
  test::WriteFile(dir + "/xypts.csv", "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y\n1,2,3,4\n");
  CliRun run =
      Chiro("triangulate --calibration " + dir + "/bad.csv --points " + dir + "/xypts.csv --out " + dir + "/x", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("bad.csv:2: column 2: 'oops' is not a number"), std::string::npos) << run.err;
  run = Chiro("triangulate --calibration " + dir + "/missing.toml --points " + dir + "/xypts.csv --out " + dir + "/x",
              dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("missing.toml: no such file"), std::string::npos) << run.err;
  run = Chiro("triangulate --points " + dir + "/xypts.csv", dir);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--calibration"), std::string::npos) << run.err;
  run = Chiro("skeleton info --skeleton " + dir + "/xypts.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("not valid JSON"), std::string::npos) << run.err;
}

TEST(ChiroCli, SkeletonInfoAndCalibConvert) {
  const std::string dir = test::MakeTempDir();
  CliRun run = Chiro("skeleton info --json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"dof\": 51"), std::string::npos);
  run = Chiro("--version", dir);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("chiro "), std::string::npos);

  const auto cameras = test::MakeTestRig(3);
  test::WriteFile(dir + "/coefficients.csv", test::DltCoefficientsCsv(cameras));
  run =
      Chiro("calib convert " + dir + "/coefficients.csv --image-size 1280x720 --out " + dir + "/calibration.toml", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--origin"), std::string::npos) << run.err;
  run = Chiro("calib convert " + dir + "/coefficients.csv --origin top-left --image-size 1280x720 --out " + dir +
                  "/calibration.toml",
              dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto read = camera::ReadCalibration({dir + "/calibration.toml"});
  ASSERT_TRUE(read.ok()) << read.error().message;
  for (size_t k = 0; k < cameras.size(); ++k) {
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(3, 1)) {
      EXPECT_LT((read->cameras[k].ProjectLinear(x) - cameras[k].ProjectLinear(x)).norm(), 1e-6);
    }
  }
  // The output's name picks its format; --out-format overrides it.
  run = Chiro("calib convert " + dir + "/calibration.toml --out " + dir + "/cameras.yaml", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = Chiro("calib convert " + dir + "/cameras.yaml --out " + dir + "/mcsc --out-format mcsc", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const std::string& path : {dir + "/cameras.yaml", dir + "/mcsc"}) {
    const auto again = camera::ReadCalibration({path});
    ASSERT_TRUE(again.ok()) << again.error().message;
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(3, 1)) {
      EXPECT_LT((again->cameras[2].ProjectLinear(x) - cameras[2].ProjectLinear(x)).norm(), 1e-6) << path;
    }
  }
}

// A synthetic flight (6 frames, 3 cameras) in dir/flight and a project over
// small videos of it, dir/bat.chiro, made with chiro synth and chiro project new.
std::string MakeSynthProject(const std::string& dir) {
  EXPECT_EQ(Chiro("synth --out " + dir + "/flight --cameras 3 --seconds 0.05", dir).exit_code, 0);
  const std::vector<std::string> videos = WriteVideos(dir, 3, 6);
  const std::string project = dir + "/bat.chiro";
  const CliRun run = Chiro("project new --calibration " + dir + "/flight/calibration.toml --videos " + videos[0] + " " +
                               videos[1] + " " + videos[2] + " --out " + project,
                           dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return project;
}

TEST(ChiroCli, ProjectNewImportTrackExport) {
  const std::string dir = test::MakeTempDir();
  const std::string project = MakeSynthProject(dir);
  ASSERT_FALSE(::testing::Test::HasFailure());
  CliRun run = Chiro("project import-points " + project + " " + dir + "/flight/xypts.csv", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = Chiro("project track " + project + " --method isc --name first", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = Chiro("project info " + project + " --json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["frames"], 6);
  EXPECT_EQ(info["cameras"].size(), 3u);
  EXPECT_EQ(info["cameras"][0]["path"], "cam1.mp4");
  EXPECT_EQ(info["cameras"][0]["fps"], 120.0);
  EXPECT_EQ(info["runs"].size(), 1u);
  EXPECT_EQ(info["runs"][0]["name"], "first");

  // Export gives back the imported labels exactly.
  run = Chiro("project export-points " + project + " --out " + dir + "/back.csv", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto original = io::ReadXypts(dir + "/flight/xypts.csv");
  const auto back = io::ReadXypts(dir + "/back.csv");
  ASSERT_TRUE(original && back);
  EXPECT_EQ(back->point_names, original->point_names);
  ASSERT_EQ(back->values.rows(), original->values.rows());
  EXPECT_TRUE((back->values.array().isNaN() == original->values.array().isNaN()).all());
  const Eigen::ArrayXXd known = original->values.array().isNaN().select(0, original->values.array());
  EXPECT_LT((back->values.array().isNaN().select(0, back->values.array()) - known).abs().maxCoeff(), 1e-9);
  EXPECT_EQ(info["labels"].get<int>(), (original->values.array().isFinite()).count() / 2);

  run = Chiro("project info " + dir + "/flight/xypts.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("not a ChiroTrack project"), std::string::npos) << run.err;
  run = Chiro("project new --calibration " + dir + "/flight/calibration.toml --videos " + dir + "/cam1.mp4 --out " +
                  dir + "/x.chiro",
              dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("3 cameras but 1 videos"), std::string::npos) << run.err;
}

// A TRC's data rows: per frame, the marker coordinates (NaN for a gap).
std::vector<std::vector<double>> TrcRows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  const auto lines = util::SplitLines(test::ReadFile(path));
  for (size_t l = 6; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    std::vector<double> row;
    const auto fields = util::SplitFields(lines[l], '\t');
    for (size_t c = 2; c < fields.size(); ++c) row.push_back(*util::ParseDouble(fields[c], true));
    rows.push_back(row);
  }
  return rows;
}

TEST(ChiroCli, ProjectExportWritesMarkersOfTheLabelsOrTheRunAndTheAngles) {
  const std::string dir = test::MakeTempDir();
  const std::string project = MakeSynthProject(dir);
  ASSERT_FALSE(::testing::Test::HasFailure());

  // Nothing labelled yet: valid files of gaps; angles need a run.
  CliRun run = Chiro("project export " + project + " --trc " + dir + "/empty.trc --c3d " + dir + "/empty.c3d", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("no run stored"), std::string::npos) << run.out;
  std::vector<std::vector<double>> rows = TrcRows(dir + "/empty.trc");
  ASSERT_EQ(rows.size(), 6U);
  for (const auto& row : rows) EXPECT_TRUE(row.empty() || std::isnan(row[0]));
  const test::C3dFile empty = test::ReadC3d(test::ReadFile(dir + "/empty.c3d"));
  ASSERT_TRUE(empty.error.empty()) << empty.error;
  EXPECT_EQ(empty.frames.size(), 6U);
  run = Chiro("project export " + project + " --angles " + dir + "/a.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("no run stored"), std::string::npos) << run.err;

  // The truth's markers, in mm, to compare with.
  const auto truth = io::ReadCsvMatrix(dir + "/flight/truth.csv");
  ASSERT_TRUE(truth) << truth.error().message;
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  auto truth_mm = [&](int f) {
    const Eigen::VectorXd q = truth->values.row(f).segment(2, bat.num_dof()).transpose();
    return Eigen::Matrix3Xd(1000 * kinematics::MarkerPositions(bat, q));
  };
  auto worst_mm = [&](const std::vector<std::vector<double>>& trc) {
    double worst = 0;
    for (int f = 0; f < 6; ++f)
      for (int m = 0; m < static_cast<int>(bat.markers().size()); ++m)
        for (int a = 0; a < 3; ++a)
          worst = std::max(worst,
                           std::abs(trc[static_cast<size_t>(f)][static_cast<size_t>(3 * m + a)] - truth_mm(f)(a, m)));
    return worst;
  };

  ASSERT_EQ(Chiro("project import-points " + project + " " + dir + "/flight/xypts.csv", dir).exit_code, 0);
  run = Chiro("project export " + project + " --trc " + dir + "/labels.trc", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_LT(worst_mm(TrcRows(dir + "/labels.trc")), 1.0) << "triangulated from the synthetic pixels";

  ASSERT_EQ(Chiro("project track " + project + " --method isc --name first", dir).exit_code, 0);
  run = Chiro("project export " + project + " --trc " + dir + "/run.trc --c3d " + dir + "/run.c3d --angles " + dir +
                  "/angles.csv",
              dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("run 1 'first'"), std::string::npos) << run.out;
  rows = TrcRows(dir + "/run.trc");
  EXPECT_LT(worst_mm(rows), 30.0) << "the filter's markers";
  const test::C3dFile c3d = test::ReadC3d(test::ReadFile(dir + "/run.c3d"));
  ASSERT_TRUE(c3d.error.empty()) << c3d.error;
  ASSERT_EQ(c3d.frames.size(), 6U);
  EXPECT_NEAR(c3d.frames[3][0], rows[3][0], 1e-3) << "C3D and TRC hold the same markers";
  const auto angles = io::ReadCsvMatrix(dir + "/angles.csv");
  ASSERT_TRUE(angles) << angles.error().message;
  EXPECT_EQ(angles->names[2], truth->names[2]);
  EXPECT_EQ(angles->names[3], truth->names[2].substr(0, truth->names[2].size() - 2) + "_sigma_m");
  EXPECT_EQ(angles->values.rows(), 6);

  run = Chiro("project export " + project + " --trc " + dir + "/x.trc --run nosuch", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stored: 1 'first'"), std::string::npos) << run.err;
  run = Chiro("project export " + project, dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("nothing to export"), std::string::npos) << run.err;
}

TEST(ChiroCli, BenchVideoReportsStepPlaybackAndJump) {
  const std::string dir = test::MakeTempDir();
  const std::vector<std::string> videos = WriteVideos(dir, 3, 20);
  const CliRun run = Chiro("bench video " + videos[0] + " " + videos[1] + " " + videos[2] +
                               " --steps 10 --jumps 3 --json " + dir + "/v.json",
                           dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(test::ReadFile(dir + "/v.json"));
  EXPECT_EQ(out["cameras"], 3);
  EXPECT_EQ(out["frames"], 20);
  EXPECT_GT(out["step_ms_median"].get<double>(), 0);
  EXPECT_GT(out["playback_fps"].get<double>(), 0);
  EXPECT_TRUE(out["decode_errors"].empty());
}

TEST(ChiroCli, BenchAnnotateCountsActionsPerMode) {
  const std::string dir = test::MakeTempDir();
  double median[2];
  int i = 0;
  for (const char* guidance : {"none", "reproject"}) {
    const CliRun run = Chiro(std::string("bench annotate --cameras 6 --seconds 0.05 --guidance ") + guidance +
                                 " --json " + dir + "/" + guidance + ".json",
                             dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json out = nlohmann::json::parse(test::ReadFile(dir + "/" + guidance + ".json"));
    EXPECT_EQ(out["guidance"], guidance);
    EXPECT_EQ(out["frames"], 6);
    EXPECT_EQ(out["accuracy"]["missed"], 0);
    EXPECT_EQ(out["clicks_per_group"].size(), 5u);
    median[i++] = out["effort"]["median_actions_per_frame"].get<double>();
  }
  EXPECT_LT(median[1], median[0]) << "reprojection saves clicks";
  const CliRun bad = Chiro("bench annotate --guidance magic", dir);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--guidance 'magic'"), std::string::npos) << bad.err;
}

TEST(ChiroCli, BenchAnnotateFollowsTheNextBestClick) {
  const std::string dir = test::MakeTempDir();
  const CliRun run =
      Chiro("bench annotate --cameras 6 --seconds 0.03 --click next-best --json " + dir + "/nb.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(test::ReadFile(dir + "/nb.json"));
  EXPECT_EQ(out["click"], "next-best");
  EXPECT_EQ(out["accuracy"]["missed"], 0);
  EXPECT_NE(run.out.find("click order next-best"), std::string::npos) << run.out;
  const CliRun bad = Chiro("bench annotate --click best", dir);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--click"), std::string::npos) << bad.err;
}

TEST(ChiroCli, BenchAnnotateLearnsThePriorWhileLabelling) {
  const std::string dir = test::MakeTempDir();
  const CliRun run = Chiro(
      "bench annotate --cameras 6 --seconds 0.3 --rotation gpdm --prior-after-frames 12 "
      "--prior-every-frames 6 --prior-validation-frames 0 --json " +
          dir + "/gpdm.json",
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(test::ReadFile(dir + "/gpdm.json"));
  EXPECT_EQ(out["rotation"], "gpdm");
  ASSERT_GE(out["prior_fits"].size(), 1u);
  // 12 frames are fewer than a GPDM prior learns from: refused, said why, and tried again 6 frames later.
  EXPECT_EQ(out["prior_fits"][0]["labelled_frames"], 12);
  EXPECT_EQ(out["prior_fits"][0]["first_frame"], -1);
  EXPECT_NE(out["prior_fits"][0]["description"].get<std::string>().find("needs 30 labelled frames"), std::string::npos);
  EXPECT_NE(run.out.find("prior refused at 12 labelled frames"), std::string::npos) << run.out;
  const nlohmann::json& fitted = out["prior_fits"][3];
  EXPECT_EQ(fitted["labelled_frames"], 30);
  EXPECT_EQ(fitted["first_frame"], 30);
  EXPECT_EQ(out["with_prior"]["from_frame"], 30);
  EXPECT_EQ(out["accuracy"]["missed"], 0);

  const CliRun lonely = Chiro("bench annotate --rotation periodic --gpdm-model " + dir + "/gpdm.json", dir);
  EXPECT_EQ(lonely.exit_code, 1);
  EXPECT_NE(lonely.err.find("--gpdm-model needs --rotation gpdm"), std::string::npos) << lonely.err;
  const CliRun early = Chiro("bench annotate --rotation periodic --prior-after-frames 1", dir);
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_NE(early.err.find("--prior-after-frames must be at least 2"), std::string::npos) << early.err;
  const CliRun unchecked = Chiro("bench annotate --rotation periodic --prior-validation-frames -1", dir);
  EXPECT_EQ(unchecked.exit_code, 1);
  EXPECT_NE(unchecked.err.find("--prior-validation-frames must be at least 0"), std::string::npos) << unchecked.err;
}

TEST(ChiroCli, BenchAnnotateOnPixelsReportsWhatAutoLabellingProposed) {
  const std::string dir = test::MakeTempDir();
  const CliRun run = Chiro("bench annotate --video --cameras 6 --seconds 0.1 --json " + dir + "/pixels.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(test::ReadFile(dir + "/pixels.json"));
  EXPECT_TRUE(out["video"].get<bool>());
  EXPECT_EQ(out["render"]["realism"], "gopro");
  const nlohmann::json& proposed = out["auto"];
  ASSERT_TRUE(proposed.is_object());
  EXPECT_GT(proposed["proposals"].get<int>(), 0);
  EXPECT_LE(proposed["wrong"].get<int>(), proposed["proposals"].get<int>());
  EXPECT_NEAR(proposed["wrong_share"].get<double>(),
              proposed["wrong"].get<double>() / proposed["proposals"].get<double>(), 1e-12);
  EXPECT_LE(proposed["wrong_unflagged"].get<int>(), proposed["wrong"].get<int>());
  EXPECT_EQ(out["accuracy"]["missed"], 0) << "the annotator labels every marker the frames show";
  EXPECT_NE(run.out.find("auto labels: "), std::string::npos) << run.out;

  const CliRun without_video = Chiro("bench annotate --blur-scale 2", dir);
  EXPECT_NE(without_video.exit_code, 0);
  EXPECT_NE(without_video.err.find("--video"), std::string::npos) << without_video.err;
}

}  // namespace
}  // namespace chiro

namespace chiro {
namespace {

TEST(ChiroCli, SynthRendersVideosWithTheRealismFlags) {
  const std::string dir = test::MakeTempDir();
  for (const std::string flags : {"", "--realism off",
                                  "--blur-scale 2 --distractors 8 --moving-distractors 0 "
                                  "--dot-radius 2.5 --noise-grey 8 --no-occlusion"}) {
    const CliRun run = Chiro("synth --out " + dir + "/f --cameras 2 --seconds 0.05 --video " + flags, dir);
    ASSERT_EQ(run.exit_code, 0) << flags << ": " << run.err;
    for (const char* camera : {"cam1", "cam2"}) {
      auto video = video::VideoFileSource::Open(dir + "/f/videos/" + camera + ".mp4");
      ASSERT_TRUE(video) << flags << ": " << video.error().message;
      EXPECT_EQ((*video)->frame_count(), 6) << flags;
    }
  }
}

TEST(ChiroCli, SynthThenTrack) {
  const std::string dir = test::MakeTempDir();
  CliRun run = Chiro("synth --out " + dir + "/flight --seconds 0.1 --cameras 8 --noise-px 0.5 --dropout 0.05", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"calibration.toml", "xypts.csv", "truth.csv", "skeleton.json"}) {
    EXPECT_FALSE(test::ReadFile(dir + "/flight/" + file).empty()) << file;
  }
  EXPECT_EQ(util::SplitLines(test::ReadFile(dir + "/flight/truth.csv"))[0].substr(0, 33),
            "frame,time_s,body_tz_m,body_ty_m,");
  run = Chiro("track --calibration " + dir + "/flight/calibration.toml --points " + dir +
                  "/flight/xypts.csv --method isc --out " + dir + "/states.csv --summary " + dir + "/summary.json",
              dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = util::SplitLines(test::ReadFile(dir + "/states.csv"));
  ASSERT_EQ(lines.size(), 13u);                                            // header + 12 frames
  EXPECT_EQ(util::SplitFields(lines[0], ',').size(), 2u + 2u * 51u + 2u);  // + nis, rows
  const std::string summary = test::ReadFile(dir + "/summary.json");
  EXPECT_NE(summary.find("\"method\": \"isc\""), std::string::npos);
  EXPECT_NE(summary.find("\"divergence_events\": []"), std::string::npos) << summary;
  // The estimate explains the labels to about their noise (0.5 px).
  const size_t at = summary.find("\"reprojection_rmse_px\": ");
  ASSERT_NE(at, std::string::npos);
  const double rmse = std::stod(summary.substr(at + 24));
  EXPECT_GT(rmse, 0.2);
  EXPECT_LT(rmse, 1.0);

  run = Chiro("track --calibration " + dir + "/flight/calibration.toml --points " + dir +
                  "/flight/xypts.csv --process-noise wing=3 --out " + dir + "/x.csv",
              dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--process-noise 'wing=3'"), std::string::npos) << run.err;
  run = Chiro("track --calibration " + dir + "/flight/calibration.toml --points " + dir +
                  "/flight/xypts.csv --process-noise 9=3 --out " + dir + "/x.csv",
              dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("process noise given for group 9, but the skeleton has 5 groups"), std::string::npos)
      << run.err;
  // A typo is refused, never read as the default.
  run = Chiro("track --calibration " + dir + "/flight/calibration.toml --points " + dir +
                  "/flight/xypts.csv --translation damped --out " + dir + "/x.csv",
              dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--translation: unknown translation model 'damped': expected random-walk or damped-velocity"),
            std::string::npos)
      << run.err;
  run = Chiro("synth --out " + dir + "/one --cameras 1", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--cameras: a rig needs at least 2 cameras, not 1"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace chiro

namespace chiro {
namespace {

TEST(ChiroCli, GpdmTrainEvaluateSimulate) {
  const std::string dir = test::MakeTempDir();
  ASSERT_EQ(Chiro("synth --out " + dir + "/flight --seconds 0.25 --cameras 2", dir).exit_code, 0);
  CliRun run = Chiro("gpdm train --input " + dir + "/flight/truth.csv --max-iterations 200 --out " + dir +
                         "/model.json --summary " + dir + "/summary.json",
                     dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(test::ReadFile(dir + "/summary.json").find("\"dimensions\": 48"), std::string::npos);
  run = Chiro("gpdm evaluate --model " + dir + "/model.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"objective\""), std::string::npos);
  run = Chiro("gpdm simulate --model " + dir + "/model.json --steps 20 --out " + dir + "/traj.csv", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = util::SplitLines(test::ReadFile(dir + "/traj.csv"));
  ASSERT_EQ(lines.size(), 21u);
  EXPECT_EQ(util::SplitFields(lines[0], ',').size(), 1u + 3u + 2u * 48u);
  run = Chiro("gpdm sample --model " + dir + "/model.json --samples 3 --burn-in 2 --length 10 --out " + dir + "/s.csv",
              dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(util::SplitLines(test::ReadFile(dir + "/s.csv")).size(), 1u + 3u * 10u);
  EXPECT_NE(run.err.find("acceptance rate"), std::string::npos);
  run = Chiro(
      "gpdm infer --model " + dir + "/model.json --poses " + dir + "/flight/truth.csv --out " + dir + "/latent.csv",
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(util::SplitLines(test::ReadFile(dir + "/latent.csv")).size(), 1u + 30u);  // 0.25 s at 120 fps
  run = Chiro("gpdm simulate --model " + dir + "/model.json --from 999 --out " + dir + "/x.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--from '999'"), std::string::npos) << run.err;
  run = Chiro("gpdm train --input " + dir + "/flight/truth.csv --columns nope --out " + dir + "/m2.json", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("no column named 'nope'"), std::string::npos) << run.err;
}

TEST(ChiroCli, ExperimentFiltersNamesEachRunsRotationModel) {
  const std::string dir = test::MakeTempDir();
  const CliRun run = Chiro(
      "experiment filters --fps 60 --seconds 0.6 --cameras 6 --rotation periodic --json " + dir + "/out.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(test::ReadFile(dir + "/out.json"));
  EXPECT_EQ(json["rotation"], "periodic");
  ASSERT_EQ(json["runs"].size(), 3u) << "std, ci, isc";
  for (const nlohmann::json& each : json["runs"]) {
    EXPECT_EQ(each["rotation"], "periodic");
    EXPECT_GT(each["prior"]["installed"].get<int>(), 0) << each.dump();
    EXPECT_EQ(each["prior"]["first_frame"].get<int>() % 5, 0) << "refitted every 5 frames";
  }
}

}  // namespace
}  // namespace chiro

namespace chiro {
namespace {

TEST(ChiroCli, TrackWithTheRotationPriors) {
  const std::string dir = test::MakeTempDir();
  CliRun run = Chiro("synth --out " + dir + "/flight --seconds 0.5 --cameras 8 --noise-px 0.5", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string inputs =
      "track --calibration " + dir + "/flight/calibration.toml --points " + dir + "/flight/xypts.csv ";
  run = Chiro(inputs + "--rotation gpdm --out " + dir + "/states.csv --summary " + dir + "/summary.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string summary = test::ReadFile(dir + "/summary.json");
  EXPECT_NE(summary.find("\"rotation_prior\": \"gpdm: 3-d latent, 60 training frames, 48 DOFs (learned from a first "
                         "pass (random walk) over 60 frames"),
            std::string::npos)
      << summary;
  EXPECT_NE(run.err.find("rotation prior: gpdm"), std::string::npos) << run.err;

  run = Chiro(inputs + "--rotation periodic --out " + dir + "/states.csv --summary " + dir + "/summary.json", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(test::ReadFile(dir + "/summary.json").find("\"rotation_prior\": \"periodic"), std::string::npos);
  EXPECT_NE(run.err.find("refitted online"), std::string::npos) << run.err;

  run = Chiro(inputs + "--rotation gpdm --gpdm-model " + dir + "/missing.json --out " + dir + "/x.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(dir + "/missing.json"), std::string::npos) << run.err;
  run = Chiro(inputs + "--gpdm-model " + dir + "/missing.json --out " + dir + "/x.csv", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("a GPDM model is used only with the rotation model gpdm"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace chiro
