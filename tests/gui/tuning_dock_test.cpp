// The estimator dock in the real window: a run over the sequence in the
// background lands in the project; Cancel stores nothing; a live re-run
// follows a changed setting in the plot, and a changed setting does not cut
// short a stored run; two runs are compared in the plots and the 3D view.
#include "app/gui/tuning_dock.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTest>

#include "app/gui/plots_dock.h"
#include "app/gui/skeleton_dock.h"
#include "core/session/project.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

QPushButton* Button(QWidget& parent, const QString& text) {
  for (QPushButton* button : parent.findChildren<QPushButton*>())
    if (button->text() == text) return button;
  ADD_FAILURE() << "no button " << text.toStdString();
  return nullptr;
}

std::vector<session::SavedRun> RunsInFile(const std::string& project) {
  auto opened = session::Project::Open(project);  // a second connection, as another program would
  EXPECT_TRUE(opened) << opened.error().message;
  return *opened->Runs(/*with_states=*/true);
}

TEST(TuningDock, ARunOverTheSequenceIsStoredWithItsSettingsAndCancelStoresNothing) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo", 4, 0.5);
  MainWindow window;
  TuningDock& dock = test::ShowTuningDock(window, project);
  dock.method_box()->setCurrentText("ci");
  dock.findChild<QLineEdit*>()->setText("ci try");
  QDoubleSpinBox* alpha = nullptr;
  for (QDoubleSpinBox* box : dock.findChildren<QDoubleSpinBox*>())
    if (box->toolTip().startsWith("Sigma-point alpha")) alpha = box;
  ASSERT_TRUE(alpha);
  alpha->setValue(0.5);
  QTest::mouseClick(Button(dock, "Run over the sequence"), Qt::LeftButton);
  ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && dock.runs_list()->count() == 1; }, 60000))
      << dock.status()->text().toStdString();
  std::vector<session::SavedRun> runs = RunsInFile(project);
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_EQ(runs[0].name, "ci try");
  EXPECT_EQ(runs[0].method, "ci");
  EXPECT_NE(runs[0].settings_json.find("\"method\":\"ci\""), std::string::npos) << runs[0].settings_json;
  EXPECT_NE(runs[0].settings_json.find("\"sigma_alpha\":0.5"), std::string::npos) << runs[0].settings_json;
  EXPECT_NE(dock.status()->text().toStdString().find("Stored run"), std::string::npos);
  EXPECT_TRUE(window.Export(exporting::ExportKind::kAngles, QString::fromStdString(dir + "/a.csv")))
      << "the run's angles export now";

  // Cancel right after the start (the worker first fits the start pose, for
  // milliseconds): the run stops and nothing more is stored.
  QTest::mouseClick(Button(dock, "Run over the sequence"), Qt::LeftButton);
  dock.CancelRun();
  ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && !dock.status()->text().contains("Running"); }, 60000));
  EXPECT_TRUE(dock.status()->text().contains("Cancelled")) << dock.status()->text().toStdString();
  EXPECT_EQ(RunsInFile(project).size(), 1U);
}

TEST(TuningDock, AGpdmPriorNeedsLabelledFramesToLearnFromAndSaysSo) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo");  // 2 labelled frames
  MainWindow window;
  test::OpenAndShow(window, project, 2);
  TuningDock& dock = *window.tuning_dock();
  dock.rotation_box()->setCurrentText("gpdm");
  QTest::mouseClick(Button(dock, "Run over the sequence"), Qt::LeftButton);
  ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && !dock.status()->text().contains("Running"); }, 60000));
  EXPECT_TRUE(dock.status()->text().contains(
      "on the first pass: a GPDM prior needs 30 labelled frames to learn from; there are 2"))
      << dock.status()->text().toStdString();
  EXPECT_EQ(dock.runs_list()->count(), 0);
}

