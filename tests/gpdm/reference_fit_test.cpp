// Against a fit by the reference code itself (Wang, Fleet and Hertzmann's
// GPDM, the copy in TangKai-HIT/GP_Human_Motion): example.m's single-walker
// model (CMU 07_01, frames 1:2:260, D = 50, q = 3, BALANCE = 1, 100 rounds of
// 10 SCG iterations), run in GNU Octave 7.3, its arrays written as a model
// file (tests/data/gpdm/walking_reference_fit.json; docs/gpdm.md says how).
// That code reported -log posterior -3539.255973 for it.
#include <gtest/gtest.h>

#include "core/gpdm/model_file.h"
#include "core/gpdm/objective.h"
#include "core/gpdm/trainer.h"
#include "tests/support/test_data.h"

namespace chiro::gpdm {
namespace {

constexpr double kReferenceObjective = -3539.255973;

TEST(GpdmReferenceFit, ItsModelEvaluatesToTheReferenceCodesObjective) {
  const auto model = ReadModelFile(test::TestDataPath("gpdm/walking_reference_fit.json"));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ(model->N(), 130);
  EXPECT_EQ(model->D(), 50);
  const Objective objective = EvaluateObjective(*model, false);
  ASSERT_TRUE(objective.ok);
  EXPECT_NEAR(objective.terms.total(), kReferenceObjective, 1e-5);
}

TEST(GpdmReferenceFit, OurFitOfTheSameDataGoesLowerInTheSameIterationBudget) {
  const auto walking = test::ReferenceWalkingData();
  ASSERT_TRUE(walking) << walking.error().message;
  TrainOptions options;
  options.balance = 1;            // as example.m
  options.max_iterations = 1000;  // the reference code's 100 x 10 SCG iterations
  TrainSummary summary;
  const auto model = Train(walking->values, {0}, options, summary);
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_LT(summary.final.total(), kReferenceObjective);
}

}  // namespace
}  // namespace chiro::gpdm
