// Auto-labelling in the real window, driven by keys: Auto-label frame (Ctrl+L) and its one undo step, the
// doubtful proposals (N, A), and Track forward (T) stopping at a distractor planted into a decoded frame.
// The demo is built with every frame imported from the truth, which the test keeps and then removes from
// frame 2 on, so the auto labels can be checked against the truth.
#include <gtest/gtest.h>

#include <QTest>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/session/project.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/label_key.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

using test::Key;
using test::WaitUntil;

constexpr int kCameras = 6;
constexpr int kKeptFrames = 2;  // imported from the truth; the rest is for auto-labelling

class AutoLabelling : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::MakeTempDir();
    const std::string project = test::MakeSmallDemo(dir_ + "/demo", kCameras, 0.2, 1000);  // 24 frames, all labelled
    {
      auto opened = session::Project::Open(project);
      ASSERT_TRUE(opened) << opened.error().message;
      auto all = opened->AllLabels();
      ASSERT_TRUE(all) << all.error().message;
      truth_ = *all;
      for (int f = kKeptFrames; f < truth_.num_frames(); ++f) {
        auto labels = opened->LabelsInFrame(f);
        for (const session::Label& label : *labels) ASSERT_TRUE(opened->RemoveLabel(label.key));
      }
    }
    test::OpenAndShow(window_, project, kKeptFrames);
    doc_ = window_.document();
    ASSERT_TRUE(doc_);
  }
  widgets::CameraTile* tile(int k) { return window_.grid()->tile(k); }
  // The frame's labels of a provenance, and how many of them lie further than 2 px from the truth.
  int Count(int frame, camera::LabelProvenance provenance, int* wrong = nullptr) {
    int n = 0;
    for (int m = 0; m < doc_->num_markers(); ++m) {
      for (int k = 0; k < doc_->num_cameras(); ++k) {
        const auto label = doc_->LabelAt(Key(frame, m, k));
        if (!label || label->provenance != provenance) continue;
        ++n;
        if (wrong && !((label->px - truth_.Get(Key(frame, m, k))).norm() <= 2)) ++*wrong;
      }
    }
    return n;
  }
  void Save(const QString& name, QWidget* widget) {
    const QString path = QString::fromStdString(dir_) + "/" + name;
    ASSERT_TRUE(widget->grab().save(path));
    std::printf("screenshot: %s\n", qPrintable(path));
  }

  // Draws a bright disc into a decoded frame, centred on the marker dot that has another marker's dot nearest
  // (3 to 6 px away, from the truth), wide enough to swallow that one too: one blob with another marker inside,
  // which auto-labelling must doubt. Returns the (marker, camera) it covers.
  std::pair<int, int> PlantMergedBlob(int frame) {
    double best = 1e9;
    std::pair<int, int> at{-1, -1};
    for (int k = 0; k < kCameras; ++k) {
      for (int m = 0; m < doc_->num_markers(); ++m) {
        for (int n = 0; n < doc_->num_markers(); ++n) {
          const double d = (truth_.Get(Key(frame, m, k)) - truth_.Get(Key(frame, n, k))).norm();
          if (n != m && d >= 3 && d < best) best = d, at = {m, k};
        }
      }
    }
    EXPECT_LT(best, 6) << "two markers this close in some camera";
    const std::optional<cv::Mat> image = doc_->loader().Get(at.second, frame);  // the cache's own pixels
    EXPECT_TRUE(image);
    if (!image) return at;
    planted_ = *image;
    const Eigen::Vector2d c = truth_.Get(Key(frame, at.first, at.second));
    constexpr int kShift = 4;  // subpixel centre
    cv::circle(planted_, cv::Point(static_cast<int>(std::lround(c.x() * (1 << kShift))),
                                   static_cast<int>(std::lround(c.y() * (1 << kShift)))),
               static_cast<int>(std::lround((best + 2) * (1 << kShift))), cv::Scalar(255, 255, 255), cv::FILLED,
               cv::LINE_AA, kShift);
    return at;
  }

  // N, then a click on the true dot, until N finds no doubtful proposal left.
  void CorrectTheDoubtfulByClicking() {
    for (int i = 0; i < doc_->num_markers() * kCameras; ++i) {
      QTest::keyClick(&window_, Qt::Key_N);
      if (!window_.status_text().startsWith("Doubtful")) return;
      const int m = doc_->current_marker(), k = window_.ActiveCamera();
      test::ClickImage(tile(k), truth_.Get(Key(doc_->frame(), m, k)));
      ASSERT_TRUE(doc_->LabelAt(Key(doc_->frame(), m, k))) << "the click labelled it";
    }
  }

  std::string dir_;
  camera::PointTracks2d truth_;
  cv::Mat planted_;  // held, so the cache keeps that frame's buffer
  MainWindow window_;
  WorkbenchDocument* doc_ = nullptr;
};

