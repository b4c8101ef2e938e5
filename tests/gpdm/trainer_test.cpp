#include "core/gpdm/trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/export/flight_gpdm.h"
#include "core/gpdm/prediction.h"
#include "core/gpdm/sampling.h"
#include "core/kinematics/skeleton_file.h"
#include "core/synth/flight.h"
#include "tests/support/finite_differences.h"

namespace chiro::gpdm {
namespace {

// The dominant period (in frames) of a signal matrix (frames x channels), by autocorrelation.
int DominantPeriod(const Eigen::MatrixXd& signal, int min_lag, int max_lag) {
  const Eigen::MatrixXd centred = signal.rowwise() - signal.colwise().mean();
  int best = min_lag;
  double best_score = -1e300;
  for (int lag = min_lag; lag <= max_lag; ++lag) {
    const Eigen::Index n = centred.rows() - lag;
    const double score = (centred.topRows(n).cwiseProduct(centred.bottomRows(n))).sum() / static_cast<double>(n);
    if (score > best_score) {
      best_score = score;
      best = lag;
    }
  }
  return best;
}

TEST(GpdmTrainer, RotationInTenDimensionsGivesAClosedLoop) {
  // y_t = A [cos(w t), sin(w t)]: a 2-D rotation embedded in 10-D, period 20 frames.
  const int N = 60, period = 20;
  std::mt19937 random(4);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(2, 10);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = normal(random);
  Eigen::MatrixXd Y(N, 10);
  for (int t = 0; t < N; ++t) {
    const double phase = 2 * std::numbers::pi * t / period;
    Y.row(t) = Eigen::RowVector2d(std::cos(phase), std::sin(phase)) * A;
  }
  TrainOptions options;
  options.latent_dim = 2;
  TrainSummary summary;
  const auto model = Train(Y, {0}, options, summary);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_LT(summary.final.total(), summary.initial.total());
  const Predictor predictor(*model);
  const Eigen::MatrixXd path = predictor.Simulate(3 * period, N - 1);
  Eigen::MatrixXd poses(path.rows(), 10);
  for (Eigen::Index s = 0; s < path.rows(); ++s) poses.row(s) = predictor.Project(path.row(s));
  // The mean prediction keeps going round the loop: same period, same amplitude, on the data.
  EXPECT_NEAR(DominantPeriod(poses, 10, 30), period, 2);
  const double scale = Y.cwiseAbs().maxCoeff();
  for (Eigen::Index s = 0; s < poses.rows(); ++s) {
    const double nearest = (Y.rowwise() - poses.row(s)).rowwise().norm().minCoeff();
    EXPECT_LT(nearest, 0.1 * scale) << "step " << s;
  }
  EXPECT_GT(poses.col(0).maxCoeff() - poses.col(0).minCoeff(), 0.8 * (Y.col(0).maxCoeff() - Y.col(0).minCoeff()));
}

TEST(GpdmTrainer, SyntheticBatFlightIsPeriodicWithTheWingbeat) {
  // 80 frames (5 wingbeats at 8 Hz, 120 fps), the 48 DOF without the body translations.
  const auto& bat = kinematics::BuiltinBat();
  synth::FlightOptions flight_options;
  flight_options.seconds = 80 / 120.0;
  const synth::Flight flight = synth::SynthesiseFlight(bat, flight_options);
  const Eigen::MatrixXd Y = exporting::RotationalPoses(bat, {.columns = {}, .mean = flight.q, .sigma = {}}).poses;
  ASSERT_EQ(Y.cols(), 48);
  TrainOptions options;  // q = 3, balanced
  TrainSummary summary;
  const auto model = Train(Y, {0}, options, summary);
  ASSERT_TRUE(model.ok()) << model.error().message;
  const Predictor predictor(*model);
  const Eigen::MatrixXd path = predictor.Simulate(90, model->N() - 1);
  Eigen::MatrixXd poses(path.rows(), 48);
  for (Eigen::Index s = 0; s < path.rows(); ++s) poses.row(s) = predictor.Project(path.row(s));
  const double wingbeat_frames = 120.0 / 8;
  EXPECT_NEAR(DominantPeriod(poses, 8, 25), wingbeat_frames, 0.1 * wingbeat_frames);
  // Projected poses stay near the training poses (RMS over the angles, to the nearest one). Leaving the sequence's
  // last frame the simulation starts off the loop and joins it within a wingbeat: measured 2.8-3.2 degrees on the
  // first steps (the fit lands either side of 3 on two machines), then 0.2-1.2 degrees. After the first wingbeat
  // the limit stays the 3 degrees it always was: a build with other flags (the sanitizers' -O0) may fit differently.
  for (Eigen::Index s = 0; s < poses.rows(); ++s) {
    const double nearest = (Y.rowwise() - poses.row(s)).rowwise().norm().minCoeff() / std::sqrt(48.0);
    const double limit_deg = static_cast<double>(s) < wingbeat_frames ? 4 : 3;
    EXPECT_LT(nearest, limit_deg * std::numbers::pi / 180) << "step " << s;
  }
}

TEST(GpdmTrainer, BadInputsAreRefusedWithAMessage) {
  TrainSummary summary;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(10, 4);
  Y(3, 2) = std::nan("");
  auto model = Train(Y, {0}, {}, summary);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("row 4, column 3"), std::string::npos) << model.error().message;
  model = Train(Eigen::MatrixXd::Random(3, 4), {0}, {}, summary);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("more frames"), std::string::npos);
  model = Train(Eigen::MatrixXd::Random(10, 4), {0, 9}, {}, summary);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("segment 2"), std::string::npos);
  TrainOptions bad;
  bad.latent_dim = 0;
  EXPECT_FALSE(Train(Eigen::MatrixXd::Random(10, 4), {0}, bad, summary).ok());
}

