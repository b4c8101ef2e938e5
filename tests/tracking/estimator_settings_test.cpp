// The estimator settings a person gives become the filter's options: the
// sigma-point parameters override the chosen set's, out-of-range ones are refused.
#include <gtest/gtest.h>

#include "core/tracking/track_labels.h"

namespace chiro::tracking {
namespace {

TEST(EstimatorSettings, SigmaPointParametersOverrideTheSetsAndBadOnesAreRefused) {
  EstimatorSettings s;
  auto options = ToEstimatorOptions(s);
  ASSERT_TRUE(options);
  EXPECT_EQ(options->sigma.alpha, 0.25);
  EXPECT_EQ(options->sigma.lambda, 2);
  s.sigma_alpha = 0.5;
  s.sigma_beta = 0;
  s.sigma_lambda = 3;
  options = ToEstimatorOptions(s);
  ASSERT_TRUE(options);
  EXPECT_EQ(options->sigma.alpha, 0.5);
  EXPECT_EQ(options->sigma.beta, 0);
  EXPECT_EQ(options->sigma.lambda, 3);
  EXPECT_EQ(ToJson(s)["sigma_lambda"], 3) << "stored with the run";

  EstimatorSettings merwe;
  merwe.sigma_points = "merwe";
  merwe.sigma_kappa = 1;
  options = ToEstimatorOptions(merwe);
  ASSERT_TRUE(options);
  EXPECT_EQ(options->sigma.weights, filter::SigmaWeights::kMerwe);
  EXPECT_EQ(options->sigma.alpha, 1) << "van der Merwe's own alpha";
  EXPECT_EQ(options->sigma.kappa, 1);

  s.sigma_alpha = 1.5;
  const auto refused = ToEstimatorOptions(s);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("alpha must be in (0, 1]"), std::string::npos);
}

}  // namespace
}  // namespace chiro::tracking
