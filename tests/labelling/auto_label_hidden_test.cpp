// Markers behind the other wing: auto-labelling proposes them hidden instead of leaving a prediction to accept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/labelling/auto_label.h"
#include "core/synth/flight_video.h"
#include "tests/support/label_key.h"
#include "tests/support/labelling.h"
#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

using test::Key;

// The clean drawing with the membranes hiding what lies behind them, on the default rig, its first five frames
// labelled from what the frames show.
struct HiddenScene {
  test::FlightScene scene = test::MakeFlightScene({.cameras = 21, .seconds = 0.1});
  synth::VideoRenderOptions render = [] {
    synth::VideoRenderOptions options = synth::VideoRenderOptions::RealismOff();
    options.realism.occlusion = true;
    return options;
  }();
  camera::PointTracks2d truth = synth::SeenMarkerPixels(scene.bat, scene.flight, scene.cameras, render);
  LabellingSession session{scene.bat, scene.cameras, truth.num_frames(), {}};

  HiddenScene() {
    for (int f = 0; f < 5; ++f) test::LabelFrameFromTruth(session, truth, f);
  }
  std::vector<cv::Mat> Render(int frame) const {
    std::vector<cv::Mat> images;
    for (size_t k = 0; k < scene.cameras.size(); ++k)
      images.push_back(synth::RenderFlightFrame(scene.bat, scene.flight, frame, synth::FlightOptions{}.fps,
                                                scene.cameras[k], render, static_cast<unsigned>(frame * 100 + k)));
    return images;
  }
};

TEST(AutoLabelHidden, MarkersTheWingHidesAreProposedHiddenAndStoredUntrackable) {
  HiddenScene s;
  int right = 0, wrong = 0, doubtful = 0, missed = 0;
  for (int f = 5; f < s.truth.num_frames(); ++f) {
    s.session.BeginFrame(f);
    const AutoLabelResult result = AutoLabelFrame(s.session, s.Render(f));
    for (const Proposal& p : result.proposals) {
      const bool seen = s.truth.Get(Key(f, p.marker.value, p.camera.value)).allFinite();
      if (p.status == ProposalStatus::kHidden) {
        (seen ? wrong : right) += 1;
        EXPECT_EQ(s.session.provenance(p.marker, p.camera), LabelProvenance::kUntrackable);
        EXPECT_EQ(p.reason, ProposalReason::kBehindWing);
      } else if (ProposesHidden(p)) {
        ++doubtful;  // shown to the person as likely hidden
      } else if (!seen && s.session.prediction(p.marker, p.camera).shown) {
        ++missed;  // hidden, but left to be marked by hand
      }
    }
    EXPECT_EQ(result.hidden, std::count_if(result.proposals.begin(), result.proposals.end(),
                                           [](const Proposal& p) { return p.status == ProposalStatus::kHidden; }));
    s.session.EndFrame();
  }
  std::printf("hidden proposals: %d right, %d wrong, %d doubtful; %d hidden views left to the person\n", right, wrong,
              doubtful, missed);
  // Measured: 17 right, 0 wrong, 36 doubtful (the filter is five frames old; 3 of them on paint), 19 left. With every
  // verdict sure (before min_sure_hidden_share): 54 right, 1 wrong (a marker a few millimetres from the membrane's
  // edge), 17 left.
  EXPECT_GT(right, 0);
  EXPECT_LE(wrong * 10, right);
  EXPECT_GT(right + doubtful, 2 * missed);
}

