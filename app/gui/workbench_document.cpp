#include "app/gui/workbench_document.h"

#include <QMetaObject>
#include <algorithm>
#include <filesystem>

#include "app/gui/label_command.h"
#include "core/export/flight_gpdm.h"
#include "core/session/project_setup.h"
#include "core/video/blob_centroid.h"
#include "core/video/frame_source.h"
#include "widgets/overlay_geometry.h"

namespace chiro::gui {
namespace {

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

labelling::Provenance ForGuidance(session::LabelProvenance provenance) {
  switch (provenance) {
    case session::LabelProvenance::kAcceptedPrediction: return labelling::Provenance::kAcceptedPrediction;
    case session::LabelProvenance::kUntrackable: return labelling::Provenance::kAbsent;
    default: return labelling::Provenance::kManual;  // a person's or an import's position
  }
}

constexpr double kUnguidedSnapRadiusPx = 4;
constexpr int kReplayFramesPerEvent = 16;  // ~50 ms of ISC steps

}  // namespace

WorkbenchDocument::WorkbenchDocument(session::Project project) : project_(std::move(project)) {
  // The replay waits for the shown frame's decoding: on two cores the two
  // would otherwise share them and a jump would show its frames later.
  replay_timer_.setInterval(10);
  connect(&replay_timer_, &QTimer::timeout, this, [this] {
    for (int k = 0; k < num_cameras(); ++k)
      if (!loader_->IsSettled(k, frame_)) return;
    if (!guidance_->ContinueReplay(kReplayFramesPerEvent)) return;
    replay_timer_.stop();
    emit labelsChanged(frame_);
  });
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
      doc->camera_problems_[static_cast<size_t>(k)] =
          QString("%1 has %2 frames; the project recorded %3").arg(QString::fromStdString(source.path))
              .arg((*opened)->frame_count()).arg(source.frame_count);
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
  doc->guidance_ = std::make_unique<labelling::LabellingSession>(doc->skeleton(), doc->cameras(), doc->num_frames_, guidance);
  doc->slots_done_.assign(static_cast<size_t>(doc->num_frames_), 0);
  for (int f = 0; f < doc->num_frames_; ++f) {
    auto labels = doc->project_.LabelsInFrame(f);
    if (!labels) return labels.error();
    for (const session::Label& label : *labels) {
      doc->labels_[doc->Index({label.frame, label.camera, label.marker})] = label;
      doc->guidance_->Put(label.frame, label.marker, label.camera, label.px, ForGuidance(label.provenance));
      ++doc->slots_done_[static_cast<size_t>(f)];
    }
  }
  doc->guidance_->StartFilterFromLabels();

  doc->loader_ = std::make_unique<video::FrameLoader>(std::move(sources), loader_options);
  WorkbenchDocument* self = doc.get();
  doc->loader_->on_ready([self](int camera, int frame) {
    // From a decoding thread: only the shown frame wakes the UI (prefetched ones
    // are found in the cache later); hop to the document's thread, dropped if it is gone.
    if (frame != self->shown_frame_.load()) return;
    QMetaObject::invokeMethod(self, [self, camera, frame] { emit self->frameDecoded(camera, frame); },
                              Qt::QueuedConnection);
  });
  doc->SetFrame(0);
  return doc;
}

std::int64_t WorkbenchDocument::Index(const LabelKey& key) const {
  return (static_cast<std::int64_t>(key.frame) * num_cameras() + key.camera) * num_markers() + key.marker;
}

void WorkbenchDocument::SetFrame(int frame) {
  frame = std::clamp(frame, 0, num_frames_ - 1);
  if (frame == frame_) return;
  if (frame_ >= 0) guidance_->EndFrame();
  frame_ = frame;
  shown_frame_ = frame;
  loader_->SetCurrentFrame(frame);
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

std::optional<session::Label> WorkbenchDocument::LabelAt(int frame, int camera, int marker) const {
  const auto found = labels_.find(Index({frame, camera, marker}));
  if (found == labels_.end()) return std::nullopt;
  return found->second;
}

bool WorkbenchDocument::Flagged(int frame, int camera, int marker) const {
  return flagged_.count(Index({frame, camera, marker})) > 0;
}

std::vector<camera::PixelObservation> WorkbenchDocument::Observations(int frame, int marker) const {
  std::vector<camera::PixelObservation> seen;
  for (int k = 0; k < num_cameras(); ++k) {
    const auto label = LabelAt(frame, k, marker);
    if (label && label->provenance != session::LabelProvenance::kUntrackable) seen.push_back({k, label->px});
  }
  return seen;
}

std::optional<Eigen::Vector3d> WorkbenchDocument::TriangulateLabels(int frame, int marker) const {
  const std::vector<camera::PixelObservation> seen = Observations(frame, marker);
  if (seen.size() < 2) return std::nullopt;
  const camera::TriangulatedPoint point = camera::Triangulate(cameras(), seen);
  if (!point.valid) return std::nullopt;
  return point.x_in_world;
}

float WorkbenchDocument::Completeness(int frame) const {
  return static_cast<float>(slots_done_[static_cast<size_t>(frame)]) / static_cast<float>(num_cameras() * num_markers());
}

int WorkbenchDocument::NextIncompleteFrame(int after) const {
  for (int i = 1; i <= num_frames_; ++i) {
    const int f = (after + i) % num_frames_;
    if (slots_done_[static_cast<size_t>(f)] < num_cameras() * num_markers()) return f;
  }
  return -1;
}

bool WorkbenchDocument::ApplyLabel(const LabelKey& key, const std::optional<session::Label>& label, bool flagged) {
  const util::Status written = label ? project_.SetLabel(*label) : project_.RemoveLabel(key.frame, key.camera, key.marker);
  if (!written) {
    emit problem(QString::fromStdString(written.error().message));
    return false;
  }
  const std::int64_t index = Index(key);
  const bool had = labels_.count(index) > 0;
  if (flagged && label) flagged_.insert(index); else flagged_.erase(index);
  if (label) {
    labels_[index] = *label;
    guidance_->Put(key.frame, key.marker, key.camera, label->px, ForGuidance(label->provenance));
  } else {
    labels_.erase(index);
    guidance_->Put(key.frame, key.marker, key.camera, Eigen::Vector2d::Zero(), labelling::Provenance::kNone);
  }
  slots_done_[static_cast<size_t>(key.frame)] += (label ? 1 : 0) - (had ? 1 : 0);
  ScheduleReplay();
  emit labelsChanged(key.frame);
  return true;
}

void WorkbenchDocument::PushEdit(const LabelKey& key, std::optional<session::Label> after, const QString& text,
                                 bool flagged) {
  undo_.push(new LabelCommand(this, key, {LabelAt(key.frame, key.camera, key.marker), Flagged(key.frame, key.camera, key.marker)},
                              {std::move(after), flagged}, text));
}

std::optional<Eigen::Vector2d> WorkbenchDocument::Snap(int camera, const Eigen::Vector2d& px,
                                                      const labelling::Prediction& prediction) {
  const auto image = loader_->Get(camera, frame_);
  if (!image) return std::nullopt;
  const bool guided = prediction.shown && prediction.cov_px2.trace() > 0;
  const Eigen::Matrix2d search = guided ? prediction.cov_px2 : Eigen::Matrix2d::Identity() * kUnguidedSnapRadiusPx *
                                                                   kUnguidedSnapRadiusPx / widgets::kChi2TwoDof95;
  return video::BlobCentroid(*image, px, search, widgets::kChi2TwoDof95);
}

session::Label WorkbenchDocument::NewLabel(int camera, int marker, const Eigen::Vector2d& px,
                                          session::LabelProvenance provenance, const labelling::Prediction& prediction) {
  session::Label label{frame_, camera, marker, px, provenance, {}};
  if (snap_) {
    if (const auto snapped = Snap(camera, px, prediction)) {
      label.px = *snapped;
      label.provenance = session::LabelProvenance::kSnapped;
    }
  }
  return label;
}

QString WorkbenchDocument::MarkerName(int marker) const {
  return QString::fromStdString(skeleton().markers()[static_cast<size_t>(marker)].name);
}

void WorkbenchDocument::ClickLabel(int camera, const Eigen::Vector2d& px) {
  const int marker = current_marker_;
  const labelling::Prediction prediction = PredictionAt(camera, marker);  // before this click corrects it
  const session::Label label = NewLabel(camera, marker, px, session::LabelProvenance::kManual, prediction);
  const LabelKey key{frame_, camera, marker};
  const bool gated = prediction.shown && prediction.cov_px2.trace() > 0 &&
                     widgets::MahalanobisSquared(label.px - prediction.mean_px, prediction.cov_px2) > widgets::kChi2TwoDof99;
  PushEdit(key, label, tr("Label %1 in %2").arg(MarkerName(marker), QString::fromStdString(cameras()[static_cast<size_t>(camera)].name())),
           gated);
  if (auto_advance_) Advance();
}

void WorkbenchDocument::Advance() { SetCurrentMarker((current_marker_ + 1) % num_markers()); }

void WorkbenchDocument::MoveLabel(int camera, int marker, const Eigen::Vector2d& px) {
  auto label = LabelAt(frame_, camera, marker);
  if (!label) return;
  label->px = px;
  label->provenance = session::LabelProvenance::kManual;  // a deliberate move: no longer flagged
  PushEdit({frame_, camera, marker}, label, tr("Move %1").arg(MarkerName(marker)));
}

void WorkbenchDocument::DeleteLabel(int camera, int marker) {
  if (!LabelAt(frame_, camera, marker)) return;
  PushEdit({frame_, camera, marker}, std::nullopt, tr("Delete %1").arg(MarkerName(marker)));
}

void WorkbenchDocument::MarkUntrackable(int camera, int marker) {
  session::Label label{frame_, camera, marker, Eigen::Vector2d::Zero(), session::LabelProvenance::kUntrackable, {}};
  PushEdit({frame_, camera, marker}, label, tr("Mark %1 untrackable").arg(MarkerName(marker)));
}

bool WorkbenchDocument::AcceptPrediction(int camera, int marker) {
  const labelling::Prediction prediction = PredictionAt(camera, marker);
  if (!prediction.shown || LabelAt(frame_, camera, marker)) return false;
  PushEdit({frame_, camera, marker},
           NewLabel(camera, marker, prediction.mean_px, session::LabelProvenance::kAcceptedPrediction, prediction),
           tr("Accept %1").arg(MarkerName(marker)));
  return true;
}

int WorkbenchDocument::AcceptPredictionEverywhere(int marker) {
  // The predictions are taken as they stand before any of them corrects the filter.
  std::vector<std::pair<int, labelling::Prediction>> shown;
  for (int k = 0; k < num_cameras(); ++k)
    if (PredictionAt(k, marker).shown && !LabelAt(frame_, k, marker)) shown.emplace_back(k, PredictionAt(k, marker));
  if (shown.empty()) return 0;
  auto* all = new QUndoCommand(tr("Accept %1 in %2 cameras").arg(MarkerName(marker)).arg(shown.size()));
  for (const auto& [k, prediction] : shown) {
    new LabelCommand(this, {frame_, k, marker}, {},
                     {NewLabel(k, marker, prediction.mean_px, session::LabelProvenance::kAcceptedPrediction, prediction)},
                     QString(), all);
  }
  undo_.push(all);
  return static_cast<int>(shown.size());
}

util::Expected<std::int64_t> WorkbenchDocument::SaveRun(const session::SavedRun& run) { return project_.SaveRun(run); }

util::Status WorkbenchDocument::SaveGpdm(const exporting::ProjectGpdm& gpdm) {
  return exporting::SaveProjectGpdm(project_, gpdm);
}

}  // namespace chiro::gui
