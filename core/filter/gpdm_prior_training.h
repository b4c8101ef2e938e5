// A GPDM prior trained on poses the filter estimated: a first pass of a run, or the
// frames labelled so far (docs/filters.md, "Motion priors").
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/filter/gpdm_prior.h"
#include "core/gpdm/trainer.h"
#include "core/kinematics/skeleton.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::filter {

// The rotational DOFs of `poses` (frames x the skeleton's DOFs; segments: 0-based first rows of each unbroken
// stretch) as the GPDM's data, columns named "<dof name>_rad" as a run's angles are.
util::Expected<gpdm::Model> TrainRotationGpdm(const kinematics::Skeleton& skeleton, const Eigen::MatrixXd& poses,
                                              const std::vector<int>& segments, const gpdm::TrainOptions& options,
                                              gpdm::TrainSummary& summary, const util::ProgressCallback& progress = {},
                                              const util::CancelToken* cancel = nullptr);

// Fewer poses than this (two wingbeats at 8 Hz and 120 fps) are refused by default: a GPDM of less than one cycle
// per dynamics pair learns no cycle. A caller that knows the frame rate passes its own minimum.
constexpr int kMinGpdmPriorFrames = 30;

struct LearnedGpdmPrior {
  std::shared_ptr<const GpdmPrior> prior;
  std::string source;  // how it was trained: frames, termination, seconds
};

// TrainRotationGpdm, then the prior. Refused with a message: fewer than min_frames poses, a cancelled or failed
// training, a model that cannot predict (GpdmPrior::Create).
util::Expected<LearnedGpdmPrior> LearnGpdmPrior(const kinematics::Skeleton& skeleton, const Eigen::MatrixXd& poses,
                                                const std::vector<int>& segments, const gpdm::TrainOptions& options,
                                                const util::ProgressCallback& progress = {},
                                                const util::CancelToken* cancel = nullptr,
                                                int min_frames = kMinGpdmPriorFrames);

}  // namespace chiro::filter
