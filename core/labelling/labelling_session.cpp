#include "core/labelling/labelling_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/camera/triangulation.h"
#include "core/filter/track.h"
#include "core/labelling/label_policy.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::labelling {

std::optional<Guidance> ParseGuidance(const std::string& text) {
  if (text == "none") return Guidance::kNone;
  if (text == "reproject") return Guidance::kReproject;
  if (text == "filter") return Guidance::kFilter;
  return std::nullopt;
}

const char* GuidanceName(Guidance guidance) {
  switch (guidance) {
    case Guidance::kNone: return "none";
    case Guidance::kReproject: return "reproject";
    case Guidance::kFilter: return "filter";
  }
  return "?";
}

filter::EstimatorOptions GuidanceEstimatorDefaults() {
  filter::EstimatorOptions options;
  options.process.preset = filter::NoisePreset::kAuthorsCode;
  options.process.translation_model = filter::TranslationModel::kDampedVelocity;
  options.process.rotation_model = filter::RotationModel::kConstantVelocity;
  options.pixel_noise_px = 1;
  return options;
}

util::Status LabellingOptions::Check() const {
  return util::CheckFields({
      {"min_markers_to_start", min_markers_to_start >= 1, "must be at least 1", min_markers_to_start},
      {"accepted_noise_scale", accepted_noise_scale > 0 && std::isfinite(accepted_noise_scale),
       "must be finite and positive", accepted_noise_scale},
      {"max_replay_frames", max_replay_frames >= 0, "must not be negative (0: no limit)", max_replay_frames},
  });
}

namespace {

std::vector<std::string> MarkerNames(const kinematics::Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const auto& marker : skeleton.markers()) names.push_back(marker.name);
  return names;
}

bool InsideImage(const camera::Camera& camera, const Eigen::Vector2d& px) {
  const camera::ImageSize size = camera.image_size();
  if (!size.Known()) return true;
  return px.x() >= 0 && px.y() >= 0 && px.x() < size.width && px.y() < size.height;
}

// Equal rows first: then z has the same size (2 per row), which Eigen's == needs.
bool SameMeasurements(const filter::FrameMeasurements& a, const filter::FrameMeasurements& b) {
  return a.rows == b.rows && a.z == b.z;
}

