#include "core/labelling/next_best_click.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/labelling/simulated_annotator.h"
#include "tests/support/labelling.h"
#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

using test::FlightScene;
using test::LabelFrameFromTruth;
using test::MakeFlightScene;

// Markers at positions p ~ N(0, marker_cov) seen by affine cameras (a slot's pixel J_i p_m(i)): the linearised
// projection is exact, so the gains must be the Gaussian closed form of the stacked H = blocks of J.
Eigen::MatrixXd StackedJacobians(const CandidateSlots& c) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(2 * static_cast<Eigen::Index>(c.keys.size()), c.marker_cov.rows());
  for (size_t i = 0; i < c.keys.size(); ++i)
    h.block<2, 3>(2 * static_cast<Eigen::Index>(i), 3 * c.keys[i].first.value) = c.jacobians[i];
  return h;
}

double LogDet(const Eigen::MatrixXd& a) {
  return 2 * Eigen::MatrixXd(a.llt().matrixL()).diagonal().array().log().sum();
}

// sum over r != s of I(z_r; z_s) = 0.5 (log det C_rr + log det C_ss - log det C_{rs}), the 4 x 4 joint determinant.
Eigen::VectorXd ClosedFormGains(const CandidateSlots& candidates, double noise_px2) {
  const Eigen::MatrixXd h = StackedJacobians(candidates);
  const Eigen::MatrixXd c =
      h * candidates.marker_cov * h.transpose() + noise_px2 * Eigen::MatrixXd::Identity(h.rows(), h.rows());
  const Eigen::Index n = h.rows() / 2;
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(n);
  for (Eigen::Index s = 0; s < n; ++s) {
    for (Eigen::Index r = 0; r < n; ++r) {
      if (r == s) continue;
      Eigen::MatrixXd joint(4, 4);
      joint << c.block(2 * r, 2 * r, 2, 2), c.block(2 * r, 2 * s, 2, 2), c.block(2 * s, 2 * r, 2, 2),
          c.block(2 * s, 2 * s, 2, 2);
      gains(s) += 0.5 * (LogDet(c.block(2 * r, 2 * r, 2, 2)) + LogDet(c.block(2 * s, 2 * s, 2, 2)) - LogDet(joint));
    }
  }
  return gains;
}

// cameras[i] views marker[i]; camera k looks from its own side at 100 px a metre.
CandidateSlots AffineViews(const std::vector<std::pair<int, int>>& slots, const Eigen::MatrixXd& marker_cov) {
  CandidateSlots c;
  c.marker_cov = marker_cov;
  for (const auto& [m, k] : slots) {
    const double angle = 0.7 * k;
    camera::Matrix23d view;
    view << std::cos(angle), std::sin(angle), 0, 0, 0, 1;
    c.keys.emplace_back(MarkerIndex(m), CameraIndex(k));
    c.jacobians.push_back(100 * view);
  }
  return c;
}

TEST(NextBestClick, GainsAreTheClosedFormMutualInformationOfALinearGaussianCase) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const int markers = 6;
  const Eigen::MatrixXd root = Eigen::MatrixXd::NullaryExpr(3 * markers, 3 * markers, [&] { return normal(rng); });
  CandidateSlots c;
  c.marker_cov = 0.01 * (root * root.transpose() + Eigen::MatrixXd::Identity(3 * markers, 3 * markers));
  for (int m = 0; m < markers; ++m) {
    for (int k = 0; k < 2 + m; ++k) {  // markers seen by 2 to 7 cameras
      c.keys.emplace_back(MarkerIndex(m), CameraIndex(k));
      c.jacobians.push_back(camera::Matrix23d::NullaryExpr([&] { return 50 * normal(rng); }));
    }
  }
  const double noise_px2 = 2.5;
  const Eigen::VectorXd expected = ClosedFormGains(c, noise_px2);
  const Eigen::VectorXd gains = ClickGains(c, noise_px2);
  ASSERT_EQ(gains.size(), static_cast<Eigen::Index>(c.keys.size()));
  for (Eigen::Index i = 0; i < gains.size(); ++i) EXPECT_NEAR(gains(i), expected(i), 1e-9 * expected(i)) << i;
  EXPECT_GT(expected.minCoeff(), 0);
}

TEST(NextBestClick, AMarkerSeenByManyCamerasWithWideEllipsesBeatsTightOrFewViews) {
  // Marker 0: wide, 6 cameras; marker 1: tight, 6 cameras; marker 2: as wide as 0, 2 cameras.
  std::vector<std::pair<int, int>> slots;
  for (int k = 0; k < 6; ++k) slots.emplace_back(0, k);
  for (int k = 0; k < 6; ++k) slots.emplace_back(1, k);
  for (int k = 0; k < 2; ++k) slots.emplace_back(2, k);
  Eigen::VectorXd sd(9);
  sd << 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 0.1;  // metres: 10 px and 1 px ellipses
  const Eigen::VectorXd gains = ClickGains(AffineViews(slots, sd.array().square().matrix().asDiagonal()), 1);
  const double wide_many = gains.head(6).minCoeff();
  EXPECT_GT(wide_many, gains.segment(6, 6).maxCoeff()) << "a tight marker's click tells little";
  EXPECT_GT(wide_many, gains.tail(2).maxCoeff()) << "a marker seen by two cameras has one other slot to inform";
  EXPECT_GT(gains.tail(2).minCoeff(), 0);
}

