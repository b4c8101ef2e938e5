#include "core/filter/gpdm_prior_training.h"

#include <fmt/core.h>

#include <string>
#include <utility>

namespace chiro::filter {

util::Expected<gpdm::Model> TrainRotationGpdm(const kinematics::Skeleton& skeleton, const Eigen::MatrixXd& poses,
                                              const std::vector<int>& segments, const gpdm::TrainOptions& options,
                                              gpdm::TrainSummary& summary, const util::ProgressCallback& progress,
                                              const util::CancelToken* cancel) {
  if (poses.cols() != skeleton.num_dof())
    return util::Error{"poses have " + std::to_string(poses.cols()) + " columns, the skeleton " +
                       std::to_string(skeleton.num_dof()) + " DOFs"};
  std::vector<int> dofs;
  std::vector<std::string> names;
  for (int d = 0; d < skeleton.num_dof(); ++d) {
    if (skeleton.dof_row(d).type == kinematics::JointType::kPrismatic) continue;
    dofs.push_back(d);
    names.push_back(skeleton.dof_name(d) + "_rad");
  }
  Eigen::MatrixXd rotations(poses.rows(), static_cast<Eigen::Index>(dofs.size()));
  for (size_t i = 0; i < dofs.size(); ++i) rotations.col(static_cast<Eigen::Index>(i)) = poses.col(dofs[i]);
  auto model = gpdm::Train(rotations, segments, options, summary, progress, cancel);
  if (model) model->columns = std::move(names);
  return model;
}

util::Expected<LearnedGpdmPrior> LearnGpdmPrior(const kinematics::Skeleton& skeleton, const Eigen::MatrixXd& poses,
                                                const std::vector<int>& segments, const gpdm::TrainOptions& options,
                                                const util::ProgressCallback& progress, const util::CancelToken* cancel,
                                                int min_frames) {
  if (poses.rows() < min_frames) {
    return util::Error{
        fmt::format("a GPDM prior needs {} labelled frames to learn from; there are {}", min_frames, poses.rows())};
  }
  gpdm::TrainSummary summary;
  auto model = TrainRotationGpdm(skeleton, poses, segments, options, summary, progress, cancel);
  if (!model) return util::Error{"training the GPDM prior: " + model.error().message};
  if (summary.termination == gpdm::Termination::kCancelled) return util::Error{"cancelled while training the GPDM"};
  if (summary.termination == gpdm::Termination::kNumericalFailure)
    return util::Error{"training the GPDM prior failed: " + summary.message};
  auto prior = GpdmPrior::Create(skeleton, std::move(*model));
  if (!prior) return prior.error();
  return LearnedGpdmPrior{*prior, fmt::format("{} frames, {}, {:.1f} s", poses.rows(),
                                              gpdm::TerminationName(summary.termination), summary.seconds)};
}

}  // namespace chiro::filter
