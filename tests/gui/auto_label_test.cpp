// Auto-labelling in the real window, driven by keys: Auto-label frame (Ctrl+L) and its one undo step, the
// doubtful proposals (N, A), accepting the rest (Ctrl+Shift+A), the next-best click (G), and Track forward (T)
// stopping at the first frame with doubtful proposals.
// The demo is built with every frame imported from the truth, which the test keeps and then removes from
// frame 2 on, so the auto labels can be checked against the truth.
#include <gtest/gtest.h>

#include <QTest>
#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/labelling/next_best_click.h"
#include "core/session/project.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/label_key.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

using test::Key;
using test::WaitUntil;

constexpr int kCameras = 6;
// Imported from the truth; the rest is for auto-labelling. Three: the filter starts at frame 0, and on the two
// frames after its start every found blob is doubtful (auto_label.h, settle_frames).
constexpr int kKeptFrames = 3;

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

  std::string dir_;
  camera::PointTracks2d truth_;
  MainWindow window_;
  WorkbenchDocument* doc_ = nullptr;
};

TEST_F(AutoLabelling, CtrlLLabelsTheFramesMarkersFromTheImagesAndOneUndoRemovesThemAll) {
  ASSERT_EQ(doc_->DoneSlots(kKeptFrames), 0);
  QTest::keyClick(&window_, Qt::Key_L, Qt::ControlModifier);
  const labelling::AutoLabelResult& result = doc_->proposals();
  ASSERT_TRUE(result.guided) << "the imported frames start the filter";
  int wrong = 0;
  const int labelled = Count(kKeptFrames, camera::LabelProvenance::kAuto, &wrong);
  std::printf("frame %d: %d auto labels (%d further than 2 px from the truth), %d doubtful, %d dropped, %.0f ms\n",
              kKeptFrames, labelled, wrong, result.doubtful, result.dropped, result.ms);
  EXPECT_EQ(labelled, result.labelled);
  EXPECT_GT(labelled, doc_->num_markers() * kCameras / 4);
  EXPECT_LE(20 * wrong, labelled) << "at most 5% wrong (the loop's own accuracy is core's test)";
  for (const labelling::Proposal& p : result.proposals) {
    if (p.status != labelling::ProposalStatus::kLabelled) continue;
    const auto label = doc_->LabelAt(Key(kKeptFrames, p.marker.value, p.camera.value));
    ASSERT_TRUE(label);
    EXPECT_EQ(label->px, p.px) << "the label is the proposal's centroid";
  }
  EXPECT_EQ(doc_->DoneSlots(kKeptFrames), labelled);
  EXPECT_TRUE(window_.status_text().contains(QString("Auto-labelled frame %1").arg(kKeptFrames))) << window_.status_text().toStdString();
  auto file = session::Project::Open(doc_->project().path());  // a second connection, as after a restart
  ASSERT_TRUE(file);
  EXPECT_EQ(static_cast<int>(file->LabelsInFrame(kKeptFrames)->size()), labelled) << "written to the project file at once";
  // The doubtful proposals are drawn apart, in their own tiles.
  int drawn = 0;
  for (int k = 0; k < kCameras; ++k) drawn += static_cast<int>(tile(k)->overlay().doubtful.size());
  EXPECT_EQ(drawn, result.doubtful);
  QTest::keyClick(&window_, Qt::Key_B);  // follow the bat, to look at the hexagons
  Save("auto-labelled.png", window_.grid());

  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc_->DoneSlots(kKeptFrames), 0) << "one undo removes the frame's auto labels";
  EXPECT_EQ(Count(kKeptFrames, camera::LabelProvenance::kAuto), 0);
  EXPECT_TRUE(session::Project::Open(doc_->project().path())->LabelsInFrame(kKeptFrames)->empty());
  const labelling::Prediction& p = doc_->PredictionAt(MarkerIndex(0), CameraIndex(0));
  EXPECT_TRUE(p.shown && p.cov_px2.trace() > 0) << "and the filter predicts the frame again";
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(Count(kKeptFrames, camera::LabelProvenance::kAuto), labelled) << "redo brings them back";
}

