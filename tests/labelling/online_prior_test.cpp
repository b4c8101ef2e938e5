// The guidance's flapping prior while labelling: the poses it learns from, a prior installed mid-sequence and
// kept through replays, when it is (re)fitted, and the simulated annotator fitting it as the workbench does.
#include "core/labelling/online_prior.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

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

// Knows the flight: predicts the true rotations of the next frame, whatever the estimate.
class OraclePrior : public filter::RotationPrior {
 public:
  explicit OraclePrior(const FlightScene& scene) : q_(scene.flight.q) {
    for (int d = 0; d < scene.bat.num_dof(); ++d)
      if (scene.bat.dof_row(d).type == kinematics::JointType::kRevolute) dofs_.push_back(d);
  }
  std::string Describe() const override { return "oracle"; }
  const std::vector<int>& dofs() const override { return dofs_; }
  Eigen::VectorXd InitialState(int, const Eigen::VectorXd&) const override { return {}; }
  filter::PriorPrediction Predict(int frame, const Eigen::VectorXd&, const Eigen::VectorXd&) const override {
    const auto n = static_cast<Eigen::Index>(dofs_.size());
    Eigen::VectorXd next(n);
    for (Eigen::Index i = 0; i < n; ++i) next(i) = q_(frame + 1, dofs_[static_cast<size_t>(i)]);
    return {next, Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Constant(n, 1e-6), {}};
  }

 private:
  Eigen::MatrixXd q_;
  std::vector<int> dofs_;
};

// Median pixel error of the shown predictions of the wing's outermost group, against the truth.
double WingtipPredictionError(const LabellingSession& session, const FlightScene& scene, int frame) {
  std::vector<double> errors;
  for (int m : scene.bat.GroupMarkers(scene.bat.num_groups())) {
    for (int k = 0; k < scene.tracks.num_cameras; ++k) {
      const Prediction& p = session.prediction(MarkerIndex(m), CameraIndex(k));
      const Eigen::Vector2d truth = scene.tracks.Get(Key(frame, m, k));
      if (p.shown && truth.allFinite()) errors.push_back((p.mean_px - truth).norm());
    }
  }
  std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
  return errors[errors.size() / 2];
}

TEST(LabellingSession, PosesSoFarAreThePosteriorsOfTheLabelledFramesInUnbrokenRuns) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  for (int f = 0; f < 3; ++f) LabelFrameFromTruth(session, scene, f);
  session.BeginFrame(3);  // looked at, nothing labelled
  session.EndFrame();
  LabelFrameFromTruth(session, scene, 4);
  const FilteredPoses poses = session.PosesSoFar();
  EXPECT_EQ(poses.frames, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(poses.segments, (std::vector<int>{0, 3}));
  ASSERT_EQ(poses.poses.rows(), 4);
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXd truth = scene.flight.q.row(poses.frames[static_cast<size_t>(i)]).transpose();
    EXPECT_LT(MarkerDistance(scene.bat, poses.poses.row(i).transpose(), truth), 0.01) << "frame " << poses.frames[i];
  }
  // An edit of frame 2 replays it at once (frame 4 is on screen); frame 4 is back when it is finished again.
  session.Remove(Key(2, 0, 0));
  EXPECT_EQ(session.PosesSoFar().frames, (std::vector<int>{0, 1, 2}));
  session.EndFrame();
  EXPECT_EQ(session.PosesSoFar().frames, (std::vector<int>{0, 1, 2, 4}));
}

