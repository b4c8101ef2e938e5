#include "core/labelling/labelling_session.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/skeleton_file.h"
#include "core/labelling/simulated_annotator.h"
#include "tests/support/label_key.h"
#include "tests/support/labelling.h"
#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

using test::FlightScene;
using test::Key;
using test::LabelFrameFromTruth;
using test::MakeFlightScene;
using test::MarkerDistance;

LabellingOptions Options(Guidance guidance) {
  LabellingOptions options;
  options.guidance = guidance;
  return options;
}

// Filter guidance with frames 0 and 1 labelled from the truth, at frame 2.
LabellingSession AtFrameTwo(const FlightScene& scene) {
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  LabelFrameFromTruth(session, scene, 0);
  LabelFrameFromTruth(session, scene, 1);
  session.BeginFrame(2);
  return session;
}

TEST(LabellingSession, ReprojectsAMarkerClickedInTwoCamerasAndAcceptsIt) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.05, .distance_m = 6});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kReproject));
  session.BeginFrame(0);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(session.prediction(MarkerIndex(0), CameraIndex(k)).shown);
  session.Click(MarkerIndex(0), CameraIndex(0), scene.tracks.Get(Key(0, 0, 0)));
  EXPECT_FALSE(session.prediction(MarkerIndex(0), CameraIndex(2)).shown) << "one view cannot be reprojected";
  session.Click(MarkerIndex(0), CameraIndex(1), scene.tracks.Get(Key(0, 0, 1)));
  for (int k = 2; k < 4; ++k) {
    ASSERT_TRUE(session.prediction(MarkerIndex(0), CameraIndex(k)).shown);
    const Prediction& p = session.prediction(MarkerIndex(0), CameraIndex(k));
    EXPECT_LT((p.mean_px - scene.tracks.Get(Key(0, 0, k))).norm(), 1e-6);
  }
  EXPECT_FALSE(session.prediction(MarkerIndex(1), CameraIndex(2)).shown) << "other markers have no labels yet";
  EXPECT_EQ(session.ReviewOrder().size(), 2u);

  session.Accept(MarkerIndex(0), CameraIndex(2));
  EXPECT_EQ(session.provenance(MarkerIndex(0), CameraIndex(2)), LabelProvenance::kAcceptedPrediction);
  EXPECT_EQ(session.provenance(MarkerIndex(0), CameraIndex(0)), LabelProvenance::kManual);
  EXPECT_LT((session.labels().Get(Key(0, 0, 2)) - scene.tracks.Get(Key(0, 0, 2))).norm(), 1e-6);
  EXPECT_EQ(session.AcceptAllPredictions(), 1) << "only camera 3 is left";
  EXPECT_EQ(session.provenance(MarkerIndex(0), CameraIndex(3)), LabelProvenance::kAcceptedPrediction);
  session.MarkAbsent(MarkerIndex(1), CameraIndex(0));
  EXPECT_EQ(session.provenance(MarkerIndex(1), CameraIndex(0)), LabelProvenance::kUntrackable);
  EXPECT_FALSE(session.labels().Get(Key(0, 1, 0)).allFinite());
}

TEST(LabellingSession, FilterStartsAfterTheFirstFrameAndOrdersByUncertainty) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  EXPECT_FALSE(session.filter_running());
  LabelFrameFromTruth(session, scene, 0);
  ASSERT_TRUE(session.filter_running());
  session.BeginFrame(1);
  const std::vector<std::pair<MarkerIndex, CameraIndex>> order = session.ReviewOrder();
  ASSERT_GT(order.size(), 100u);
  for (size_t i = 1; i < order.size(); ++i) {
    EXPECT_GE(session.prediction(order[i - 1].first, order[i - 1].second).cov_px2.trace(),
              session.prediction(order[i].first, order[i].second).cov_px2.trace());
  }
  // A click corrects the frame: the filter's marker moves towards the click.
  const auto [m, k] = order.front();
  const Eigen::Vector2d click = scene.tracks.Get(camera::FrameIndex(1), m, k);
  const Prediction before = session.prediction(m, k);
  session.Click(m, k, click);
  const Prediction after = session.prediction(m, k);
  EXPECT_LT((after.mean_px - click).norm(), (before.mean_px - click).norm());
  EXPECT_LT(after.cov_px2.trace(), before.cov_px2.trace());
  const std::vector<std::pair<MarkerIndex, CameraIndex>> rest = session.ReviewOrder();
  EXPECT_EQ(rest.size() + 1, order.size());
  for (const auto& entry : rest) EXPECT_FALSE(entry == std::make_pair(m, k)) << "labelled cameras leave the review";
}