TEST_F(AutoLabelling, CtrlLLabelsTheFramesMarkersFromTheImagesAndOneUndoRemovesThemAll) {
  ASSERT_EQ(doc_->DoneSlots(2), 0);
  QTest::keyClick(&window_, Qt::Key_L, Qt::ControlModifier);
  const labelling::AutoLabelResult& result = doc_->proposals();
  ASSERT_TRUE(result.guided) << "frames 0 and 1 start the filter";
  int wrong = 0;
  const int labelled = Count(2, camera::LabelProvenance::kAuto, &wrong);
  std::printf("frame 2: %d auto labels (%d further than 2 px from the truth), %d doubtful, %d dropped, %.0f ms\n",
              labelled, wrong, result.doubtful, result.dropped, result.ms);
  EXPECT_EQ(labelled, result.labelled);
  EXPECT_GT(labelled, doc_->num_markers() * kCameras / 4);
  EXPECT_LE(20 * wrong, labelled) << "at most 5% wrong (the loop's own accuracy is core's test)";
  for (const labelling::Proposal& p : result.proposals) {
    if (p.status != labelling::ProposalStatus::kLabelled) continue;
    const auto label = doc_->LabelAt(Key(2, p.marker.value, p.camera.value));
    ASSERT_TRUE(label);
    EXPECT_EQ(label->px, p.px) << "the label is the proposal's centroid";
  }
  EXPECT_EQ(doc_->DoneSlots(2), labelled);
  EXPECT_TRUE(window_.status_text().contains("Auto-labelled frame 2")) << window_.status_text().toStdString();
  auto file = session::Project::Open(doc_->project().path());  // a second connection, as after a restart
  ASSERT_TRUE(file);
  EXPECT_EQ(static_cast<int>(file->LabelsInFrame(2)->size()), labelled) << "written to the project file at once";
  // The doubtful proposals are drawn apart, in their own tiles.
  int drawn = 0;
  for (int k = 0; k < kCameras; ++k) drawn += static_cast<int>(tile(k)->overlay().doubtful.size());
  EXPECT_EQ(drawn, result.doubtful);
  QTest::keyClick(&window_, Qt::Key_B);  // follow the bat, to look at the hexagons
  Save("auto-labelled.png", window_.grid());

  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc_->DoneSlots(2), 0) << "one undo removes the frame's auto labels";
  EXPECT_EQ(Count(2, camera::LabelProvenance::kAuto), 0);
  EXPECT_TRUE(session::Project::Open(doc_->project().path())->LabelsInFrame(2)->empty());
  const labelling::Prediction& p = doc_->PredictionAt(MarkerIndex(0), CameraIndex(0));
  EXPECT_TRUE(p.shown && p.cov_px2.trace() > 0) << "and the filter predicts the frame again";
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(Count(2, camera::LabelProvenance::kAuto), labelled) << "redo brings them back";
}