TEST(LabellingSession, ARotationPriorSetMidwayPredictsTheNextFrameAndSurvivesAReplay) {
  const FlightScene scene = MakeFlightScene({.cameras = 6, .seconds = 0.05});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  for (int f = 0; f < 3; ++f) LabelFrameFromTruth(session, scene, f);
  session.BeginFrame(3);
  const double constant_velocity = WingtipPredictionError(session, scene, 3);
  session.SetRotationPrior(std::make_shared<OraclePrior>(scene));
  EXPECT_EQ(session.rotation_prior()->Describe(), "oracle");
  const double oracle = WingtipPredictionError(session, scene, 3);
  EXPECT_LT(oracle, 0.5 * constant_velocity) << "the frame on screen is predicted again with the prior";
  EXPECT_LT(oracle, 1.0);
  // An edit of frame 1 replays frames 1-2 from a state saved before the prior: the prior stays.
  session.Put(Key(1, 0, 0), scene.tracks.Get(Key(1, 0, 0)) + Eigen::Vector2d(0.2, 0), LabelProvenance::kManual);
  EXPECT_NEAR(WingtipPredictionError(session, scene, 3), oracle, 0.2);
  session.SetRotationPrior(nullptr);
  EXPECT_NEAR(WingtipPredictionError(session, scene, 3), constant_velocity, 0.5);
}

// A prior fitted after a finished frame (as the annotator and the workbench fit it) changes no posterior
// already made: it predicts the next frame only.
TEST(LabellingSession, ARotationPriorSetAfterAFinishedFrameLeavesThePosteriorsSoFar) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.2});
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
  for (int f = 0; f < 18; ++f) LabelFrameFromTruth(session, scene, f);  // a checkpoint at frame 16
  const FilteredPoses before = session.PosesSoFar();
  session.SetRotationPrior(std::make_shared<OraclePrior>(scene));
  EXPECT_EQ((session.PosesSoFar().poses - before.poses).cwiseAbs().maxCoeff(), 0);
  session.BeginFrame(18);
  EXPECT_LT(WingtipPredictionError(session, scene, 18), 1.0) << "frame 18 is predicted with the prior";
  session.BeginFrame(10);  // back: replays from frame 0 with the prior, then forward again
  session.BeginFrame(18);
  EXPECT_LT(WingtipPredictionError(session, scene, 18), 1.0);
}

TEST(OnlinePrior, IsDueAfterTheFirstFitFramesThenAfterEveryRefitFramesMore) {
  OnlinePrior prior({.first_fit_frames = 30, .refit_every_frames = 10});
  EXPECT_FALSE(prior.Due(29));
  EXPECT_TRUE(prior.Due(30));
  EXPECT_EQ(prior.Status(), "");
  prior.Record({.labelled_frames = 31, .first_frame = -1, .description = "too few wingbeats"});
  EXPECT_EQ(prior.Status(), "refused: too few wingbeats");
  EXPECT_FALSE(prior.Due(40)) << "a refusal waits for more frames too";
  EXPECT_TRUE(prior.Due(41));
  prior.Record({.labelled_frames = 41, .first_frame = 41, .description = "periodic: 8 Hz"});
  prior.Record({.labelled_frames = 51, .first_frame = -1, .description = "no frequency"});
  EXPECT_EQ(prior.Status(), "periodic: 8 Hz") << "the prior installed stays in use after a refusal";
}

