#include "core/tracking/prior_tracking.h"

#include <fmt/core.h>

#include <utility>

#include "core/filter/gpdm_prior.h"
#include "core/filter/gpdm_prior_training.h"
#include "core/filter/periodic_prior.h"
#include "core/gpdm/model_file.h"

namespace chiro::tracking {
namespace {

// progress over [from, to) of the whole.
util::ProgressCallback Part(const util::ProgressCallback& progress, double from, double to, const std::string& stage) {
  if (!progress) return {};
  return [=](double fraction, const std::string& message) {
    progress(from + (to - from) * fraction, stage + ": " + message);
  };
}

// The first pass's estimates of the frames with labels, as poses; a frame without labels (its estimate only the
// prediction) ends a segment, so no dynamics pair bridges it and no repeated pose makes the kernels singular.
struct Poses {
  Eigen::MatrixXd rows;
  std::vector<int> segments;
};
Poses LabelledPoses(const filter::TrackResult& run, int dofs) {
  Poses out;
  std::vector<Eigen::Index> frames;
  for (size_t f = 0; f < run.frames.size(); ++f) {
    if (run.frames[f].rows == 0) continue;
    if (frames.empty() || frames.back() + 1 != static_cast<Eigen::Index>(f))
      out.segments.push_back(static_cast<int>(frames.size()));
    frames.push_back(static_cast<Eigen::Index>(f));
  }
  out.rows.resize(static_cast<Eigen::Index>(frames.size()), dofs);
  for (size_t i = 0; i < frames.size(); ++i)
    out.rows.row(static_cast<Eigen::Index>(i)) = run.frames[static_cast<size_t>(frames[i])].mean;
  return out;
}

struct LearnedModel {
  std::shared_ptr<const filter::GpdmPrior> prior;
  std::string source;
};

util::Expected<LearnedModel> LearnFromFirstPass(const kinematics::Skeleton& s,
                                                const std::vector<camera::Camera>& cameras,
                                                const camera::PointTracks2d& tracks, filter::EstimatorOptions options,
                                                const PriorTrackingOptions& prior,
                                                const util::ProgressCallback& progress, const util::CancelToken* cancel,
                                                const StartFitPolicy& policy) {
  options.process.rotation_model = filter::RotationModel::kRandomWalk;
  auto first = TrackLabels(s, cameras, tracks, options, Part(progress, 0, 0.4, "first pass"), cancel, policy);
  if (!first) return first.error();
  if (first->run.cancelled) return util::Error{"cancelled during the first pass"};
  const Poses poses = LabelledPoses(first->run, s.num_dof());
  auto learned = filter::LearnGpdmPrior(s, poses.rows, poses.segments, prior.training,
                                        Part(progress, 0.4, 0.6, "training the GPDM"), cancel);
  if (!learned) return util::Error{"on the first pass: " + learned.error().message};
  return LearnedModel{learned->prior, "learned from a first pass (random walk) over " + learned->source};
}

util::Expected<TrackOutcome> TrackPeriodic(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                                           const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options,
                                           const PriorTrackingOptions& prior, const util::ProgressCallback& progress,
                                           const util::CancelToken* cancel, const StartFitPolicy& policy) {
  filter::PeriodicPriorOptions periodic;
  periodic.floor_sigma = filter::ProcessSigma(s, options.process);
  const filter::PriorRefit refit = filter::PeriodicRefit(s, prior.fps, periodic);
  auto outcome = TrackLabels(s, cameras, tracks, options, progress, cancel, policy, refit);
  if (!outcome) return outcome;
  const filter::TrackResult& run = outcome->run;
  outcome->summary.rotation_prior =
      run.priors.empty() ? "periodic: never fitted (" + run.refit_refusal + ")"
                         : fmt::format("{} (refitted online {} times, first used on frame {})",
                                       run.priors.back().description, run.priors.size(), run.priors.front().frame);
  return outcome;
}

}  // namespace

util::Expected<TrackOutcome> TrackWithRotationPrior(
    const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras, const camera::PointTracks2d& tracks,
    const EstimatorSettings& settings, const PriorTrackingOptions& prior, const util::ProgressCallback& progress,
    const util::CancelToken* cancel, const StartFitPolicy& policy) {
  auto options = ToEstimatorOptions(settings);
  if (!options) return options.error();
  if (settings.rotation == filter::RotationModel::kPeriodic)
    return TrackPeriodic(s, cameras, tracks, *options, prior, progress, cancel, policy);
  if (settings.rotation != filter::RotationModel::kGpdm)
    return TrackLabels(s, cameras, tracks, *options, progress, cancel, policy);

  LearnedModel learned;
  if (prior.gpdm_model || settings.gpdm_model) {
    std::string source = "given";
    gpdm::Model model;
    if (prior.gpdm_model) {
      model = *prior.gpdm_model;
    } else {
      auto read = gpdm::ReadModelFile(*settings.gpdm_model);
      if (!read) return read.error();
      model = std::move(*read);
      source = "from " + *settings.gpdm_model;
    }
    auto gpdm_prior = filter::GpdmPrior::Create(s, std::move(model));
    if (!gpdm_prior) return gpdm_prior.error();
    learned = {*gpdm_prior, source};
  } else {
    auto first = LearnFromFirstPass(s, cameras, tracks, *options, prior, progress, cancel, policy);
    if (!first) return first.error();
    learned = std::move(*first);
  }
  options->rotation_prior = learned.prior;
  const bool learned_here = !prior.gpdm_model && !settings.gpdm_model;
  auto outcome = TrackLabels(s, cameras, tracks, *options,
                             learned_here ? Part(progress, 0.6, 1, "with the prior") : progress, cancel, policy);
  if (outcome) outcome->summary.rotation_prior = learned.prior->Describe() + " (" + learned.source + ")";
  return outcome;
}

}  // namespace chiro::tracking
