// chirotrack: the ChiroTrack workbench.
//   chirotrack [PROJECT.chiro | --demo] [--frame N] [--camera K] [--zoom F]
//              [--screenshot FILE.png [--screenshot-3d FILE.png]] [--benchmark [--track-only N]]
//   chirotrack --doc-tour FOLDER   (the pictures of the tuning and latent guides)
// --screenshot opens the window, waits until every visible camera shows the
// frame, saves the whole window as a PNG and exits 0 (2 on failure).
// --benchmark prints the workbench's timings as JSON (gui_benchmark.h) and exits;
// it works on a scratch copy of the project, so the project keeps its labels.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>
#include <optional>

#include "app/gui/demo_builder.h"
#include "app/gui/doc_tour.h"
#include "app/gui/gui_benchmark.h"
#include "app/gui/main_window.h"
#include "app/gui/project_scratch_copy.h"
#include "app/gui/skeleton_dock.h"
#include "core/util/allocator.h"
#include "widgets/vtk_view.h"

int main(int argc, char** argv) {
  chiro::util::KeepLargeAllocationsInHeap();
  chiro::widgets::UseVtkSurfaceFormat();  // before the QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName("chirotrack");
  QApplication::setOrganizationName("ChiroTrack");
  QApplication::setApplicationVersion(CHIRO_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("ChiroTrack: hand labelling of bat flight, guided by the ISC filter");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "A ChiroTrack project (.chiro) to open");
  const QCommandLineOption demo("demo", "Build the demo project once (in the cache folder) and open it");
  const QCommandLineOption frame("frame", "Show this frame", "N", "0");
  const QCommandLineOption screenshot("screenshot", "Save a PNG of the window once the frames show, then exit", "FILE");
  const QCommandLineOption doc_tour("doc-tour", "Make the tuning and latent guides' pictures in FOLDER, then exit",
                                    "FOLDER");
  const QCommandLineOption screenshot_3d("screenshot-3d", "With --screenshot: also save a PNG of the 3D view", "FILE");
  const QCommandLineOption camera("camera", "Show this camera alone (1-based, natural order)", "K");
  const QCommandLineOption zoom("zoom", "Zoom the shown cameras by F about the bat (its labels and predictions)", "F");
  const QCommandLineOption benchmark("benchmark", "Print step, play, jump and click timings as JSON, then exit");
  const QCommandLineOption track_only(
      "track-only", "With --benchmark: time Track forward alone, for N frames, from a cold start", "N");
  parser.addOptions({demo, frame, screenshot, screenshot_3d, camera, zoom, benchmark, track_only, doc_tour});
  parser.process(app);

  chiro::gui::GuiBenchmarkOptions benchmark_options;
  if (parser.isSet(track_only)) {
    bool number = false;
    benchmark_options.tracked_frames = parser.value(track_only).toInt(&number);
    if (!number || benchmark_options.tracked_frames < 1) {
      std::fprintf(stderr, "chirotrack: --track-only wants a number of frames >= 1, not '%s'\n",
                   qPrintable(parser.value(track_only)));
      return 2;
    }
    benchmark_options.track_forward_only = true;
  }

  std::optional<chiro::gui::ProjectScratchCopy> benchmark_copy;  // outlives the window, which closes it
  chiro::gui::MainWindow window;
  if (parser.isSet(doc_tour)) return chiro::gui::RunDocTour(window, parser.value(doc_tour));
  const bool scripted = parser.isSet(screenshot) || parser.isSet(benchmark);
  window.SetScripted(scripted);
  QString project = parser.positionalArguments().value(0);
  if (parser.isSet(demo)) {
    project = chiro::gui::EnsureDemoWithProgress(&window);
    if (project.isEmpty()) return 2;
  }
  if (parser.isSet(benchmark) && !project.isEmpty()) {
    benchmark_copy.emplace(project);
    if (benchmark_copy->path().isEmpty()) {
      std::fprintf(stderr, "chirotrack: cannot copy the project for the benchmark: %s\n",
                   qPrintable(benchmark_copy->error()));
      return 2;
    }
    project = benchmark_copy->path();
  }
  window.show();
  if (!project.isEmpty() && !window.OpenProject(project) && scripted) return 2;
  if (window.document()) {
    window.document()->SetFrame(parser.value(frame).toInt());
    if (parser.isSet(camera)) window.ShowCameraAlone(parser.value(camera).toInt() - 1);
    if (parser.isSet(zoom)) window.ZoomOnTheBat(parser.value(zoom).toDouble());
  }
  if (!scripted) return QApplication::exec();
  if (parser.isSet(benchmark)) {
    if (!window.document()) return 2;
    std::printf("%s\n", chiro::gui::RunGuiBenchmark(window, benchmark_options).dump(2).c_str());
    return 0;
  }

  // Scripted: poll until the visible frames are painted, then grab the window.
  const QString file = parser.value(screenshot);
  QTimer poll;
  int waited_ms = 0;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    waited_ms += 50;
    if (window.VisibleFramesShown() || !window.document()) {
      window.skeleton_dock()->RefreshNow();  // not waiting for its timer
      QApplication::processEvents();
      const QString file_3d = parser.value(screenshot_3d);
      if (!window.grab().save(file) ||
          (!file_3d.isEmpty() && !window.skeleton_dock()->view()->Snapshot().save(file_3d))) {
        std::fprintf(stderr, "chirotrack: cannot write %s\n",
                     qPrintable(file_3d.isEmpty() ? file : file + " or " + file_3d));
        QApplication::exit(2);
      } else {
        QApplication::exit(0);
      }
    } else if (waited_ms > 120000) {
      std::fprintf(stderr, "chirotrack: the frames did not decode within 120 s\n");
      QApplication::exit(2);
    }
  });
  poll.start(50);
  return QApplication::exec();
}