TEST(TuningDock, AGpdmPriorLearnedFromAFirstPassIsNamedInTheFiguresAndTheStoredRun) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo", 4, 0.5, 40);
  MainWindow window;
  TuningDock& dock = test::ShowTuningDock(window, project);
  dock.rotation_box()->setCurrentText("gpdm");
  dock.findChild<QLineEdit*>()->setText("with the prior");
  QTest::mouseClick(Button(dock, "Run over the sequence"), Qt::LeftButton);
  ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && dock.runs_list()->count() == 1; }, 120000))
      << dock.status()->text().toStdString();
  EXPECT_TRUE(dock.status()->text().contains("joint angles by gpdm: 3-d latent"))
      << dock.status()->text().toStdString();
  const std::vector<session::SavedRun> runs = RunsInFile(project);
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_NE(runs[0].settings_json.find("\"rotation\":\"gpdm\""), std::string::npos) << runs[0].settings_json;
  EXPECT_NE(runs[0].summary_json.find("learned from a first pass"), std::string::npos) << runs[0].summary_json;
}

TEST(TuningDock, ALiveReRunFollowsAChangedSettingInThePlotWithoutStoringIt) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo", 4, 0.1, 6);
  MainWindow window;
  test::OpenAndShow(window, project, 2);
  TuningDock& dock = *window.tuning_dock();
  PlotsDock& plots = *window.plots_dock();
  plots.show();
  plots.raise();
  plots.SetDof(window.document()->skeleton().num_dof() - 1);
  dock.findChild<QCheckBox*>()->setChecked(true);  // runs live at once
  ASSERT_TRUE(test::WaitUntil([&] { return dock.status()->text().startsWith("Live"); }, 30000))
      << dock.status()->text().toStdString();
  EXPECT_NE(dock.status()->text().toStdString().find("6 frames"), std::string::npos) << "frames 0 to 5 are labelled";
  ASSERT_EQ(plots.plot()->series().size(), 1U);
  const widgets::AngleSeries before = plots.plot()->series()[0];
  EXPECT_EQ(before.name, "live");
  EXPECT_TRUE(std::isfinite(before.mean[5]));
  EXPECT_TRUE(std::isnan(before.mean[8])) << "beyond the labelled frames";

  dock.findChildren<QDoubleSpinBox*>().front()->setValue(30);  // the pixel noise: 3 -> 30 px
  ASSERT_TRUE(test::WaitUntil(
      [&] { return plots.plot()->series().size() == 1 && plots.plot()->series()[0].sigma[5] != before.sigma[5]; },
      30000));
  const widgets::AngleSeries after = plots.plot()->series()[0];
  double largest = 0;
  for (size_t f = 0; f < 6; ++f) largest = std::max(largest, std::abs(after.mean[f] - before.mean[f]));
  EXPECT_GT(largest, 0.01) << "the plotted estimate follows the setting";
  EXPECT_GT(after.sigma[5], before.sigma[5]) << "and its band widens";
  EXPECT_TRUE(RunsInFile(project).empty()) << "nothing stored";

  dock.findChild<QCheckBox*>()->setChecked(false);
  EXPECT_TRUE(plots.plot()->series().empty()) << "the live curve goes with live";
}

TEST(TuningDock, AChangedSettingNeverCutsShortAStoredRun) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo", 4, 0.3, 30);  // 36 frames
  MainWindow window;
  test::OpenAndShow(window, project, 2);
  TuningDock& dock = *window.tuning_dock();
  dock.findChild<QCheckBox*>()->setChecked(true);
  ASSERT_TRUE(test::WaitUntil([&] { return dock.status()->text().startsWith("Live"); }, 30000))
      << dock.status()->text().toStdString();
  dock.RunOverSequence();
  ASSERT_TRUE(dock.running());
  dock.findChildren<QDoubleSpinBox*>().front()->setValue(10);  // with live on, a change re-runs; not over a stored run
  ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && dock.runs_list()->count() == 1; }, 60000))
      << dock.status()->text().toStdString();
  EXPECT_TRUE(dock.status()->text().startsWith("Stored run")) << dock.status()->text().toStdString();
  EXPECT_EQ(RunsInFile(project).size(), 1U);
}