// A planted distractor was the stop: on this demo with the realistic rendering, a spot beside a marker's
// dot (or in place of it) lies outside the tight gate of frame 12 and is rightly ignored, so the test stops at the
// first frame the loop itself doubts instead.
TEST_F(AutoLabelling, TrackForwardLabelsFrameAfterFrameStopsAtTheFirstDoubtAndOneUndoRemovesOneFrame) {
  doc_->SetFrame(kKeptFrames - 1);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  QTest::keyClick(&window_, Qt::Key_B);
  QTest::keyClick(&window_, Qt::Key_T);
  ASSERT_TRUE(WaitUntil([&] { return !window_.track_forward()->running(); }, 120000));
  const int stopped = doc_->frame();
  std::printf("%s\n", qPrintable(window_.status_text()));
  ASSERT_GE(stopped, kKeptFrames);
  EXPECT_EQ(window_.track_forward()->frames_done(), stopped - kKeptFrames + 1);
  EXPECT_TRUE(window_.status_text().contains("doubtful")) << window_.status_text().toStdString();
  ASSERT_FALSE(doc_->proposals().DoubtOrder().empty()) << "it stops where a proposal is doubtful";
  ASSERT_TRUE(window_.next_click()) << "held back while it ran, the next-best click is suggested at the stop";
  for (int k = 0; k < kCameras; ++k)
    EXPECT_EQ(tile(k)->overlay().next_click.has_value(), k == window_.next_click()->camera.value) << "tile " << k;
  for (int f = kKeptFrames; f < stopped; ++f) {
    int wrong = 0;
    const int labelled = Count(f, camera::LabelProvenance::kAuto, &wrong);
    std::printf("frame %d: %d auto labels, %d further than 2 px from the truth\n", f, labelled, wrong);
    EXPECT_GT(labelled, doc_->num_markers() * kCameras / 8) << "frame " << f;
    EXPECT_LE(5 * wrong, labelled) << "frame " << f;
  }
  const labelling::Proposal* doubt = doc_->proposals().DoubtOrder().front();
  window_.ShowCameraAlone(doubt->camera.value);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  tile(doubt->camera.value)->ZoomAt(8, labelling::ShownAt(*doubt));
  Save("doubtful.png", tile(doubt->camera.value));
  window_.ShowCameraAlone(-1);

  const int in_frame_before = Count(stopped - 1, camera::LabelProvenance::kAuto);
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc_->frame(), stopped);
  EXPECT_EQ(Count(stopped, camera::LabelProvenance::kAuto), 0) << "one undo: the last frame's auto labels";
  EXPECT_EQ(Count(stopped - 1, camera::LabelProvenance::kAuto), in_frame_before) << "the frame before keeps its";

  // N selects a doubtful proposal (most doubtful first), A accepts it as an auto label at its blob.
  QTest::keyClick(&window_, Qt::Key_N);
  const int m = doc_->current_marker(), k = window_.ActiveCamera();
  const labelling::Proposal* selected = doc_->DoubtfulAt(MarkerIndex(m), CameraIndex(k));
  ASSERT_TRUE(selected) << "N selected marker " << m << " in camera " << k;
  EXPECT_EQ(selected, doc_->proposals().DoubtOrder().front()) << "the most doubtful first";
  EXPECT_TRUE(window_.status_text().startsWith("Doubtful")) << window_.status_text().toStdString();
  const Eigen::Vector2d px = selected->px;
  const bool hidden = labelling::ProposesHidden(*selected);
  QTest::keyClick(&window_, Qt::Key_A);
  const auto accepted = doc_->LabelAt(Key(stopped, m, k));
  ASSERT_TRUE(accepted);
  if (hidden) {
    EXPECT_EQ(accepted->provenance, camera::LabelProvenance::kUntrackable) << "a doubtful hidden proposal, accepted";
  } else {
    EXPECT_EQ(accepted->provenance, camera::LabelProvenance::kAuto);
    EXPECT_EQ(accepted->px, px);
  }
}

