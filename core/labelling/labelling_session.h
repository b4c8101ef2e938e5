// The labelling loop: labels of one sequence, and the guidance that predicts the rest.
//
// The workbench's grid and the simulated annotator (simulated_annotator.h) drive the same
// controller. A person works frame by frame:
//   BeginFrame(f)        the controller predicts every marker in every camera;
//   Click(m, k, px)      a label by hand (marker m, camera k: label_key.h's
//                        order and types); with filter guidance the estimator
//                        corrects this frame's prior again with every label of
//                        the frame, and the predictions are refreshed;
//   Accept(m, k) / AcceptAllPredictions()   take predictions as labels;
//   MarkAbsent(m, k)     the marker is not visible there (no prediction is taken);
//   EndFrame()           the frame's labels correct the filter for good; the next
//                        frame's prediction starts from there.
// Guidance:
//   kNone        no predictions;
//   kReproject   DLTdv / Label3D style: a marker labelled in two or more cameras
//                this frame is triangulated and reprojected into the others;
//   kFilter      the estimator's prediction (unscented transform of the state
//                through each camera, with covariance). Until the filter has a
//                start pose (the first frame with enough labelled markers, fitted
//                by inverse kinematics), reprojection guides instead.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/label_key.h"
#include "core/camera/label_provenance.h"
#include "core/camera/point_tracks.h"
#include "core/filter/estimator.h"
#include "core/filter/guidance.h"
#include "core/kinematics/skeleton.h"

namespace chiro::labelling {

enum class Guidance { kNone, kReproject, kFilter };
std::optional<Guidance> ParseGuidance(const std::string& text);  // "none" | "reproject" | "filter"
const char* GuidanceName(Guidance guidance);

using camera::CameraIndex;
using camera::LabelKey;
using camera::LabelProvenance;
using camera::MarkerIndex;

// A label of the current frame, for PutFrameLabels.
struct FrameLabel {
  MarkerIndex marker;
  CameraIndex camera;
  Eigen::Vector2d px;  // finite unless the provenance has no pixel
  LabelProvenance provenance = LabelProvenance::kManual;
};

struct Prediction {
  bool shown = false;  // in front of the camera and inside its image
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_px2 = Eigen::Matrix2d::Zero();  // zero for reprojections
};

// The estimator settings the guidance measured best with (docs/labelling.md):
// the authors' code noise, damped-velocity translation, constant-velocity joint
// angles, and 1 px measurement noise (clicks are accurate to about 0.5 px).
filter::EstimatorOptions GuidanceEstimatorDefaults();

struct LabellingOptions {
  Guidance guidance = Guidance::kFilter;
  filter::EstimatorOptions estimator = GuidanceEstimatorDefaults();
  int min_markers_to_start = 6;  // labelled markers (2+ cameras) before the filter starts
  // The pixel noise of an accepted prediction, in units of a click's (the
  // estimator's pixel noise): it is only known to lie within the tolerance,
  // and its error is the filter's own. 3 measured best (docs/labelling.md).
  double accepted_noise_scale = 3;
  // Frames the filter may replay inside one call (after a jump or an edit of
  // an earlier frame); 0: no limit. Beyond it the frame is predicted by
  // reprojection until ContinueReplay() has caught the filter up, so an
  // interactive caller stays responsive.
  int max_replay_frames = 0;
  // estimator.joint_limits apply only while a rotation prior guides (SetRotationPrior), unless this is set:
  // with constant-velocity joint angles the limits cost 27 against 20 actions a frame at 120 fps and 248
  // against 29 at 60, while a learned GPDM needs them (docs/labelling.md, "The joint limits and constant velocity").
  bool limits_before_prior = false;

  // min_markers_to_start >= 1, accepted_noise_scale > 0, max_replay_frames >= 0; not the estimator's options.
  util::Status Check() const;
};

// The guidance filter's posterior means of the frames with labels, from its start to the last finished frame:
// what an online prior learns from (online_prior.h).
struct FilteredPoses {
  std::vector<int> frames;    // ascending
  Eigen::MatrixXd poses;      // one row per frame, the skeleton's DOFs
  std::vector<int> segments;  // first rows of each run of consecutive frames
};

class LabellingSession {
 public:
  LabellingSession(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras, int num_frames,
                   LabellingOptions options);

  void BeginFrame(int frame);
  void Click(MarkerIndex marker, CameraIndex camera, const Eigen::Vector2d& px);
  void Accept(MarkerIndex marker, CameraIndex camera);      // the shown prediction becomes the label
  int AcceptAllPredictions();                               // every shown prediction not yet labelled; returns how many
  void MarkAbsent(MarkerIndex marker, CameraIndex camera);  // stored as untrackable
  void EndFrame();
  // Sets (Put) or clears (Remove) a label of any frame: labels loaded from a
  // project, undo and redo, edits of earlier frames. Predictions of the current
  // frame are refreshed when it, or a frame the filter already passed, changes.
  // Only accepted predictions weigh less in the filter (accepted_noise_scale);
  // every other provenance with a pixel counts as a click.
  void Put(const LabelKey& key, const Eigen::Vector2d& px, LabelProvenance provenance);
  void Remove(const LabelKey& key);
  // Many labels of the current frame with one refresh of the guidance (auto-labelling puts a frame's blobs at once);
  // none when no label gives or takes a pixel (untrackable over unlabelled or untrackable): the filter sees the same.
  void PutFrameLabels(const std::vector<FrameLabel>& labels);
  // Clears many labels of the current frame with one refresh (undoing a frame's auto labels).
  void RemoveFrameLabels(const std::vector<std::pair<MarkerIndex, CameraIndex>>& slots);
  // After labels were Put: starts the filter at the first frame with enough
  // labelled markers, as finishing that frame would have. Returns that frame or -1.
  int StartFilterFromLabels();
  // The filter still has frames to replay before it predicts this frame.
  bool replay_pending() const { return replay_pending_; }
  // Replays up to `frames` more frames; true once caught up (the filter's
  // predictions are then in place).
  bool ContinueReplay(int frames);

