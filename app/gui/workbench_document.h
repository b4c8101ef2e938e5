// The open project as the workbench edits it: labels in memory and in the
// project file, the labelling guidance (ISC predictions), the frame loader,
// the current frame and marker, and the undo stack.
//
// Every label edit is a LabelCommand on the undo stack; its redo and undo call
// ApplyLabel, the one write path: the project file first (its own transaction,
// so a crash loses at most that edit), then memory and the guidance. The
// document never waits on a decode: frames arrive through frameDecoded. The
// filter replays at most 16 frames per event (after a jump, or an edit of an
// earlier frame), and only once the shown frame is decoded, so the window stays
// responsive; until it has caught up the frame is guided by reprojection, then
// labelsChanged brings its predictions. Labels are addressed by
// camera::LabelKey (frame, marker, camera), with typed indices. Runs and the
// GPDM model are saved through the document too; it gives the project out only
// to read.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <QUndoStack>
#include <atomic>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "app/gui/guidance_prior.h"
#include "core/camera/label_key.h"
#include "core/camera/triangulation.h"
#include "core/labelling/auto_label.h"
#include "core/labelling/labelling_session.h"
#include "core/session/project.h"
#include "core/util/expected.h"
#include "core/video/frame_loader.h"

namespace chiro::exporting {
struct ProjectGpdm;
}  // namespace chiro::exporting

namespace chiro::gui {

using camera::CameraIndex;
using camera::FrameIndex;
using camera::LabelKey;
using camera::MarkerIndex;

class WorkbenchDocument : public QObject {
  Q_OBJECT

 public:
  // Problems with the videos (missing, unreadable, lengths that disagree) are
  // not fatal: they are listed in source_problems() and those tiles stay empty.
  static util::Expected<std::unique_ptr<WorkbenchDocument>> Open(const std::string& project_path,
                                                                 video::LoaderOptions loader_options = {});
  ~WorkbenchDocument() override;

  // To read; what the workbench writes goes through the document (labels, runs, the GPDM).
  const session::Project& project() const { return project_; }
  const kinematics::Skeleton& skeleton() const { return project_.skeleton(); }
  const std::vector<camera::Camera>& cameras() const { return project_.calibration().cameras; }
  QUndoStack* undo_stack() { return &undo_; }
  video::FrameLoader& loader() { return *loader_; }
  const labelling::LabellingSession& guidance() const { return *guidance_; }
  GuidancePrior& guidance_prior() { return *guidance_prior_; }  // the guidance filter's flapping prior
  const std::vector<QString>& source_problems() const { return source_problems_; }
  QString CameraProblem(int camera) const { return camera_problems_[static_cast<size_t>(camera)]; }

  int frame() const { return frame_; }
  int num_frames() const { return num_frames_; }
  int num_cameras() const { return static_cast<int>(cameras().size()); }
  int num_markers() const { return static_cast<int>(skeleton().markers().size()); }
  int current_marker() const { return current_marker_; }
  int frame_offset(int camera) const { return project_.sources()[static_cast<size_t>(camera)].frame_offset; }

  void SetFrame(int frame);
  void SetCurrentMarker(int marker);
  void SetAutoAdvance(bool on) { auto_advance_ = on; }
  void SetSnap(bool on) { snap_ = on; }
  bool auto_advance() const { return auto_advance_; }
  bool snap() const { return snap_; }

  std::optional<session::Label> LabelAt(const LabelKey& key) const;
  bool Flagged(const LabelKey& key) const;  // outside its prediction's 99% ellipse when clicked
  // A marker's labels in one frame as pixel observations (untrackable marks left
  // out), and their triangulation (nullopt: fewer than two cameras, or it failed).
  std::vector<camera::PixelObservation> Observations(FrameIndex frame, MarkerIndex marker) const;
  std::optional<Eigen::Vector3d> TriangulateLabels(FrameIndex frame, MarkerIndex marker) const;
  // The current frame's prediction.
  const labelling::Prediction& PredictionAt(MarkerIndex marker, CameraIndex camera) const {
    return guidance_->prediction(marker, camera);
  }
  int DoneSlots(int frame) const { return slots_done_[static_cast<size_t>(frame)]; }  // labelled or untrackable
  float Completeness(int frame) const;       // done slots / all (marker, camera) slots
  int NextIncompleteFrame(int after) const;  // -1: none