// A hidden verdict the filter is not sure of (auto_label.h, min_sure_hidden_share) is doubtful: drawn on its
// prediction, reached with N, and A marks the marker hidden (untrackable), one undo step.
TEST_F(AutoLabelling, ADoubtfulHiddenProposalIsDrawnOnItsPredictionAndAMarksItHidden) {
  const labelling::Proposal* hidden = nullptr;
  for (int f = kKeptFrames; f < doc_->num_frames() && !hidden; ++f) {
    doc_->SetFrame(f);
    ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown() && doc_->FrameReady(); }));
    QTest::keyClick(&window_, Qt::Key_L, Qt::ControlModifier);
    for (const labelling::Proposal* p : doc_->proposals().DoubtOrder())
      if (labelling::ProposesHidden(*p)) hidden = p;
  }
  ASSERT_TRUE(hidden) << "the demo's membranes leave some hidden verdict unsure";
  const int frame = doc_->frame(), m = hidden->marker.value, k = hidden->camera.value;
  std::printf("frame %d: %s doubtful hidden in camera %d (share %.2f)\n", frame,
              doc_->skeleton().markers()[static_cast<size_t>(m)].name.c_str(), k, hidden->confidence);
  const auto& drawn = tile(k)->overlay().doubtful;
  EXPECT_TRUE(std::any_of(drawn.begin(), drawn.end(), [&](const widgets::DoubtMark& d) {
    return d.marker == m && d.px == hidden->predicted_px && d.hidden;
  })) << "drawn where the marker is predicted, as hidden";
  window_.ShowCameraAlone(k);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  tile(k)->ZoomAt(6, hidden->predicted_px);
  Save("doubtful-hidden.png", tile(k));
  window_.ShowCameraAlone(-1);
  bool selected = false;
  for (size_t i = 0; i < doc_->proposals().DoubtOrder().size() && !selected; ++i) {
    QTest::keyClick(&window_, Qt::Key_N);
    selected = doc_->current_marker() == m && window_.ActiveCamera() == k;
  }
  ASSERT_TRUE(selected) << "N reaches it";
  EXPECT_TRUE(window_.status_text().contains("the other wing hides it")) << window_.status_text().toStdString();
  QTest::keyClick(&window_, Qt::Key_A);
  const auto label = doc_->LabelAt(Key(frame, m, k));
  ASSERT_TRUE(label);
  EXPECT_EQ(label->provenance, camera::LabelProvenance::kUntrackable);
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(doc_->LabelAt(Key(frame, m, k))) << "one undo";
}

// After N through the doubtful proposals, Ctrl+Shift+A takes the rest of the frame as A would take each slot: its
// doubtful proposal, else its shown prediction; one undo step. The simulated annotator counts it as one action.
TEST_F(AutoLabelling, CtrlShiftAAcceptsEveryDoubtfulProposalAndShownPredictionLeftAsOneUndoStep) {
  for (int f = kKeptFrames; f < doc_->num_frames() && doc_->proposals().doubtful == 0; ++f) {
    doc_->SetFrame(f);
    ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown() && doc_->FrameReady(); }));
    QTest::keyClick(&window_, Qt::Key_L, Qt::ControlModifier);
  }
  const int frame = doc_->frame();
  ASSERT_GT(doc_->proposals().doubtful, 0) << "the demo has doubtful proposals";
  struct Expected {
    int m, k;
    camera::LabelProvenance provenance;
    Eigen::Vector2d px;
  };
  std::vector<Expected> expected;
  for (int m = 0; m < doc_->num_markers(); ++m) {
    for (int k = 0; k < doc_->num_cameras(); ++k) {
      if (doc_->LabelAt(Key(frame, m, k))) continue;
      if (const labelling::Proposal* p = doc_->DoubtfulAt(MarkerIndex(m), CameraIndex(k))) {
        expected.push_back(
            {m, k,
             labelling::ProposesHidden(*p) ? camera::LabelProvenance::kUntrackable : camera::LabelProvenance::kAuto,
             p->px});
      } else if (doc_->PredictionAt(MarkerIndex(m), CameraIndex(k)).shown) {
        expected.push_back({m, k, camera::LabelProvenance::kAcceptedPrediction,
                            doc_->PredictionAt(MarkerIndex(m), CameraIndex(k)).mean_px});
      }
    }
  }
  const int done_before = doc_->DoneSlots(frame);
  const int undo_index = doc_->undo_stack()->index();
  QTest::keyClick(&window_, Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(doc_->undo_stack()->index(), undo_index + 1) << "one undo step";
  EXPECT_EQ(doc_->DoneSlots(frame), done_before + static_cast<int>(expected.size()));
  for (const Expected& e : expected) {
    const auto label = doc_->LabelAt(Key(frame, e.m, e.k));
    ASSERT_TRUE(label) << "marker " << e.m << " camera " << e.k;
    if (e.provenance == camera::LabelProvenance::kAcceptedPrediction) {
      EXPECT_TRUE(label->provenance == e.provenance || label->provenance == camera::LabelProvenance::kSnapped)
          << "marker " << e.m << " camera " << e.k;
      if (label->provenance == e.provenance) {
        EXPECT_EQ(label->px, e.px);
      }
    } else {
      EXPECT_EQ(label->provenance, e.provenance) << "marker " << e.m << " camera " << e.k;
      if (e.provenance == camera::LabelProvenance::kAuto) {
        EXPECT_EQ(label->px, e.px);
      }
    }
  }
  EXPECT_TRUE(window_.status_text().startsWith(QString("Accepted %1 labels").arg(expected.size())))
      << window_.status_text().toStdString();
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc_->DoneSlots(frame), done_before) << "one undo takes them all back";
}

