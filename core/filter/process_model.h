// The motion model: a random walk q_k+1 = q_k + w, w ~ N(0, Q), Q diagonal.
//
// Noise presets (standard deviations per frame), from the paper and the
// authors' code (docs/filters.md, "Sources"):
//   kPaper:      15 mm body translation, 12 degrees for every rotational DOF;
//   kAuthorsCode: 5 mm translation, 1 degree body roll and pitch, 10 degrees for
//                the humerus, radius, body yaw and flex, 5 degrees for the
//                metacarpals and phalanges.
// The same values are the initial covariance. Options: the body translation
// predicted by the authors' damped constant velocity x_k = 1.9 x_k-1 - 0.9 x_k-2;
// the joint angles at constant velocity q_k = 2 q_k-1 - q_k-2 (not in the paper;
// it halves the labelling guidance's prediction error, docs/labelling.md).
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

#include "core/kinematics/skeleton.h"
#include "core/util/expected.h"

namespace chiro::filter {

enum class NoisePreset { kPaper, kAuthorsCode };
enum class TranslationModel { kRandomWalk, kDampedVelocity };
// kPeriodic and kGpdm name a RotationPrior (rotation_prior.h) built outside the filter; until the estimator
// has one, they predict as the random walk (on the synthetic flight ISC's wing error is 7.1 deg with it against
// 12.4 deg at constant velocity, docs/filters.md).
enum class RotationModel { kRandomWalk, kConstantVelocity, kPeriodic, kGpdm };

struct ProcessNoiseOptions {
  NoisePreset preset = NoisePreset::kPaper;
  // Overrides: rotational DOFs of a group (degrees), and the translations (mm).
  std::map<int, double> group_sigma_deg;
  std::optional<double> translation_sigma_mm;
  TranslationModel translation_model = TranslationModel::kRandomWalk;
  RotationModel rotation_model = RotationModel::kRandomWalk;

  // The overrides name groups counted from 1 and are finite and positive.
  util::Status Check() const;
};

// Per-DOF standard deviation (metres or radians) for one frame.
Eigen::VectorXd ProcessSigma(const kinematics::Skeleton& skeleton, const ProcessNoiseOptions& options);

// "2=8,3=4,translation=10" -> overrides; errors name the bad item.
util::Status ParseProcessNoiseOverrides(const std::string& text, ProcessNoiseOptions& options);

// The predicted mean: q (random walk), 1.9 q - 0.9 q_previous for the
// translations with kDampedVelocity, 2 q - q_previous for the rotations with
// kConstantVelocity (q_previous: the estimate a frame earlier).
Eigen::VectorXd PredictMean(const kinematics::Skeleton& skeleton, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& q_previous, const ProcessNoiseOptions& options);

}  // namespace chiro::filter