TEST(LabellingSession, ThePosesOfThisFrameTheOneBeforeAndTheNextFollowTheTruth) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  LabelFrameFromTruth(session, scene, 0);
  session.BeginFrame(0);
  ASSERT_TRUE(session.pose()) << "the start frame shows the filter's first posterior";
  EXPECT_LT(MarkerDistance(scene.bat, *session.pose(), scene.flight.q.row(0).transpose()), 0.01);
  session.EndFrame();
  LabelFrameFromTruth(session, scene, 1);
  LabelFrameFromTruth(session, scene, 2);
  session.BeginFrame(3);
  ASSERT_TRUE(session.pose() && session.previous_pose() && session.next_pose());
  const double previous = MarkerDistance(scene.bat, *session.previous_pose(), scene.flight.q.row(2).transpose());
  const double next = MarkerDistance(scene.bat, *session.next_pose(), scene.flight.q.row(4).transpose());
  EXPECT_LT(previous, 0.01) << "the posterior of frame 2, all labelled";
  // Two frames past the last labels the wingtips are off by centimetres, but
  // the prediction moves with the flight: nearer frame 4 than frame 2 is.
  EXPECT_LT(next, MarkerDistance(scene.bat, *session.previous_pose(), scene.flight.q.row(4).transpose()));
}

TEST(LabellingSession, JumpingBackReplaysTheFilterToTheSamePrediction) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session = AtFrameTwo(scene);
  const Prediction first = session.prediction(MarkerIndex(33), CameraIndex(4));
  session.BeginFrame(0);
  session.BeginFrame(2);
  const Prediction again = session.prediction(MarkerIndex(33), CameraIndex(4));
  ASSERT_TRUE(first.shown && again.shown);
  EXPECT_LT((first.mean_px - again.mean_px).norm(), 1e-9);
  EXPECT_LT((first.cov_px2 - again.cov_px2).norm(), 1e-9);
}

void PutFrameFromTruth(LabellingSession& session, const FlightScene& scene, int frame) {
  for (int m = 0; m < scene.tracks.num_points(); ++m)
    for (int k = 0; k < scene.tracks.num_cameras; ++k)
      if (const Eigen::Vector2d px = scene.tracks.Get(Key(frame, m, k)); px.allFinite())
        session.Put(Key(frame, m, k), px, LabelProvenance::kManual);
}

TEST(LabellingSession, LoadedLabelsPredictAsClickedOnesDo) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession clicked = AtFrameTwo(scene);
  LabellingSession loaded(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  PutFrameFromTruth(loaded, scene, 0);
  PutFrameFromTruth(loaded, scene, 1);
  EXPECT_EQ(loaded.StartFilterFromLabels(), 0);
  loaded.BeginFrame(2);
  const MarkerIndex m(20);
  const CameraIndex k(3);
  ASSERT_TRUE(clicked.prediction(m, k).shown && loaded.prediction(m, k).shown);
  EXPECT_LT((clicked.prediction(m, k).mean_px - loaded.prediction(m, k).mean_px).norm(), 1e-9);
}

// EndFrame commits the posterior of the frame's last refresh when the labels are the same, and the hidden markers
// auto-labelling marks after its last round need no refresh: the next frame must be predicted as a replay of the
// stored labels predicts it. Marker 5 in camera 2 loses its pixel to "hidden": that one changes what the filter sees.
TEST(LabellingSession, HiddenMarkersPutAfterTheLastRefreshAreCommittedAsAReplayWould) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession tracked = AtFrameTwo(scene);
  std::vector<FrameLabel> seen;
  for (int m = 0; m < 12; ++m)
    for (int k = 0; k < 6; ++k)
      seen.push_back({MarkerIndex(m), CameraIndex(k), scene.tracks.Get(Key(2, m, k)), LabelProvenance::kAuto});
  tracked.PutFrameLabels(seen);
  const Prediction before = tracked.prediction(MarkerIndex(20), CameraIndex(3));
  const Eigen::Vector2d none = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  tracked.PutFrameLabels({{MarkerIndex(20), CameraIndex(3), none, LabelProvenance::kUntrackable}});
  EXPECT_EQ(tracked.prediction(MarkerIndex(20), CameraIndex(3)).mean_px, before.mean_px);
  tracked.PutFrameLabels({{MarkerIndex(5), CameraIndex(2), none, LabelProvenance::kUntrackable}});
  EXPECT_NE(tracked.prediction(MarkerIndex(20), CameraIndex(3)).mean_px, before.mean_px) << "a pixel less";
  tracked.EndFrame();
  tracked.BeginFrame(3);

  LabellingSession loaded(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  PutFrameFromTruth(loaded, scene, 0);
  PutFrameFromTruth(loaded, scene, 1);
  for (const FrameLabel& label : seen)
    loaded.Put(Key(2, label.marker.value, label.camera.value), label.px, label.provenance);
  loaded.Put(Key(2, 20, 3), none, LabelProvenance::kUntrackable);
  loaded.Put(Key(2, 5, 2), none, LabelProvenance::kUntrackable);
  ASSERT_EQ(loaded.StartFilterFromLabels(), 0);
  loaded.BeginFrame(3);
  for (int m : {0, 20, 30}) {
    const Prediction& a = tracked.prediction(MarkerIndex(m), CameraIndex(1));
    const Prediction& b = loaded.prediction(MarkerIndex(m), CameraIndex(1));
    ASSERT_TRUE(a.shown && b.shown);
    EXPECT_LT((a.mean_px - b.mean_px).norm(), 1e-9) << "marker " << m;
    EXPECT_LT((a.cov_px2 - b.cov_px2).norm(), 1e-9) << "marker " << m;
  }
}