TEST(TuningDock, TwoRunsOfDifferentSettingsArePlottedAndOverlaidIn3DAndAClickOnThePlotJumps) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo", 4, 0.3, 30);  // 36 frames, 30 labelled
  MainWindow window;
  test::OpenAndShow(window, project, 2);
  TuningDock& dock = *window.tuning_dock();
  auto run_with_pixel_noise = [&](double px) {
    const int before = dock.runs_list()->count();
    dock.findChildren<QDoubleSpinBox*>().front()->setValue(px);
    dock.RunOverSequence();
    ASSERT_TRUE(test::WaitUntil([&] { return !dock.running() && dock.runs_list()->count() == before + 1; }, 60000))
        << dock.status()->text().toStdString();
  };
  run_with_pixel_noise(3);
  run_with_pixel_noise(30);

  PlotsDock& plots = *window.plots_dock();
  plots.show();
  plots.raise();
  const int dof = window.document()->skeleton().num_dof() - 1;  // a wingtip joint, group 5
  plots.SetDof(dof);
  const std::vector<widgets::AngleSeries>& series = plots.plot()->series();
  ASSERT_EQ(series.size(), 2U) << "both new runs are checked and plotted";
  const auto runs = RunsInFile(project);
  const auto angles = exporting::ReadRunAngles(*session::Project::Open(project), runs[0]);
  ASSERT_TRUE(angles);
  ASSERT_EQ(series[0].mean.size(), static_cast<size_t>(angles->mean.rows()));
  EXPECT_NEAR(series[0].mean[10], angles->mean(10, dof) * 180 / M_PI, 1e-9) << "degrees of the stored run";
  EXPECT_NEAR(series[0].sigma[10], angles->sigma(10, dof) * 180 / M_PI, 1e-9);
  double largest = 0;
  for (size_t f = 0; f < series[0].mean.size(); ++f)
    largest = std::max(largest, std::abs(series[0].mean[f] - series[1].mean[f]));
  EXPECT_GT(largest, 0.01) << "ten times the pixel noise changes the estimate";
  double sigma_a = 0, sigma_b = 0;
  for (size_t f = 0; f < series[0].sigma.size(); ++f) sigma_a += series[0].sigma[f], sigma_b += series[1].sigma[f];
  EXPECT_GT(sigma_b, sigma_a) << "and widens its band";

  // A click in the plot moves the grid to that frame.
  widgets::AnglePlot* plot = plots.plot();
  const QPointF at = plot->chart()->mapToPosition(QPointF(20, series[0].mean[20]));
  QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, plot->mapFromScene(at));
  EXPECT_EQ(window.document()->frame(), 20);

  // The 3D view overlays both runs' skeletons of frame 20 in the plot colours.
  SkeletonDock& view3d = *window.skeleton_dock();
  view3d.show();
  view3d.raise();
  ASSERT_TRUE(test::WaitUntil([&] { return view3d.view()->isVisible(); }));
  view3d.RefreshNow();
  const widgets::SkeletonScene& scene = view3d.view()->scene();
  const size_t per_skeleton = window.document()->skeleton().links().size() - 1;
  ASSERT_EQ(scene.overlay_bones.size(), 2 * per_skeleton);
  EXPECT_EQ(scene.overlay_bones.front().colour, series[0].colour);
  EXPECT_EQ(scene.overlay_bones.back().colour, series[1].colour);
  double apart = 0;
  for (size_t b = 0; b < per_skeleton; ++b)
    apart = std::max(apart, (scene.overlay_bones[b].b - scene.overlay_bones[per_skeleton + b].b).norm());
  EXPECT_GT(apart, 1e-4) << "the two runs' poses differ";
  const QImage with_runs = view3d.view()->Snapshot();
  view3d.findChild<QCheckBox*>("runs_shown")->setChecked(false);
  view3d.RefreshNow();
  EXPECT_TRUE(view3d.view()->scene().overlay_bones.empty());
  EXPECT_GT(test::DifferingPixels(view3d.view()->Snapshot(), with_runs), 100) << "the overlaid skeletons were drawn";
}

}  // namespace
}  // namespace chiro::gui