class Stopwatch {
 public:
  explicit Stopwatch(double& total_ms) : total_ms_(total_ms), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() {
    total_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_ms_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

LabellingSession::LabellingSession(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras,
                                   int num_frames, LabellingOptions options)
    : skeleton_(skeleton),
      cameras_(std::move(cameras)),
      options_(std::move(options)),
      estimator_(skeleton_, cameras_, options_.estimator),
      rotation_prior_(options_.estimator.rotation_prior),
      labels_(camera::PointTracks2d::Empty(MarkerNames(skeleton), static_cast<int>(cameras_.size()), num_frames)) {
  CHIRO_CHECK(num_frames > 0 && !cameras_.empty(), "a labelling session needs frames and cameras");
  CHIRO_CHECK_OPTIONS(options_);
  provenance_.assign(static_cast<size_t>(num_frames) * skeleton_.markers().size() * cameras_.size(), std::nullopt);
  predictions_.assign(skeleton_.markers().size() * cameras_.size(), Prediction{});
  posterior_means_.assign(static_cast<size_t>(num_frames), std::nullopt);
  estimator_.SetJointLimits(JointLimits());
}

size_t LabellingSession::Index(int marker, int camera) const {
  CHIRO_CHECK(marker >= 0 && marker < labels_.num_points() && camera >= 0 && camera < labels_.num_cameras,
              "marker or camera index out of range");
  return static_cast<size_t>(marker) * cameras_.size() + static_cast<size_t>(camera);
}

std::optional<LabelProvenance>& LabellingSession::Slot(int frame, int marker, int camera) {
  CHIRO_CHECK(frame >= 0 && frame < labels_.num_frames(), "frame out of range");
  return provenance_[static_cast<size_t>(frame) * predictions_.size() + Index(marker, camera)];
}

const std::optional<LabelProvenance>& LabellingSession::Slot(int frame, int marker, int camera) const {
  CHIRO_CHECK(frame >= 0 && frame < labels_.num_frames(), "frame out of range (BeginFrame first?)");
  return provenance_[static_cast<size_t>(frame) * predictions_.size() + Index(marker, camera)];
}

void LabellingSession::Store(int marker, int camera, const Eigen::Vector2d& px, LabelProvenance provenance) {
  labels_.Set(camera::FrameIndex(frame_), MarkerIndex(marker), CameraIndex(camera), px);
  Slot(frame_, marker, camera) = provenance;
  Invalidate(frame_);
}

void LabellingSession::Put(const LabelKey& key, const Eigen::Vector2d& px, LabelProvenance provenance) {
  const int frame = key.frame.value;
  const bool has_pixel = camera::HasPixel(provenance);
  CHIRO_CHECK(!has_pixel || px.allFinite(), "a label must be a finite pixel");
  const bool filtered_past = estimator_.initialized() && frame < frame_ && frame >= start_frame_;
  Slot(frame, key.marker.value, key.camera.value) = provenance;
  labels_.Set(key, has_pixel ? px : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  Invalidate(frame);
  if (frame_ >= 0 && (frame == frame_ || filtered_past)) Refresh();
}

void LabellingSession::Remove(const LabelKey& key) {
  const int frame = key.frame.value;
  const bool filtered_past = estimator_.initialized() && frame < frame_ && frame >= start_frame_;
  Slot(frame, key.marker.value, key.camera.value).reset();
  labels_.Set(key, Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  Invalidate(frame);
  if (frame_ >= 0 && (frame == frame_ || filtered_past)) Refresh();
}

void LabellingSession::PutFrameLabels(const std::vector<FrameLabel>& labels) {
  CHIRO_CHECK(frame_ >= 0, "BeginFrame first");
  bool measurements_change = false;
  for (const FrameLabel& label : labels) {
    const bool has_pixel = camera::HasPixel(label.provenance);
    CHIRO_CHECK(!has_pixel || label.px.allFinite(), "a label must be a finite pixel");
    const std::optional<LabelProvenance>& before = Slot(frame_, label.marker.value, label.camera.value);
    measurements_change = measurements_change || has_pixel || (before && camera::HasPixel(*before));
    Store(label.marker.value, label.camera.value,
          has_pixel ? label.px : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()), label.provenance);
  }
  // Labels without a pixel over slots without one (auto-labelling's hidden markers) leave the filter's
  // measurements as they were, and so its estimate and predictions: a refresh would only repeat them.
  if (measurements_change) Refresh();
}

void LabellingSession::RemoveFrameLabels(const std::vector<std::pair<MarkerIndex, CameraIndex>>& slots) {
  CHIRO_CHECK(frame_ >= 0, "BeginFrame first");
  for (const auto& [marker, camera] : slots) {
    labels_.Set(camera::FrameIndex(frame_), marker, camera,
                Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    Slot(frame_, marker.value, camera.value).reset();
  }
  if (slots.empty()) return;
  Invalidate(frame_);
  Refresh();
}

const Prediction& LabellingSession::prediction(MarkerIndex marker, CameraIndex camera) const {
  return predictions_[Index(marker.value, camera.value)];
}

std::optional<LabelProvenance> LabellingSession::provenance(MarkerIndex marker, CameraIndex camera) const {
  return Slot(frame_, marker.value, camera.value);
}

void LabellingSession::BeginFrame(int frame) {
  CHIRO_CHECK(frame >= 0 && frame < labels_.num_frames(), "frame out of range");
  frame_ = frame;
  Refresh();
}

bool LabellingSession::CatchUp(int limit) {
  const int target = frame_ - 1;
  if (!estimator_.initialized() || target < start_frame_ || committed_frame_ == target) return true;
  int from = start_frame_;
  if (committed_frame_ >= start_frame_ && committed_frame_ < target) {
    Restore(committed_);
    from = committed_frame_ + 1;
  } else {
    const auto checkpoint = checkpoints_.upper_bound(target);
    if (checkpoint == checkpoints_.begin()) {
      estimator_.Initialize(start_pose_);
      ApplyRotationPrior();
    } else {
      Restore(std::prev(checkpoint)->second);
      from = std::prev(checkpoint)->first + 1;
    }
  }
  const int until = target - from < limit ? target : from + limit - 1;  // no overflow for an unlimited limit
  const int current = frame_;
  for (int f = from; f <= until; ++f) {
    frame_ = f;  // FrameLabels() reads frame_
    estimator_.Step(f, FrameLabels());
    Commit(f);
  }
  frame_ = current;
  return until == target;
}

int LabellingSession::ReplayLimit() const {
  return options_.max_replay_frames > 0 ? options_.max_replay_frames : std::numeric_limits<int>::max();
}

bool LabellingSession::ContinueReplay(int frames) {
  if (!replay_pending_) return true;
  if (!CatchUp(frames)) return false;
  Refresh();
  return true;
}

void LabellingSession::Restore(const filter::SkeletonEstimator::State& state) {
  stepped_with_.reset();
  estimator_.Restore(state);
  // A state saved before the last SetRotationPrior holds the prior before it.
  if (state.prior != rotation_prior_) ApplyRotationPrior();
}

bool LabellingSession::JointLimits() const {
  return options_.estimator.joint_limits && (rotation_prior_ || options_.limits_before_prior);
}

void LabellingSession::ApplyRotationPrior() {
  stepped_with_.reset();
  estimator_.SetRotationPrior(rotation_prior_);
  estimator_.SetJointLimits(JointLimits());
}

void LabellingSession::Commit(int frame) {
  committed_ = estimator_.Save();
  committed_frame_ = frame;  // the estimator holds this frame's posterior
  if ((frame - start_frame_) % kCheckpointEvery == 0) checkpoints_[frame] = committed_;
  const bool labelled = labels_.values.row(frame).array().isFinite().any();
  posterior_means_[static_cast<size_t>(frame)] = labelled ? std::optional(committed_.mean) : std::nullopt;
}

void LabellingSession::Invalidate(int frame) {
  checkpoints_.erase(checkpoints_.lower_bound(frame), checkpoints_.end());
  if (committed_frame_ >= frame) committed_frame_ = -1;
  for (size_t f = static_cast<size_t>(frame); f < posterior_means_.size(); ++f) posterior_means_[f].reset();
}

void LabellingSession::SetRotationPrior(std::shared_ptr<const filter::RotationPrior> prior) {
  rotation_prior_ = std::move(prior);
  // The frames up to the committed one keep the posteriors they were labelled with; states after it were
  // derived with the prior before and are derived again (a replay restores only states of one history).
  checkpoints_.erase(checkpoints_.upper_bound(committed_frame_), checkpoints_.end());
  if (estimator_.initialized() && committed_frame_ >= 0) {
    Restore(committed_);
    committed_ = estimator_.Save();
  }
  if (frame_ >= 0 && committed_frame_ == frame_ - 1) Refresh();  // the frame on screen, predicted again
}

FilteredPoses LabellingSession::PosesSoFar() const {
  FilteredPoses out;
  for (size_t f = 0; f < posterior_means_.size(); ++f)
    if (posterior_means_[f]) out.frames.push_back(static_cast<int>(f));
  out.poses.resize(static_cast<Eigen::Index>(out.frames.size()), skeleton_.num_dof());
  for (size_t i = 0; i < out.frames.size(); ++i) {
    out.poses.row(static_cast<Eigen::Index>(i)) = posterior_means_[static_cast<size_t>(out.frames[i])]->transpose();
    if (i == 0 || out.frames[i - 1] + 1 != out.frames[i]) out.segments.push_back(static_cast<int>(i));
  }
  return out;
}

camera::PointTracks2d LabellingSession::CurrentFrameTracks() const {
  camera::PointTracks2d one = camera::PointTracks2d::Empty(labels_.point_names, labels_.num_cameras, 1);
  one.values.row(0) = labels_.values.row(frame_);
  return one;
}

filter::FrameMeasurements LabellingSession::FrameLabels() const {
  filter::FrameMeasurements measurements = filter::PrepareMeasurements(CurrentFrameTracks(), cameras_)[0];
  for (filter::MeasurementRow& row : measurements.rows)
    if (Slot(frame_, row.marker, row.camera) == LabelProvenance::kAcceptedPrediction)
      row.noise_scale = options_.accepted_noise_scale;
  return measurements;
}

void LabellingSession::Refresh() {
  Stopwatch watch(guidance_ms_);
  stepped_with_.reset();
  for (Prediction& p : predictions_) p = Prediction{};
  pose_.reset();
  previous_pose_.reset();
  next_pose_.reset();
  estimate_.reset();
  if (options_.guidance == Guidance::kNone) return;
  replay_pending_ = options_.guidance == Guidance::kFilter && !CatchUp(ReplayLimit());
  if (!replay_pending_ && options_.guidance == Guidance::kFilter && estimator_.initialized() &&
      committed_frame_ == frame_ - 1) {
    Restore(committed_);
    previous_pose_ = committed_.mean;
    filter::FrameMeasurements labels = FrameLabels();
    const filter::FrameEstimate estimate = estimator_.Step(frame_, labels);
    stepped_with_ = std::move(labels);
    pose_ = estimate.mean;
    next_pose_ = estimator_.PredictNext().mean;
    PredictFromFilter(estimate);
    estimate_ = estimate;
  } else {
    // The frame the filter started at: its posterior is the committed state.
    if (!replay_pending_ && estimator_.initialized() && committed_frame_ == frame_) pose_ = committed_.mean;
    PredictByReprojection();
  }
}

void LabellingSession::PredictFromFilter(const filter::FrameEstimate& estimate) {
  const filter::PixelPredictions pixels =
      filter::PredictMarkerPixels(skeleton_, cameras_, estimate, options_.estimator.sigma, JointLimits());
  for (int m = 0; m < labels_.num_points(); ++m) {
    for (int k = 0; k < labels_.num_cameras; ++k) {
      const filter::PixelPrediction& p = pixels[static_cast<size_t>(m)][static_cast<size_t>(k)];
      Prediction& out = predictions_[Index(m, k)];
      out.shown = p.in_front && p.mean_px.allFinite() && InsideImage(cameras_[static_cast<size_t>(k)], p.mean_px);
      out.mean_px = p.mean_px;
      out.cov_px2 = p.cov_px2;
    }
  }
}

void LabellingSession::PredictByReprojection() {
  for (int m = 0; m < labels_.num_points(); ++m) {
    std::vector<camera::PixelObservation> observations;
    for (int k = 0; k < labels_.num_cameras; ++k) {
      const Eigen::Vector2d px = labels_.Get(camera::FrameIndex(frame_), MarkerIndex(m), CameraIndex(k));
      if (px.allFinite()) observations.push_back({k, px});
    }
    if (observations.size() < 2) continue;
    const camera::TriangulatedPoint point = camera::Triangulate(cameras_, observations);
    if (!point.valid) continue;
    for (int k = 0; k < labels_.num_cameras; ++k) {
      const camera::Camera& cam = cameras_[static_cast<size_t>(k)];
      if (cam.Depth(point.x_in_world) <= 0) continue;
      Prediction& out = predictions_[Index(m, k)];
      out.mean_px = cam.Project(point.x_in_world);
      out.shown = InsideImage(cam, out.mean_px);
    }
  }
}

void LabellingSession::Click(MarkerIndex marker, CameraIndex camera, const Eigen::Vector2d& px) {
  CHIRO_CHECK(frame_ >= 0, "BeginFrame first");
  CHIRO_CHECK(px.allFinite(), "a label must be a finite pixel");
  Store(marker.value, camera.value, px, LabelProvenance::kManual);
  Refresh();
}

void LabellingSession::Accept(MarkerIndex marker, CameraIndex camera) {
  const Prediction& p = prediction(marker, camera);
  CHIRO_CHECK(p.shown, "only a shown prediction can be accepted");
  Store(marker.value, camera.value, p.mean_px, LabelProvenance::kAcceptedPrediction);
  Refresh();
}

int LabellingSession::AcceptAllPredictions() {
  CHIRO_CHECK(frame_ >= 0, "BeginFrame first");
  int accepted = 0;
  for (int m = 0; m < labels_.num_points(); ++m) {
    for (int k = 0; k < labels_.num_cameras; ++k) {
      const Prediction& p = predictions_[Index(m, k)];
      if (!Acceptable(p, Slot(frame_, m, k))) continue;
      Store(m, k, p.mean_px, LabelProvenance::kAcceptedPrediction);
      ++accepted;
    }
  }
  if (accepted) Refresh();
  return accepted;
}

void LabellingSession::MarkAbsent(MarkerIndex marker, CameraIndex camera) {
  Store(marker.value, camera.value, Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()),
        LabelProvenance::kUntrackable);
  Refresh();
}

std::vector<std::pair<MarkerIndex, CameraIndex>> LabellingSession::ReviewOrder() const {
  std::vector<std::pair<MarkerIndex, CameraIndex>> order;
  for (int m = 0; m < labels_.num_points(); ++m)
    for (int k = 0; k < labels_.num_cameras; ++k)
      if (Acceptable(predictions_[Index(m, k)], Slot(frame_, m, k))) order.emplace_back(MarkerIndex(m), CameraIndex(k));
  std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return prediction(a.first, a.second).cov_px2.trace() > prediction(b.first, b.second).cov_px2.trace();
  });
  return order;
}

void LabellingSession::StartFilterIfReady() {
  Eigen::VectorXd q0;
  if (filter::InitialPoseFromLabels(skeleton_, cameras_, CurrentFrameTracks(), q0, options_.min_markers_to_start) < 0)
    return;
  start_frame_ = frame_;
  start_pose_ = q0;
  estimator_.Initialize(q0);
  ApplyRotationPrior();
  estimator_.Step(frame_, FrameLabels());
  Commit(frame_);
}

int LabellingSession::StartFilterFromLabels() {
  if (options_.guidance != Guidance::kFilter || estimator_.initialized()) return start_frame_;
  const int current = frame_;
  for (int f = 0; f < labels_.num_frames() && !estimator_.initialized(); ++f) {
    frame_ = f;
    StartFilterIfReady();
  }
  frame_ = current;
  if (frame_ >= 0) Refresh();
  return start_frame_;
}

void LabellingSession::EndFrame() {
  CHIRO_CHECK(frame_ >= 0, "BeginFrame first");
  if (options_.guidance != Guidance::kFilter) return;
  Stopwatch watch(guidance_ms_);
  if (!estimator_.initialized()) {
    StartFilterIfReady();
    return;
  }
  if (!CatchUp(ReplayLimit())) return;         // the replay goes on in ContinueReplay
  if (committed_frame_ != frame_ - 1) return;  // at or before the start frame
  const filter::FrameMeasurements labels = FrameLabels();
  // The last refresh stepped to this frame with the same labels (Track forward's frames): its posterior stands.
  if (!stepped_with_ || !SameMeasurements(*stepped_with_, labels)) {
    Restore(committed_);
    estimator_.Step(frame_, labels);
  }
  Commit(frame_);
}

}  // namespace chiro::labelling
