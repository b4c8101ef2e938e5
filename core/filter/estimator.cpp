#include "core/filter/estimator.h"

#include <cmath>
#include <numeric>
#include <utility>

#include "core/util/check.h"
#include "core/util/check_op.h"
#include "core/util/field_check.h"

namespace chiro::filter {

std::optional<Method> ParseMethod(const std::string& text) {
  if (text == "std" || text == "standard") return Method::kStandard;
  if (text == "ci") return Method::kCi;
  if (text == "isc") return Method::kIsc;
  return std::nullopt;
}

const char* MethodName(Method method) {
  switch (method) {
    case Method::kStandard: return "std";
    case Method::kCi: return "ci";
    case Method::kIsc: return "isc";
  }
  return "?";
}

util::Status EstimatorOptions::Check() const {
  if (auto status = util::CheckMember("sigma", sigma.Check()); !status) return status;
  if (auto status = util::CheckMember("process", process.Check()); !status) return status;
  return util::CheckFields({
      {"pixel_noise_px", std::isfinite(pixel_noise_px) && pixel_noise_px > 0, "must be finite and positive",
       pixel_noise_px},
      {"divergence_nis_per_row", divergence_nis_per_row > 0, "must be positive (infinity: never report)",
       divergence_nis_per_row},
  });
}

SkeletonEstimator::SkeletonEstimator(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras,
                                     EstimatorOptions options)
    : projector_(skeleton, std::move(cameras)), options_(std::move(options)) {
  CHIRO_CHECK_OPTIONS(options_);
  process_variance_ = ProcessSigma(skeleton, options_.process).array().square();
  limits_ = SkeletonLimits(skeleton);
  BuildStacks();
  for (Stack& stack : stacks_) stack.limits = SelectLimits(limits_, stack.dofs);
}

void SkeletonEstimator::BuildStacks() {
  const size_t markers = skeleton().markers().size();
  auto markers_of = [&](int first_group, int last_group) {
    std::vector<bool> mask(markers, false);
    for (int g = first_group; g <= last_group; ++g)
      for (int m : skeleton().GroupMarkers(g)) mask[static_cast<size_t>(m)] = true;
    return mask;
  };
  const int groups = skeleton().num_groups();
  if (options_.method == Method::kStandard) {
    std::vector<int> all(static_cast<size_t>(skeleton().num_dof()));
    std::iota(all.begin(), all.end(), 0);
    stacks_.push_back({0, all, {skeleton().num_dof()}, markers_of(1, groups), {}});  // limits: set after
    return;
  }
  std::vector<int> inboard;
  for (int g = 1; g <= groups; ++g) {
    const std::vector<int> own = skeleton().GroupDofs(g);
    if (own.empty()) continue;
    if (options_.method == Method::kCi) {
      stacks_.push_back({g, own, {static_cast<int>(own.size())}, markers_of(g, g), {}});
    } else {
      Stack stack{g, inboard, {}, markers_of(1, g), {}};
      if (!inboard.empty()) stack.blocks.push_back(static_cast<int>(inboard.size()));
      stack.blocks.push_back(static_cast<int>(own.size()));
      stack.dofs.insert(stack.dofs.end(), own.begin(), own.end());
      stacks_.push_back(stack);
    }
    inboard.insert(inboard.end(), own.begin(), own.end());
  }
}

void SkeletonEstimator::Initialize(const Eigen::VectorXd& q0) {
  CHIRO_CHECK(q0.size() == skeleton().num_dof() && q0.allFinite(), "initial pose must be finite, one value per DOF");
  mean_ = q0;
  ProjectOntoLimits(mean_);
  previous_mean_ = mean_;
  cov_ = process_variance_.asDiagonal();
  started_ = false;
  frame_ = 0;
  prior_state_.resize(0);
  events_.clear();
}

void SkeletonEstimator::SetRotationPrior(std::shared_ptr<const RotationPrior> prior) {
  options_.rotation_prior = std::move(prior);
  prior_state_.resize(0);
  if (options_.rotation_prior && started_) prior_state_ = options_.rotation_prior->InitialState(frame_, mean_);
}

void SkeletonEstimator::Restore(const State& state) {
  CHIRO_CHECK_LE(state.events, events_.size(), "restore only a state saved from this estimator");
  mean_ = state.mean;
  previous_mean_ = state.previous_mean;
  cov_ = state.cov;
  started_ = state.started;
  events_.resize(state.events);
  frame_ = state.frame;
  prior_state_ = state.prior_state;
  options_.rotation_prior = state.prior;
}

SkeletonEstimator::Prediction SkeletonEstimator::Predict() const {
  Prediction out;
  FrameEstimate& next = out.estimate;
  next.mean = PredictMean(skeleton(), mean_, previous_mean_, options_.process);
  const RotationPrior* prior = options_.rotation_prior.get();
  if (!prior) {
    next.cov = cov_;
    next.cov.diagonal() += process_variance_;
    ProjectOntoLimits(next.mean);
    return out;
  }
  const Eigen::VectorXd state = prior_state_.size() ? prior_state_ : prior->InitialState(frame_, mean_);
  PriorPrediction p = prior->Predict(frame_, mean_, state);
  const std::vector<int>& dofs = prior->dofs();
  CHIRO_CHECK_EQ(p.rotations.size(), static_cast<Eigen::Index>(dofs.size()), "prior predicts its own DOFs");
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(cov_.rows(), cov_.cols());
  Eigen::VectorXd variance = process_variance_;
  for (size_t i = 0; i < dofs.size(); ++i) {
    next.mean(dofs[i]) = p.rotations(static_cast<Eigen::Index>(i));
    variance(dofs[i]) = p.variance(static_cast<Eigen::Index>(i));
    for (size_t j = 0; j < dofs.size(); ++j)
      F(dofs[i], dofs[j]) = p.transition(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  next.cov = F * cov_ * F.transpose();
  next.cov.diagonal() += variance;
  next.transition = std::move(F);
  out.prior_state = std::move(p.state);
  ProjectOntoLimits(next.mean);
  return out;
}

void SkeletonEstimator::ProjectOntoLimits(Eigen::VectorXd& q) const {
  if (options_.joint_limits) ClampColumns(limits_, q);
}

FrameEstimate SkeletonEstimator::PredictNext() const { return Predict().estimate; }

double SkeletonEstimator::Correct(int frame, const Stack& stack, const FrameMeasurements& all, int& rows) {
  const FrameMeasurements measured = SelectMarkers(all, stack.markers);
  if (measured.rows.empty()) return 0;
  const Eigen::Index n = static_cast<Eigen::Index>(stack.dofs.size());
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = mean_(stack.dofs[static_cast<size_t>(i)]);
  // Stack covariance: diagonal blocks only (ISC resets the inboard-to-new cross-covariance).
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index start = 0;
  for (int size : stack.blocks) {
    for (Eigen::Index i = start; i < start + size; ++i)
      for (Eigen::Index j = start; j < start + size; ++j)
        P(i, j) = cov_(stack.dofs[static_cast<size_t>(i)], stack.dofs[static_cast<size_t>(j)]);
    start += size;
  }
  const BatchMeasurement h = [&](const Eigen::MatrixXd& sigma, Eigen::MatrixXd& predicted) {
    projector_.PredictSigmaPoints(mean_, stack.dofs, sigma, measured.rows, predicted);
  };
  Eigen::VectorXd r(measured.z.size());
  for (size_t i = 0; i < measured.rows.size(); ++i) {
    const double sigma = options_.pixel_noise_px * measured.rows[i].noise_scale;
    r.segment<2>(static_cast<Eigen::Index>(2 * i)).setConstant(sigma * sigma);
  }
  const UpdateResult result = UnscentedUpdate(x, P, h, measured.z, r, options_.sigma, options_.form, stack.blocks,
                                              options_.joint_limits ? &stack.limits : nullptr);
  if (!result.ok) {
    events_.push_back({frame, stack.group, result.failure + "; the prediction is kept"});
    return 0;
  }
  const double per_row = result.nis / static_cast<double>(measured.z.size());
  if (per_row > options_.divergence_nis_per_row) {
    events_.push_back({frame, stack.group,
                       "innovation too large: NIS per row " + std::to_string(per_row) +
                           " (labels or calibration wrong, or the filter lost track)"});
  }
  // Write the stack back; its cross-covariance with the other DOFs is reset.
  std::vector<bool> in_stack(static_cast<size_t>(skeleton().num_dof()), false);
  for (int d : stack.dofs) in_stack[static_cast<size_t>(d)] = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int di = stack.dofs[static_cast<size_t>(i)];
    mean_(di) = result.mean(i);
    for (int other = 0; other < skeleton().num_dof(); ++other) {
      if (!in_stack[static_cast<size_t>(other)]) cov_(di, other) = cov_(other, di) = 0;
    }
    for (Eigen::Index j = 0; j < n; ++j) cov_(di, stack.dofs[static_cast<size_t>(j)]) = result.cov(i, j);
  }
  rows += static_cast<int>(measured.z.size());
  return result.nis;
}

FrameEstimate SkeletonEstimator::Step(int frame, const FrameMeasurements& measurements) {
  CHIRO_CHECK_EQ(mean_.size(), skeleton().num_dof(), "Initialize the estimator first");
  FrameEstimate estimate;
  if (started_) {
    Prediction prediction = Predict();
    previous_mean_ = mean_;
    mean_ = prediction.estimate.mean;
    cov_ = prediction.estimate.cov;
    prior_state_ = std::move(prediction.prior_state);
    estimate.predicted_mean = std::move(prediction.estimate.mean);
    estimate.predicted_cov = std::move(prediction.estimate.cov);
    estimate.transition = std::move(prediction.estimate.transition);
  } else if (options_.rotation_prior) {
    prior_state_ = options_.rotation_prior->InitialState(frame, mean_);
  }
  started_ = true;
  frame_ = frame;
  for (const Stack& stack : stacks_) {
    int rows = 0;
    const double nis = Correct(frame, stack, measurements, rows);
    // ISC's last stack sees every marker: its NIS is the frame's. CI's rows are disjoint: add up.
    if (options_.method == Method::kCi) {
      estimate.nis += nis;
      estimate.rows += rows;
    } else if (rows > 0) {
      estimate.nis = nis;
      estimate.rows = rows;
    }
  }
  estimate.mean = mean_;
  estimate.cov = cov_;
  return estimate;
}

}  // namespace chiro::filter
