// The estimator settings a person gives become the filter's options: the
// sigma-point parameters override the chosen set's, out-of-range ones are
// refused, unknown names are refused with the accepted ones, and the settings
// and a run's summary survive JSON (as older versions stored them, too).
#include <gtest/gtest.h>

#include "core/synth/camera_rig.h"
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
  merwe.sigma_points = filter::SigmaWeights::kMerwe;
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

TEST(EstimatorSettings, CheckRefusesEachOutOfRangeValue) {
  EXPECT_TRUE(EstimatorSettings{}.Check());
  auto refused = [](void (*spoil)(EstimatorSettings&)) {
    EstimatorSettings s;
    spoil(s);
    const util::Status status = s.Check();
    return status ? std::string() : status.error().message;
  };
  // The filter's rules (EstimatorOptions::Check), named as a person knows the settings.
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.pixel_noise_px = 0; }),
            "the pixel noise must be finite and positive (is 0)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.group_noise_deg[0] = 5; }),
            "the process noise per group must name groups counted from 1 (is 0)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.group_noise_deg[2] = -1; }),
            "the process noise per group must be finite and positive in group 2 (is -1)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.translation_noise_mm = 0; }),
            "the translation's process noise must be finite and positive when set (is 0)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.sigma_alpha = 0; }), "sigma-point alpha must be in (0, 1] (is 0)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.sigma_beta = -1; }),
            "sigma-point beta must be finite and not negative (is -1)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.sigma_lambda = -1; }),
            "sigma-point lambda must be finite and not negative (is -1)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.sigma_kappa = -2; }),
            "sigma-point kappa must be finite and not negative (is -2)");
  EXPECT_EQ(refused([](EstimatorSettings& s) { s.gpdm_model = "walk.json"; }),
            "a GPDM model is used only with the rotation model gpdm");
}

TEST(EstimatorSettings, UnknownNamesAreRefusedWithTheAcceptedOnes) {
  const auto translation = ParseTranslationModel("damped");
  ASSERT_FALSE(translation) << "a typo is not a random walk";
  EXPECT_EQ(translation.error().message, "unknown translation model 'damped': expected random-walk or damped-velocity");
  EXPECT_EQ(ParseRotationModel("constant").error().message,
            "unknown rotation model 'constant': expected random-walk, constant-velocity, periodic or gpdm");
  EXPECT_EQ(ParseMethodName("ukf").error().message, "unknown method 'ukf': expected std, ci or isc");
  EXPECT_FALSE(ParseNoisePreset("Paper"));
  EXPECT_FALSE(ParseSigmaPoints("julier"));
  EXPECT_FALSE(ParseSquareRoot("svd"));
  EXPECT_EQ(*ParseTranslationModel("damped-velocity"), filter::TranslationModel::kDampedVelocity);
  EXPECT_EQ(*ParseSquareRoot("cholesky"), filter::MatrixSquareRoot::kCholesky);
}

TEST(EstimatorSettings, RoundTripThroughJson) {
  EstimatorSettings s;
  s.method = filter::Method::kCi;
  s.pixel_noise_px = 1.5;
  s.noise_preset = filter::NoisePreset::kPaper;
  s.group_noise_deg = {{2, 8}, {5, 4.5}};
  s.translation_noise_mm = 10;
  s.sigma_points = filter::SigmaWeights::kMerwe;
  s.sigma_alpha = 0.5;
  s.sigma_kappa = 1;
  s.square_root = filter::MatrixSquareRoot::kCholesky;
  s.translation = filter::TranslationModel::kDampedVelocity;
  s.rotation = filter::RotationModel::kConstantVelocity;
  const nlohmann::json json = ToJson(s);
  EXPECT_EQ(json["process_noise"], "2=8,5=4.5,translation=10");
  const auto back = SettingsFromJson(nlohmann::json::parse(json.dump()));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(ToJson(*back), json);
  EXPECT_EQ(back->group_noise_deg, s.group_noise_deg);
  EXPECT_EQ(back->sigma_alpha, 0.5);
  EXPECT_FALSE(back->sigma_beta) << "the set's own stays the set's own";
  EXPECT_EQ(back->rotation, filter::RotationModel::kConstantVelocity);

  nlohmann::json typo = json;
  typo["translation"] = "damped";
  const auto refused = SettingsFromJson(typo);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("expected random-walk or damped-velocity"), std::string::npos);
}

TEST(EstimatorSettings, OlderStoredRunsStillLoad) {
  session::SavedRun run;
  run.id = 3;
  run.name = "old";
  // As the string-typed settings wrote them: -1 for the set's own parameters.
  run.settings_json =
      R"({"method":"ci","pixel_noise_px":3.0,"process_noise":"2=8","noise_preset":"code",)"
      R"("sigma_points":"authors","square_root":"symmetric","translation":"random-walk",)"
      R"("rotation":"random-walk","sigma_alpha":0.5,"sigma_beta":-1.0,"sigma_lambda":-1.0,"sigma_kappa":-1.0})";
  run.summary_json =
      R"({"method":"ci","frames":12,"start_pose_frame":0,"median_ms_per_frame":4.5,)"
      R"("reprojection_rmse_px":0.61,"reprojection_rmse_px_per_camera":[{"camera":"cam1","rmse_px":0.5},)"
      R"({"camera":"cam2","rmse_px":null}],"labels":90,"divergence_events":[{"frame":3,"group":2,"reason":"NIS"}]})";
  const auto settings = RunSettings(run);
  ASSERT_TRUE(settings) << settings.error().message;
  EXPECT_EQ(settings->method, filter::Method::kCi);
  EXPECT_EQ(settings->sigma_alpha, 0.5);
  EXPECT_FALSE(settings->sigma_beta);
  EXPECT_EQ(settings->group_noise_deg.at(2), 8);
  const auto summary = RunSummary(run);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(summary->frames, 12);
  EXPECT_EQ(summary->reprojection_rmse_px, 0.61);
  EXPECT_FALSE(summary->start_pose_rmse_px) << "not measured then";
  ASSERT_EQ(summary->per_camera.size(), 2u);
  EXPECT_FALSE(summary->per_camera[1].rmse_px);
  ASSERT_EQ(summary->divergence_events.size(), 1u);
  EXPECT_EQ(summary->divergence_events[0].group, 2);
  EXPECT_EQ(ToJson(*summary)["labels"], 90);

  // The first stored runs had only the method, noise and overrides.
  run.settings_json = R"({"method":"isc","pixel_noise_px":2.0,"process_noise":""})";
  ASSERT_TRUE(RunSettings(run));
  EXPECT_EQ(RunSettings(run)->pixel_noise_px, 2);
  run.summary_json = "not json";
  EXPECT_EQ(RunSummary(run).error().message, "run 3 'old': its figures are not JSON");
}

TEST(RigOptions, CheckRefusesARigThatCannotTriangulate) {
  EXPECT_TRUE(synth::RigOptions{}.Check());
  EXPECT_EQ(synth::RigOptions{.num_cameras = 1}.Check().error().message, "a rig needs at least 2 cameras, not 1");
  EXPECT_FALSE(synth::RigOptions{.distance_m = 0}.Check());
  EXPECT_FALSE((synth::RigOptions{.image_size = {0, 720}}.Check()));
}

}  // namespace
}  // namespace chiro::tracking
