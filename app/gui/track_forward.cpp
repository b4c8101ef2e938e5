#include "app/gui/track_forward.h"

#include "app/gui/workbench_document.h"

namespace chiro::gui {
namespace {

constexpr int kWaitMs = 5;

}  // namespace

TrackForward::TrackForward(QObject* parent) : QObject(parent) {
  timer_.setInterval(0);  // whenever the event queue is empty: paints and keys go first
  connect(&timer_, &QTimer::timeout, this, &TrackForward::Tick);
}

void TrackForward::Start(WorkbenchDocument* document, int max_frames) {
  document_ = document;
  max_frames_ = max_frames;
  step_next_ = true;
  frame_ms_.clear();
  auto_label_ms_.clear();
  timer_.start(0);
}

void TrackForward::Stop() {
  if (running()) Finish(End::kStopped, tr("Track forward stopped at frame %1").arg(document_->frame()));
}

void TrackForward::Tick() {
  WorkbenchDocument& doc = *document_;
  if (step_next_) {
    if (doc.frame() + 1 >= doc.num_frames()) return Finish(End::kLastFrame, tr("Tracked to the last frame"));
    step_next_ = false;
    frame_start_ = std::chrono::steady_clock::now();
    doc.SetFrame(doc.frame() + 1);  // a prefetched frame is ready at once: labelled before the grid repaints
  }
  // Decoding, or the filter catching up: look again shortly, leaving the cores to them meanwhile.
  timer_.setInterval(doc.FrameReady() ? 0 : kWaitMs);
  if (timer_.interval() > 0) return;
  const labelling::AutoLabelResult& result = doc.AutoLabel();
  frame_ms_.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start_).count());
  auto_label_ms_.push_back(result.ms);
  emit progress(frames_done(), doc.frame(), result.labelled);
  if (result.doubtful > 0) {
    return Finish(End::kDoubtful,
                  tr("Frame %1 has %2 doubtful proposals: N goes through them").arg(doc.frame()).arg(result.doubtful));
  }
  if (result.labelled == 0) return Finish(End::kNothingLabelled, tr("Nothing to label in frame %1").arg(doc.frame()));
  if (frames_done() >= max_frames_) return Finish(End::kLimit, tr("Tracked %1 frames").arg(frames_done()));
  step_next_ = true;
}

void TrackForward::Finish(End end, const QString& message) {
  timer_.stop();
  emit finished(end, message);
}

}  // namespace chiro::gui
