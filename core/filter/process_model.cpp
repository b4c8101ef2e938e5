#include "core/filter/process_model.h"

#include <cmath>
#include <numbers>

#include "core/util/field_check.h"
#include "core/util/text.h"

namespace chiro::filter {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

bool Contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

double AuthorsCodeSigmaDeg(const kinematics::Skeleton& s, int dof) {
  const std::string& name = s.dof_name(dof);
  if (Contains(name, "body_roll") || Contains(name, "body_pitch")) return 1;
  if (s.dof_group(dof) <= 2) return 10;  // humerus, radius, body yaw and flex
  return 5;                              // metacarpals and phalanges
}

bool FiniteAndPositive(double value) { return std::isfinite(value) && value > 0; }

}  // namespace

util::Status ProcessNoiseOptions::Check() const {
  for (const auto& [group, deg] : group_sigma_deg) {
    const std::string in_group = "must be finite and positive in group " + std::to_string(group);
    if (auto status = util::CheckFields({
            {"group_sigma_deg", group >= 1, "must name groups counted from 1", static_cast<double>(group)},
            {"group_sigma_deg", FiniteAndPositive(deg), in_group.c_str(), deg},
        });
        !status)
      return status;
  }
  return util::CheckFields({{"translation_sigma_mm", !translation_sigma_mm || FiniteAndPositive(*translation_sigma_mm),
                             "must be finite and positive when set", translation_sigma_mm}});
}

Eigen::VectorXd ProcessSigma(const kinematics::Skeleton& s, const ProcessNoiseOptions& o) {
  Eigen::VectorXd sigma(s.num_dof());
  for (int i = 0; i < s.num_dof(); ++i) {
    if (s.dof_row(i).type == kinematics::JointType::kPrismatic) {
      const double mm = o.translation_sigma_mm ? *o.translation_sigma_mm : (o.preset == NoisePreset::kPaper ? 15 : 5);
      sigma(i) = mm * 1e-3;
      continue;
    }
    double deg = o.preset == NoisePreset::kPaper ? 12 : AuthorsCodeSigmaDeg(s, i);
    if (auto it = o.group_sigma_deg.find(s.dof_group(i)); it != o.group_sigma_deg.end()) deg = it->second;
    sigma(i) = deg * kDeg;
  }
  return sigma;
}

util::Status ParseProcessNoiseOverrides(const std::string& text, ProcessNoiseOptions& options) {
  for (const std::string& item : util::SplitFields(text, ',')) {
    if (item.empty()) continue;
    const size_t equals = item.find('=');
    const auto value = equals == std::string::npos ? std::nullopt : util::ParseDouble(item.substr(equals + 1));
    if (!value || !(*value > 0)) {
      return util::Error{"--process-noise '" + item +
                         "': expected GROUP=DEGREES or translation=MM with a positive value"};
    }
    const std::string key = util::Trim(item.substr(0, equals));
    if (key == "translation") {
      options.translation_sigma_mm = *value;
    } else if (const auto group = util::ParseInt(key); group && *group >= 1) {
      options.group_sigma_deg[*group] = *value;
    } else {
      return util::Error{"--process-noise '" + item + "': '" + key + "' is neither a group number nor 'translation'"};
    }
  }
  return util::Ok{};
}

Eigen::VectorXd PredictMean(const kinematics::Skeleton& s, const Eigen::VectorXd& q, const Eigen::VectorXd& q_previous,
                            const ProcessNoiseOptions& options) {
  Eigen::VectorXd predicted = q;
  for (int i = 0; i < s.num_dof(); ++i) {
    const bool translation = s.dof_row(i).type == kinematics::JointType::kPrismatic;
    if (translation && options.translation_model == TranslationModel::kDampedVelocity) {
      predicted(i) = 1.9 * q(i) - 0.9 * q_previous(i);
    } else if (!translation && options.rotation_model == RotationModel::kConstantVelocity) {
      predicted(i) = 2 * q(i) - q_previous(i);
    }
  }
  return predicted;
}

}  // namespace chiro::filter
