#include "core/tracking/estimator_settings.h"

#include <array>

#include "core/util/check.h"
#include "core/util/field_check.h"
#include "core/util/text.h"

namespace chiro::tracking {
namespace {

template <typename E>
struct Named {
  E value;
  const char* name;
};

constexpr std::array<Named<filter::NoisePreset>, 2> kPresets{
    {{filter::NoisePreset::kAuthorsCode, "code"}, {filter::NoisePreset::kPaper, "paper"}}};
constexpr std::array<Named<filter::SigmaWeights>, 2> kSigmaPoints{
    {{filter::SigmaWeights::kAuthors, "authors"}, {filter::SigmaWeights::kMerwe, "merwe"}}};
constexpr std::array<Named<filter::MatrixSquareRoot>, 2> kSquareRoots{
    {{filter::MatrixSquareRoot::kSymmetric, "symmetric"}, {filter::MatrixSquareRoot::kCholesky, "cholesky"}}};
constexpr std::array<Named<filter::TranslationModel>, 2> kTranslationModels{
    {{filter::TranslationModel::kRandomWalk, "random-walk"},
     {filter::TranslationModel::kDampedVelocity, "damped-velocity"}}};
constexpr std::array<Named<filter::RotationModel>, 4> kRotationModels{
    {{filter::RotationModel::kRandomWalk, "random-walk"},
     {filter::RotationModel::kConstantVelocity, "constant-velocity"},
     {filter::RotationModel::kPeriodic, "periodic"},
     {filter::RotationModel::kGpdm, "gpdm"}}};

template <typename E, size_t N>
util::Expected<E> ParseNamed(const std::array<Named<E>, N>& table, const std::string& name, const std::string& what) {
  std::string accepted;
  for (size_t i = 0; i < N; ++i) {
    if (name == table[i].name) return table[i].value;
    accepted += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + table[i].name;
  }
  return util::Error{"unknown " + what + " '" + name + "': expected " + accepted};
}

template <typename E, size_t N>
std::string NameOf(const std::array<Named<E>, N>& table, E value) {
  for (const Named<E>& named : table)
    if (named.value == value) return named.name;
  CHIRO_CHECK(false, "a setting value without a name");
  return {};
}

nlohmann::json Optional(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

// A stored name under key, parsed; the default when the key is missing (older runs).
template <typename E>
util::Status ReadName(const nlohmann::json& json, const char* key, util::Expected<E> (*parse)(const std::string&),
                      E& out) {
  if (!json.contains(key)) return util::Ok{};
  if (!json[key].is_string()) return util::Error{std::string("stored settings: '") + key + "' is not a name"};
  auto parsed = parse(json[key].get<std::string>());
  if (!parsed) return util::Error{"stored settings: " + parsed.error().message};
  out = *parsed;
  return util::Ok{};
}

// A stored sigma-point parameter: a number, or null, negative or missing for the set's own.
util::Status ReadOptional(const nlohmann::json& json, const char* key, std::optional<double>& out) {
  if (!json.contains(key) || json[key].is_null()) return util::Ok{};
  if (!json[key].is_number()) return util::Error{std::string("stored settings: '") + key + "' is not a number"};
  const double value = json[key].get<double>();
  if (value >= 0) out = value;
  return util::Ok{};
}

// Unchecked: Check() checks the result, so the filter's rules are written once.
filter::EstimatorOptions Convert(const EstimatorSettings& s) {
  filter::EstimatorOptions options;
  options.method = s.method;
  options.pixel_noise_px = s.pixel_noise_px;
  options.process.preset = s.noise_preset;
  options.process.translation_model = s.translation;
  options.process.rotation_model = s.rotation;
  options.process.group_sigma_deg = s.group_noise_deg;
  options.process.translation_sigma_mm = s.translation_noise_mm;
  options.sigma.weights = s.sigma_points;
  if (s.sigma_points == filter::SigmaWeights::kMerwe) options.sigma.alpha = 1;
  options.sigma.alpha = s.sigma_alpha.value_or(options.sigma.alpha);
  options.sigma.beta = s.sigma_beta.value_or(options.sigma.beta);
  options.sigma.lambda = s.sigma_lambda.value_or(options.sigma.lambda);
  options.sigma.kappa = s.sigma_kappa.value_or(options.sigma.kappa);
  options.sigma.square_root = s.square_root;
  return options;
}

}  // namespace

// The filter's own parser (it also takes "standard", as stored runs may say), with the error a user needs.
util::Expected<filter::Method> ParseMethodName(const std::string& name) {
  if (const auto method = filter::ParseMethod(name)) return *method;
  return util::Error{"unknown method '" + name + "': expected std, ci or isc"};
}
util::Expected<filter::NoisePreset> ParseNoisePreset(const std::string& name) {
  return ParseNamed(kPresets, name, "noise preset");
}
util::Expected<filter::SigmaWeights> ParseSigmaPoints(const std::string& name) {
  return ParseNamed(kSigmaPoints, name, "sigma-point set");
}
util::Expected<filter::MatrixSquareRoot> ParseSquareRoot(const std::string& name) {
  return ParseNamed(kSquareRoots, name, "square root");
}
util::Expected<filter::TranslationModel> ParseTranslationModel(const std::string& name) {
  return ParseNamed(kTranslationModels, name, "translation model");
}
util::Expected<filter::RotationModel> ParseRotationModel(const std::string& name) {
  return ParseNamed(kRotationModels, name, "rotation model");
}
std::string Name(filter::NoisePreset value) { return NameOf(kPresets, value); }
std::string Name(filter::SigmaWeights value) { return NameOf(kSigmaPoints, value); }
std::string Name(filter::MatrixSquareRoot value) { return NameOf(kSquareRoots, value); }
std::string Name(filter::TranslationModel value) { return NameOf(kTranslationModels, value); }
std::string Name(filter::RotationModel value) { return NameOf(kRotationModels, value); }

util::Status EstimatorSettings::Check() const {
  if (auto status = Convert(*this).Check(); !status) {
    return util::Error{
        util::RenameField(status.error().message, {{"pixel_noise_px", "the pixel noise"},
                                                   {"process.group_sigma_deg", "the process noise per group"},
                                                   {"process.translation_sigma_mm", "the translation's process noise"},
                                                   {"sigma.alpha", "sigma-point alpha"},
                                                   {"sigma.beta", "sigma-point beta"},
                                                   {"sigma.lambda", "sigma-point lambda"},
                                                   {"sigma.kappa", "sigma-point kappa"}})};
  }
  if (gpdm_model && rotation != filter::RotationModel::kGpdm)
    return util::Error{"a GPDM model is used only with the rotation model gpdm"};
  return util::Ok{};
}

util::Expected<filter::EstimatorOptions> ToEstimatorOptions(const EstimatorSettings& s) {
  if (auto status = s.Check(); !status) return status.error();
  return Convert(s);
}

util::Status ParseProcessNoise(const std::string& text, EstimatorSettings& settings) {
  filter::ProcessNoiseOptions parsed;
  if (auto status = filter::ParseProcessNoiseOverrides(text, parsed); !status) return status;
  settings.group_noise_deg = parsed.group_sigma_deg;
  settings.translation_noise_mm = parsed.translation_sigma_mm;
  return util::Ok{};
}

std::string FormatProcessNoise(const EstimatorSettings& s) {
  std::string text;
  for (const auto& [group, noise] : s.group_noise_deg)
    text += (text.empty() ? "" : ",") + std::to_string(group) + "=" + util::FormatDouble(noise);
  if (s.translation_noise_mm)
    text += (text.empty() ? "" : ",") + std::string("translation=") + util::FormatDouble(*s.translation_noise_mm);
  return text;
}

nlohmann::json ToJson(const EstimatorSettings& s) {
  return {{"method", filter::MethodName(s.method)},
          {"pixel_noise_px", s.pixel_noise_px},
          {"process_noise", FormatProcessNoise(s)},
          {"noise_preset", Name(s.noise_preset)},
          {"sigma_points", Name(s.sigma_points)},
          {"square_root", Name(s.square_root)},
          {"translation", Name(s.translation)},
          {"rotation", Name(s.rotation)},
          {"sigma_alpha", Optional(s.sigma_alpha)},
          {"sigma_beta", Optional(s.sigma_beta)},
          {"sigma_lambda", Optional(s.sigma_lambda)},
          {"sigma_kappa", Optional(s.sigma_kappa)},
          {"gpdm_model", s.gpdm_model ? nlohmann::json(*s.gpdm_model) : nlohmann::json()}};
}

util::Expected<EstimatorSettings> SettingsFromJson(const nlohmann::json& json) {
  if (!json.is_object()) return util::Error{"stored settings: expected a JSON object"};
  EstimatorSettings s;
  for (const util::Status& status :
       {ReadName(json, "method", ParseMethodName, s.method),
        ReadName(json, "noise_preset", ParseNoisePreset, s.noise_preset),
        ReadName(json, "sigma_points", ParseSigmaPoints, s.sigma_points),
        ReadName(json, "square_root", ParseSquareRoot, s.square_root),
        ReadName(json, "translation", ParseTranslationModel, s.translation),
        ReadName(json, "rotation", ParseRotationModel, s.rotation), ReadOptional(json, "sigma_alpha", s.sigma_alpha),
        ReadOptional(json, "sigma_beta", s.sigma_beta), ReadOptional(json, "sigma_lambda", s.sigma_lambda),
        ReadOptional(json, "sigma_kappa", s.sigma_kappa)}) {
    if (!status) return status.error();
  }
  if (json.contains("pixel_noise_px")) {
    if (!json["pixel_noise_px"].is_number()) return util::Error{"stored settings: 'pixel_noise_px' is not a number"};
    s.pixel_noise_px = json["pixel_noise_px"].get<double>();
  }
  if (json.contains("process_noise")) {
    if (!json["process_noise"].is_string()) return util::Error{"stored settings: 'process_noise' is not text"};
    if (auto status = ParseProcessNoise(json["process_noise"].get<std::string>(), s); !status) {
      return util::Error{"stored settings: " + status.error().message};
    }
  }
  if (json.contains("gpdm_model") && !json["gpdm_model"].is_null()) {
    if (!json["gpdm_model"].is_string()) return util::Error{"stored settings: 'gpdm_model' is not text"};
    s.gpdm_model = json["gpdm_model"].get<std::string>();
  }
  if (auto status = s.Check(); !status) return util::Error{"stored settings: " + status.error().message};
  return s;
}

}  // namespace chiro::tracking