TEST(OnlinePrior, FitsTheLatestFramesWithTheirSegments) {
  FilteredPoses poses{.frames = {0, 1, 2, 4, 5, 7}, .poses = Eigen::MatrixXd(6, 2), .segments = {0, 3, 5}};
  for (int i = 0; i < 6; ++i) poses.poses.row(i) << i, -i;
  const FilteredPoses latest = LatestPoses(poses, 4);
  EXPECT_EQ(latest.frames, (std::vector<int>{2, 4, 5, 7}));
  EXPECT_EQ(latest.segments, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(latest.poses(0, 0), 2);
  EXPECT_EQ(latest.poses(3, 1), -5);
  EXPECT_EQ(LatestPoses(poses, 6).frames, poses.frames);
  EXPECT_EQ(LatestPoses(poses, 3).segments, (std::vector<int>{0, 2})) << "a cut at a segment's start";
}

TEST(OnlinePrior, RefusesBadOptionsByName) {
  const util::Status checked = OnlinePriorOptions{.model = filter::RotationModel::kConstantVelocity}.Check();
  ASSERT_FALSE(checked.ok());
  EXPECT_EQ(checked.error().message.rfind("model must be periodic or gpdm", 0), 0) << checked.error().message;
  EXPECT_FALSE(OnlinePriorOptions{.first_fit_frames = 1}.Check().ok());
  EXPECT_FALSE(OnlinePriorOptions{.refit_every_frames = 0}.Check().ok());
  EXPECT_FALSE(OnlinePriorOptions{.fps = 0}.Check().ok());
  EXPECT_FALSE((OnlinePriorOptions{.first_fit_frames = 40, .max_fit_frames = 39}.Check().ok()));
  EXPECT_FALSE(OnlinePriorOptions{.validation_frames = -1}.Check().ok());
  EXPECT_FALSE(OnlinePriorOptions{.max_validation_error_ratio = 0}.Check().ok());
  EXPECT_FALSE(OnlinePriorOptions{.max_given_error_ratio = 0}.Check().ok());
  EXPECT_FALSE(OnlinePriorOptions{.max_given_normalised_error = 0}.Check().ok());
}

// Predicts every rotation to move on as it did from the frame before: constant velocity, as a prior (gain 1), or
// gain times that step, claiming `variance`.
class VelocityPrior : public filter::RotationPrior {
 public:
  explicit VelocityPrior(std::vector<int> dofs, double variance = 1e-6, double gain = 1)
      : dofs_(std::move(dofs)), variance_(variance), gain_(gain) {}
  std::string Describe() const override { return "velocity"; }
  const std::vector<int>& dofs() const override { return dofs_; }
  Eigen::VectorXd InitialState(int, const Eigen::VectorXd& q) const override { return q; }
  filter::PriorPrediction Predict(int, const Eigen::VectorXd& q, const Eigen::VectorXd& before) const override {
    const auto n = static_cast<Eigen::Index>(dofs_.size());
    Eigen::VectorXd next(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int d = dofs_[static_cast<size_t>(i)];
      next(i) = q(d) + gain_ * (q(d) - before(d));
    }
    return {next, Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Constant(n, variance_), q};
  }

 private:
  std::vector<int> dofs_;
  double variance_, gain_;
};

FilteredPoses TruePoses(const FlightScene& scene) {
  FilteredPoses poses{.frames = {}, .poses = scene.flight.q, .segments = {0}};
  for (int f = 0; f < scene.flight.q.rows(); ++f) poses.frames.push_back(f);
  return poses;
}

TEST(OnlinePrior, PredictionErrorsAreZeroForTheTruthAndEqualForConstantVelocity) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .seconds = 0.2});
  FilteredPoses poses = TruePoses(scene);
  const OraclePrior oracle(scene);
  const OneFrameAheadErrors exact = PredictionErrors(oracle, poses, 10);
  EXPECT_EQ(exact.predictions, static_cast<int>(poses.frames.size()) - 10);
  EXPECT_LT(exact.prior_rms, 1e-12);
  EXPECT_GT(exact.constant_velocity_rms, 1e-3) << "the wing accelerates";
  const OneFrameAheadErrors same = PredictionErrors(VelocityPrior(oracle.dofs()), poses, 2);
  EXPECT_NEAR(same.prior_rms, same.constant_velocity_rms, 1e-12);
  // A gap: the two frames after it have no two frames before them.
  const Eigen::MatrixXd all = poses.poses;
  const Eigen::Index rows = all.rows();
  poses.frames.erase(poses.frames.begin() + 12);
  poses.poses = Eigen::MatrixXd(rows - 1, all.cols());
  poses.poses << all.topRows(12), all.bottomRows(rows - 13);
  poses.segments = {0, 12};
  EXPECT_EQ(PredictionErrors(oracle, poses, 10).predictions, static_cast<int>(poses.frames.size()) - 10 - 2);
}

// Halfway between the truth and constant velocity: half constant velocity's error, claiming `variance`.
class HalfwayPrior : public filter::RotationPrior {
 public:
  HalfwayPrior(const FlightScene& scene, double variance) : oracle_(scene), velocity_(oracle_.dofs(), variance) {}
  std::string Describe() const override { return "halfway"; }
  const std::vector<int>& dofs() const override { return oracle_.dofs(); }
  Eigen::VectorXd InitialState(int frame, const Eigen::VectorXd& q) const override {
    return velocity_.InitialState(frame, q);
  }
  filter::PriorPrediction Predict(int frame, const Eigen::VectorXd& q, const Eigen::VectorXd& before) const override {
    filter::PriorPrediction p = velocity_.Predict(frame, q, before);
    p.rotations = 0.5 * (p.rotations + oracle_.Predict(frame, q, before).rotations);
    return p;
  }

