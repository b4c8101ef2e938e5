#include "core/labelling/label_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/confidence_ellipse.h"

namespace chiro::labelling {
namespace {

Prediction Guided(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov) { return {true, mean, cov}; }

TEST(LabelPolicy, TheGateIsThePredictions99PercentEllipse) {
  // sigma 2 px along x, 1 px along y: the 99% ellipse reaches 2 sqrt(9.21) = 6.07 px and 3.03 px.
  const Prediction p = Guided({100, 50}, Eigen::Vector2d(4, 1).asDiagonal());
  EXPECT_FALSE(OutsideGate(p, Eigen::Vector2d(106.0, 50)));
  EXPECT_TRUE(OutsideGate(p, Eigen::Vector2d(106.2, 50)));
  EXPECT_FALSE(OutsideGate(p, Eigen::Vector2d(100, 53.0)));
  EXPECT_TRUE(OutsideGate(p, Eigen::Vector2d(100, 53.1)));
  LabelPolicy loose;
  loose.gate_probability = 0.999;  // sqrt(-2 ln 0.001) = 3.72 sigma
  EXPECT_FALSE(OutsideGate(p, Eigen::Vector2d(107.4, 50), loose));
  EXPECT_TRUE(OutsideGate(p, Eigen::Vector2d(107.5, 50), loose));
  // Without an ellipse (a reprojection, or nothing shown) nothing is flagged.
  EXPECT_FALSE(OutsideGate({true, {100, 50}, Eigen::Matrix2d::Zero()}, Eigen::Vector2d(300, 50)));
  EXPECT_FALSE(OutsideGate({false, {100, 50}, Eigen::Matrix2d::Identity()}, Eigen::Vector2d(300, 50)));
}

TEST(LabelPolicy, HonestClicksAreFlaggedOnePercentOfTheTime) {
  const double angle = 0.7;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::Matrix2d cov = rotation * Eigen::Vector2d(25, 2).asDiagonal() * rotation.transpose();
  const Prediction p = Guided({640, 360}, cov);
  const Eigen::Matrix2d root = cov.llt().matrixL();
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  constexpr int kClicks = 40000;
  int flagged = 0;
  for (int i = 0; i < kClicks; ++i)
    flagged += OutsideGate(p, p.mean_px + root * Eigen::Vector2d(normal(random), normal(random)));
  EXPECT_NEAR(static_cast<double>(flagged) / kClicks, 0.01, 0.0015);  // binomial sd 0.0005
}

TEST(LabelPolicy, SnappingSearchesThe95PercentEllipseOrA4PixelCircle) {
  const Eigen::Matrix2d cov = Eigen::Vector2d(9, 4).asDiagonal();
  const SnapRegion guided = SnapSearchRegion(Guided({10, 10}, cov));
  EXPECT_EQ(guided.cov_px2, cov);
  EXPECT_NEAR(guided.chi2, 5.991464547107979, 1e-12);
  const SnapRegion unguided = SnapSearchRegion({true, {10, 10}, Eigen::Matrix2d::Zero()});
  const math::Ellipse2d circle = math::ConfidenceEllipse(unguided.cov_px2, unguided.chi2);
  EXPECT_NEAR(circle.semi_major, 4, 1e-12);
  EXPECT_NEAR(circle.semi_minor, 4, 1e-12);
  EXPECT_EQ(ProvenanceAfterSnap(camera::LabelProvenance::kAcceptedPrediction, true), camera::LabelProvenance::kSnapped);
  EXPECT_EQ(ProvenanceAfterSnap(camera::LabelProvenance::kManual, false), camera::LabelProvenance::kManual);
}

TEST(LabelPolicy, OnlyAShownPredictionOfAnEmptySlotIsAcceptable) {
  const Prediction shown = Guided({1, 2}, Eigen::Matrix2d::Identity());
  EXPECT_TRUE(Acceptable(shown, std::nullopt));
  EXPECT_FALSE(Acceptable(shown, camera::LabelProvenance::kUntrackable));
  EXPECT_FALSE(Acceptable(shown, camera::LabelProvenance::kManual));
  EXPECT_FALSE(Acceptable(Prediction{}, std::nullopt));
}

}  // namespace
}  // namespace chiro::labelling
