#include "core/labelling/online_prior.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/filter/gpdm_prior_training.h"
#include "core/filter/periodic_prior.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::labelling {

int OnlinePriorOptions::MinGpdmFrames() const { return static_cast<int>(std::ceil(first_fit_seconds * fps - 1e-9)); }

int OnlinePriorOptions::FirstFitFrames() const {
  return first_fit_frames.value_or(MinGpdmFrames() + validation_frames);
}

util::Status OnlinePriorOptions::Check() const {
  const bool timed = fps > 0 && std::isfinite(fps) && first_fit_seconds > 0 && std::isfinite(first_fit_seconds);
  if (auto fields = util::CheckFields({
          {"model", model == filter::RotationModel::kPeriodic || model == filter::RotationModel::kGpdm,
           "must be periodic or gpdm", static_cast<int>(model)},
          {"fps", fps > 0 && std::isfinite(fps), "must be finite and positive", fps},
          {"first_fit_seconds", first_fit_seconds > 0 && std::isfinite(first_fit_seconds),
           "must be finite and positive", first_fit_seconds},
          {"first_fit_frames", !timed || FirstFitFrames() >= 2, "must be at least 2", timed ? FirstFitFrames() : 0},
          {"refit_every_frames", refit_every_frames >= 1, "must be at least 1", refit_every_frames},
          {"max_fit_frames", !timed || max_fit_frames >= FirstFitFrames(), "must be at least first_fit_frames",
           max_fit_frames},
          {"validation_frames", validation_frames >= 0, "must be at least 0", validation_frames},
          {"max_validation_error_ratio", max_validation_error_ratio > 0 && std::isfinite(max_validation_error_ratio),
           "must be finite and positive", max_validation_error_ratio},
          {"max_given_error_ratio", max_given_error_ratio > 0 && std::isfinite(max_given_error_ratio),
           "must be finite and positive", max_given_error_ratio},
          {"max_given_normalised_error", max_given_normalised_error > 0 && std::isfinite(max_given_normalised_error),
           "must be finite and positive", max_given_normalised_error},
      });
      !fields)
    return fields;
  return util::CheckMember("training", training.Check());
}

OneFrameAheadErrors PredictionErrors(const filter::RotationPrior& prior, const FilteredPoses& poses, int first) {
  OneFrameAheadErrors errors;
  if (poses.frames.empty()) return errors;
  const std::vector<int>& dofs = prior.dofs();
  double prior_sum = 0, velocity_sum = 0, normalised_sum = 0;
  Eigen::VectorXd state = prior.InitialState(poses.frames[0], poses.poses.row(0).transpose());
  for (size_t i = 0; i + 1 < poses.frames.size(); ++i) {
    const Eigen::VectorXd q = poses.poses.row(static_cast<Eigen::Index>(i)).transpose();
    filter::PriorPrediction predicted = prior.Predict(poses.frames[i], q, state);
    state = std::move(predicted.state);
    const bool consecutive =
        i >= 1 && poses.frames[i + 1] == poses.frames[i] + 1 && poses.frames[i] == poses.frames[i - 1] + 1;
    if (static_cast<int>(i) + 1 < first || !consecutive) continue;
    const Eigen::VectorXd before = poses.poses.row(static_cast<Eigen::Index>(i) - 1).transpose();
    const Eigen::VectorXd next = poses.poses.row(static_cast<Eigen::Index>(i) + 1).transpose();
    for (size_t j = 0; j < dofs.size(); ++j) {
      const int d = dofs[j];
      const double squared = std::pow(predicted.rotations(static_cast<Eigen::Index>(j)) - next(d), 2);
      prior_sum += squared;
      normalised_sum += squared / predicted.variance(static_cast<Eigen::Index>(j));
      velocity_sum += std::pow(2 * q(d) - before(d) - next(d), 2);
    }
    ++errors.predictions;
  }
  if (errors.predictions == 0 || dofs.empty()) return errors;
  const double n = static_cast<double>(errors.predictions) * static_cast<double>(dofs.size());
  errors.prior_rms = std::sqrt(prior_sum / n);
  errors.constant_velocity_rms = std::sqrt(velocity_sum / n);
  errors.prior_normalised = normalised_sum / n;
  return errors;
}

namespace {

// Rows [first, end) of the poses, a segment starting at the first.
FilteredPoses PoseRows(const FilteredPoses& poses, int first, int end) {
  FilteredPoses out;
  out.frames.assign(poses.frames.begin() + first, poses.frames.begin() + end);
  out.poses = poses.poses.middleRows(first, end - first);
  out.segments.push_back(0);
  for (int s : poses.segments)
    if (s > first && s < end) out.segments.push_back(s - first);
  return out;
}

}  // namespace

FilteredPoses LatestPoses(const FilteredPoses& poses, int frames) {
  const auto all = static_cast<int>(poses.frames.size());
  return all <= frames ? poses : PoseRows(poses, all - frames, all);
}

