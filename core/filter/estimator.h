// The three skeleton estimators of the paper, one unscented update scheme each.
//
// A frame: predict with the motion model (process_model.h; for the rotations a
// RotationPrior when one is set, rotation_prior.h), then correct with the
// frame's undistorted marker pixels (marker_measurement.h). Groups g = 1..G are
// the skeleton's estimation groups, root first.
//   kStandard: one update over all DOFs with all markers.
//   kCi (conditionally independent): for g = 1..G, an update over group g's DOFs
//     alone with the markers on group g's links; the inboard groups stay at their
//     values corrected this frame and are not touched again; cross-covariances
//     between groups are zero.
//   kIsc (inboard state correction): for g = 1..G, stack the groups 1..g-1 already
//     corrected this frame with the predicted group g, covariance
//     blkdiag(P_1..g-1, P_g) (cross-covariance reset to zero), update the stack
//     with the markers of groups 1..g, and write all of groups 1..g back.
// (Paper Sect. 4.2, settled by the authors' code: docs/filters.md, "Sources".)
// A failed or implausible update (non-finite, or NIS per row above a threshold)
// is reported with its frame and group; a failed one leaves the prior in place,
// so no NaN ever leaves the estimator.
// With joint_limits (default) every sigma point and every estimate (initial,
// predicted, corrected) respects the skeleton's joint limits (joint_limits.h):
// the stacks' sigma points are clipped, the means projected onto the box.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/filter/joint_limits.h"
#include "core/filter/marker_measurement.h"
#include "core/filter/process_model.h"
#include "core/filter/rotation_prior.h"
#include "core/filter/sigma_points.h"
#include "core/filter/unscented_update.h"
#include "core/kinematics/skeleton.h"
#include "core/util/expected.h"

namespace chiro::filter {

enum class Method { kStandard, kCi, kIsc };
std::optional<Method> ParseMethod(const std::string& text);  // "std" | "ci" | "isc"
const char* MethodName(Method method);

struct EstimatorOptions {
  Method method = Method::kIsc;
  SigmaPointOptions sigma;
  ProcessNoiseOptions process;
  double pixel_noise_px = 3;  // the paper's figure; the authors' code used sqrt(5)
  UpdateForm form = UpdateForm::kAuto;
  double divergence_nis_per_row = 100;  // report an update whose NIS / rows exceeds this
  // Predicts the prior's DOFs in place of process.rotation_model (null: none; see also SetRotationPrior).
  std::shared_ptr<const RotationPrior> rotation_prior;
  bool joint_limits = true;  // clip sigma points and project estimates onto the skeleton's limits

  // Its members' checks, a finite positive pixel noise and a positive divergence threshold.
  util::Status Check() const;
};

struct DivergenceEvent {
  int frame = 0;
  int group = 0;  // 0: the whole state (standard filter)
  std::string reason;
};

struct FrameEstimate {
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  double nis = 0;  // of the last update (std, ISC) or summed over groups (CI)
  int rows = 0;    // measurement rows used (2 per labelled marker and camera)
  // What a smoother needs (empty on the first frame and from PredictNext): the prediction this frame was
  // corrected from, and the transition F from the previous frame's estimate (empty: the identity).
  Eigen::VectorXd predicted_mean;
  Eigen::MatrixXd predicted_cov;
  Eigen::MatrixXd transition;
};

// Keeps its own copy of the skeleton and cameras (in its projector): callers need not keep theirs alive.
class SkeletonEstimator {
 public:
  SkeletonEstimator(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras,
                    EstimatorOptions options);

  // Starts at q0 with the process noise as initial covariance.
  void Initialize(const Eigen::VectorXd& q0);
  // Predicts from the previous frame (not before the first), then corrects.
  FrameEstimate Step(int frame, const FrameMeasurements& measurements);
  // The prediction for the next frame: the labelling guidance's input.
  FrameEstimate PredictNext() const;
  // Switches the rotations' prior from the next prediction on (null: back to process.rotation_model); the
  // prior's state starts from the current estimate. The labelling loop swaps in each refitted prior.
  void SetRotationPrior(std::shared_ptr<const RotationPrior> prior);
  // Switches options.joint_limits from the next step on (the labelling loop applies them once a prior guides).
  void SetJointLimits(bool on) { options_.joint_limits = on; }

  // The whole filter state, so a caller can re-run a frame with more labels
  // (the labelling loop corrects the same prior again after every click).
  struct State {
    Eigen::VectorXd mean, previous_mean;
    Eigen::MatrixXd cov;
    bool started = false;
    size_t events = 0;
    int frame = 0;                // of the last Step
    Eigen::VectorXd prior_state;  // the rotation prior's own (empty: none yet)
    std::shared_ptr<const RotationPrior> prior;
  };
  State Save() const {
    return {mean_, previous_mean_, cov_, started_, events_.size(), frame_, prior_state_, options_.rotation_prior};
  }
  void Restore(const State& state);
  bool initialized() const { return mean_.size() == skeleton().num_dof(); }

  const std::vector<DivergenceEvent>& events() const { return events_; }
  const EstimatorOptions& options() const { return options_; }
  const kinematics::Skeleton& skeleton() const { return projector_.skeleton(); }

 private:
  struct Stack {
    int group;                  // 0 for the standard filter's single stack
    std::vector<int> dofs;      // state indices updated
    std::vector<int> blocks;    // sizes of the diagonal blocks of the stack covariance
    std::vector<bool> markers;  // markers whose rows correct the stack
    JointLimits limits;         // of dofs
  };
  struct Prediction {
    FrameEstimate estimate;
    Eigen::VectorXd prior_state;
  };
  Prediction Predict() const;
  void ProjectOntoLimits(Eigen::VectorXd& q) const;  // when options_.joint_limits
  void BuildStacks();
  double Correct(int frame, const Stack& stack, const FrameMeasurements& measurements, int& rows);

  MarkerProjector projector_;
  EstimatorOptions options_;
  JointLimits limits_;
  Eigen::VectorXd process_variance_;
  std::vector<Stack> stacks_;
  Eigen::VectorXd mean_, previous_mean_;
  Eigen::MatrixXd cov_;
  bool started_ = false;
  int frame_ = 0;
  Eigen::VectorXd prior_state_;
  std::vector<DivergenceEvent> events_;
};

}  // namespace chiro::filter
