#include "core/labelling/next_best_click.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "core/filter/sigma_points.h"
#include "core/labelling/simulated_annotator.h"
#include "tests/support/labelling.h"
#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

using test::FlightScene;
using test::LabelFrameFromTruth;
using test::MakeFlightScene;

// The sigma-point pixels of slots y_i = H_i x + offset_i with x ~ N(mean, P): a linear map, whose unscented
// transform is exact, so the gains must be the Gaussian closed form.
struct LinearSlots {
  Eigen::MatrixXd h;  // 2N x n
  Eigen::MatrixXd pixels;
  Eigen::VectorXd wm, wc;
};

LinearSlots Project(const Eigen::MatrixXd& h, const Eigen::MatrixXd& cov, const filter::SigmaPointOptions& options) {
  const Eigen::VectorXd mean = Eigen::VectorXd::LinSpaced(cov.rows(), -1, 2);
  const filter::SigmaPoints s = filter::MakeSigmaPoints(mean, cov, options);
  const Eigen::VectorXd offset = Eigen::VectorXd::LinSpaced(h.rows(), 300, 900);
  return {h, (h * s.points).colwise() + offset, s.wm, s.wc};
}

double LogDet(const Eigen::MatrixXd& a) { return 2 * Eigen::MatrixXd(a.llt().matrixL()).diagonal().array().log().sum(); }

// sum over r != s of I(z_r; z_s) = 0.5 (log det C_rr + log det C_ss - log det C_{rs}), the 4 x 4 joint determinant.
Eigen::VectorXd ClosedFormGains(const Eigen::MatrixXd& h, const Eigen::MatrixXd& cov, double noise_px2) {
  const Eigen::MatrixXd c = h * cov * h.transpose() + noise_px2 * Eigen::MatrixXd::Identity(h.rows(), h.rows());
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

TEST(NextBestClick, GainsAreTheClosedFormMutualInformationOfALinearGaussianCase) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const int state = 5, slots = 70;  // more slots than a block, so pairs across blocks count too
  const Eigen::MatrixXd root = Eigen::MatrixXd::NullaryExpr(state, state, [&] { return normal(rng); });
  const Eigen::MatrixXd cov = root * root.transpose() + 0.1 * Eigen::MatrixXd::Identity(state, state);
  const Eigen::MatrixXd h = Eigen::MatrixXd::NullaryExpr(2 * slots, state, [&] { return 3 * normal(rng); });
  const double noise_px2 = 2.5;
  const Eigen::VectorXd expected = ClosedFormGains(h, cov, noise_px2);
  filter::SigmaPointOptions merwe;
  merwe.weights = filter::SigmaWeights::kMerwe;  // a negative centre weight
  for (const filter::SigmaPointOptions& options : {filter::SigmaPointOptions{}, merwe}) {
    const LinearSlots linear = Project(h, cov, options);
    const Eigen::VectorXd gains = ClickGains(linear.pixels, linear.wm, linear.wc, noise_px2);
    ASSERT_EQ(gains.size(), slots);
    for (Eigen::Index i = 0; i < slots; ++i) EXPECT_NEAR(gains(i), expected(i), 1e-8 * expected(i)) << "slot " << i;
    EXPECT_GT(expected.minCoeff(), 0);
  }
}

// Two markers a, b (3-D points, one state) seen by affine cameras: rows 2 per (marker, camera).
Eigen::MatrixXd AffineViews(const std::vector<std::pair<int, int>>& slots, int markers) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(2 * static_cast<Eigen::Index>(slots.size()), 3 * markers);
  for (size_t i = 0; i < slots.size(); ++i) {
    const double angle = 0.7 * slots[i].second;  // camera k looks from its own side
    Eigen::Matrix<double, 2, 3> view;
    view << std::cos(angle), std::sin(angle), 0, 0, 0, 1;
    h.block<2, 3>(2 * static_cast<Eigen::Index>(i), 3 * slots[i].first) = 100 * view;  // 100 px a metre
  }
  return h;
}

