// Auto-labelling whole frames of a rendered flight through the labelling session: what it labels, how far from the
// truth, and that a frame's auto labels correct the filter as clicks would.
#include "core/labelling/auto_label.h"

#include <gtest/gtest.h>

#include "core/synth/flight_video.h"
#include "tests/support/label_key.h"
#include "tests/support/labelling.h"
#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

using test::FlightScene;
using test::Key;
using test::MakeFlightScene;

// The clean drawing (no blur, noise or distractors; dots of 2.2 px): these tests check the loop's logic, and
// chiro bench annotate --video measures it on realistic frames (docs/labelling.md).
std::vector<cv::Mat> Render(const FlightScene& scene, int frame) {
  std::vector<cv::Mat> images;
  for (size_t k = 0; k < scene.cameras.size(); ++k)
    images.push_back(synth::RenderFlightFrame(scene.bat, scene.flight, frame, synth::FlightOptions{}.fps,
                                              scene.cameras[k], synth::VideoRenderOptions::RealismOff(),
                                              static_cast<unsigned>(frame * 100 + k)));
  return images;
}

struct Tally {
  int labelled = 0, labelled_wrong = 0, doubtful = 0, dropped = 0;
};

Tally Count(const AutoLabelResult& result, const FlightScene& scene, int frame) {
  Tally tally;
  for (const Proposal& p : result.proposals) {
    const Eigen::Vector2d truth = scene.tracks.Get(Key(frame, p.marker.value, p.camera.value));
    tally.labelled += p.status == ProposalStatus::kLabelled;
    tally.labelled_wrong += p.status == ProposalStatus::kLabelled && !((p.px - truth).norm() <= 2);
    tally.doubtful += p.status == ProposalStatus::kDoubtful;
    tally.dropped += p.status == ProposalStatus::kDropped;
  }
  return tally;
}

TEST(AutoLabel, LabelsARenderedFrameFromTheFiltersPredictions) {
  const FlightScene scene = MakeFlightScene({.cameras = 8, .seconds = 0.1, .distance_m = 1.2});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  for (int f = 0; f < 5; ++f) test::LabelFrameFromTruth(session, scene, f);
  session.BeginFrame(5);
  const std::vector<cv::Mat> images = Render(scene, 5);
  const AutoLabelResult result = AutoLabelFrame(session, images);
  ASSERT_TRUE(result.guided);
  const Tally tally = Count(result, scene, 5);
  const int slots = scene.tracks.num_points() * scene.tracks.num_cameras;
  std::printf("labelled %d (wrong %d), doubtful %d, dropped %d of %d slots in %d rounds, %.1f ms\n", tally.labelled,
              tally.labelled_wrong, tally.doubtful, tally.dropped, slots, result.rounds, result.ms);
  EXPECT_GT(tally.labelled, slots / 2);
  EXPECT_EQ(tally.labelled_wrong, 0);
  // The labelled proposals are the session's kAuto labels, at their centroids.
  for (const Proposal& p : result.proposals) {
    const bool labelled = p.status == ProposalStatus::kLabelled;
    EXPECT_EQ(session.provenance(p.marker, p.camera) == LabelProvenance::kAuto, labelled);
    if (labelled) {
      EXPECT_EQ(session.labels().Get(Key(5, p.marker.value, p.camera.value)), p.px);
    }
  }
}

TEST(AutoLabel, RightAfterTheFilterStartsEveryFoundBlobIsDoubtful) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05, .distance_m = 1.2});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  test::LabelFrameFromTruth(session, scene, 0);
  ASSERT_EQ(session.filter_start_frame(), 0);
  for (int frame : {1, 2}) {
    session.BeginFrame(frame);
    const AutoLabelResult result = AutoLabelFrame(session, Render(scene, frame));
    EXPECT_EQ(result.labelled, 0) << frame;
    EXPECT_GT(result.doubtful, 0) << frame;
    for (const Proposal& p : result.proposals) {
      if (p.status == ProposalStatus::kDoubtful && p.reason != ProposalReason::kFilterSettling) {
        EXPECT_NE(p.reason, ProposalReason::kClearBlob);
      }
    }
    // The person accepts them (a doubtful proposal that is right is a label like any).
    std::vector<FrameLabel> accepted;
    for (const Proposal* p : result.DoubtOrder())
      accepted.push_back({p->marker, p->camera, p->px, LabelProvenance::kAuto});
    session.PutFrameLabels(accepted);
    session.EndFrame();
  }
  session.BeginFrame(3);
  EXPECT_GT(AutoLabelFrame(session, Render(scene, 3)).labelled, 0);
}

TEST(AutoLabel, WithoutPredictionsThereIsNothingToSearch) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  session.BeginFrame(0);
  const AutoLabelResult result = AutoLabelFrame(session, Render(scene, 0));
  EXPECT_FALSE(result.guided);
  EXPECT_TRUE(result.proposals.empty());
}

}  // namespace
}  // namespace chiro::labelling