 private:
  OraclePrior oracle_;
  VelocityPrior velocity_;
};

TEST(OnlinePrior, PredictionErrorsWeighAPriorsErrorsByTheVarianceItClaims) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .seconds = 0.2});
  const FilteredPoses poses = TruePoses(scene);
  const OraclePrior oracle(scene);
  EXPECT_LT(PredictionErrors(oracle, poses, 10).prior_normalised, 1e-12);
  const double cv = PredictionErrors(oracle, poses, 10).constant_velocity_rms;
  for (double variance : {1e-6, cv * cv, 100 * cv * cv}) {
    const OneFrameAheadErrors errors = PredictionErrors(VelocityPrior(oracle.dofs(), variance), poses, 10);
    EXPECT_NEAR(errors.prior_normalised, cv * cv / variance, 1e-9 * cv * cv / variance);
  }
}

// Labelled frames so far: the first `frames` of the poses.
FilteredPoses FirstPoses(FilteredPoses poses, int frames) {
  poses.frames.resize(static_cast<size_t>(frames));
  poses.poses.conservativeResize(frames, Eigen::NoChange);
  return poses;
}

TEST(OnlinePrior, AGivenPriorIsCheckedOnceTheValidationFramesAreLabelledAndDroppedWhenItFails) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .seconds = 0.3});
  const std::vector<int> dofs = OraclePrior(scene).dofs();
  const OnlinePriorOptions options{.model = filter::RotationModel::kGpdm};
  const int first_check = options.validation_frames + 2;
  const double cv = PredictionErrors(OraclePrior(scene), TruePoses(scene), 2).constant_velocity_rms;
  struct Case {
    std::shared_ptr<const filter::RotationPrior> prior;
    const char* dropped_because;  // nullptr: kept
  };
  const Case cases[] = {
      {std::make_shared<OraclePrior>(scene), nullptr},
      {std::make_shared<HalfwayPrior>(scene, cv * cv), nullptr},            // better, and honest about it
      {std::make_shared<HalfwayPrior>(scene, 1e-6), "variance it claims"},  // the same, overconfident
      {std::make_shared<VelocityPrior>(dofs, 1e3, 1.5), "worse than constant velocity"},
  };
  for (const Case& c : cases) {
    OnlinePrior online(options, c.prior);
    EXPECT_TRUE(online.KeepGiven(FirstPoses(TruePoses(scene), first_check - 1)))
        << c.prior->Describe() << ": too early to tell";
    EXPECT_TRUE(online.given());
    const bool kept = online.KeepGiven(FirstPoses(TruePoses(scene), first_check));
    EXPECT_EQ(kept, c.dropped_because == nullptr);
    EXPECT_EQ(online.given() != nullptr, kept);
    if (kept) {
      EXPECT_FALSE(online.given_dropped());
      continue;
    }
    ASSERT_TRUE(online.given_dropped());
    EXPECT_EQ(online.given_dropped()->labelled_frames, first_check);
    EXPECT_NE(online.given_dropped()->description.find(c.dropped_because), std::string::npos)
        << online.given_dropped()->description;
    EXPECT_TRUE(online.fits().empty()) << "the first learned fit still waits for its frames";
  }
  OnlinePriorOptions unchecked = options;
  unchecked.validation_frames = 0;
  OnlinePrior trusting(unchecked, std::make_shared<VelocityPrior>(dofs, 1e-6));
  EXPECT_TRUE(trusting.KeepGiven(TruePoses(scene)));
}

