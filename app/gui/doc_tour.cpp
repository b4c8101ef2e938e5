#include "app/gui/doc_tour.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QThread>
#include <cstdio>
#include <functional>

#include "app/gui/demo_builder.h"
#include "app/gui/gpdm_dock.h"
#include "app/gui/main_window.h"
#include "app/gui/plots_dock.h"
#include "app/gui/skeleton_dock.h"
#include "app/gui/tuning_dock.h"
#include "core/demo/demo_project.h"

namespace chiro::gui {
namespace {

bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_ms) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(10);
  }
  return true;
}

void Settle() { WaitFor([] { return false; }, 400); }  // layouts and deferred repaints

}  // namespace

int RunDocTour(MainWindow& window, const QString& out_dir) {
  auto fail = [](const QString& why) {
    std::fprintf(stderr, "chirotrack --doc-tour: %s\n", qPrintable(why));
    return 2;
  };
  demo::DemoOptions options;
  options.labelled_frames = 120;  // every frame: the runs have labels to follow throughout
  const QString folder = DemoFolder() + "-tour";
  std::fprintf(stderr, "chirotrack --doc-tour: the demo, labelled in every frame, in %s\n", qPrintable(folder));
  const auto project = demo::EnsureDemoProject(folder.toStdString(), options);
  if (!project) return fail(QString::fromStdString(project.error().message));
  QDir().mkpath(out_dir);
  window.SetScripted(true);
  window.resize(1600, 950);
  window.show();
  if (!window.OpenProject(QString::fromStdString(*project))) return fail("cannot open " + QString::fromStdString(*project));
  WorkbenchDocument& doc = *window.document();

  TuningDock& tuning = *window.tuning_dock();
  tuning.show();
  tuning.raise();
  for (const char* method : {"isc", "ci"}) {  // stored once; a later tour reuses them
    bool stored = false;
    for (int i = 0; i < tuning.runs_list()->count(); ++i) stored = stored || tuning.runs_list()->item(i)->text().contains(QString(" · %1 · ").arg(method));
    if (stored) continue;
    tuning.method_box()->setCurrentText(method);
    tuning.findChild<QLineEdit*>()->setText(method);
    const int before = tuning.runs_list()->count();
    tuning.RunOverSequence();
    if (!WaitFor([&] { return !tuning.running() && tuning.runs_list()->count() > before; }, 600000))
      return fail("the " + QString(method) + " run did not finish: " + tuning.status()->text());
  }
  for (int i = 0; i < tuning.runs_list()->count(); ++i) tuning.runs_list()->item(i)->setCheckState(Qt::Checked);

  GpdmDock& gpdm = *window.gpdm_dock();
  gpdm.show();
  gpdm.raise();
  gpdm.SetFrameRange(15, doc.num_frames() - 1);  // after the filter has settled
  gpdm.Train();
  if (!WaitFor([&] { return !gpdm.running(); }, 600000) || !gpdm.model()) return fail("training: " + gpdm.status()->text());
  const QString trained = gpdm.status()->text();
  gpdm.Sample();
  if (!WaitFor([&] { return !gpdm.running(); }, 600000)) return fail("sampling: " + gpdm.status()->text());
  std::fprintf(stderr, "chirotrack --doc-tour: %s\n%s\n", qPrintable(trained), qPrintable(gpdm.status()->text()));
  doc.SetFrame(40);
  window.ShowCameraAlone(4);  // one camera: the docks are the subject
  window.ZoomOnTheBat(3);
  gpdm.colouring_box()->setCurrentIndex(1);
  gpdm.scrub_slider()->setValue(72);  // frame 87: a third of a wingbeat from frame 40
  if (!WaitFor([&] { return window.VisibleFramesShown(); }, 120000)) return fail("the frames did not decode");
  Settle();

  bool written = true;
  auto save = [&](const QImage& image, const char* name) {
    const QString file = out_dir + "/" + name;
    written = image.save(file) && written;
    std::printf("%s\n", qPrintable(file));
  };
  window.skeleton_dock()->RefreshNow();
  window.skeleton_dock()->view()->ShowPreset(widgets::ViewPreset::kFront);  // the flapping shows head-on
  Settle();
  save(window.grab().toImage().scaledToWidth(1200, Qt::SmoothTransformation), "workbench-gpdm.png");
  save(gpdm.grab().toImage(), "gpdm-dock.png");
  save(window.skeleton_dock()->view()->Snapshot(), "view3d-compare.png");

  tuning.raise();
  PlotsDock& plots = *window.plots_dock();
  plots.setFloating(true);  // a picture of its own size
  plots.show();
  plots.resize(760, 540);
  Settle();
  save(tuning.grab().toImage(), "estimator-dock.png");
  plots.SetDof(doc.skeleton().num_dof() - 4);  // a joint of the wing's outer group
  plots.ShowTab(PlotsDock::kAngles);
  Settle();
  save(plots.grab().toImage(), "plot-angles.png");
  plots.SetCamera(4);
  plots.ShowTab(PlotsDock::kReprojection);
  Settle();
  save(plots.grab().toImage(), "plot-reprojection.png");
  plots.ShowTab(PlotsDock::kResiduals);
  Settle();
  save(plots.grab().toImage(), "plot-residuals.png");
  return written ? 0 : fail("cannot write the pictures in " + out_dir);
}

}  // namespace chiro::gui
