#include "app/gui/workbench_document.h"

#include <QMetaObject>
#include <algorithm>
#include <filesystem>

#include "app/gui/label_command.h"
#include "core/export/flight_gpdm.h"
#include "core/export/project_export.h"
#include "core/labelling/label_policy.h"
#include "core/session/project_setup.h"
#include "core/util/check_op.h"
#include "core/video/blob_centroid.h"
#include "core/video/frame_source.h"

namespace chiro::gui {
namespace {

session::Label Untrackable(const LabelKey& key) {
  return {key, Eigen::Vector2d::Zero(), camera::LabelProvenance::kUntrackable, {}};
}

// The label a proposal stands for: its blob (auto), or untrackable when it proposes the marker hidden.
session::Label LabelOf(const LabelKey& key, const labelling::Proposal& proposal) {
  return labelling::ProposesHidden(proposal) ? Untrackable(key)
                                             : session::Label{key, proposal.px, camera::LabelProvenance::kAuto, {}};
}

// A camera whose video cannot be read: every frame is an error, the tile stays
// empty, and the rest of the project works.
class MissingSource final : public video::FrameSource {
 public:
  MissingSource(int frames, std::string why) : frames_(frames), why_(std::move(why)) {}
  int frame_count() const override { return frames_; }
  util::Status ReadInto(int, cv::Mat&) override { return util::Error{why_}; }

