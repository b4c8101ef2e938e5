// Edit > Track forward (T): DLTdv's autotrack done with the skeleton. From
// the current frame, taken as checked, it steps to the next and auto-labels
// it, and again, each frame its own undo step, until a frame has doubtful
// proposals (it stays there for the person to check, and T goes on from it),
// a frame where nothing could be labelled, the last frame, the frame limit,
// or Stop (Esc, or Cancel beside the progress bar). Auto-label frame (Ctrl+L)
// labels the current frame itself.
//
// It runs on the UI thread in slices, one step of the loop per timer event,
// not on a BackgroundJob: the loop reads and writes the labelling session and
// the project file, which are not shared between threads, and between its
// steps the window repaints and takes keys (Esc). A frame waits, without
// blocking, until every camera's image is decoded and the filter caught up.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <chrono>
#include <climits>
#include <vector>

namespace chiro::gui {

class WorkbenchDocument;

class TrackForward : public QObject {
  Q_OBJECT

 public:
  enum class End { kDoubtful, kNothingLabelled, kLastFrame, kLimit, kStopped };

  explicit TrackForward(QObject* parent = nullptr);

  // From the current frame on; the document must outlive the run (Stop first).
  void Start(WorkbenchDocument* document, int max_frames = INT_MAX);
  void Stop();  // at once: the frame being waited for is left unlabelled
  bool running() const { return timer_.isActive(); }
  int frames_done() const { return static_cast<int>(frame_ms_.size()); }
  // Per auto-labelled frame: from its step until its labels are in, wall time.
  const std::vector<double>& frame_ms() const { return frame_ms_; }
  const std::vector<double>& auto_label_ms() const { return auto_label_ms_; }  // AutoLabelFrame's own, per frame

 signals:
  void progress(int done, int frame, int labelled);
  void finished(End end, const QString& message);

 private:
  void Tick();
  void Finish(End end, const QString& message);

  QTimer timer_;
  WorkbenchDocument* document_ = nullptr;
  int max_frames_ = INT_MAX;
  bool step_next_ = true;  // the current frame is done: step before labelling again
  std::chrono::steady_clock::time_point frame_start_;
  std::vector<double> frame_ms_, auto_label_ms_;
};

}  // namespace chiro::gui