// A wing that stops flapping after frame 12: the flight's own prior passes its first check at 10 labelled frames,
// is not checked again until 10 frames later, and then fails (constant velocity predicts a still wing exactly).
TEST(OnlinePrior, AGivenPriorIsCheckedAgainEveryRefitFramesAndDroppedWhenItFailsLater) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .seconds = 0.3});
  FilteredPoses stopping = TruePoses(scene);
  for (Eigen::Index f = 13; f < stopping.poses.rows(); ++f) stopping.poses.row(f) = stopping.poses.row(12);
  const OnlinePriorOptions options{.model = filter::RotationModel::kGpdm};
  ASSERT_EQ(options.validation_frames + 2, 10);
  ASSERT_EQ(options.refit_every_frames, 10);
  OnlinePrior online(options, std::make_shared<OraclePrior>(scene));
  EXPECT_TRUE(online.KeepGiven(FirstPoses(stopping, 10)));
  EXPECT_FALSE(CheckGivenPrior(OraclePrior(scene), options, FirstPoses(stopping, 19)).ok()) << "it would fail now";
  EXPECT_TRUE(online.KeepGiven(FirstPoses(stopping, 19))) << "but is not due before 20";
  EXPECT_TRUE(online.given());
  EXPECT_FALSE(online.KeepGiven(FirstPoses(stopping, 20)));
  ASSERT_TRUE(online.given_dropped());
  EXPECT_EQ(online.given_dropped()->labelled_frames, 20);
  EXPECT_NE(online.given_dropped()->description.find("the latest 8 of 20 labelled frames worse than constant velocity"),
            std::string::npos)
      << online.given_dropped()->description;
}

// In the session: the given prior guides until its check fails, then constant velocity does.
TEST(OnlinePrior, AGivenPriorThatFailsStopsGuidingTheSession) {
  const FlightScene scene = MakeFlightScene({.cameras = 4, .seconds = 0.1});
  LabellingOptions options;
  options.estimator.rotation_prior = std::make_shared<VelocityPrior>(OraclePrior(scene).dofs(), 1e-9);
  LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), options);
  OnlinePrior online(OnlinePriorOptions{.model = filter::RotationModel::kGpdm}, session.rotation_prior());
  int dropped_after = -1;
  for (int f = 0; f < 12 && dropped_after < 0; ++f) {
    LabelFrameFromTruth(session, scene, f);
    EXPECT_FALSE(online.RefitIfDue(session, scene.bat));
    if (!session.rotation_prior()) dropped_after = f + 1;
  }
  EXPECT_EQ(dropped_after, online.options().validation_frames + 2);
  EXPECT_FALSE(online.given());
}

// A wing that stops flapping in the last frames: the periodic prior fitted before it would keep flapping.
TEST(OnlinePrior, RefusesAPriorThatPredictsTheLatestFramesWorseThanConstantVelocity) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .seconds = 0.5});
  const OnlinePriorOptions options{.first_fit_frames = 50, .max_fit_frames = 60};
  const filter::ProcessNoiseOptions process;
  const FilteredPoses flapping = TruePoses(scene);
  const FittedOnlinePrior kept = FitOnlinePrior(scene.bat, options, process, flapping);
  ASSERT_TRUE(kept.prior) << kept.fit.description;
  FilteredPoses stopping = flapping;
  const Eigen::Index rows = stopping.poses.rows();
  for (Eigen::Index f = rows - options.validation_frames; f < rows; ++f)
    stopping.poses.row(f) = stopping.poses.row(rows - options.validation_frames - 1);
  const FittedOnlinePrior refused = FitOnlinePrior(scene.bat, options, process, stopping);
  EXPECT_FALSE(refused.prior);
  EXPECT_EQ(refused.fit.first_frame, -1);
  EXPECT_NE(refused.fit.description.find("worse than constant velocity"), std::string::npos) << refused.fit.description;
  OnlinePriorOptions unchecked = options;
  unchecked.validation_frames = 0;
  EXPECT_TRUE(FitOnlinePrior(scene.bat, unchecked, process, stopping).prior) << "without the check it is taken";
}