  // What a person does in the current frame; each is one undo step.
  void ClickLabel(int camera, const Eigen::Vector2d& px);  // the current marker
  void MoveLabel(MarkerIndex marker, CameraIndex camera, const Eigen::Vector2d& px);
  void DeleteLabel(MarkerIndex marker, CameraIndex camera);
  void MarkUntrackable(MarkerIndex marker, CameraIndex camera);
  // A doubtful proposal of this slot is taken as its kAuto label; else the shown prediction (kAcceptedPrediction).
  bool AcceptPrediction(MarkerIndex marker, CameraIndex camera);
  int AcceptPredictionEverywhere(int marker);
  // Every slot of the frame still without a label, as A would take it: its doubtful proposal, else its shown
  // prediction. One undo step; returns how many. The annotator's one "accept the rest" (docs/labelling.md).
  int AcceptTheRest();

  // Auto-label frame: every unlabelled marker searched for in the current frame's decoded images
  // (core/labelling/auto_label.h); the labelled proposals become kAuto labels as one undo step. The outcome,
  // doubtful proposals included, stays to be shown (proposals()) until the frame changes.
  const labelling::AutoLabelResult& AutoLabel();
  const labelling::AutoLabelResult& proposals() const { return proposals_; }
  // This frame's doubtful proposal of a slot still without a label, or null.
  const labelling::Proposal* DoubtfulAt(MarkerIndex marker, CameraIndex camera) const;
  // The current frame can be auto-labelled now: every camera's image decoded (or known missing), the filter caught up.
  bool FrameReady() const;

  // The one write path, for LabelCommand. Returns false (and reports) when the file refused it.
  bool ApplyLabel(const LabelKey& key, const std::optional<session::Label>& label, bool flagged = false);
  // The same for many labels of the current frame (FrameLabelsCommand): one transaction (all or none stored) and
  // one refresh of the guidance.
  using FrameEdit = session::LabelEdit;
  bool ApplyFrameLabels(const std::vector<FrameEdit>& edits);

  // A run into the project file (its id), and the project's GPDM (replacing the one before).
  util::Expected<std::int64_t> SaveRun(const session::SavedRun& run);
  util::Status SaveGpdm(const exporting::ProjectGpdm& gpdm);

 signals:
  void frameChanged(int frame);
  void labelsChanged(int frame);  // labels or predictions of this frame changed
  void currentMarkerChanged(int marker);
  void frameDecoded(int camera, int frame);
  void problem(const QString& message);

 private:
  explicit WorkbenchDocument(session::Project project);
  std::int64_t Index(const LabelKey& key) const;
  void PushEdit(const LabelKey& key, std::optional<session::Label> after, const QString& text, bool flagged = false);
  LabelKey Here(MarkerIndex marker, CameraIndex camera) const { return {FrameIndex(frame_), marker, camera}; }
  std::optional<Eigen::Vector2d> Snap(CameraIndex camera, const Eigen::Vector2d& px,
                                      const labelling::Prediction& prediction);
  // A label of this frame at px, snapped to the blob (provenance "snapped") when snapping is on and finds one.
  session::Label NewLabel(const LabelKey& key, const Eigen::Vector2d& px, camera::LabelProvenance provenance,
                          const labelling::Prediction& prediction);
  // Accepting the slot's shown prediction: its label, or none when the prediction may not be accepted there.
  std::optional<session::Label> AcceptedPredictionLabel(const LabelKey& key);
  // Labels for slots of this frame that had none, as one undo step (one guidance refresh); text's last
  // placeholder takes how many. Returns how many.
  int PushAddedLabels(std::vector<FrameEdit> added, const QString& text);
  QString MarkerName(int marker) const;
  void Advance();
  void ScheduleReplay();  // continues a pending filter replay between events
  bool FrameSettled() const;  // every camera's image of the current frame decoded, failed or not filmed
  // The guidance's label of a slot of the current frame made to agree with memory's (after a refused write).
  void SyncGuidance(const LabelKey& key);

  session::Project project_;
  int num_frames_ = 0;
  int frame_ = -1;
  std::atomic<int> shown_frame_{-1};  // frame_, for the decoding threads
  int current_marker_ = 0;
  bool auto_advance_ = false;
  bool snap_ = false;
  std::unordered_map<std::int64_t, session::Label> labels_;
  std::unordered_set<std::int64_t> flagged_;
  std::vector<int> slots_done_;  // per frame: labelled or untrackable slots
  std::vector<QString> source_problems_, camera_problems_;
  labelling::AutoLabelResult proposals_;  // of the current frame
  QUndoStack undo_;
  QTimer replay_timer_;
  QTimer settle_timer_;  // asks again for the current frame's images pushed out of the cache
  std::unique_ptr<labelling::LabellingSession> guidance_;
  std::unique_ptr<GuidancePrior> guidance_prior_;  // after guidance_: its fit stops before the session goes
  std::unique_ptr<video::FrameLoader> loader_;     // last: its threads stop before the rest goes
};

}  // namespace chiro::gui