// A small smooth data set: a 2-D loop in 5-D, with a little noise so no kernel is singular.
Eigen::MatrixXd LoopData() {
  std::mt19937 random(2);
  std::normal_distribution<double> normal(0, 0.01);
  Eigen::MatrixXd Y(30, 5);
  for (int t = 0; t < 30; ++t)
    for (int d = 0; d < 5; ++d) Y(t, d) = std::sin(0.4 * t + d) + normal(random);
  return Y;
}

TEST(GpdmTrainer, ReportsWhyItStopped) {
  TrainOptions options;
  options.latent_dim = 2;
  options.tolerance = 1e-2;
  TrainSummary summary;
  ASSERT_TRUE(Train(LoopData(), {0}, options, summary).ok());
  EXPECT_EQ(summary.termination, Termination::kConvergence) << summary.message;
  EXPECT_TRUE(summary.converged());
  EXPECT_LT(summary.iterations, options.max_iterations) << summary.rounds << " rounds";

  options.tolerance = 0;
  options.max_iterations = 7;
  options.iterations_per_round = 3;
  ASSERT_TRUE(Train(LoopData(), {0}, options, summary).ok());
  EXPECT_EQ(summary.termination, Termination::kMaxIterations) << summary.message;
  EXPECT_EQ(summary.iterations, 7);
  EXPECT_EQ(summary.rounds, 3);
  EXPECT_FALSE(summary.converged());
  EXPECT_STREQ(TerminationName(summary.termination), "max iterations");
}

TEST(GpdmTrainer, CancelledAndNonFiniteRunsSaySo) {
  TrainOptions options;
  options.latent_dim = 2;
  util::CancelToken cancel;
  cancel.Cancel();
  TrainSummary summary;
  ASSERT_TRUE(Train(LoopData(), {0}, options, summary, {}, &cancel).ok());
  EXPECT_EQ(summary.termination, Termination::kCancelled);
  EXPECT_EQ(summary.iterations, 0);
  // Finite poses whose squares overflow: the objective is infinite from the start.
  ASSERT_TRUE(Train(LoopData() * 1e160, {0}, options, summary).ok());
  EXPECT_EQ(summary.termination, Termination::kNumericalFailure) << summary.message;
  EXPECT_NE(summary.message.find("round 1"), std::string::npos) << summary.message;
  EXPECT_EQ(summary.rounds, 0);
}

}  // namespace
}  // namespace chiro::gpdm

