#include "core/filter/unscented_update.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "core/filter/sigma_points.h"

namespace chiro::filter {
namespace {

Eigen::MatrixXd RandomSpd(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n * n; ++i) A(i) = normal(random);
  return A * A.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::VectorXd RandomVector(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = normal(random);
  return v;
}

TEST(SigmaPoints, WeightsSumToOneAndRecoverMeanAndCovariance) {
  const Eigen::VectorXd mean = RandomVector(51, 1);
  const Eigen::MatrixXd cov = RandomSpd(51, 2);
  for (SigmaWeights weights : {SigmaWeights::kAuthors, SigmaWeights::kMerwe}) {
    for (MatrixSquareRoot root : {MatrixSquareRoot::kSymmetric, MatrixSquareRoot::kCholesky}) {
      SigmaPointOptions options;
      options.weights = weights;
      options.square_root = root;
      if (weights == SigmaWeights::kMerwe) options.alpha = 0.5;
      const SigmaPoints s = MakeSigmaPoints(mean, cov, options);
      EXPECT_NEAR(s.wm.sum(), 1, 1e-12);
      EXPECT_LT((s.points * s.wm - mean).norm(), 1e-10);
      const Eigen::MatrixXd d = s.points.colwise() - mean;
      EXPECT_LT((d * s.wc.asDiagonal() * d.transpose() - cov).norm() / cov.norm(), 1e-10);
    }
  }
}

TEST(SigmaPoints, AuthorsWeightsForTheBat) {
  const SigmaPoints s = MakeSigmaPoints(Eigen::VectorXd::Zero(51), Eigen::MatrixXd::Identity(51, 51), {});
  EXPECT_NEAR(s.wm(0), 0.037736, 1e-6);
  EXPECT_NEAR(s.wc(0), 2.975236, 1e-6);
  EXPECT_NEAR(s.wm(1), 0.009434, 1e-6);
  EXPECT_EQ(s.points.cols(), 103);
}

TEST(SigmaPoints, CholeskyJitterHandlesASingularCovariance) {
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(3, 3);
  cov(0, 0) = 1;  // rank one
  const Eigen::MatrixXd S = SquareRoot(cov, MatrixSquareRoot::kCholesky);
  EXPECT_TRUE(S.allFinite());
  EXPECT_LT((S * S.transpose() - cov).norm(), 1e-6);
}

struct LinearCase {
  Eigen::VectorXd mean, z, r;
  Eigen::MatrixXd cov, H;
};

LinearCase MakeLinearCase(int n, int m, unsigned seed) {
  LinearCase c;
  c.mean = RandomVector(n, seed);
  c.cov = RandomSpd(n, seed + 1);
  c.H = Eigen::MatrixXd(m, n);
  const Eigen::VectorXd h = RandomVector(m * n, seed + 2);
  c.H = Eigen::Map<const Eigen::MatrixXd>(h.data(), m, n);
  c.z = RandomVector(m, seed + 3);
  c.r = RandomVector(m, seed + 4).array().square() + 0.5;
  return c;
}

TEST(UnscentedUpdate, EqualsTheLinearKalmanFilterOnALinearModel) {
  for (UpdateForm form : {UpdateForm::kDense, UpdateForm::kInformation}) {
    const LinearCase c = MakeLinearCase(6, 40, 10);
    const BatchMeasurement h = [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Z) { Z = c.H * X; };
    const UpdateResult u = UnscentedUpdate(c.mean, c.cov, h, c.z, c.r, {}, form);
    ASSERT_TRUE(u.ok) << u.failure;
    const Eigen::MatrixXd S = c.H * c.cov * c.H.transpose() + Eigen::MatrixXd(c.r.asDiagonal());
    const Eigen::MatrixXd K = c.cov * c.H.transpose() * S.inverse();
    const Eigen::VectorXd innovation = c.z - c.H * c.mean;
    const Eigen::VectorXd mean = c.mean + K * innovation;
    const Eigen::MatrixXd cov = (Eigen::MatrixXd::Identity(6, 6) - K * c.H) * c.cov;
    EXPECT_LT((u.mean - mean).norm() / mean.norm(), 1e-7);
    EXPECT_LT((u.cov - cov).norm() / cov.norm(), 1e-7);
    EXPECT_NEAR(u.nis, innovation.dot(S.inverse() * innovation), 1e-7 * u.nis);
  }
}

TEST(UnscentedUpdate, InformationFormEqualsDenseOnANonlinearModel) {
  const LinearCase c = MakeLinearCase(8, 60, 20);
  const BatchMeasurement h = [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Z) {
    Z = (c.H * X).array().sin() + 0.3 * (c.H * X).array().square();
  };
  for (SigmaWeights weights : {SigmaWeights::kAuthors, SigmaWeights::kMerwe}) {
    SigmaPointOptions options;
    options.weights = weights;
    if (weights == SigmaWeights::kMerwe) options.alpha = 0.3;  // gives a negative wc_0
    const UpdateResult dense = UnscentedUpdate(c.mean, c.cov, h, c.z, c.r, options, UpdateForm::kDense);
    const UpdateResult fast = UnscentedUpdate(c.mean, c.cov, h, c.z, c.r, options, UpdateForm::kInformation);
    ASSERT_TRUE(dense.ok && fast.ok);
    EXPECT_LT((fast.mean - dense.mean).norm() / dense.mean.norm(), 1e-9);
    EXPECT_LT((fast.cov - dense.cov).norm() / dense.cov.norm(), 1e-9);
    EXPECT_NEAR(fast.nis, dense.nis, 1e-9 * dense.nis);
    EXPECT_GT((dense.mean - c.mean).norm(), 1e-3) << "the update should move the state";
  }
}

TEST(UnscentedUpdate, NoMeasurementsKeepsThePrior) {
  const LinearCase c = MakeLinearCase(4, 0, 30);
  const BatchMeasurement h = [](const Eigen::MatrixXd& X, Eigen::MatrixXd& Z) { Z.resize(0, X.cols()); };
  const UpdateResult u = UnscentedUpdate(c.mean, c.cov, h, Eigen::VectorXd(0), Eigen::VectorXd(0), {});
  ASSERT_TRUE(u.ok);
  EXPECT_EQ(u.mean, c.mean);
}

TEST(UnscentedUpdate, NonFiniteMeasurementsFailCleanly) {
  const LinearCase c = MakeLinearCase(3, 5, 40);
  const BatchMeasurement h = [](const Eigen::MatrixXd& X, Eigen::MatrixXd& Z) {
    Z = Eigen::MatrixXd::Constant(5, X.cols(), std::nan(""));
  };
  const UpdateResult u = UnscentedUpdate(c.mean, c.cov, h, c.z, c.r, {});
  EXPECT_FALSE(u.ok);
  EXPECT_FALSE(u.failure.empty());
}

}  // namespace
}  // namespace chiro::filter
