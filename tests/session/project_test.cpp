#include "core/session/project.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/export/project_export.h"
#include "core/synth/camera_rig.h"
#include "tests/support/label_key.h"
#include "tests/support/scene.h"

namespace chiro::session {
namespace {

namespace fs = std::filesystem;
using camera::LabelProvenance;
using test::Key;

// A folder of `frames` small grey PNGs.
std::string WriteImageFolder(const std::string& dir, const std::string& name, int frames) {
  const std::string folder = dir + "/" + name;
  fs::create_directories(folder);
  for (int f = 0; f < frames; ++f) {
    cv::imwrite(folder + "/frame" + std::to_string(f + 1) + ".png", cv::Mat(8, 12, CV_8UC1, cv::Scalar(10 * f)));
  }
  return folder;
}

ProjectSetup MakeSetup(const std::string& dir, int cameras = 3) {
  ProjectSetup setup;
  synth::RigOptions rig;
  rig.num_cameras = cameras;
  setup.calibration.cameras = synth::MakeCameraRig(rig);
  for (int k = 0; k < cameras; ++k) {
    const std::string folder = WriteImageFolder(dir, "cam" + std::to_string(k), 4);
    setup.sources.push_back({setup.calibration.cameras[static_cast<size_t>(k)].name(), SourceKind::kImages, folder, 4,
                             120, k == 2 ? 1 : 0});
  }
  return setup;
}

void ExecSql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

TEST(Project, CreateAndReopenKeepsCamerasSourcesAndSkeleton) {
  const std::string dir = test::MakeTempDir();
  const ProjectSetup setup = MakeSetup(dir);
  {
    auto created = Project::Create(dir + "/p.chiro", setup);
    ASSERT_TRUE(created) << created.error().message;
  }
  auto project = Project::Open(dir + "/p.chiro");
  ASSERT_TRUE(project) << project.error().message;
  EXPECT_EQ(project->schema_version(), kSchemaVersion);
  ASSERT_EQ(project->sources().size(), 3u);
  EXPECT_EQ(project->sources()[0].path, "cam0") << "stored relative to the project file";
  EXPECT_TRUE(fs::is_directory(project->ResolvedPath(project->sources()[0])));
  EXPECT_EQ(project->num_frames(), 4) << "camera 2's offset of one frame: its video starts a frame early";
  ASSERT_EQ(project->calibration().cameras.size(), 3u);
  const Eigen::Vector3d x(0.1, -0.2, 1.4);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(project->calibration().cameras[k].name(), setup.calibration.cameras[k].name());
    EXPECT_LT((project->calibration().cameras[k].Project(x) - setup.calibration.cameras[k].Project(x)).norm(), 1e-6);
  }
  EXPECT_EQ(project->skeleton().markers().size(), 34u);
}

TEST(Project, ReplacesItsCalibrationKeepingNamesAndTheOneBefore) {
  const std::string dir = test::MakeTempDir();
  const ProjectSetup setup = MakeSetup(dir);
  ASSERT_TRUE(Project::Create(dir + "/p.chiro", setup));
  synth::RigOptions rig;
  rig.num_cameras = 3;
  rig.distance_m = 3.1;
  camera::Calibration recalibrated;
  for (const camera::Camera& camera : synth::MakeCameraRig(rig))
    recalibrated.cameras.push_back(camera.Renamed("light" + camera.name()));
  {
    auto project = Project::Open(dir + "/p.chiro");
    ASSERT_TRUE(project);
    EXPECT_FALSE(*project->PreviousCalibration()) << "none replaced yet";
    camera::Calibration two = recalibrated;
    two.cameras.pop_back();
    const util::Status refused = project->ReplaceCalibration(two);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("2 cameras but the project has 3"), std::string::npos)
        << refused.error().message;
    ASSERT_TRUE(project->ReplaceCalibration(recalibrated));
  }
  auto project = Project::Open(dir + "/p.chiro");  // as after a restart
  ASSERT_TRUE(project) << project.error().message;
  const auto previous = project->PreviousCalibration();
  ASSERT_TRUE(previous && *previous);
  const Eigen::Vector3d x(0.1, -0.2, 1.4);
  for (size_t k = 0; k < 3; ++k) {
    const camera::Camera& now = project->calibration().cameras[k];
    EXPECT_EQ(now.name(), setup.calibration.cameras[k].name()) << "the project's camera names stay";
    EXPECT_LT((now.Project(x) - recalibrated.cameras[k].Project(x)).norm(), 1e-6);
    EXPECT_GT((now.Project(x) - setup.calibration.cameras[k].Project(x)).norm(), 1) << "it did change";
    EXPECT_LT(((*previous)->cameras[k].Project(x) - setup.calibration.cameras[k].Project(x)).norm(), 1e-6);
  }
}