 private:
  int frames_;
  std::string why_;
};

util::Expected<std::unique_ptr<video::FrameSource>> OpenSource(const session::Project& project,
                                                               const session::CameraSource& source) {
  const std::string path = project.ResolvedPath(source);
  if (source.kind == session::SourceKind::kImages) {
    auto opened = video::ImageSequenceSource::Open(path);
    if (!opened) return opened.error();
    return std::unique_ptr<video::FrameSource>(std::move(*opened));
  }
  auto opened = video::VideoFileSource::Open(path);
  if (!opened) return opened.error();
  return std::unique_ptr<video::FrameSource>(std::move(*opened));
}

constexpr int kReplayFramesPerEvent = 16;  // ~50 ms of ISC steps

}  // namespace

WorkbenchDocument::WorkbenchDocument(session::Project project) : project_(std::move(project)) {
  // The replay waits for the shown frame's decoding: on two cores the two
  // would otherwise share them and a jump would show its frames later.
  replay_timer_.setInterval(10);
  connect(&replay_timer_, &QTimer::timeout, this, [this] {
    if (!FrameSettled()) return;
    if (!guidance_->ContinueReplay(kReplayFramesPerEvent)) return;
    replay_timer_.stop();
    emit labelsChanged(frame_);
  });
  // Until the shown frame is settled in every camera, its images pushed out of the cache before the tiles took
  // them are asked for again: the tiles, the replay and Track forward would wait for them for ever.
  settle_timer_.setInterval(100);
  connect(&settle_timer_, &QTimer::timeout, this, [this] {
    if (FrameSettled()) return settle_timer_.stop();
    loader_->RequestUnsettled(frame_);
  });
}

bool WorkbenchDocument::FrameSettled() const {
  for (int k = 0; k < num_cameras(); ++k)
    if (!loader_->IsSettled(k, frame_)) return false;
  return true;
}

void WorkbenchDocument::ScheduleReplay() {
  if (guidance_->replay_pending() && !replay_timer_.isActive()) replay_timer_.start();
}

WorkbenchDocument::~WorkbenchDocument() {
  loader_.reset();  // its threads call back into this object
}

util::Expected<std::unique_ptr<WorkbenchDocument>> WorkbenchDocument::Open(const std::string& project_path,
                                                                           video::LoaderOptions loader_options) {
  auto project = session::Project::Open(project_path);
  if (!project) return project.error();
  std::unique_ptr<WorkbenchDocument> doc(new WorkbenchDocument(std::move(*project)));
  doc->num_frames_ = std::max(1, doc->project_.num_frames());
  const int cameras = doc->num_cameras();

  std::vector<std::unique_ptr<video::FrameSource>> sources;
  doc->camera_problems_.assign(static_cast<size_t>(cameras), QString());
  loader_options.frame_offsets.clear();
  for (int k = 0; k < cameras; ++k) {
    const session::CameraSource& source = doc->project_.sources()[static_cast<size_t>(k)];
    loader_options.frame_offsets.push_back(source.frame_offset);
    auto opened = OpenSource(doc->project_, source);
    if (!opened) {
      doc->camera_problems_[static_cast<size_t>(k)] = QString::fromStdString(opened.error().message);
      sources.push_back(std::make_unique<MissingSource>(source.frame_count, opened.error().message));
      continue;
    }
    if ((*opened)->frame_count() != source.frame_count) {
      doc->camera_problems_[static_cast<size_t>(k)] = QString("%1 has %2 frames; the project recorded %3")
                                                          .arg(QString::fromStdString(source.path))
                                                          .arg((*opened)->frame_count())
                                                          .arg(source.frame_count);
    }
    sources.push_back(std::move(*opened));
  }
  for (int k = 0; k < cameras; ++k) {
    if (!doc->camera_problems_[static_cast<size_t>(k)].isEmpty()) {
      doc->source_problems_.push_back(QString::fromStdString(doc->cameras()[static_cast<size_t>(k)].name()) + ": " +
                                      doc->camera_problems_[static_cast<size_t>(k)]);
    }
  }
  std::vector<int> frame_counts;
  for (const auto& source : sources) frame_counts.push_back(source->frame_count());
  if (const std::string mismatch = session::FrameCountMismatch(frame_counts); !mismatch.empty()) {
    doc->source_problems_.push_back(QString("the videos have different lengths (%1): check the frame offsets")
                                        .arg(QString::fromStdString(mismatch)));
  }

  labelling::LabellingOptions guidance;
  guidance.max_replay_frames = kReplayFramesPerEvent;
  doc->guidance_ =
      std::make_unique<labelling::LabellingSession>(doc->skeleton(), doc->cameras(), doc->num_frames_, guidance);
  doc->slots_done_.assign(static_cast<size_t>(doc->num_frames_), 0);
  for (int f = 0; f < doc->num_frames_; ++f) {
    auto labels = doc->project_.LabelsInFrame(f);
    if (!labels) return labels.error();
    for (const session::Label& label : *labels) {
      doc->labels_[doc->Index(label.key)] = label;
      doc->guidance_->Put(label.key, label.px, label.provenance);
      ++doc->slots_done_[static_cast<size_t>(f)];
    }
  }
  doc->guidance_->StartFilterFromLabels();
  doc->guidance_prior_ =
      std::make_unique<GuidancePrior>(doc->skeleton(), *doc->guidance_, exporting::FrameRate(doc->project_));
  doc->guidance_prior_->SetMode(GuidancePrior::Mode::kGpdm);  // the best guidance measured (docs/labelling.md)

  doc->loader_ = std::make_unique<video::FrameLoader>(std::move(sources), loader_options);
  WorkbenchDocument* self = doc.get();
  QObject::connect(doc->guidance_prior_.get(), &GuidancePrior::changed, self, [self] {
    self->ScheduleReplay();  // a new prior may replay frames
    emit self->labelsChanged(self->frame_);
  });
  doc->loader_->on_ready([self](int camera, int frame) {
    // From a decoding thread: only the shown frame wakes the UI (prefetched ones
    // are found in the cache later); hop to the document's thread, dropped if it is gone.
    if (frame != self->shown_frame_.load()) return;
    QMetaObject::invokeMethod(
        self, [self, camera, frame] { emit self->frameDecoded(camera, frame); }, Qt::QueuedConnection);
  });
  doc->SetFrame(0);
  return doc;
}

std::int64_t WorkbenchDocument::Index(const LabelKey& key) const {
  const std::int64_t frame = key.frame.value;
  return (frame * num_markers() + key.marker.value) * num_cameras() + key.camera.value;
}

void WorkbenchDocument::SetFrame(int frame) {
  frame = std::clamp(frame, 0, num_frames_ - 1);
  if (frame == frame_) return;
  if (frame_ >= 0) {
    guidance_->EndFrame();
    guidance_prior_->FrameFinished();
  }
  frame_ = frame;
  shown_frame_ = frame;
  proposals_ = {};
  loader_->SetCurrentFrame(frame);
  settle_timer_.start();
  guidance_->BeginFrame(frame);
  ScheduleReplay();
  emit frameChanged(frame);
}

void WorkbenchDocument::SetCurrentMarker(int marker) {
  marker = std::clamp(marker, 0, num_markers() - 1);
  if (marker == current_marker_) return;
  current_marker_ = marker;
  emit currentMarkerChanged(marker);
}

std::optional<session::Label> WorkbenchDocument::LabelAt(const LabelKey& key) const {
  const auto found = labels_.find(Index(key));
  if (found == labels_.end()) return std::nullopt;
  return found->second;
}

bool WorkbenchDocument::Flagged(const LabelKey& key) const { return flagged_.count(Index(key)) > 0; }

std::vector<camera::PixelObservation> WorkbenchDocument::Observations(FrameIndex frame, MarkerIndex marker) const {
  std::vector<camera::PixelObservation> seen;
  for (int k = 0; k < num_cameras(); ++k) {
    const auto label = LabelAt({frame, marker, CameraIndex(k)});
    if (label && camera::HasPixel(label->provenance)) seen.push_back({k, label->px});
  }
  return seen;
}

std::optional<Eigen::Vector3d> WorkbenchDocument::TriangulateLabels(FrameIndex frame, MarkerIndex marker) const {
  const std::vector<camera::PixelObservation> seen = Observations(frame, marker);
  if (seen.size() < 2) return std::nullopt;
  const camera::TriangulatedPoint point = camera::Triangulate(cameras(), seen);
  if (!point.valid) return std::nullopt;
  return point.x_in_world;
}

float WorkbenchDocument::Completeness(int frame) const {
  return static_cast<float>(slots_done_[static_cast<size_t>(frame)]) /
         static_cast<float>(num_cameras() * num_markers());
}

int WorkbenchDocument::NextIncompleteFrame(int after) const {
  for (int i = 1; i <= num_frames_; ++i) {
    const int f = (after + i) % num_frames_;
    if (slots_done_[static_cast<size_t>(f)] < num_cameras() * num_markers()) return f;
  }
  return -1;
}

bool WorkbenchDocument::ApplyLabel(const LabelKey& key, const std::optional<session::Label>& label, bool flagged) {
  const util::Status written = label ? project_.SetLabel(*label) : project_.RemoveLabel(key);
  if (!written) {
    emit problem(QString::fromStdString(written.error().message));
    return false;
  }
  const std::int64_t index = Index(key);
  const bool had = labels_.count(index) > 0;
  if (flagged && label) flagged_.insert(index);
  else flagged_.erase(index);
  if (label) {
    labels_[index] = *label;
    guidance_->Put(key, label->px, label->provenance);
  } else {
    labels_.erase(index);
    guidance_->Remove(key);
  }
  slots_done_[static_cast<size_t>(key.frame.value)] += (label ? 1 : 0) - (had ? 1 : 0);
  ScheduleReplay();
  emit labelsChanged(key.frame.value);
  return true;
}

void WorkbenchDocument::PushEdit(const LabelKey& key, std::optional<session::Label> after, const QString& text,
                                 bool flagged) {
  undo_.push(new LabelCommand(this, key, {LabelAt(key), Flagged(key)}, {std::move(after), flagged}, text));
}

std::optional<session::Label> WorkbenchDocument::AcceptedPredictionLabel(const LabelKey& key) {
  const labelling::Prediction& prediction = PredictionAt(key.marker, key.camera);
  if (!labelling::Acceptable(prediction, guidance_->provenance(key.marker, key.camera))) return std::nullopt;
  return NewLabel(key, prediction.mean_px, camera::LabelProvenance::kAcceptedPrediction, prediction);
}

std::optional<Eigen::Vector2d> WorkbenchDocument::Snap(CameraIndex camera, const Eigen::Vector2d& px,
                                                       const labelling::Prediction& prediction) {
  const auto image = loader_->Get(camera.value, frame_);
  if (!image) return std::nullopt;
  const labelling::SnapRegion search = labelling::SnapSearchRegion(prediction);
  return video::BlobCentroid(*image, px, search.cov_px2, search.chi2);
}

session::Label WorkbenchDocument::NewLabel(const LabelKey& key, const Eigen::Vector2d& px,
                                           camera::LabelProvenance provenance,
                                           const labelling::Prediction& prediction) {
  const std::optional<Eigen::Vector2d> snapped = snap_ ? Snap(key.camera, px, prediction) : std::nullopt;
  return {key, snapped.value_or(px), labelling::ProvenanceAfterSnap(provenance, snapped.has_value()), {}};
}

QString WorkbenchDocument::MarkerName(int marker) const {
  return QString::fromStdString(skeleton().markers()[static_cast<size_t>(marker)].name);
}

void WorkbenchDocument::ClickLabel(int camera, const Eigen::Vector2d& px) {
  const LabelKey key = Here(MarkerIndex(current_marker_), CameraIndex(camera));
  const labelling::Prediction prediction = PredictionAt(key.marker, key.camera);  // before this click corrects it
  const session::Label label = NewLabel(key, px, camera::LabelProvenance::kManual, prediction);
  const bool gated = labelling::OutsideGate(prediction, label.px);
  const QString camera_name = QString::fromStdString(cameras()[static_cast<size_t>(camera)].name());
  PushEdit(key, label, tr("Label %1 in %2").arg(MarkerName(current_marker_), camera_name), gated);
  if (auto_advance_) Advance();
}

void WorkbenchDocument::Advance() { SetCurrentMarker((current_marker_ + 1) % num_markers()); }

void WorkbenchDocument::MoveLabel(MarkerIndex marker, CameraIndex camera, const Eigen::Vector2d& px) {
  const LabelKey key = Here(marker, camera);
  auto label = LabelAt(key);
  if (!label) return;
  label->px = px;
  label->provenance = camera::LabelProvenance::kManual;  // a deliberate move: no longer flagged
  PushEdit(key, label, tr("Move %1").arg(MarkerName(marker.value)));
}

void WorkbenchDocument::DeleteLabel(MarkerIndex marker, CameraIndex camera) {
  const LabelKey key = Here(marker, camera);
  if (!LabelAt(key)) return;
  PushEdit(key, std::nullopt, tr("Delete %1").arg(MarkerName(marker.value)));
}

void WorkbenchDocument::MarkUntrackable(MarkerIndex marker, CameraIndex camera) {
  const LabelKey key = Here(marker, camera);
  PushEdit(key, Untrackable(key), tr("Mark %1 untrackable").arg(MarkerName(marker.value)));
}

bool WorkbenchDocument::AcceptPrediction(MarkerIndex marker, CameraIndex camera) {
  const LabelKey key = Here(marker, camera);
  if (const labelling::Proposal* doubtful = DoubtfulAt(marker, camera)) {
    if (labelling::ProposesHidden(*doubtful)) MarkUntrackable(marker, camera);
    else PushEdit(key, LabelOf(key, *doubtful), tr("Accept the proposal for %1").arg(MarkerName(marker.value)));
    return true;
  }
  std::optional<session::Label> accepted = AcceptedPredictionLabel(key);
  if (!accepted) return false;
  PushEdit(key, std::move(accepted), tr("Accept %1").arg(MarkerName(marker.value)));
  return true;
}

int WorkbenchDocument::AcceptPredictionEverywhere(int marker) {
  // The predictions are taken as they stand before any of them corrects the filter, and applied with one refresh.
  std::vector<FrameEdit> added;
  for (int k = 0; k < num_cameras(); ++k) {
    const LabelKey key = Here(MarkerIndex(marker), CameraIndex(k));
    if (std::optional<session::Label> accepted = AcceptedPredictionLabel(key))
      added.push_back({key, std::move(accepted)});
  }
  return PushAddedLabels(std::move(added), tr("Accept %1 in %2 cameras").arg(MarkerName(marker)));
}

int WorkbenchDocument::AcceptTheRest() {
  // As A would take each, but with the predictions as they stand before any of them corrects the filter.
  std::vector<FrameEdit> added;
  for (int m = 0; m < num_markers(); ++m) {
    for (int k = 0; k < num_cameras(); ++k) {
      const LabelKey key = Here(MarkerIndex(m), CameraIndex(k));
      if (LabelAt(key)) continue;
      const labelling::Proposal* doubtful = DoubtfulAt(key.marker, key.camera);
      std::optional<session::Label> accepted = doubtful ? LabelOf(key, *doubtful) : AcceptedPredictionLabel(key);
      if (accepted) added.push_back({key, std::move(accepted)});
    }
  }
  return PushAddedLabels(std::move(added), tr("Accept the rest of frame %1 (%2 labels)").arg(frame_));
}

int WorkbenchDocument::PushAddedLabels(std::vector<FrameEdit> added, const QString& text) {
  if (added.empty()) return 0;
  std::vector<FrameEdit> before;
  for (const FrameEdit& edit : added) before.push_back({edit.key, std::nullopt});
  const int count = static_cast<int>(added.size());
  undo_.push(new FrameLabelsCommand(this, frame_, std::move(before), std::move(added), text.arg(count)));
  return count;
}

const labelling::AutoLabelResult& WorkbenchDocument::AutoLabel() {
  std::vector<cv::Mat> images(static_cast<size_t>(num_cameras()));
  for (int k = 0; k < num_cameras(); ++k)
    if (const auto image = loader_->Get(k, frame_)) images[static_cast<size_t>(k)] = *image;
  proposals_ =
      labelling::AutoLabelFrame(*guidance_, images);  // its labels are in the guidance now, not yet in the file
  std::vector<FrameEdit> before, after;
  for (const labelling::Proposal& p : proposals_.proposals) {
    const bool hidden = p.status == labelling::ProposalStatus::kHidden;
    if (p.status != labelling::ProposalStatus::kLabelled && !hidden) continue;
    const LabelKey key = Here(p.marker, p.camera);
    before.push_back({key, LabelAt(key)});
    after.push_back({key, LabelOf(key, p)});
  }
  if (after.empty()) {
    emit labelsChanged(frame_);  // the doubtful proposals to show
  } else {
    undo_.push(new FrameLabelsCommand(
        this, frame_, std::move(before), std::move(after),
        tr("Auto-label frame %1 (%2 labels, %3 hidden)").arg(frame_).arg(proposals_.labelled).arg(proposals_.hidden)));
  }
  return proposals_;
}

const labelling::Proposal* WorkbenchDocument::DoubtfulAt(MarkerIndex marker, CameraIndex camera) const {
  if (LabelAt(Here(marker, camera))) return nullptr;
  for (const labelling::Proposal& p : proposals_.proposals)
    if (p.status == labelling::ProposalStatus::kDoubtful && p.marker == marker && p.camera == camera) return &p;
  return nullptr;
}

bool WorkbenchDocument::FrameReady() const { return FrameSettled() && !guidance_->replay_pending(); }

bool WorkbenchDocument::ApplyFrameLabels(const std::vector<FrameEdit>& edits) {
  for (const FrameEdit& edit : edits)
    CHIRO_CHECK_EQ(edit.key.frame.value, frame_, "a frame's labels are applied at that frame");
  const util::Status written = project_.ApplyLabelEdits(edits);
  if (!written) {  // none stored: the guidance back to the file (auto-labelling put its labels in it already)
    emit problem(QString::fromStdString(written.error().message));
    for (const FrameEdit& edit : edits) SyncGuidance(edit.key);
    ScheduleReplay();
    emit labelsChanged(frame_);
    return false;
  }
  std::vector<labelling::FrameLabel> put;
  std::vector<std::pair<MarkerIndex, CameraIndex>> cleared;
  for (const FrameEdit& edit : edits) {
    const std::int64_t index = Index(edit.key);
    slots_done_[static_cast<size_t>(frame_)] += (edit.label ? 1 : 0) - (labels_.count(index) > 0 ? 1 : 0);
    flagged_.erase(index);
    const std::optional<camera::LabelProvenance> in_guidance = guidance_->provenance(edit.key.marker, edit.key.camera);
    if (edit.label) {
      labels_[index] = *edit.label;
      // Auto-labelling put its labels in the guidance already: those need no second refresh.
      const bool known =
          in_guidance == edit.label->provenance && (!camera::HasPixel(edit.label->provenance) ||
                                                    (guidance_->labels().Get(edit.key) - edit.label->px).norm() == 0);
      if (!known) put.push_back({edit.key.marker, edit.key.camera, edit.label->px, edit.label->provenance});
    } else {
      labels_.erase(index);
      if (in_guidance) cleared.emplace_back(edit.key.marker, edit.key.camera);
    }
  }
  guidance_->RemoveFrameLabels(cleared);
  guidance_->PutFrameLabels(put);
  ScheduleReplay();
  emit labelsChanged(frame_);
  return true;
}

void WorkbenchDocument::SyncGuidance(const LabelKey& key) {
  const std::optional<session::Label> label = LabelAt(key);
  if (label) guidance_->Put(key, label->px, label->provenance);
  else if (guidance_->provenance(key.marker, key.camera)) guidance_->Remove(key);
}

util::Expected<std::int64_t> WorkbenchDocument::SaveRun(const session::SavedRun& run) { return project_.SaveRun(run); }

util::Status WorkbenchDocument::SaveGpdm(const exporting::ProjectGpdm& gpdm) {
  return exporting::SaveProjectGpdm(project_, gpdm);
}

}  // namespace chiro::gui