// The same frames, the same session before each: the sure threshold only splits the hidden verdicts. Those that
// fewer than min_sure_hidden_share of the sigma points share are doubtful, without a pixel, and not stored (those
// on paint are doubtful at any share: the next test).
TEST(AutoLabelHidden, AHiddenVerdictNotEverySigmaPointSharesIsDoubtfulAndNotStored) {
  HiddenScene s;
  AutoLabelOptions never_doubtful;
  never_doubtful.min_sure_hidden_share = never_doubtful.min_hidden_share;
  int doubtful = 0, sure = 0;
  for (int f = 5; f < s.truth.num_frames(); ++f) {
    s.session.BeginFrame(f);
    LabellingSession all_sure = s.session;
    const std::vector<cv::Mat> images = s.Render(f);
    const AutoLabelResult result = AutoLabelFrame(s.session, images);
    const AutoLabelResult without_doubt = AutoLabelFrame(all_sure, images, never_doubtful);
    ASSERT_EQ(result.proposals.size(), without_doubt.proposals.size());
    for (size_t i = 0; i < result.proposals.size(); ++i) {
      const Proposal& p = result.proposals[i];
      ASSERT_EQ(ProposesHidden(p), ProposesHidden(without_doubt.proposals[i])) << "frame " << f;
      if (!ProposesHidden(p)) continue;
      if (without_doubt.proposals[i].reason == ProposalReason::kHiddenOnPaint) {
        EXPECT_EQ(p.status, ProposalStatus::kDoubtful) << "on paint, whatever its share";
        continue;
      }
      EXPECT_EQ(without_doubt.proposals[i].status, ProposalStatus::kHidden);
      EXPECT_EQ(all_sure.provenance(p.marker, p.camera), LabelProvenance::kUntrackable);
      if (p.status == ProposalStatus::kHidden) {
        ++sure;
        EXPECT_GE(p.confidence, AutoLabelOptions{}.min_sure_hidden_share);
        continue;
      }
      ++doubtful;
      EXPECT_EQ(p.reason, ProposalReason::kBehindWing);
      EXPECT_FALSE(p.px.allFinite());
      EXPECT_EQ(ShownAt(p), p.predicted_px);
      EXPECT_GE(p.confidence, AutoLabelOptions{}.min_hidden_share);
      EXPECT_LT(p.confidence, AutoLabelOptions{}.min_sure_hidden_share);
      EXPECT_FALSE(s.session.provenance(p.marker, p.camera)) << "doubtful: left for a person";
    }
    s.session.EndFrame();
  }
  std::printf("hidden verdicts: %d sure, %d doubtful\n", sure, doubtful);
  EXPECT_GT(sure, 0);
  EXPECT_GT(doubtful, 0);
}

// A visible marker merged into its neighbours' blob has no blob of its own either, but its pixel is paint: a
// bright bar drawn from a hidden marker's prediction outwards (its centroid far from the gate) makes the verdict
// doubtful.
TEST(AutoLabelHidden, AHiddenVerdictOnAPixelAsBrightAsTheDotsIsDoubtful) {
  HiddenScene s;
  for (int f = 5; f < s.truth.num_frames(); ++f) {
    s.session.BeginFrame(f);
    LabellingSession on_clean_frames = s.session;
    std::vector<cv::Mat> images = s.Render(f);
    const AutoLabelResult clean = AutoLabelFrame(on_clean_frames, images);
    const auto sure = std::find_if(clean.proposals.begin(), clean.proposals.end(),
                                   [](const Proposal& p) { return p.status == ProposalStatus::kHidden; });
    if (sure == clean.proposals.end()) {
      s.session.EndFrame();
      continue;
    }
    const cv::Point2d from(sure->predicted_px.x(), sure->predicted_px.y());
    cv::line(images[static_cast<size_t>(sure->camera.value)], from, from + cv::Point2d(30, 0), cv::Scalar::all(255), 3);
    const AutoLabelResult painted = AutoLabelFrame(s.session, images);
    const auto same = std::find_if(painted.proposals.begin(), painted.proposals.end(), [&](const Proposal& p) {
      return p.marker == sure->marker && p.camera == sure->camera;
    });
    ASSERT_NE(same, painted.proposals.end());
    EXPECT_EQ(same->status, ProposalStatus::kDoubtful);
    EXPECT_EQ(same->reason, ProposalReason::kHiddenOnPaint);
    EXPECT_TRUE(ProposesHidden(*same));
    EXPECT_FALSE(same->px.allFinite());
    EXPECT_FALSE(s.session.provenance(same->marker, same->camera)) << "doubtful: left for a person";
    return;
  }
  FAIL() << "no sure hidden verdict to paint over";
}

TEST(AutoLabelHidden, NothingIsProposedHiddenWhenTheWingsDoNotHideMarkers) {
  HiddenScene hiding, showing;
  AutoLabelOptions see_through;
  see_through.wings_hide_markers = false;
  int hidden = 0, hidden_see_through = 0;
  for (int f = 5; f < hiding.truth.num_frames(); ++f) {
    for (HiddenScene* s : {&hiding, &showing}) {
      s->session.BeginFrame(f);
      const int n = AutoLabelFrame(s->session, s->Render(f), s == &hiding ? AutoLabelOptions{} : see_through).hidden;
      (s == &hiding ? hidden : hidden_see_through) += n;
      s->session.EndFrame();
    }
  }
  EXPECT_GT(hidden, 0);
  EXPECT_EQ(hidden_see_through, 0);
}

}  // namespace
}  // namespace chiro::labelling
