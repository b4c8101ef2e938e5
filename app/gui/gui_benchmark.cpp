#include "app/gui/gui_benchmark.h"

#include <QApplication>
#include <chrono>
#include <ctime>
#include <random>

#include "app/gui/main_window.h"
#include "app/gui/skeleton_dock.h"
#include "core/util/statistics.h"
#include "widgets/camera_grid.h"

namespace chiro::gui {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Events until every visible tile has the frame.
void UntilShown(MainWindow& window) {
  while (!window.VisibleFramesShown()) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
}

// ... then one synchronous repaint.
void UntilShownAndPainted(MainWindow& window) {
  UntilShown(window);
  window.grid()->repaint();
}

// Until every camera's frame is in the cache (at most 2 s).
void WaitForPrefetch(MainWindow& window, int frame) {
  WorkbenchDocument& doc = *window.document();
  const auto start = Clock::now();
  auto cached = [&] {
    for (int k = 0; k < doc.num_cameras(); ++k)
      if (doc.CameraProblem(k).isEmpty() && !doc.loader().cache().Contains(k, frame)) return false;
    return true;
  };
  while (!cached() && MsSince(start) < 2000) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

nlohmann::json Summary(const std::vector<double>& ms) {
  if (ms.empty()) return {{"count", 0}};
  return {{"median_ms", util::Median(ms)}, {"max_ms", *std::max_element(ms.begin(), ms.end())}, {"count", ms.size()}};
}

// Track forward from frame 1 (the demo's last labelled frame) for `frames` frames, as the person starts it
// (again after each stop at doubtful proposals, leaving them), then undone.
nlohmann::json TrackForwardFigures(MainWindow& window, int frames) {
  WorkbenchDocument& doc = *window.document();
  TrackForward& track = *window.track_forward();
  const int undo_index = doc.undo_stack()->index();
  doc.SetFrame(std::min(1, doc.num_frames() - 1));
  UntilShownAndPainted(window);
  std::vector<double> frame_ms, auto_label_ms;
  std::vector<int> labelled, doubtful;
  QMetaObject::Connection counted = QObject::connect(&track, &TrackForward::progress, [&](int, int, int in_frame) {
    labelled.push_back(in_frame);
    doubtful.push_back(doc.proposals().doubtful);
  });
  int stops = 0;
  double wall_ms = 0;
  while (static_cast<int>(frame_ms.size()) < frames) {
    const auto start = Clock::now();
    track.Start(&doc, frames - static_cast<int>(frame_ms.size()));
    TrackForward::End end = TrackForward::End::kStopped;
    QMetaObject::Connection done =
        QObject::connect(&track, &TrackForward::finished, [&end](TrackForward::End e, const QString&) { end = e; });
    while (track.running()) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    QObject::disconnect(done);
    window.grid()->repaint();  // its last frame shown too
    wall_ms += MsSince(start);
    frame_ms.insert(frame_ms.end(), track.frame_ms().begin(), track.frame_ms().end());
    auto_label_ms.insert(auto_label_ms.end(), track.auto_label_ms().begin(), track.auto_label_ms().end());
    if (end != TrackForward::End::kDoubtful) break;
    ++stops;  // and on from there, as the person presses T again
  }
  QObject::disconnect(counted);
  doc.undo_stack()->setIndex(undo_index);
  if (frame_ms.empty()) return {{"frames", 0}};
  return {{"frames", frame_ms.size()},
          {"fps", 1000.0 * static_cast<double>(frame_ms.size()) / wall_ms},
          {"frame_median_ms", util::Median(frame_ms)},
          {"auto_label_median_ms", util::Median(auto_label_ms)},
          {"stops_at_doubtful", stops},
          {"labelled_per_frame", labelled},
          {"doubtful_per_frame", doubtful}};
}

}  // namespace

nlohmann::json RunGuiBenchmark(MainWindow& window, const GuiBenchmarkOptions& options) {
  WorkbenchDocument& doc = *window.document();
  const int frames = doc.num_frames();
  nlohmann::json out = {{"cameras", doc.num_cameras()}, {"frames", frames}};
  if (options.track_forward_only) {
    out["track_forward"] = TrackForwardFigures(window, options.tracked_frames);
    return out;
  }

  // Stepping as a labeller does: look (the prefetch catches up), then step.
  doc.SetFrame(0);
  UntilShownAndPainted(window);
  std::vector<double> step, set_frame, shown, view3d;
  const widgets::SkeletonView* view = window.skeleton_dock()->view();
  for (int i = 0; i < options.steps && i + 1 < frames; ++i) {
    WaitForPrefetch(window, doc.frame() + 1);
    const auto start = Clock::now();
    doc.SetFrame(doc.frame() + 1);
    set_frame.push_back(MsSince(start));
    UntilShown(window);
    shown.push_back(MsSince(start));
    const int renders = view->renders();
    window.grid()->repaint();
    step.push_back(MsSince(start));
    // The 3D view follows after the tiles (its dock's timer), when it is shown.
    if (view->isVisible()) {
      while (view->renders() == renders && MsSince(start) < 1000)
        QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
      view3d.push_back(MsSince(start));
    }
  }
  out["step"] = Summary(step);
  if (!view3d.empty()) out["step"]["view3d_median_ms"] = util::Median(view3d);
  out["step"]["shown_median_ms"] = util::Median(shown);
  out["step"]["guidance_and_overlays_median_ms"] = util::Median(set_frame);

  // Playing: back to back, as fast as the frames decode and paint.
  doc.SetFrame(0);
  UntilShownAndPainted(window);
  const auto play_start = Clock::now();
  const double ui_cpu_start = ThreadCpuMs();
  int played = 0;
  for (; played < options.steps && played + 1 < frames; ++played) {
    doc.SetFrame(doc.frame() + 1);
    UntilShownAndPainted(window);
  }
  out["play"] = {{"fps", 1000.0 * played / MsSince(play_start)},
                 {"ui_thread_cpu_ms_per_frame", (ThreadCpuMs() - ui_cpu_start) / std::max(1, played)}};

  std::mt19937 rng(options.seed);
  std::uniform_int_distribution<int> any_frame(0, frames - 1);
  std::vector<double> jump;
  for (int i = 0; i < options.jumps; ++i) {
    int target = any_frame(rng);
    if (target == doc.frame()) target = (target + frames / 2) % frames;
    const auto start = Clock::now();
    doc.SetFrame(target);
    UntilShownAndPainted(window);
    jump.push_back(MsSince(start));
  }
  out["jump"] = Summary(jump);

  // Clicks on the frame after the labelled ones, where the filter predicts.
  doc.SetFrame(std::min(2, frames - 1));
  UntilShownAndPainted(window);
  std::vector<double> click;
  for (int i = 0; i < options.clicks; ++i) {
    const int camera = i % doc.num_cameras(), marker = (i * 7) % doc.num_markers();
    doc.SetCurrentMarker(marker);
    const labelling::Prediction& p = doc.PredictionAt(MarkerIndex(marker), CameraIndex(camera));
    if (!p.shown || doc.LabelAt({FrameIndex(doc.frame()), MarkerIndex(marker), CameraIndex(camera)})) continue;
    const Eigen::Vector2d px = p.mean_px;
    window.grid()->repaint();
    const auto start = Clock::now();
    doc.ClickLabel(camera, px);
    window.grid()->repaint();
    click.push_back(MsSince(start));
    doc.undo_stack()->undo();
  }
  if (!click.empty()) out["click"] = Summary(click);
  out["track_forward"] = TrackForwardFigures(window, options.tracked_frames);
  return out;
}

}  // namespace chiro::gui
