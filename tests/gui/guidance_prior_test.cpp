// The labelling guidance's flapping prior in the real window, as a person meets it: a GPDM learned in the
// background once 38 frames are labelled (30 to fit, 8 to validate the fit) takes over the grid's predictions, the dock
// says which prior guides, and a GPDM file trained on another trial is loaded through the file dialog.
#include <gtest/gtest.h>

#include <QAbstractItemView>
#include <QComboBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QTest>
#include <QTimer>

#include "app/gui/guidance_prior_box.h"
#include "core/filter/gpdm_prior_training.h"
#include "core/gpdm/model_file.h"
#include "core/kinematics/skeleton_file.h"
#include "core/synth/flight.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

std::string StatusOf(const GuidancePriorBox& box) { return box.status()->text().toStdString(); }

// Opens the list and clicks the item, as a person picks it (the same item again too).
void Choose(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  ASSERT_GE(index, 0) << text.toStdString();
  box->showPopup();
  QAbstractItemView* list = box->view();
  ASSERT_TRUE(test::WaitUntil([&] { return list->isVisible(); }));
  const QRect item = list->visualRect(box->model()->index(index, 0));
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, item.center());
  ASSERT_TRUE(test::WaitUntil([&] { return !list->isVisible(); }));
}

// Answers the next file dialog with `path`, as a person types a file name and presses Open.
void AnswerFileDialog(const std::string& path) {
  auto* poll = new QTimer;
  QObject::connect(poll, &QTimer::timeout, [poll, path] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    poll->stop();
    poll->deleteLater();
    auto* name = dialog->findChild<QLineEdit*>("fileNameEdit");  // Qt's own dialog (no native one under Xvfb)
    ASSERT_TRUE(name);
    name->setText(QString::fromStdString(path));
    QTest::keyClick(name, Qt::Key_Return);
  });
  poll->start(50);
}

// Another trial: a flight of another seed, its rotations' GPDM written as chiro gpdm train writes it.
void WriteOtherFlightsGpdm(const std::string& path) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const synth::Flight other = synth::SynthesiseFlight(bat, {.seconds = 0.4, .seed = 7});
  gpdm::TrainSummary summary;
  auto model = filter::TrainRotationGpdm(bat, other.q, {0}, {}, summary);
  ASSERT_TRUE(model) << model.error().message;
  test::WriteFile(path, gpdm::FormatModelJson(*model));
}

TEST(GuidancePrior, AGpdmLearnedInTheBackgroundGuidesOnceThirtyEightFramesAreLabelled) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo", 4, 0.4, 40);
  MainWindow window;
  TuningDock& dock = test::ShowTuningDock(window, project);
  const GuidancePriorBox& box = *dock.guidance_prior_box();
  EXPECT_EQ(box.choice()->currentText(), "GPDM, learned while labelling") << "the workbench's default";
  EXPECT_NE(StatusOf(box).find("constant velocity until 38 frames are labelled"), std::string::npos) << StatusOf(box);
  for (int f = 2; f < 40; ++f) QTest::keyClick(&window, Qt::Key_Right);  // frames 0-39 looked at and left
  ASSERT_EQ(window.document()->frame(), 40);
  ASSERT_TRUE(test::WaitUntil([&] { return StatusOf(box).find("Guiding: gpdm:") == 0; }, 60000)) << StatusOf(box);
  EXPECT_NE(StatusOf(box).find("38 training frames, 48 DOFs, learned while labelling (fit 1, to the frames up to 37)"),
            std::string::npos)
      << StatusOf(box);
  ASSERT_TRUE(window.document()->guidance().rotation_prior());
  dock.grab().save(QString::fromStdString(test::MakeTempDir() + "/guidance_prior_dock.png"));

  Choose(dock.guidance_prior_box()->choice(), "constant velocity");
  EXPECT_FALSE(window.document()->guidance().rotation_prior()) << "switched back";
  EXPECT_EQ(StatusOf(box), "Guiding: constant velocity");
}

