// The main window's menus and the small dialogs they open (shortcuts,
// settings, open, recent projects). The shortcut list is built from the menus
// themselves, so it cannot go stale.
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>
#include <QTextBrowser>
#include <QUndoGroup>
#include <QVBoxLayout>

#include "app/gui/demo_builder.h"
#include "app/gui/main_window.h"
#include "app/gui/new_project_dialog.h"
#include "app/gui/selfcal_wizard.h"
#include "app/gui/skeleton_dock.h"
#include "widgets/camera_grid.h"

namespace chiro::gui {
namespace {

constexpr int kMaxRecent = 8;

}  // namespace

void MainWindow::BuildMenus() {
  auto* group = new QUndoGroup(this);
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New project…"), QKeySequence::New, this, [this] {
    NewProjectDialog dialog(this);
    if (dialog.exec() == QDialog::Accepted) OpenProject(dialog.created_path());
  });
  file->addAction(tr("&Open project…"), QKeySequence::Open, this, &MainWindow::OpenDialog);
  file->addAction(tr("Open the &demo"), this, &MainWindow::OpenDemo);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  RebuildRecentMenu();
  file->addSeparator();
  QMenu* exports = file->addMenu(tr("&Export"));
  auto add_export = [&](const QString& name, exporting::ExportKind kind, const QString& filter, const QString& suffix) {
    exports->addAction(name, this, [this, kind, filter, suffix] {
      if (!document_) return;
      const QString path = QFileDialog::getSaveFileName(this, tr("Export"), QString("export.%1").arg(suffix), filter);
      if (!path.isEmpty()) Export(kind, path);
    });
  };
  add_export(tr("3D markers as &TRC (OpenSim)…"), exporting::ExportKind::kTrc, tr("TRC files (*.trc)"), "trc");
  add_export(tr("3D markers as &C3D…"), exporting::ExportKind::kC3d, tr("C3D files (*.c3d)"), "c3d");
  add_export(tr("Joint &angles of the latest run (CSV)…"), exporting::ExportKind::kAngles, tr("CSV files (*.csv)"),
             "csv");
  add_export(tr("&Labels as DLTdv xypts…"), exporting::ExportKind::kXypts, tr("CSV files (*.csv)"), "csv");
  exports->addSeparator();
  exports->addAction(tr("Camera &grid as PNG…"), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save the camera grid"), "grid.png", tr("PNG images (*.png)"));
    if (!path.isEmpty()) SaveGridImage(path);
  });
  file->addSeparator();
  file->addAction(tr("&Calibrate from a moving light…"), this, &MainWindow::ShowSelfCalibration);
  file->addSeparator();
  file->addAction(tr("&Settings…"), this, &MainWindow::ShowSettings);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = group->createUndoAction(this, tr("&Undo"));
  undo_action_->setShortcut(QKeySequence::Undo);
  redo_action_ = group->createRedoAction(this, tr("&Redo"));
  redo_action_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo_action_);
  edit->addAction(redo_action_);
  edit->addSeparator();
  edit->addAction(tr("&Accept prediction (this camera)"), QKeySequence(Qt::Key_A), this, [this] {
    if (document_) document_->AcceptPrediction(MarkerIndex(document_->current_marker()), CameraIndex(ActiveCamera()));
  });
  edit->addAction(tr("Accept prediction in &all cameras"), QKeySequence(Qt::SHIFT | Qt::Key_A), this, [this] {
    if (document_) document_->AcceptPredictionEverywhere(document_->current_marker());
  });
  // After N through the doubtful proposals, the one step that takes the rest, as the annotator counts it.
  edit->addAction(tr("Accept the &rest of the frame"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), this, [this] {
    if (!document_) return;
    const int accepted = document_->AcceptTheRest();
    status_->setText(tr("Accepted %1 labels: every doubtful proposal and shown prediction left in frame %2")
                         .arg(accepted)
                         .arg(document_->frame()));
  });
  edit->addAction(tr("&Delete label (this camera)"), QKeySequence::Delete, this, [this] {
    if (document_) document_->DeleteLabel(MarkerIndex(document_->current_marker()), CameraIndex(ActiveCamera()));
  });
  edit->addAction(tr("Mark &untrackable (this camera)"), QKeySequence(Qt::Key_U), this, [this] {
    if (document_) document_->MarkUntrackable(MarkerIndex(document_->current_marker()), CameraIndex(ActiveCamera()));
  });
  edit->addSeparator();
  edit->addAction(tr("Auto-&label frame"), QKeySequence(Qt::CTRL | Qt::Key_L), this, &MainWindow::AutoLabelFrame);
  edit->addAction(tr("&Track forward"), QKeySequence(Qt::Key_T), this, &MainWindow::StartTracking);
  edit->addAction(tr("&Stop tracking"), QKeySequence(Qt::Key_Escape), track_, &TrackForward::Stop);

  QMenu* go = menuBar()->addMenu(tr("&Go"));
  go->addAction(tr("&Next frame"), QKeySequence(Qt::Key_Right), this, [this] { StepFrame(1); });
  go->addAction(tr("&Previous frame"), QKeySequence(Qt::Key_Left), this, [this] { StepFrame(-1); });
  go->addAction(tr("Next &marker"), QKeySequence(Qt::Key_Down), this, [this] {
    if (document_) document_->SetCurrentMarker((document_->current_marker() + 1) % document_->num_markers());
  });
  go->addAction(tr("Previous m&arker"), QKeySequence(Qt::Key_Up), this, [this] {
    if (document_)
      document_->SetCurrentMarker((document_->current_marker() + document_->num_markers() - 1) %
                                  document_->num_markers());
  });
  go->addAction(tr("Next &unlabelled frame"), QKeySequence(Qt::Key_J), this, [this] {
    if (!document_) return;
    const int next = document_->NextIncompleteFrame(document_->frame());
    if (next >= 0) document_->SetFrame(next);
    else status_->setText(tr("Every frame is complete."));
  });
  go->addAction(tr("Next &doubtful proposal"), QKeySequence(Qt::Key_N), this, &MainWindow::NextDoubtful);
  go->addAction(tr("Next-best &click"), QKeySequence(Qt::Key_G), this, &MainWindow::GoToNextClick);
  play_action_ = go->addAction(tr("&Play / pause"), QKeySequence(Qt::Key_Space), this, &MainWindow::TogglePlay);
  play_action_->setCheckable(true);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto toggle = [&](const QString& name, QKeySequence key, bool widgets::OverlayVisibility::*flag) {
    QAction* action = view->addAction(name);
    action->setShortcut(key);
    action->setCheckable(true);
    action->setChecked(show_.*flag);
    connect(action, &QAction::toggled, this, [this, flag](bool on) {
      show_.*flag = on;
      RefreshOverlays();
    });
  };
  toggle(tr("&Labels"), QKeySequence(Qt::Key_L), &widgets::OverlayVisibility::labels);
  toggle(tr("&Predictions and ellipses"), QKeySequence(Qt::Key_P), &widgets::OverlayVisibility::predictions);
  toggle(tr("&Epipolar curves"), QKeySequence(Qt::Key_E), &widgets::OverlayVisibility::epipolar);
  toggle(tr("&Reprojection"), QKeySequence(Qt::Key_R), &widgets::OverlayVisibility::reprojection);
  toggle(tr("Marker &names"), QKeySequence(Qt::SHIFT | Qt::Key_N), &widgets::OverlayVisibility::names);
  toggle(tr("Next-best &click"), QKeySequence(Qt::SHIFT | Qt::Key_G), &widgets::OverlayVisibility::next_click);
  view->addSeparator();
  follow_action_ = view->addAction(tr("Follow the &bat (every camera)"));
  follow_action_->setShortcut(QKeySequence(Qt::Key_B));
  follow_action_->setCheckable(true);
  connect(follow_action_, &QAction::toggled, this, [this](bool on) {
    follower_.SetOn(on);
    follower_.Follow(*grid_);
  });
  auto zoom_by_hand = [this](double factor) {
    follower_.LeaveAlone(ActiveCamera());
    grid_->tile(ActiveCamera())->ZoomBy(factor);
  };
  view->addAction(tr("Zoom &in (this camera)"), QKeySequence(Qt::Key_Plus), this, [zoom_by_hand] { zoom_by_hand(1.5); });
  view->addAction(tr("Zoom &out (this camera)"), QKeySequence(Qt::Key_Minus), this,
                  [zoom_by_hand] { zoom_by_hand(1 / 1.5); });
  view->addAction(tr("Reset &zoom (all cameras)"), QKeySequence(Qt::Key_0), this, [this] {
    follow_action_->setChecked(false);  // else the next frame would zoom them again
    for (int k = 0; k < grid_->count(); ++k) grid_->tile(k)->ResetView();
  });
  QAction* magnifier = view->addAction(tr("&Magnifier"));
  magnifier->setShortcut(QKeySequence(Qt::Key_M));
  magnifier->setCheckable(true);
  connect(magnifier, &QAction::toggled, this, [this](bool on) {
    for (int k = 0; k < grid_->count(); ++k) grid_->tile(k)->SetMagnifier(on);
  });
  view->addAction(tr("&One camera / all cameras"), QKeySequence(Qt::Key_F), this, [this] {
    if (grid_->count()) grid_->ShowSingle(grid_->single() >= 0 ? -1 : ActiveCamera());
  });
  view->addSeparator();
  QAction* view3d = skeleton_dock_->toggleViewAction();
  view3d->setText(tr("&3D view"));
  view3d->setShortcut(QKeySequence(Qt::Key_F3));
  view->addAction(view3d);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts"), QKeySequence::HelpContents, this, &MainWindow::ShowShortcuts);
  help->addAction(tr("&About ChiroTrack"), this, [this] {
    QMessageBox::about(this, tr("About ChiroTrack"),
                       tr("<b>ChiroTrack</b> %1<p>Hand labelling of bat flight filmed by many cameras, guided by "
                          "the ISC unscented Kalman filter of Bender et al. (2018).</p>")
                           .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::ShowShortcuts() {
  QString html = "<table cellpadding=3>";
  for (QAction* menu : menuBar()->actions()) {
    if (!menu->menu()) continue;
    for (QAction* action : menu->menu()->actions()) {
      if (action->shortcut().isEmpty()) continue;
      html += QString("<tr><td><b>%1</b></td><td>%2</td></tr>")
                  .arg(action->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                       action->text().remove('&').toHtmlEscaped());
    }
  }
  html +=
      tr("<tr><td><b>Left click</b></td><td>label the current marker here</td></tr>"
         "<tr><td><b>Left drag a label</b></td><td>move it</td></tr>"
         "<tr><td><b>Wheel</b></td><td>zoom about the cursor</td></tr>"
         "<tr><td><b>Right or middle drag</b></td><td>pan (when zoomed)</td></tr>"
         "<tr><td><b>Double click a tile's name</b></td><td>this camera alone / all cameras</td></tr>"
         "<tr><td><b>3D view: left drag</b></td><td>orbit (Shift: pan)</td></tr>"
         "<tr><td><b>3D view: middle drag</b></td><td>pan</td></tr>"
         "<tr><td><b>3D view: right drag or wheel</b></td><td>zoom</td></tr></table>");
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Keyboard shortcuts"));
  auto* layout = new QVBoxLayout(&dialog);
  auto* text = new QTextBrowser(&dialog);
  text->setHtml(html);
  layout->addWidget(text);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  dialog.resize(520, 600);
  dialog.exec();
}

bool MainWindow::Export(exporting::ExportKind kind, const QString& path) {
  if (!document_) return false;
  const auto wrote = exporting::ExportProject(document_->project(), kind, path.toStdString());
  if (!wrote) {
    Report(tr("Export"), QString::fromStdString(wrote.error().message));
    return false;
  }
  status_->setText(tr("Wrote %1: %2").arg(path, QString::fromStdString(*wrote)));
  return true;
}

bool MainWindow::SaveGridImage(const QString& path) {
  if (!grid_->grab().save(path, "PNG")) {
    Report(tr("Save image"), tr("Cannot write %1").arg(path));
    return false;
  }
  status_->setText(tr("Wrote %1").arg(path));
  return true;
}

// A window of its own beside the workbench: detection and calibration take minutes, and the grid stays usable.
void MainWindow::ShowSelfCalibration() {
  if (!document_) return Report(tr("Calibrate from a moving light"), tr("Open a project first: the calibration is for its cameras."));
  if (selfcal_) {
    selfcal_->raise();
    selfcal_->activateWindow();
    return;
  }
  std::vector<int> offsets;
  for (const session::CameraSource& source : document_->project().sources()) offsets.push_back(source.frame_offset);
  selfcal_ = new SelfCalWizard(document_->project().path(), document_->project().calibration(), offsets, this);
  selfcal_->setAttribute(Qt::WA_DeleteOnClose);
  connect(selfcal_, &QObject::destroyed, this, [this] { selfcal_ = nullptr; });
  connect(selfcal_, &SelfCalWizard::saved, this, [this](const QString& path) {
    selfcal_->close();
    OpenProject(path);  // every view and the guidance with the new cameras
    status_->setText(tr("Calibration saved into the project and reopened with it"));
  });
  selfcal_->show();
}

void MainWindow::ShowSettings() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Settings"));
  auto* form = new QFormLayout(&dialog);
  auto* cache = new QSpinBox(&dialog);
  cache->setRange(64, 65536);
  cache->setSuffix(" MiB");
  cache->setValue(QSettings().value("video/cache_mib", 2048).toInt());
  form->addRow(tr("Decoded-frame cache (next open)"), cache);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() == QDialog::Accepted) QSettings().setValue("video/cache_mib", cache->value());
}

void MainWindow::OpenDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr("ChiroTrack projects (*.chiro)"));
  if (!path.isEmpty()) OpenProject(path);
}

void MainWindow::OpenDemo() {
  const QString path = EnsureDemoWithProgress(this);
  if (!path.isEmpty()) OpenProject(path);
}

void MainWindow::AddRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recent", recent);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& path : recent) recent_menu_->addAction(path, this, [this, path] { OpenProject(path); });
  recent_menu_->setEnabled(!recent.isEmpty());
}

}  // namespace chiro::gui