  // The guidance filter's rotation prior (rotation_prior.h), from the next prediction on and in every replay;
  // null: options.estimator.process.rotation_model. Starts as options.estimator.rotation_prior.
  void SetRotationPrior(std::shared_ptr<const filter::RotationPrior> prior);
  const std::shared_ptr<const filter::RotationPrior>& rotation_prior() const { return rotation_prior_; }
  FilteredPoses PosesSoFar() const;
  const filter::EstimatorOptions& estimator_options() const { return options_.estimator; }
  const kinematics::Skeleton& skeleton() const { return skeleton_; }
  // The filter's estimate of this frame after its labels, which the predictions project (nullopt when the
  // filter does not guide this frame), and whether those projections clip into the joint limits.
  const std::optional<filter::FrameEstimate>& guidance_estimate() const { return estimate_; }
  bool guidance_joint_limits() const { return JointLimits(); }

  int frame() const { return frame_; }
  Guidance guidance() const { return options_.guidance; }
  const Prediction& prediction(MarkerIndex marker, CameraIndex camera) const;
  std::optional<LabelProvenance> provenance(MarkerIndex marker, CameraIndex camera) const;  // nullopt: no label
  // Unlabelled cameras with a shown prediction, most uncertain first (the order to check them in).
  std::vector<std::pair<MarkerIndex, CameraIndex>> ReviewOrder() const;

  const camera::PointTracks2d& labels() const { return labels_; }
  const std::vector<camera::Camera>& cameras() const { return cameras_; }
  bool filter_running() const { return estimator_.initialized(); }
  int filter_start_frame() const { return start_frame_; }  // -1 before the filter starts
  const std::vector<filter::DivergenceEvent>& events() const { return estimator_.events(); }
  double guidance_ms() const { return guidance_ms_; }  // time spent computing guidance so far
  // The filter's joint vector at this frame after its labels (nullopt when the
  // filter does not guide this frame), at the frame before, and predicted for the next.
  const std::optional<Eigen::VectorXd>& pose() const { return pose_; }
  const std::optional<Eigen::VectorXd>& previous_pose() const { return previous_pose_; }
  const std::optional<Eigen::VectorXd>& next_pose() const { return next_pose_; }

 private:
  size_t Index(int marker, int camera) const;  // into this frame's predictions_
  std::optional<LabelProvenance>& Slot(int frame, int marker, int camera);
  const std::optional<LabelProvenance>& Slot(int frame, int marker, int camera) const;
  void Store(int marker, int camera, const Eigen::Vector2d& px, LabelProvenance provenance);
  void Refresh();  // re-correct this frame (filter) and recompute the predictions
  void PredictFromFilter(const filter::FrameEstimate& estimate);
  void PredictByReprojection();
  camera::PointTracks2d CurrentFrameTracks() const;  // this frame's labels as one-frame tracks
  filter::FrameMeasurements FrameLabels() const;
  void StartFilterIfReady();
  // Makes the committed state the posterior of frame_ - 1 (when the filter has
  // started before it), replaying labelled frames from the nearest checkpoint,
  // at most `limit` of them. True when caught up.
  bool CatchUp(int limit);
  int ReplayLimit() const;
  void Restore(const filter::SkeletonEstimator::State& state);  // with the current rotation prior
  void ApplyRotationPrior();   // the prior, and the joint limits that go with it, to the estimator
  bool JointLimits() const;    // applied now
  void Commit(int frame);      // the estimator's state becomes the committed one
  void Invalidate(int frame);  // labels of this frame changed: forget states from it on

  const kinematics::Skeleton& skeleton_;
  std::vector<camera::Camera> cameras_;
  LabellingOptions options_;
  filter::SkeletonEstimator estimator_;
  filter::SkeletonEstimator::State committed_;  // after the last finished frame
  int committed_frame_ = -1;
  std::optional<Eigen::VectorXd> pose_, previous_pose_, next_pose_;
  std::optional<filter::FrameEstimate> estimate_;
  // The labels of frame_ whose posterior the estimator holds, stepped to by the last Refresh; reset by whatever
  // moves the estimator since (Restore, a new prior). EndFrame then commits that posterior without a second Step.
  std::optional<filter::FrameMeasurements> stepped_with_;
  // Posteriors every kCheckpointEvery frames from the start, so a jump back or
  // an edit replays at most that many frames (a state per frame would cost
  // ~80 KB each on long videos).
  static constexpr int kCheckpointEvery = 16;
  std::map<int, filter::SkeletonEstimator::State> checkpoints_;
  std::shared_ptr<const filter::RotationPrior> rotation_prior_;
  std::vector<std::optional<Eigen::VectorXd>> posterior_means_;  // per frame with labels, committed
  int start_frame_ = -1;                                         // the frame the filter started at, from start_pose_
  Eigen::VectorXd start_pose_;
  int frame_ = -1;
  bool replay_pending_ = false;
  camera::PointTracks2d labels_;
  std::vector<std::optional<LabelProvenance>> provenance_;  // [(frame * markers + marker) * cameras + camera]
  std::vector<Prediction> predictions_;                     // this frame, [marker * cameras + camera]
  double guidance_ms_ = 0;
};

}  // namespace chiro::labelling
