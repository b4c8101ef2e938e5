// chirotrack --benchmark: the workbench's own timings on the open project,
// measured the way a person meets them (a change, then every visible tile
// repainted with its new frame and overlays), printed as JSON.
//   step    next frame until every tile shows it (the 50 ms target);
//   play    frames per second of uninterrupted stepping (the 20 fps target);
//   jump    a random frame until every tile shows it (the 1 s target);
//   click   a label click until every tile's predictions are rebuilt and
//           repainted (the 30 ms target); each click is undone afterwards;
//   track_forward  Track forward from the last labelled frame, every frame
//           stepped to, auto-labelled and shown (the 10 frames/s target); where
//           it stops at doubtful proposals the benchmark starts it again (they
//           stay unlabelled); undone afterwards. With the labels and the
//           doubtful proposals of each frame, so a lost wing shows as a drop.
// The workbench runs it on a scratch copy of the project (main.cpp): a run
// killed before its undo leaves the project as it was.
#pragma once

#include <nlohmann/json.hpp>

namespace chiro::gui {

class MainWindow;

struct GuiBenchmarkOptions {
  int steps = 40;
  int jumps = 10;
  int clicks = 20;
  int tracked_frames = 60;  // past the flapping prior's first fit (38 labelled frames), which once lost the wing
  bool track_forward_only = false;  // from a cold start: nothing stepped to or decoded ahead before
  unsigned seed = 1;
};

nlohmann::json RunGuiBenchmark(MainWindow& window, const GuiBenchmarkOptions& options = {});

}  // namespace chiro::gui