// The next-best click (core/labelling/next_best_click.h) in one tile, G to go there, and a click that labels it.
TEST_F(AutoLabelling, TheNextBestClickIsDrawnInOneTileAndGGoesThere) {
  ASSERT_TRUE(WaitUntil([&] { return window_.next_click().has_value(); })) << "the filter guides the frame";
  QTest::keyClick(&window_, Qt::Key_L, Qt::ControlModifier);  // as a person would: the images first
  ASSERT_TRUE(window_.next_click()) << "auto-labelling leaves slots for hand work on this demo";
  const labelling::ClickSuggestion suggested = *window_.next_click();
  const std::optional<labelling::ClickSuggestion> core = labelling::SuggestNextClick(doc_->guidance());
  ASSERT_TRUE(core);
  EXPECT_EQ(core->marker, suggested.marker);
  EXPECT_EQ(core->camera, suggested.camera);
  EXPECT_FALSE(doc_->LabelAt(Key(kKeptFrames, suggested.marker.value, suggested.camera.value)));
  int tiles = 0;
  for (int k = 0; k < kCameras; ++k) {
    const auto& hint = tile(k)->overlay().next_click;
    if (!hint) continue;
    ++tiles;
    EXPECT_EQ(k, suggested.camera.value);
    EXPECT_EQ(hint->marker, suggested.marker.value);
    EXPECT_EQ(hint->px, doc_->PredictionAt(suggested.marker, suggested.camera).mean_px) << "on its prediction";
  }
  EXPECT_EQ(tiles, 1);

  QTest::keyClick(&window_, Qt::Key_G);
  EXPECT_EQ(doc_->current_marker(), suggested.marker.value);
  EXPECT_EQ(window_.ActiveCamera(), suggested.camera.value);
  EXPECT_TRUE(window_.status_text().startsWith("Next-best click")) << window_.status_text().toStdString();
  window_.ShowCameraAlone(suggested.camera.value);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  widgets::CameraTile* here = tile(suggested.camera.value);
  here->ZoomAt(4, doc_->PredictionAt(suggested.marker, suggested.camera).mean_px);
  Save("next-click.png", here);

  test::ClickImage(here, truth_.Get(Key(kKeptFrames, suggested.marker.value, suggested.camera.value)));
  EXPECT_TRUE(doc_->LabelAt(Key(kKeptFrames, suggested.marker.value, suggested.camera.value))) << "the click labels it";
  ASSERT_TRUE(WaitUntil([&] { return window_.next_click().has_value(); }));
  EXPECT_FALSE(window_.next_click()->marker == suggested.marker && window_.next_click()->camera == suggested.camera)
      << "the next suggestion is another slot";
  window_.ShowCameraAlone(-1);

  QTest::keyClick(&window_, Qt::Key_G, Qt::ShiftModifier);  // View > Next-best click off
  EXPECT_FALSE(window_.next_click());
  for (int k = 0; k < kCameras; ++k) EXPECT_FALSE(tile(k)->overlay().next_click) << "tile " << k;
}

// Frames can be changed while it runs, and it builds no overlays for a frame until it has labelled it: where it
// ends on a frame the person went to, that frame's overlays are built then (here the last frame, so it ends at once).
TEST_F(AutoLabelling, TrackForwardEndingOnAFrameThePersonWentToShowsThatFramesOverlays) {
  const int last = doc_->num_frames() - 1;
  doc_->SetFrame(kKeptFrames - 1);
  ASSERT_TRUE(WaitUntil([&] { return window_.VisibleFramesShown(); }));
  for (int k = 0; k < kCameras; ++k) ASSERT_FALSE(tile(k)->overlay().labels.empty()) << "frame 2 is labelled";
  QTest::keyClick(&window_, Qt::Key_T);
  ASSERT_TRUE(window_.track_forward()->running());
  doc_->SetFrame(last);
  ASSERT_TRUE(WaitUntil([&] { return !window_.track_forward()->running(); }));
  EXPECT_EQ(doc_->frame(), last);
  EXPECT_EQ(window_.track_forward()->frames_done(), 0);
  for (int k = 0; k < kCameras; ++k) {
    EXPECT_TRUE(tile(k)->overlay().labels.empty()) << "tile " << k << " shows frame 2's labels on frame " << last;
    int shown = 0;
    for (int m = 0; m < doc_->num_markers(); ++m) shown += doc_->PredictionAt(MarkerIndex(m), CameraIndex(k)).shown;
    EXPECT_EQ(static_cast<int>(tile(k)->overlay().predictions.size()), shown) << "tile " << k;
  }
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
