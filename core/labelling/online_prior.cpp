#include "core/labelling/online_prior.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "core/filter/gpdm_prior_training.h"
#include "core/filter/periodic_prior.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::labelling {

util::Status OnlinePriorOptions::Check() const {
  if (auto fields = util::CheckFields({
          {"model", model == filter::RotationModel::kPeriodic || model == filter::RotationModel::kGpdm,
           "must be periodic or gpdm", static_cast<int>(model)},
          {"fps", fps > 0 && std::isfinite(fps), "must be finite and positive", fps},
          {"first_fit_frames", first_fit_frames >= 2, "must be at least 2", first_fit_frames},
          {"refit_every_frames", refit_every_frames >= 1, "must be at least 1", refit_every_frames},
          {"max_fit_frames", max_fit_frames >= first_fit_frames, "must be at least first_fit_frames", max_fit_frames},
      });
      !fields)
    return fields;
  return util::CheckMember("training", training.Check());
}

FilteredPoses LatestPoses(const FilteredPoses& poses, int frames) {
  const auto all = static_cast<int>(poses.frames.size());
  if (all <= frames) return poses;
  const int first = all - frames;
  FilteredPoses out;
  out.frames.assign(poses.frames.begin() + first, poses.frames.end());
  out.poses = poses.poses.bottomRows(frames);
  out.segments.push_back(0);
  for (int s : poses.segments)
    if (s > first) out.segments.push_back(s - first);
  return out;
}

namespace {

util::Expected<std::shared_ptr<const filter::RotationPrior>> Fit(
    const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options, const filter::ProcessNoiseOptions& process,
    const FilteredPoses& poses, const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  if (options.model == filter::RotationModel::kGpdm) {
    auto learned = filter::LearnGpdmPrior(skeleton, poses.poses, poses.segments, options.training, progress, cancel);
    if (!learned) return learned.error();
    return std::shared_ptr<const filter::RotationPrior>(learned->prior);
  }
  filter::PeriodicPriorOptions periodic;
  periodic.floor_sigma = filter::ProcessSigma(skeleton, process);
  auto prior = filter::FitPeriodicPrior(skeleton, poses.frames, options.fps, poses.poses, periodic);
  if (!prior) return prior.error();
  return std::shared_ptr<const filter::RotationPrior>(*prior);
}

}  // namespace

FittedOnlinePrior FitOnlinePrior(const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options,
                                 const filter::ProcessNoiseOptions& process, const FilteredPoses& all_poses,
                                 const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  auto prior = Fit(skeleton, options, process, LatestPoses(all_poses, options.max_fit_frames), progress, cancel);
  FittedOnlinePrior out;
  out.fit.labelled_frames = static_cast<int>(all_poses.frames.size());
  out.fit.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!prior) {
    out.fit.first_frame = -1;
    out.fit.description = prior.error().message;
    return out;
  }
  out.prior = std::move(*prior);
  out.fit.first_frame = all_poses.frames.back() + 1;
  out.fit.description = out.prior->Describe();
  return out;
}

OnlinePrior::OnlinePrior(OnlinePriorOptions options) : options_(std::move(options)) { CHIRO_CHECK_OPTIONS(options_); }

bool OnlinePrior::Due(int labelled_frames) const {
  if (fits_.empty()) return labelled_frames >= options_.first_fit_frames;
  return labelled_frames >= fits_.back().labelled_frames + options_.refit_every_frames;
}

void OnlinePrior::Record(OnlinePriorFit fit) { fits_.push_back(std::move(fit)); }

const OnlinePriorFit* OnlinePrior::last_installed() const {
  for (auto fit = fits_.rbegin(); fit != fits_.rend(); ++fit)
    if (fit->first_frame >= 0) return &*fit;
  return nullptr;
}

std::string OnlinePrior::Status() const {
  if (const OnlinePriorFit* installed = last_installed()) return installed->description;
  return fits_.empty() ? "" : "refused: " + fits_.back().description;
}

bool OnlinePrior::RefitIfDue(LabellingSession& session, const kinematics::Skeleton& skeleton) {
  const FilteredPoses poses = session.PosesSoFar();
  if (!Due(static_cast<int>(poses.frames.size()))) return false;
  FittedOnlinePrior fitted = FitOnlinePrior(skeleton, options_, session.estimator_options().process, poses);
  Record(fitted.fit);
  if (!fitted.prior) return false;
  session.SetRotationPrior(std::move(fitted.prior));
  return true;
}

}  // namespace chiro::labelling