namespace chiro::gpdm {
namespace {

Model RotationModel() {
  const int N = 40, period = 20;
  std::mt19937 random(9);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(2, 6);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = normal(random);
  Eigen::MatrixXd Y(N, 6);
  for (int t = 0; t < N; ++t) {
    const double phase = 2 * std::numbers::pi * t / period;
    Y.row(t) = Eigen::RowVector2d(std::cos(phase), std::sin(phase)) * A + Eigen::RowVectorXd::Constant(6, 3.0);
  }
  TrainOptions options;
  options.latent_dim = 2;
  options.max_iterations = 500;
  TrainSummary summary;
  return Train(Y, {0}, options, summary).value();
}

TEST(GpdmSampling, DynamicsGradientMatchesFiniteDifferences) {
  // At the start values (a well-conditioned KX), so differences are accurate.
  Model m = RotationModel();
  m.thetad << 0.9, 1, 0.1, std::exp(1.0);
  m.X = PcaLatents(m.Y, 2);
  const DynamicsTerm term = EvaluateDynamics(m, true);
  ASSERT_TRUE(term.ok);
  const auto energy = [&](const Eigen::VectorXd& x) {
    Model trial = m;
    trial.X = x.reshaped(m.X.rows(), m.X.cols());
    return EvaluateDynamics(trial, false).energy;
  };
  EXPECT_TRUE(test::DerivativesAgree(term.dX.reshaped(), test::NumericGradient(energy, m.X.reshaped()), 1e-5));
}

TEST(GpdmSampling, HmcSamplesStayOnTheManifold) {
  const Model m = RotationModel();
  HmcOptions options;
  options.length = 15;
  options.samples = 8;
  options.burn_in = 4;
  options.leapfrog_steps = 20;
  options.adaptation_block = 5;
  options.max_adaptation_blocks = 20;
  const auto result = SampleTrajectories(m, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->samples.size(), 8u);
  EXPECT_GT(result->acceptance_rate, 0.0);
  const Predictor predictor(m);
  const Eigen::MatrixXd data = m.Y.rowwise() + m.mean;
  const double scale = m.Y.cwiseAbs().maxCoeff();
  for (const Eigen::MatrixXd& z : result->samples) {
    ASSERT_TRUE(z.allFinite());
    for (Eigen::Index s = 0; s < z.rows(); ++s) {
      const double nearest = (data.rowwise() - predictor.Project(z.row(s))).rowwise().norm().minCoeff();
      EXPECT_LT(nearest, 0.3 * scale);
    }
  }
}

// A balanced model of noise-free data learns the least dynamics noise the
// reference bounds allow (thd4 = 1e6); with lambda = 16 the target's scale is
// 2.5e-4, below where the reference step size of 0.01 gets in ten x0.7
// adaptations (2.8e-4), and nothing was accepted; the step starts at the scale.
TEST(GpdmSampling, HmcAcceptsOnAModelWithAlmostNoDynamicsNoise) {
  Model m = RotationModel();
  m.thetad(3) = 1e6;
  m.balance = 16;
  HmcOptions options;
  options.length = 15;
  options.samples = 10;
  options.burn_in = 5;
  options.leapfrog_steps = 20;
  options.adaptation_block = 10;
  const auto result = SampleTrajectories(m, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_GT(result->acceptance_rate, 0.3);
  EXPECT_LT(result->step_size, 1 / std::sqrt(m.balance * m.thetad(3)) * 1.5 + 1e-12);
}

TEST(GpdmSampling, InferredLatentsReproduceThePoses) {
  const Model m = RotationModel();
  const Eigen::MatrixXd poses = (m.Y.topRows(10).rowwise() + m.mean);
  const auto latents = InferLatents(m, poses);
  ASSERT_TRUE(latents.ok()) << latents.error().message;
  const Predictor predictor(m);
  for (Eigen::Index r = 0; r < poses.rows(); ++r) {
    EXPECT_LT((predictor.Project(latents->row(r)) - poses.row(r)).norm(), 0.05 * m.Y.cwiseAbs().maxCoeff()) << r;
  }
  EXPECT_FALSE(InferLatents(m, Eigen::MatrixXd::Zero(2, 3)).ok()) << "wrong column count";
}

}  // namespace
}  // namespace chiro::gpdm