TEST(Project, AWorldUpToASimilarityIsKeptAndRefusesMetricExports) {
  const std::string dir = test::MakeTempDir();
  ProjectSetup setup = MakeSetup(dir);
  setup.calibration.up_to_similarity = true;
  ASSERT_TRUE(Project::Create(dir + "/p.chiro", setup));
  auto project = Project::Open(dir + "/p.chiro");
  ASSERT_TRUE(project) << project.error().message;
  EXPECT_TRUE(project->calibration().up_to_similarity);
  for (const auto kind : {exporting::ExportKind::kTrc, exporting::ExportKind::kC3d}) {
    const auto exported = exporting::ExportProject(*project, kind, dir + "/out", {.run = "", .from = "labels"});
    ASSERT_FALSE(exported.ok());
    EXPECT_NE(exported.error().message.find("up to a similarity"), std::string::npos) << exported.error().message;
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
  EXPECT_TRUE(exporting::ExportProject(*project, exporting::ExportKind::kXypts, dir + "/labels.csv").ok())
      << "pixels have their unit";
}

TEST(Project, LabelsKeepProvenanceAndTimeAndCanBeReplacedOrRemoved) {
  const std::string dir = test::MakeTempDir();
  auto project = Project::Create(dir + "/p.chiro", MakeSetup(dir));
  ASSERT_TRUE(project) << project.error().message;
  const camera::LabelKey in_camera_1 = Key(2, 5, 1), in_camera_0 = Key(2, 5, 0);
  ASSERT_TRUE(project->SetLabel({in_camera_1, {100.5, 200.25}, LabelProvenance::kManual, ""}));
  ASSERT_TRUE(project->SetLabel({in_camera_0, {0, 0}, LabelProvenance::kUntrackable, ""}));
  ASSERT_TRUE(project->SetLabel({in_camera_1, {101, 201}, LabelProvenance::kAcceptedPrediction, ""}));  // replaces
  std::vector<Label> labels = *project->LabelsInFrame(2);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].key, in_camera_0);
  EXPECT_EQ(labels[0].provenance, LabelProvenance::kUntrackable);
  EXPECT_EQ(labels[1].provenance, LabelProvenance::kAcceptedPrediction);
  EXPECT_EQ(labels[1].px, Eigen::Vector2d(101, 201));
  EXPECT_EQ(labels[1].edited_at.size(), 24u) << labels[1].edited_at;  // 2026-12-14T18:00:00.000Z
  EXPECT_EQ(*project->CountLabels(), 1) << "untrackable marks are not labels";
  const camera::PointTracks2d tracks = *project->AllLabels();
  EXPECT_EQ(tracks.Get(in_camera_1), Eigen::Vector2d(101, 201));
  EXPECT_FALSE(tracks.Get(in_camera_0).allFinite());
  ASSERT_TRUE(project->RemoveLabel(in_camera_1));
  EXPECT_EQ(*project->CountLabels(), 0);
  EXPECT_FALSE(project->SetLabel({Key(3, 0, 0), {NAN, 1}, LabelProvenance::kManual, ""}));
}