TEST(GuidancePrior, AGpdmFileFromAnotherTrialGuidesFromTheStartAndABadFileIsRefused) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo", 4, 0.1, 2);
  WriteOtherFlightsGpdm(dir + "/other_trial.json");
  test::WriteFile(dir + "/broken.json", "{ not a model");

  MainWindow window;
  TuningDock& dock = test::ShowTuningDock(window, project);
  GuidancePriorBox& box = *dock.guidance_prior_box();
  AnswerFileDialog(dir + "/other_trial.json");
  Choose(box.choice(), "GPDM from a file…");
  ASSERT_TRUE(test::WaitUntil([&] { return window.document()->guidance().rotation_prior() != nullptr; }));
  EXPECT_EQ(StatusOf(box).find("Guiding: gpdm: 3-d latent, 48 training frames"), 0u) << StatusOf(box);
  EXPECT_NE(StatusOf(box).find("(other_trial.json)"), std::string::npos) << StatusOf(box);
  EXPECT_EQ(box.choice()->currentText(), "GPDM from a file…");

  AnswerFileDialog(dir + "/broken.json");
  Choose(box.choice(), "GPDM from a file…");
  EXPECT_EQ(StatusOf(box).find("Not loaded: "), 0u) << StatusOf(box);
  EXPECT_NE(StatusOf(box).find("broken.json"), std::string::npos) << "the message names the file: " << StatusOf(box);
  EXPECT_TRUE(window.document()->guidance().rotation_prior()) << "the file loaded before still guides";
  Choose(box.choice(), "GPDM, learned while labelling");
  EXPECT_FALSE(window.document()->guidance().rotation_prior()) << "none learned yet from 2 labelled frames";
}

// 40 frames labelled and looked at, then a GPDM of another flight: it predicts them worse than constant velocity
// (or beyond the variance it claims), so it is dropped at once, the dock says why, and a GPDM is learned from the
// labelled frames instead.
TEST(GuidancePrior, AGpdmFileThatMispredictsTheLabelledFramesIsDroppedForALearnedOne) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo", 4, 0.4, 40);
  WriteOtherFlightsGpdm(dir + "/other_flight.json");

  MainWindow window;
  TuningDock& dock = test::ShowTuningDock(window, project);
  GuidancePriorBox& box = *dock.guidance_prior_box();
  Choose(box.choice(), "constant velocity");
  for (int f = 2; f < 40; ++f) QTest::keyClick(&window, Qt::Key_Right);
  ASSERT_EQ(window.document()->frame(), 40);
  AnswerFileDialog(dir + "/other_flight.json");
  Choose(box.choice(), "GPDM from a file…");
  ASSERT_TRUE(test::WaitUntil([&] { return StatusOf(box).find("was dropped") != std::string::npos; })) << StatusOf(box);
  EXPECT_NE(StatusOf(box).find("(other_flight.json) was dropped: "), std::string::npos) << StatusOf(box);
  EXPECT_NE(StatusOf(box).find("the latest 8 of 40 labelled frames"), std::string::npos) << StatusOf(box);
  EXPECT_EQ(StatusOf(box).find("Guiding: constant velocity"), 0u) << "until a GPDM is learned: " << StatusOf(box);
  ASSERT_TRUE(
      test::WaitUntil([&] { return StatusOf(box).find("learned while labelling (fit 1") != std::string::npos; }, 60000))
      << StatusOf(box);
  ASSERT_TRUE(window.document()->guidance().rotation_prior());
  EXPECT_EQ(window.document()->guidance().rotation_prior()->Describe().find("gpdm: 3-d latent, 40 training frames"), 0u)
      << "learned from this trial's 40 frames, not the file's 48";
  dock.grab().save(QString::fromStdString(dir + "/guidance_prior_dropped.png"));
  std::printf("dock: %s\n", (dir + "/guidance_prior_dropped.png").c_str());
}

}  // namespace
}  // namespace chiro::gui