TEST(NextBestClick, AnIndependentSlotGainsNothing) {
  const std::vector<std::pair<int, int>> slots = {{0, 0}, {0, 1}, {1, 0}};
  const Eigen::VectorXd gains = ClickGains(AffineViews(slots, 0.01 * Eigen::MatrixXd::Identity(6, 6)), 1);
  EXPECT_NEAR(gains(2), 0, 1e-12) << "marker 1 shares nothing with marker 0";
  EXPECT_GT(gains(0), 0.5);
  EXPECT_NEAR(gains(0), gains(1), 1e-12) << "I(z_0; z_1) counts for both";
}

LabellingOptions Filtered() {
  LabellingOptions options;
  options.guidance = Guidance::kFilter;
  return options;
}

TEST(NextBestClick, SuggestsOnlyUnlabelledShownSlotsAndNoneOnceAllAreLabelled) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Filtered());
  session.BeginFrame(0);
  EXPECT_FALSE(SuggestNextClick(session)) << "before the filter starts it has no estimate";
  session.EndFrame();
  LabelFrameFromTruth(session, scene, 0);
  ASSERT_TRUE(session.filter_running());
  session.BeginFrame(1);
  for (int click = 0; click < 4; ++click) {
    const std::optional<ClickSuggestion> s = SuggestNextClick(session);
    ASSERT_TRUE(s);
    const std::vector<ClickSuggestion> ranked = RankClicks(session);
    ASSERT_GT(ranked.size(), 100u);
    EXPECT_EQ(ranked.front().marker, s->marker);
    EXPECT_EQ(ranked.front().camera, s->camera);
    for (size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].gain_nats, ranked[i].gain_nats);
    EXPECT_FALSE(session.provenance(s->marker, s->camera)) << "click " << click;
    EXPECT_TRUE(session.prediction(s->marker, s->camera).shown);
    EXPECT_GT(s->gain_nats, 0);
    const Eigen::Vector2d truth = scene.tracks.Get(camera::FrameIndex(1), s->marker, s->camera);
    if (truth.allFinite()) session.Click(s->marker, s->camera, truth);
    else session.MarkAbsent(s->marker, s->camera);
  }
  session.AcceptAllPredictions();
  EXPECT_FALSE(SuggestNextClick(session)) << "no unlabelled slot is left";
}

TEST(NextBestClick, TheLinearisedSlotCovariancesAreTheGuidanceEllipses) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Filtered());
  LabelFrameFromTruth(session, scene, 0);
  session.BeginFrame(1);
  const std::optional<CandidateSlots> c = PredictCandidates(session);
  ASSERT_TRUE(c);
  ASSERT_GT(c->keys.size(), 150u);
  std::vector<double> errors;
  for (size_t i = 0; i < c->keys.size(); ++i) {
    const auto [marker, camera] = c->keys[i];
    const Eigen::Matrix2d linearised =
        c->jacobians[i] * c->marker_cov.block<3, 3>(3 * marker.value, 3 * marker.value) * c->jacobians[i].transpose();
    const Eigen::Matrix2d& ellipse = session.prediction(marker, camera).cov_px2;  // the full camera model's
    errors.push_back((linearised - ellipse).norm() / ellipse.norm());
  }
  // The widest ellipses (16 px, a marker spread over 5 cm at 3 m) differ by up to 9%, the median by 1.6%.
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.03) << "the projection is nearly linear over a marker's spread";
  EXPECT_LT(errors.back(), 0.1);
}

TEST(NextBestClick, ReprojectionGuidanceSuggestsNothing) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.05, .distance_m = 6});
  LabellingOptions options;
  options.guidance = Guidance::kReproject;
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), options);
  LabelFrameFromTruth(session, scene, 0);
  session.BeginFrame(1);
  session.Click(MarkerIndex(0), CameraIndex(0),
                scene.tracks.Get(camera::FrameIndex(1), MarkerIndex(0), CameraIndex(0)));
  session.Click(MarkerIndex(0), CameraIndex(1),
                scene.tracks.Get(camera::FrameIndex(1), MarkerIndex(0), CameraIndex(1)));
  ASSERT_TRUE(session.prediction(MarkerIndex(0), CameraIndex(2)).shown) << "a reprojection to suggest from";
  EXPECT_FALSE(SuggestNextClick(session));
}

TEST(NextBestClick, TheAnnotatorFollowingTheSuggestionLeavesNoLabelWrong) {
  const FlightScene scene = MakeFlightScene({.cameras = 8, .seconds = 0.06});
  for (ClickOrder order : {ClickOrder::kNextBest, ClickOrder::kNextBestWrong}) {
    LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Filtered());
    AnnotatorOptions careful;
    careful.click_noise_px = 0.3;  // no click lands beyond the tolerance by chance
    careful.click_order = order;
    const AnnotationResult result = SimulateAnnotator(session, scene.bat, scene.tracks, careful);
    EXPECT_EQ(result.missed, 0) << ClickOrderName(order);
    EXPECT_EQ(result.spurious, 0);
    EXPECT_EQ(result.share_beyond_tolerance, 0);
    int actions = 0;
    for (size_t f = 1; f < result.frames.size(); ++f) actions += result.frames[f].actions();
    EXPECT_LT(actions, 34 * 8 * static_cast<int>(result.frames.size() - 1)) << "fewer than a click per visible slot";
  }
}

TEST(NextBestClick, ClickOrderNamesRoundTrip) {
  for (ClickOrder order : {ClickOrder::kWorstFirst, ClickOrder::kNextBest, ClickOrder::kNextBestWrong})
    EXPECT_EQ(ParseClickOrder(ClickOrderName(order)), order);
  EXPECT_FALSE(ParseClickOrder("best"));
}

}  // namespace
}  // namespace chiro::labelling