TEST(Project, ACopyHasEveryLabelAndItsEditsLeaveTheOriginalAlone) {
  const std::string dir = test::MakeTempDir();
  auto original = Project::Create(dir + "/p.chiro", MakeSetup(dir));
  ASSERT_TRUE(original) << original.error().message;
  ASSERT_TRUE(original->SetLabel({Key(1, 3, 0), {10, 20}, LabelProvenance::kManual, ""}));
  ASSERT_TRUE(original->CopyTo(dir + "/copy.chiro"));  // while the original is open, its last label in the WAL
  auto copy = Project::Open(dir + "/copy.chiro");
  ASSERT_TRUE(copy) << copy.error().message;
  EXPECT_EQ(copy->sources().size(), 3u);
  EXPECT_EQ(copy->AllLabels()->Get(Key(1, 3, 0)), Eigen::Vector2d(10, 20));
  ASSERT_TRUE(copy->SetLabel({Key(2, 3, 0), {11, 21}, LabelProvenance::kManual, ""}));
  EXPECT_EQ(*copy->CountLabels(), 2);
  EXPECT_EQ(*original->CountLabels(), 1);
  const util::Status again = original->CopyTo(dir + "/copy.chiro");
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("exists already"), std::string::npos) << again.error().message;
}

TEST(Project, AppliesAFramesEditsInOneTransactionAllOrNone) {
  const std::string dir = test::MakeTempDir();
  auto project = Project::Create(dir + "/p.chiro", MakeSetup(dir));
  ASSERT_TRUE(project) << project.error().message;
  ASSERT_TRUE(project->SetLabel({Key(1, 3, 0), {5, 6}, LabelProvenance::kManual, ""}));
  const std::vector<LabelEdit> edits = {
      {Key(1, 0, 0), Label{Key(1, 0, 0), {10, 20}, LabelProvenance::kAuto, ""}},
      {Key(1, 0, 1), Label{Key(1, 0, 1), {}, LabelProvenance::kUntrackable, ""}},
      {Key(1, 3, 0), std::nullopt},  // removed
  };
  ASSERT_TRUE(project->ApplyLabelEdits(edits));
  std::vector<Label> labels = *project->LabelsInFrame(1);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].px, Eigen::Vector2d(10, 20));
  EXPECT_EQ(labels[0].provenance, LabelProvenance::kAuto);
  EXPECT_EQ(labels[1].provenance, LabelProvenance::kUntrackable);

  // One bad edit (a pixel label without a pixel) after a good one and a removal: nothing of the batch is stored.
  const util::Status refused = project->ApplyLabelEdits({
      {Key(1, 5, 2), Label{Key(1, 5, 2), {1, 1}, LabelProvenance::kAuto, ""}},
      {Key(1, 0, 0), std::nullopt},
      {Key(1, 6, 2), Label{Key(1, 6, 2), {NAN, 1}, LabelProvenance::kAuto, ""}},
  });
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("finite pixel"), std::string::npos) << refused.error().message;
  labels = *project->LabelsInFrame(1);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].key, Key(1, 0, 0));
}

TEST(Project, ImportsPointTracksInOneTransactionAndStoresRuns) {
  const std::string dir = test::MakeTempDir();
  auto project = Project::Create(dir + "/p.chiro", MakeSetup(dir));
  ASSERT_TRUE(project);
  camera::PointTracks2d tracks = *project->AllLabels();
  tracks.Set(Key(0, 0, 0), {1, 2});
  tracks.Set(Key(3, 33, 2), {3, 4});
  EXPECT_EQ(*project->ImportLabels(tracks, LabelProvenance::kImported), 2);
  EXPECT_EQ(project->LabelsInFrame(3)->front().provenance, LabelProvenance::kImported);
  const camera::PointTracks2d back = *project->AllLabels();
  EXPECT_TRUE((back.values.array().isNaN() == tracks.values.array().isNaN()).all());
  EXPECT_EQ(back.Get(Key(0, 0, 0)), Eigen::Vector2d(1, 2));
  EXPECT_EQ(back.Get(Key(3, 33, 2)), Eigen::Vector2d(3, 4));

  EXPECT_FALSE(project->ImportLabels(camera::PointTracks2d::Empty({"a"}, 3, 2), LabelProvenance::kImported));
  const auto id = project->SaveRun({0, "first", "isc", "{}", "{\"frames\": 5}", "frame\n0\n", ""});
  ASSERT_TRUE(id);
  const std::vector<SavedRun> runs = *project->Runs(true);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].name, "first");
  EXPECT_EQ(runs[0].states_csv, "frame\n0\n");
  ASSERT_TRUE(project->SetSetting("estimator", "{\"method\": \"isc\"}"));
  EXPECT_EQ(**project->Setting("estimator"), "{\"method\": \"isc\"}");
  EXPECT_FALSE(project->Setting("missing")->has_value());
}