TEST(LabellingSession, AFramesLabelsPutAndRemovedAtOncePredictAsOneByOne) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session = AtFrameTwo(scene);
  const MarkerIndex watched(20);
  const CameraIndex here(3);
  const Prediction before = session.prediction(watched, here);
  std::vector<FrameLabel> labels;
  std::vector<std::pair<MarkerIndex, CameraIndex>> slots;
  for (int m = 0; m < 10; ++m) {
    for (int k = 0; k < 6; ++k) {
      labels.push_back({MarkerIndex(m), CameraIndex(k), scene.tracks.Get(Key(2, m, k)), LabelProvenance::kAuto});
      slots.emplace_back(MarkerIndex(m), CameraIndex(k));
    }
  }
  session.PutFrameLabels(labels);
  const Prediction put = session.prediction(watched, here);
  EXPECT_GT((put.mean_px - before.mean_px).norm(), 1e-6) << "the labels corrected the frame";
  session.RemoveFrameLabels(slots);
  EXPECT_FALSE(session.provenance(MarkerIndex(0), here));
  EXPECT_FALSE(session.labels().Get(Key(2, 0, 3)).allFinite());
  EXPECT_LT((session.prediction(watched, here).mean_px - before.mean_px).norm(), 1e-9);
  EXPECT_LT((session.prediction(watched, here).cov_px2 - before.cov_px2).norm(), 1e-9);
  for (const FrameLabel& label : labels)
    session.Put(Key(2, label.marker.value, label.camera.value), label.px, label.provenance);
  EXPECT_LT((session.prediction(watched, here).mean_px - put.mean_px).norm(), 1e-9) << "one by one, the same";
}

TEST(LabellingSession, EditingAnEarlierFrameRefiltersAndUndoingRestores) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.2});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  for (int f = 0; f < 20; ++f) PutFrameFromTruth(session, scene, f);  // past a checkpoint (every 16)
  session.StartFilterFromLabels();
  session.BeginFrame(20);
  const Prediction before = session.prediction(MarkerIndex(33), CameraIndex(2));
  const Eigen::Vector2d original = scene.tracks.Get(Key(3, 33, 2));
  session.Put(Key(3, 33, 2), original + Eigen::Vector2d(40, -30), LabelProvenance::kManual);  // a bad label long ago
  const Prediction edited = session.prediction(MarkerIndex(33), CameraIndex(2));
  EXPECT_GT((edited.mean_px - before.mean_px).norm(), 1e-6) << "the edit must reach the current prediction";
  session.Put(Key(3, 33, 2), original, LabelProvenance::kManual);  // undo
  EXPECT_LT((session.prediction(MarkerIndex(33), CameraIndex(2)).mean_px - before.mean_px).norm(), 1e-9);
  session.Put(Key(20, 33, 2), before.mean_px, LabelProvenance::kAcceptedPrediction);
  EXPECT_EQ(session.provenance(MarkerIndex(33), CameraIndex(2)), LabelProvenance::kAcceptedPrediction);
  session.Remove(Key(20, 33, 2));
  EXPECT_FALSE(session.provenance(MarkerIndex(33), CameraIndex(2)));
  EXPECT_FALSE(session.labels().Get(Key(20, 33, 2)).allFinite());
}