TEST(NextBestClick, AMarkerSeenByManyCamerasWithWideEllipsesBeatsTightOrFewViews) {
  // Marker 0: wide, 6 cameras; marker 1: tight, 6 cameras; marker 2: as wide as 0, 2 cameras.
  std::vector<std::pair<int, int>> slots;
  for (int k = 0; k < 6; ++k) slots.emplace_back(0, k);
  for (int k = 0; k < 6; ++k) slots.emplace_back(1, k);
  for (int k = 0; k < 2; ++k) slots.emplace_back(2, k);
  Eigen::VectorXd sd(9);
  sd << 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 0.1;  // metres: 10 px and 1 px ellipses
  const Eigen::MatrixXd cov = sd.array().square().matrix().asDiagonal();
  const LinearSlots linear = Project(AffineViews(slots, 3), cov, {});
  const Eigen::VectorXd gains = ClickGains(linear.pixels, linear.wm, linear.wc, 1);
  const double wide_many = gains.head(6).minCoeff();
  EXPECT_GT(wide_many, gains.segment(6, 6).maxCoeff()) << "a tight marker's click tells little";
  EXPECT_GT(wide_many, gains.tail(2).maxCoeff()) << "a marker seen by two cameras has one other slot to inform";
  EXPECT_GT(gains.tail(2).minCoeff(), 0);
}

TEST(NextBestClick, AnIndependentSlotGainsNothing) {
  const std::vector<std::pair<int, int>> slots = {{0, 0}, {0, 1}, {1, 0}};
  const LinearSlots linear = Project(AffineViews(slots, 2), 0.01 * Eigen::MatrixXd::Identity(6, 6), {});
  const Eigen::VectorXd gains = ClickGains(linear.pixels, linear.wm, linear.wc, 1);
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

TEST(NextBestClick, ReprojectionGuidanceSuggestsNothing) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.05, .distance_m = 6});
  LabellingOptions options;
  options.guidance = Guidance::kReproject;
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), options);
  LabelFrameFromTruth(session, scene, 0);
  session.BeginFrame(1);
  session.Click(MarkerIndex(0), CameraIndex(0), scene.tracks.Get(camera::FrameIndex(1), MarkerIndex(0), CameraIndex(0)));
  session.Click(MarkerIndex(0), CameraIndex(1), scene.tracks.Get(camera::FrameIndex(1), MarkerIndex(0), CameraIndex(1)));
  ASSERT_TRUE(session.prediction(MarkerIndex(0), CameraIndex(2)).shown) << "a reprojection to suggest from";
  EXPECT_FALSE(SuggestNextClick(session));
}

TEST(NextBestClick, TheAnnotatorFollowingTheSuggestionLeavesNoLabelWrong) {
  const FlightScene scene = MakeFlightScene({.cameras = 8, .seconds = 0.1});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), Filtered());
  AnnotatorOptions careful;
  careful.click_noise_px = 0.3;  // no click lands beyond the tolerance by chance
  careful.click_order = ClickOrder::kNextBest;
  const AnnotationResult result = SimulateAnnotator(session, scene.bat, scene.tracks, careful);
  EXPECT_EQ(result.missed, 0);
  EXPECT_EQ(result.spurious, 0);
  EXPECT_EQ(result.share_beyond_tolerance, 0);
  int actions = 0;
  for (size_t f = 1; f < result.frames.size(); ++f) actions += result.frames[f].actions();
  EXPECT_LT(actions, 34 * 8 * static_cast<int>(result.frames.size() - 1)) << "fewer than a click per visible slot";
}

TEST(NextBestClick, ClickOrderNamesRoundTrip) {
  for (ClickOrder order : {ClickOrder::kWorstFirst, ClickOrder::kNextBest})
    EXPECT_EQ(ParseClickOrder(ClickOrderName(order)), order);
  EXPECT_FALSE(ParseClickOrder("best"));
}

}  // namespace
}  // namespace chiro::labelling