TEST(Project, RefusesNewerSchemasForeignFilesAndOverwrites) {
  const std::string dir = test::MakeTempDir();
  const ProjectSetup setup = MakeSetup(dir);
  ASSERT_TRUE(Project::Create(dir + "/p.chiro", setup));
  auto again = Project::Create(dir + "/p.chiro", setup);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("already exists"), std::string::npos);

  ExecSql(dir + "/p.chiro", "PRAGMA user_version = 99");
  auto newer = Project::Open(dir + "/p.chiro");
  ASSERT_FALSE(newer);
  EXPECT_NE(newer.error().message.find("newer ChiroTrack (project schema 99"), std::string::npos)
      << newer.error().message;

  test::WriteFile(dir + "/garbage.chiro", std::string(4096, 'x'));
  auto garbage = Project::Open(dir + "/garbage.chiro");
  ASSERT_FALSE(garbage);
  EXPECT_NE(garbage.error().message.find("not a ChiroTrack project"), std::string::npos) << garbage.error().message;

  ExecSql(dir + "/other.db", "CREATE TABLE t(x)");
  auto other = Project::Open(dir + "/other.db");
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().message.find("another program"), std::string::npos) << other.error().message;

  ProjectSetup short_setup = setup;
  short_setup.sources.pop_back();
  auto mismatch = Project::Create(dir + "/q.chiro", short_setup);
  ASSERT_FALSE(mismatch);
  EXPECT_NE(mismatch.error().message.find("3 cameras but 2"), std::string::npos) << mismatch.error().message;
}

// A labelling process killed without warning loses no committed label.
TEST(Project, SurvivesSigkillWithEveryCommittedLabel) {
  const std::string dir = test::MakeTempDir();
  const std::string path = dir + "/p.chiro";
  ASSERT_TRUE(Project::Create(path, MakeSetup(dir)));
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fds[0]);
    auto project = Project::Open(path);
    for (int i = 0; project; ++i) {  // label until killed; report each committed label
      if (!project->SetLabel({Key(i / 34, i % 34, i % 3), {1.0 * i, 2.0 * i}, LabelProvenance::kManual, ""})) _exit(2);
      if (write(pipe_fds[1], &i, sizeof i) != sizeof i) _exit(3);
    }
    _exit(1);
  }
  close(pipe_fds[1]);
  int committed = -1, value = 0;
  while (committed < 200 && read(pipe_fds[0], &value, sizeof value) == sizeof value) committed = value;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(pipe_fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child stopped by itself: " << WEXITSTATUS(status);
  ASSERT_GE(committed, 200);

  auto project = Project::Open(path);
  ASSERT_TRUE(project) << project.error().message;
  for (int i = 0; i <= committed; ++i) {
    const std::vector<Label> labels = *project->LabelsInFrame(i / 34);
    const bool found = std::any_of(labels.begin(), labels.end(), [&](const Label& l) {
      return l.key == Key(i / 34, i % 34, i % 3) && l.px == Eigen::Vector2d(1.0 * i, 2.0 * i);
    });
    ASSERT_TRUE(found) << "label " << i << " of " << committed << " committed labels is lost";
  }
}

}  // namespace
}  // namespace chiro::session