TEST_F(AutoLabelling, TrackForwardLabelsTenFramesStopsAtAPlantedDistractorAndOneUndoRemovesOneFrame) {
  constexpr int kPlanted = kKeptFrames + 10;
  doc_->SetFrame(kPlanted);  // decoded, then planted, then back
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  const auto [marker, camera] = PlantMergedBlob(kPlanted);
  doc_->SetFrame(kKeptFrames);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));

  // From the last labelled frame, as a person does: T, and where it stops, every doubtful proposal corrected
  // by a click on the marker's dot (the tiles zoomed onto the bat), then T again. On the demo most frames have
  // doubtful proposals (markers whose dots merge in some view), so it stops often.
  doc_->SetFrame(kKeptFrames - 1);
  QTest::keyClick(&window_, Qt::Key_B);
  int presses = 0, tracked = 0;
  while (doc_->frame() < kPlanted && presses < kPlanted) {
    QTest::keyClick(&window_, Qt::Key_T);
    ++presses;
    ASSERT_TRUE(WaitUntil([&] { return !window_.track_forward()->running(); }, 120000));
    tracked += window_.track_forward()->frames_done();
    std::printf("%s\n", qPrintable(window_.status_text()));
    if (doc_->frame() < kPlanted) CorrectTheDoubtfulByClicking();
  }
  ASSERT_EQ(doc_->frame(), kPlanted) << window_.status_text().toStdString();
  EXPECT_EQ(tracked, kPlanted - kKeptFrames + 1) << "every frame from 2 to the planted one, once";
  // Sanity bounds only: the loop's accuracy is core's to test (on this demo, 2-8% of a tracked frame's auto
  // labels lie further than 2 px from the truth by frame 11, printed here).
  for (int f = kKeptFrames; f < kPlanted; ++f) {
    int wrong = 0;
    const int labelled = Count(f, camera::LabelProvenance::kAuto, &wrong);
    std::printf("frame %d: %d auto labels, %d further than 2 px from the truth\n", f, labelled, wrong);
    EXPECT_GT(labelled, doc_->num_markers() * kCameras / 5) << "frame " << f;
    EXPECT_LE(5 * wrong, labelled) << "frame " << f;
  }
  EXPECT_TRUE(window_.status_text().contains("doubtful")) << window_.status_text().toStdString();
  const labelling::Proposal* doubt = doc_->DoubtfulAt(MarkerIndex(marker), CameraIndex(camera));
  ASSERT_TRUE(doubt) << "the planted blob is doubted";
  EXPECT_LT((doubt->px - truth_.Get(Key(kPlanted, marker, camera))).norm(), 0.5) << "at the planted disc's centre";
  std::printf("planted: %s\n", labelling::ProposalReasonText(doubt->reason));
  window_.ShowCameraAlone(camera);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  tile(camera)->ZoomAt(8, doubt->px);
  Save("doubtful.png", tile(camera));
  window_.ShowCameraAlone(-1);

  const int in_frame_before = Count(kPlanted - 1, camera::LabelProvenance::kAuto);
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc_->frame(), kPlanted);
  EXPECT_EQ(Count(kPlanted, camera::LabelProvenance::kAuto), 0) << "one undo: the last frame's auto labels";
  EXPECT_EQ(Count(kPlanted - 1, camera::LabelProvenance::kAuto), in_frame_before) << "the frame before keeps its";

  // N selects a doubtful proposal (most doubtful first), A accepts it as an auto label at its blob.
  QTest::keyClick(&window_, Qt::Key_N);
  const int m = doc_->current_marker(), k = window_.ActiveCamera();
  const labelling::Proposal* selected = doc_->DoubtfulAt(MarkerIndex(m), CameraIndex(k));
  ASSERT_TRUE(selected) << "N selected marker " << m << " in camera " << k;
  EXPECT_EQ(selected, doc_->proposals().DoubtOrder().front()) << "the most doubtful first";
  EXPECT_TRUE(window_.status_text().startsWith("Doubtful")) << window_.status_text().toStdString();
  const Eigen::Vector2d px = selected->px;
  QTest::keyClick(&window_, Qt::Key_A);
  const auto accepted = doc_->LabelAt(Key(kPlanted, m, k));
  ASSERT_TRUE(accepted);
  EXPECT_EQ(accepted->provenance, camera::LabelProvenance::kAuto);
  EXPECT_EQ(accepted->px, px);
}

TEST_F(AutoLabelling, EscStopsTrackForward) {
  QTest::keyClick(&window_, Qt::Key_T);  // it steps first, at the next turn of the event loop
  ASSERT_TRUE(window_.track_forward()->running());
  QTest::keyClick(&window_, Qt::Key_Escape);
  EXPECT_FALSE(window_.track_forward()->running());
  EXPECT_TRUE(window_.status_text().contains("stopped")) << window_.status_text().toStdString();
}

}  // namespace
}  // namespace chiro::gui