TEST(OnlinePrior, TheFirstFitWaitsForAQuarterSecondOfFlightAndTheValidationFrames) {
  EXPECT_EQ(OnlinePriorOptions{}.FirstFitFrames(), 38) << "30 to fit and 8 to validate, at 120 fps";
  EXPECT_EQ(OnlinePriorOptions{.fps = 60}.FirstFitFrames(), 23);
  EXPECT_EQ(OnlinePriorOptions{.fps = 240}.FirstFitFrames(), 68);
  EXPECT_EQ((OnlinePriorOptions{.fps = 60, .validation_frames = 0}.FirstFitFrames()), 15);
  EXPECT_EQ((OnlinePriorOptions{.fps = 60, .first_fit_frames = 30}.FirstFitFrames()), 30) << "set, it is taken";
  EXPECT_FALSE(OnlinePriorOptions{.first_fit_seconds = 0}.Check().ok());
}

TEST(OnlinePrior, AGpdmAt60FpsLearnsFromAQuarterSecondOfFrames) {
  const FlightScene scene = MakeFlightScene({.cameras = 2, .fps = 60, .seconds = 0.4});
  OnlinePriorOptions options{.model = filter::RotationModel::kGpdm, .fps = 60};
  const FilteredPoses poses = LatestPoses(TruePoses(scene), options.FirstFitFrames());
  ASSERT_EQ(poses.frames.size(), 23u);
  const FittedOnlinePrior fitted = FitOnlinePrior(scene.bat, options, {}, poses);
  EXPECT_TRUE(fitted.prior) << fitted.fit.description;
  options.fps = 120;  // the same 15 frames are an eighth of a second at 120 fps: too few
  const FittedOnlinePrior refused = FitOnlinePrior(scene.bat, options, {}, poses);
  EXPECT_FALSE(refused.prior);
  EXPECT_NE(refused.fit.description.find("needs 30 labelled frames"), std::string::npos) << refused.fit.description;
}

// The annotator learns a GPDM after 38 frames (30 to fit, 8 to validate the fit), as the workbench would, and the
// wing's first look improves.
TEST(SimulatedAnnotator, AGpdmLearnedWhileLabellingPredictsTheWingBetterThanConstantVelocity) {
  const FlightScene scene = MakeFlightScene({.cameras = 8, .seconds = 0.6});
  AnnotationResult results[2];
  for (int i = 0; i < 2; ++i) {
    LabellingSession session(scene.bat, scene.cameras, scene.tracks.num_frames(), {});
    AnnotatorOptions careful;
    careful.click_noise_px = 0.3;
    if (i == 1)
      careful.online_prior = OnlinePriorOptions{.model = filter::RotationModel::kGpdm, .refit_every_frames = 10};
    results[i] = SimulateAnnotator(session, scene.bat, scene.tracks, careful);
  }
  const AnnotationResult& learned = results[1];
  ASSERT_FALSE(learned.prior_fits.empty());
  const int first_fit = OnlinePriorOptions{}.FirstFitFrames();
  EXPECT_EQ(learned.prior_fits.front().labelled_frames, first_fit);
  EXPECT_EQ(learned.prior_fits.front().first_frame, first_fit) << learned.prior_fits.front().description;
  EXPECT_GE(learned.prior_fits.size(), 2u) << "refitted every 10 frames more";
  auto wing_first_look_after = [](const AnnotationResult& r, int from) {
    std::vector<double> errors;
    const size_t g = r.first_look_error_px.size() - 1;
    for (size_t i = 0; i < r.first_look_error_px[g].size(); ++i)
      if (r.first_look_frame[g][i] >= from) errors.push_back(r.first_look_error_px[g][i]);
    std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
    return errors[errors.size() / 2];
  };
  std::printf("wing first look from frame %d: %.3f px learned, %.3f px constant velocity\n", first_fit,
              wing_first_look_after(learned, first_fit), wing_first_look_after(results[0], first_fit));
  EXPECT_LT(wing_first_look_after(learned, first_fit), 0.8 * wing_first_look_after(results[0], first_fit));
  EXPECT_EQ(learned.share_beyond_tolerance, 0);
  EXPECT_EQ(learned.missed, 0);
}

}  // namespace
}  // namespace chiro::labelling