TEST(LabellingSession, ABoundedReplayReprojectsUntilItCatchesUpToTheSamePrediction) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.5});
  LabellingOptions bounded = Options(Guidance::kFilter);
  bounded.max_replay_frames = 16;
  LabellingSession slow(scene.bat, scene.cameras, scene.tracks.num_frames(), bounded);
  LabellingSession reference(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(Guidance::kFilter));
  for (int f = 0; f < 50; ++f) {
    PutFrameFromTruth(slow, scene, f);
    PutFrameFromTruth(reference, scene, f);
  }
  for (int k : {0, 2}) {  // frame 50: one marker labelled in two cameras
    slow.Put(Key(50, 33, k), scene.tracks.Get(Key(50, 33, k)), LabelProvenance::kManual);
    reference.Put(Key(50, 33, k), scene.tracks.Get(Key(50, 33, k)), LabelProvenance::kManual);
  }
  slow.StartFilterFromLabels();
  reference.StartFilterFromLabels();
  reference.BeginFrame(50);
  slow.BeginFrame(50);  // 49 frames to replay, 16 at a time
  ASSERT_TRUE(slow.replay_pending());
  const MarkerIndex m(33);
  const CameraIndex k(1);
  ASSERT_TRUE(slow.prediction(m, k).shown);
  EXPECT_EQ(slow.prediction(m, k).cov_px2.trace(), 0) << "meanwhile: a reprojection, no ellipse";
  EXPECT_LT((slow.prediction(m, k).mean_px - scene.tracks.Get(Key(50, 33, 1))).norm(), 1e-6);
  EXPECT_FALSE(slow.prediction(MarkerIndex(20), CameraIndex(1)).shown) << "unlabelled markers wait for the filter";
  int calls = 0;
  while (!slow.ContinueReplay(16)) ++calls;
  EXPECT_EQ(calls, 2);  // 16 in BeginFrame, then 16, 16 and the last 1
  EXPECT_FALSE(slow.replay_pending());
  EXPECT_LT((slow.prediction(m, k).mean_px - reference.prediction(m, k).mean_px).norm(), 1e-9);
  EXPECT_LT((slow.prediction(m, k).cov_px2 - reference.prediction(m, k).cov_px2).norm(), 1e-9);
}

TEST(SimulatedAnnotator, NoneAndReprojectMatchTheirClosedFormsWhenEverythingIsVisible) {
  const FlightScene scene = MakeFlightScene({.cameras = 5, .seconds = 0.03, .distance_m = 6});
  ASSERT_TRUE(scene.tracks.values.allFinite()) << "the far rig must see every marker in every camera";
  const int markers = scene.tracks.num_points();
  AnnotatorOptions exact;
  exact.click_noise_px = 0;
  for (Guidance guidance : {Guidance::kNone, Guidance::kReproject}) {
    LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(guidance));
    const AnnotationResult result = SimulateAnnotator(session, scene.bat, scene.tracks, exact);
    ASSERT_EQ(static_cast<int>(result.frames.size()), scene.tracks.num_frames());
    const int expected = guidance == Guidance::kNone ? markers * 5 : 2 * markers;
    for (const FrameEffort& frame : result.frames) {
      EXPECT_EQ(frame.actions(), expected) << GuidanceName(guidance);
      EXPECT_EQ(frame.flagged, 0) << "reprojections have no ellipse: the workbench flags nothing";
    }
    EXPECT_EQ(result.missed, 0);
    EXPECT_EQ(result.spurious, 0);
    EXPECT_EQ(result.labels, markers * 5 * scene.tracks.num_frames());
    EXPECT_LT(result.label_rmse_px, 1e-6);
  }
}

TEST(SimulatedAnnotator, FilterGuidanceBeatsReprojectionOnAShortFlight) {
  const FlightScene scene = MakeFlightScene({.cameras = 8, .seconds = 0.1});
  AnnotationResult results[2];
  int i = 0;
  for (Guidance guidance : {Guidance::kReproject, Guidance::kFilter}) {
    LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Options(guidance));
    AnnotatorOptions careful;
    careful.click_noise_px = 0.3;  // no click lands beyond the tolerance by chance
    results[i++] = SimulateAnnotator(session, scene.bat, scene.tracks, careful);
  }
  auto actions_after_first = [](const AnnotationResult& r) {
    int total = 0;
    for (size_t f = 1; f < r.frames.size(); ++f) total += r.frames[f].actions();
    return total;
  };
  EXPECT_LT(actions_after_first(results[1]), actions_after_first(results[0]));
  for (const AnnotationResult& r : results) {
    EXPECT_EQ(r.missed, 0);
    EXPECT_EQ(r.spurious, 0);
    EXPECT_EQ(r.share_beyond_tolerance, 0) << "no accepted prediction may be off by more than the tolerance";
  }
}

}  // namespace
}  // namespace chiro::labelling