namespace {

util::Expected<std::shared_ptr<const filter::RotationPrior>> Fit(
    const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options, const filter::ProcessNoiseOptions& process,
    const FilteredPoses& poses, const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  if (options.model == filter::RotationModel::kGpdm) {
    auto learned = filter::LearnGpdmPrior(skeleton, poses.poses, poses.segments, options.training, progress, cancel,
                                          options.MinGpdmFrames());
    if (!learned) return learned.error();
    return std::shared_ptr<const filter::RotationPrior>(learned->prior);
  }
  filter::PeriodicPriorOptions periodic;
  periodic.floor_sigma = filter::ProcessSigma(skeleton, process);
  auto prior = filter::FitPeriodicPrior(skeleton, poses.frames, options.fps, poses.poses, periodic);
  if (!prior) return prior.error();
  return std::shared_ptr<const filter::RotationPrior>(*prior);
}

// "0.115 against 0.046 rad RMS, a frame ahead; at most 2 times is taken": why a prior predicts too badly.
std::string AgainstConstantVelocity(const OneFrameAheadErrors& errors, double max_ratio) {
  char text[128];
  std::snprintf(text, sizeof text, "%.3f against %.3f rad RMS, a frame ahead; at most %g times is taken",
                errors.prior_rms, errors.constant_velocity_rms, max_ratio);
  return text;
}

// Fitted without the latest validation_frames, the prior must predict them with at most max_validation_error_ratio
// times the RMS error of constant velocity.
util::Status Validate(const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options,
                      const filter::ProcessNoiseOptions& process, const FilteredPoses& poses,
                      const util::CancelToken* cancel) {
  const int rows = static_cast<int>(poses.frames.size());
  if (options.validation_frames == 0) return util::Ok{};
  const std::string validating = "validated on the latest " + std::to_string(options.validation_frames) + " of " +
                                 std::to_string(rows) + " frames: ";
  if (rows - options.validation_frames < 2) return util::Error{validating + "too few frames left to fit"};
  auto trial = Fit(skeleton, options, process, PoseRows(poses, 0, rows - options.validation_frames), {}, cancel);
  if (!trial) return util::Error{validating + trial.error().message};
  const OneFrameAheadErrors errors = PredictionErrors(**trial, poses, rows - options.validation_frames);
  if (errors.predictions == 0 || errors.prior_rms <= options.max_validation_error_ratio * errors.constant_velocity_rms)
    return util::Ok{};
  return util::Error{validating + (*trial)->Describe() + ", fitted without them, predicts them worse than constant " +
                     "velocity (" + AgainstConstantVelocity(errors, options.max_validation_error_ratio) + ")"};
}

}  // namespace

FittedOnlinePrior FitOnlinePrior(const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options,
                                 const filter::ProcessNoiseOptions& process, const FilteredPoses& all_poses,
                                 const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  const FilteredPoses poses = LatestPoses(all_poses, options.max_fit_frames);
  const util::Status valid = Validate(skeleton, options, process, poses, cancel);
  auto prior = valid ? Fit(skeleton, options, process, poses, progress, cancel)
                     : util::Expected<std::shared_ptr<const filter::RotationPrior>>(valid.error());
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

util::Status CheckGivenPrior(const filter::RotationPrior& prior, const OnlinePriorOptions& options,
                             const FilteredPoses& all_poses) {
  const FilteredPoses poses = LatestPoses(all_poses, options.max_fit_frames);
  const int rows = static_cast<int>(poses.frames.size());
  if (options.validation_frames == 0 || rows < options.validation_frames + 2) return util::Ok{};
  const OneFrameAheadErrors errors = PredictionErrors(prior, poses, rows - options.validation_frames);
  if (errors.predictions == 0) return util::Ok{};
  // Written so that a NaN (a claimed variance of 0) fails.
  const bool worse = !(errors.prior_rms <= options.max_given_error_ratio * errors.constant_velocity_rms);
  const bool overconfident = !(errors.prior_normalised <= options.max_given_normalised_error);
  if (!worse && !overconfident) return util::Ok{};
  const std::string latest = " the latest " + std::to_string(options.validation_frames) + " of " +
                             std::to_string(all_poses.frames.size()) + " labelled frames";
  if (worse)
    return util::Error{"it predicts" + latest + " worse than constant velocity (" +
                       AgainstConstantVelocity(errors, options.max_given_error_ratio) + ")"};
  char text[128];
  std::snprintf(text, sizeof text, "%.1f times the variance it claims (at most %g is taken)", errors.prior_normalised,
                options.max_given_normalised_error);
  return util::Error{"its errors on" + latest + " are " + text};
}

OnlinePrior::OnlinePrior(OnlinePriorOptions options, std::shared_ptr<const filter::RotationPrior> given)
    : options_(std::move(options)), given_(std::move(given)) {
  CHIRO_CHECK_OPTIONS(options_);
}

bool OnlinePrior::KeepGiven(const FilteredPoses& poses) {
  const auto labelled = static_cast<int>(poses.frames.size());
  const bool due = labelled >= options_.validation_frames + 2 &&
                   (given_checked_at_ < 0 || labelled >= given_checked_at_ + options_.refit_every_frames);
  if (!given_ || !due) return true;
  given_checked_at_ = labelled;
  const util::Status check = CheckGivenPrior(*given_, options_, poses);
  if (check) return true;
  given_dropped_ = OnlinePriorFit{.labelled_frames = labelled, .first_frame = -1, .description = check.error().message};
  given_.reset();
  return false;
}

bool OnlinePrior::Due(int labelled_frames) const {
  if (fits_.empty()) return labelled_frames >= options_.FirstFitFrames();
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
  if (given_) {
    if (KeepGiven(poses)) return false;
    session.SetRotationPrior(nullptr);
  }
  if (!Due(static_cast<int>(poses.frames.size()))) return false;
  FittedOnlinePrior fitted = FitOnlinePrior(skeleton, options_, session.estimator_options().process, poses);
  Record(fitted.fit);
  if (!fitted.prior) return false;
  session.SetRotationPrior(std::move(fitted.prior));
  return true;
}

}  // namespace chiro::labelling
