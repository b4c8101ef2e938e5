#include "app/gui/main_window.h"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QToolButton>
#include <QUndoGroup>
#include <QVBoxLayout>
#include <chrono>
#include <cstdio>

#include "app/gui/gpdm_dock.h"
#include "app/gui/plots_dock.h"
#include "app/gui/skeleton_dock.h"
#include "app/gui/tile_overlays.h"
#include "app/gui/tuning_dock.h"
#include "widgets/camera_grid.h"
#include "widgets/marker_list.h"
#include "widgets/timeline_strip.h"

namespace chiro::gui {
MainWindow::MainWindow() {
  setWindowTitle("ChiroTrack");
  grid_ = new widgets::CameraGrid(this);
  setCentralWidget(grid_);
  status_ = new QLabel(this);
  statusBar()->addWidget(status_, 1);
  BuildFrameBar();
  BuildTrackingBar();
  BuildDocks();
  BuildMenus();
  connect(grid_, &widgets::CameraGrid::tileClicked, this, [this](int camera, Eigen::Vector2d px) {
    last_camera_ = camera;
    if (document_) document_->ClickLabel(camera, px);
  });
  connect(grid_, &widgets::CameraGrid::tileHovered, this, [this](int camera) { last_camera_ = camera; });
  connect(grid_, &widgets::CameraGrid::tileViewMovedByHand, this, [this](int camera) { follower_.LeaveAlone(camera); });
  connect(grid_, &widgets::CameraGrid::labelMoved, this,
          [this](camera::MarkerIndex marker, camera::CameraIndex camera, Eigen::Vector2d px) {
            last_camera_ = camera.value;
            if (document_) document_->MoveLabel(marker, camera, px);
          });
  // Decoded frames arrive one camera at a time; handing them to the tiles in
  // batches (at most every 15 ms) repaints the window a few times per step, not 21.
  decoded_timer_.setSingleShot(true);
  decoded_timer_.setInterval(15);
  connect(&decoded_timer_, &QTimer::timeout, this, [this] {
    for (int camera : decoded_tiles_) RefreshTileImage(camera);
    decoded_tiles_.clear();
  });
  connect(&play_timer_, &QTimer::timeout, this, [this] {
    if (!document_ || document_->frame() + 1 >= document_->num_frames()) return TogglePlay();
    StepFrame(1);
  });
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  resize(settings.contains("window/geometry") ? size() : QSize(1600, 950));
  RefreshTitle();
}

// The docks are destroyed after the document (as children of the window): their
// jobs are abandoned first, so no finishing step reaches a document that has gone.
MainWindow::~MainWindow() {
  track_->Stop();
  tuning_dock_->SetDocument(nullptr);
  gpdm_dock_->SetDocument(nullptr, nullptr);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings().setValue("window/geometry", saveGeometry());
  QMainWindow::closeEvent(event);
}

bool MainWindow::OpenProject(const QString& path) {
  video::LoaderOptions options;
  options.cache_budget_bytes = static_cast<size_t>(QSettings().value("video/cache_mib", 2048).toInt()) << 20;
  auto opened = WorkbenchDocument::Open(path.toStdString(), options);
  if (!opened) {
    Report(tr("Open project"), QString::fromStdString(opened.error().message));
    return false;
  }
  play_timer_.stop();
  track_->Stop();                      // it steps the old document
  tuning_dock_->SetDocument(nullptr);  // its run's finishing step writes to the old document
  gpdm_dock_->SetDocument(nullptr, nullptr);
  // And every view of it: the compared runs' change (ConnectDocument) reached the plots while they still held
  // the old document, after it was destroyed.
  skeleton_dock_->SetDocument(nullptr, nullptr);
  plots_dock_->SetDocument(nullptr, nullptr);
  compared_runs_->SetDocument(nullptr);
  document_ = std::move(*opened);
  document_->SetAutoAdvance(QSettings().value("label/auto_advance", false).toBool());
  document_->SetSnap(QSettings().value("label/snap", false).toBool());
  ConnectDocument();
  AddRecent(path);
  grid_->SetCameraCount(document_->num_cameras());
  last_camera_ = 0;
  std::vector<widgets::MarkerRow> rows;
  for (int m = 0; m < document_->num_markers(); ++m) {
    const auto& marker = document_->skeleton().markers()[static_cast<size_t>(m)];
    rows.push_back({QString::fromStdString(marker.name),
                    document_->skeleton().links()[static_cast<size_t>(marker.link)].group - 1,
                    MarkerColour(document_->skeleton(), m)});
  }
  markers_->SetMarkers(rows);
  markers_->SetCurrentMarker(document_->current_marker());
  slider_->setRange(0, document_->num_frames() - 1);
  frame_box_->setRange(0, document_->num_frames() - 1);
  std::vector<float> completeness;
  for (int f = 0; f < document_->num_frames(); ++f) completeness.push_back(document_->Completeness(f));
  timeline_->SetCompleteness(completeness);
  ShowFrame(document_->frame());
  RefreshTitle();
  if (!document_->source_problems().empty()) {
    QStringList lines;
    for (const QString& line : document_->source_problems()) lines << line;
    Report(tr("Video problems"),
           tr("The project opened, but:\n\n%1\n\nThe affected tiles stay empty.").arg(lines.join("\n")));
  }
  return true;
}

void MainWindow::ConnectDocument() {
  WorkbenchDocument* doc = document_.get();
  auto* group = findChild<QUndoGroup*>();
  group->addStack(doc->undo_stack());
  group->setActiveStack(doc->undo_stack());
  connect(doc, &WorkbenchDocument::frameChanged, this, &MainWindow::ShowFrame);
  compared_runs_->SetDocument(doc);
  skeleton_dock_->SetDocument(doc, compared_runs_);
  plots_dock_->SetDocument(doc, compared_runs_);
  gpdm_dock_->SetDocument(doc, compared_runs_);
  tuning_dock_->SetDocument(doc);  // after the others: it tells them which runs are checked
  connect(doc, &WorkbenchDocument::labelsChanged, this, [this](int frame) {
    timeline_->SetCompleteness(frame, document_->Completeness(frame));
    if (frame != document_->frame()) return;
    const auto start = std::chrono::steady_clock::now();
    RefreshOverlays();
    RefreshMarkerStatus();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    status_->setText(
        tr("Frame %1: %2 of %3 slots labelled · overlays rebuilt in %4 ms%5")
            .arg(frame)
            .arg(document_->DoneSlots(frame))
            .arg(document_->num_cameras() * document_->num_markers())
            .arg(ms, 0, 'f', 1)
            .arg(document_->guidance().replay_pending() ? tr(" · the filter is catching up…") : QString()));
  });
  connect(doc, &WorkbenchDocument::currentMarkerChanged, this, [this](int marker) {
    markers_->SetCurrentMarker(marker);
    RefreshOverlays();
  });
  connect(doc, &WorkbenchDocument::frameDecoded, this, [this](int camera, int frame) {
    if (frame != document_->frame()) return;
    decoded_tiles_.insert(camera);
    if (!decoded_timer_.isActive()) decoded_timer_.start();
  });
  connect(doc, &WorkbenchDocument::problem, this,
          [this](const QString& message) { Report(tr("ChiroTrack"), message); });
}

void MainWindow::ShowFrame(int frame) {
  if (!document_) return;
  const QSignalBlocker block_slider(slider_), block_box(frame_box_);
  slider_->setValue(frame);
  frame_box_->setValue(frame);
  timeline_->SetCurrentFrame(frame);
  decoded_tiles_.clear();
  doubt_cursor_ = -1;
  if (track_ && track_->running()) {
    // Its auto labels follow in this turn of the event loop when the frame is decoded, and rebuild the overlays
    // then (labelsChanged): building them for the bare predictions too cost every tracked frame 10-15 ms.
    for (int k = 0; k < grid_->count(); ++k) RefreshTileImage(k);
    return;
  }
  RefreshOverlays();  // and every tile's image
  RefreshMarkerStatus();
}

void MainWindow::RefreshTileImage(int camera) {
  widgets::CameraTile* tile = grid_->tile(camera);
  const int frame = document_->frame();
  const int offset = document_->frame_offset(camera);
  const QString name = QString::fromStdString(document_->cameras()[static_cast<size_t>(camera)].name());
  const QString problem = document_->CameraProblem(camera);
  QString detail = offset == 0 ? tr("frame %1").arg(frame) : tr("frame %1 (video %2)").arg(frame).arg(frame + offset);
  if (!problem.isEmpty()) detail += " · " + problem;
  int labelled = 0;
  for (int m = 0; m < document_->num_markers(); ++m)
    labelled += document_->LabelAt({FrameIndex(frame), MarkerIndex(m), CameraIndex(camera)}) ? 1 : 0;
  detail += tr(" · %1 labels").arg(labelled);
  const bool settled =
      document_->loader().IsSettled(camera, frame);  // before Get: a frame decoded in between is not lost
  if (const auto image = document_->loader().Get(camera, frame)) {
    tile->SetImage(*image);
    tile->SetLoading(false);
  } else if (settled) {
    tile->SetImage(cv::Mat());  // not filmed (an offset, a shorter video) or undecodable
    tile->SetLoading(false);
    detail += tr(" · no image for this frame");
  } else {
    tile->SetLoading(true);
  }
  tile->SetHeader(name, detail);
}

void MainWindow::RefreshOverlays() {
  if (!document_) return;
  next_click_ = SuggestedClick();
  std::vector<widgets::TileOverlay> overlays = BuildTileOverlays(*document_, show_, next_click_);
  overlay_frame_ = document_->frame();
  for (int k = 0; k < grid_->count(); ++k) {
    grid_->tile(k)->SetOverlay(std::move(overlays[static_cast<size_t>(k)]));
    RefreshTileImage(k);  // the header counts labels
  }
  follower_.Follow(*grid_);
}

std::optional<labelling::ClickSuggestion> MainWindow::SuggestedClick() const {
  // Not while Track forward runs: nobody clicks then, and it costs every frame a few milliseconds.
  const bool suggest = show_.next_click && !(track_ && track_->running());
  return suggest ? labelling::SuggestNextClick(document_->guidance()) : std::nullopt;
}

void MainWindow::RefreshNextClick() {
  next_click_ = SuggestedClick();
  for (int k = 0; k < grid_->count(); ++k) grid_->tile(k)->SetNextClick(ClickHintIn(*document_, next_click_, k));
}

void MainWindow::RefreshMarkerStatus() {
  std::vector<widgets::MarkerStatus> status(static_cast<size_t>(document_->num_markers()));
  const int frame = document_->frame();
  for (int m = 0; m < document_->num_markers(); ++m) {
    widgets::MarkerStatus& s = status[static_cast<size_t>(m)];
    s.cameras = document_->num_cameras();
    for (int k = 0; k < document_->num_cameras(); ++k) {
      const auto label = document_->LabelAt({FrameIndex(frame), MarkerIndex(m), CameraIndex(k)});
      if (label && !camera::HasPixel(label->provenance)) ++s.untrackable;
      else if (label) ++s.labelled;
      else if (document_->PredictionAt(MarkerIndex(m), CameraIndex(k)).shown) ++s.predicted;
    }
  }
  markers_->SetStatus(status);
}

bool MainWindow::VisibleFramesShown() const {
  if (!document_) return false;
  for (int k = 0; k < grid_->count(); ++k)
    if (grid_->tile(k)->isVisible() && grid_->tile(k)->loading()) return false;
  return true;
}

void MainWindow::ShowCameraAlone(int camera) {
  grid_->ShowSingle(camera >= 0 && camera < grid_->count() ? camera : -1);
}

void MainWindow::ZoomOnTheBat(double zoom) {
  for (int k = 0; k < grid_->count(); ++k) {
    const widgets::TileOverlay& overlay = grid_->tile(k)->overlay();
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (const auto& label : overlay.labels)
      if (camera::HasPixel(label.provenance)) sum += label.px, ++n;
    for (const auto& prediction : overlay.predictions) sum += prediction.px, ++n;
    if (n > 0) grid_->tile(k)->ZoomAt(zoom, sum / n);
  }
}

int MainWindow::ActiveCamera() const { return grid_->single() >= 0 ? grid_->single() : last_camera_; }

void MainWindow::StepFrame(int delta) {
  if (document_) document_->SetFrame(document_->frame() + delta);
}

void MainWindow::TogglePlay() {
  if (play_timer_.isActive()) {
    play_timer_.stop();
  } else if (document_) {
    const double fps = document_->project().sources().empty() ? 30 : document_->project().sources().front().fps;
    play_timer_.start(static_cast<int>(1000 / std::min(fps, 30.0)));  // at most 30 frames/s: 21 tiles on 2 cores
  }
  play_action_->setChecked(play_timer_.isActive());
}

void MainWindow::BuildFrameBar() {
  auto* bar = new QWidget(this);
  auto* layout = new QVBoxLayout(bar);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* row = new QHBoxLayout;
  slider_ = new QSlider(Qt::Horizontal, bar);
  slider_->setFocusPolicy(Qt::NoFocus);  // the arrow keys step frames and markers everywhere
  frame_box_ = new QSpinBox(bar);
  frame_box_->setPrefix(tr("frame "));
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip, auto slot) {
    auto* b = new QToolButton(bar);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, slot);
    row->addWidget(b);
    return b;
  };
  button(QStyle::SP_MediaSkipBackward, tr("First frame"), [this] {
    if (document_) document_->SetFrame(0);
  });
  button(QStyle::SP_MediaSeekBackward, tr("Previous frame (Left)"), [this] { StepFrame(-1); });
  button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"), [this] { TogglePlay(); });
  button(QStyle::SP_MediaSeekForward, tr("Next frame (Right)"), [this] { StepFrame(1); });
  row->addWidget(slider_, 1);
  row->addWidget(frame_box_);
  layout->addLayout(row);
  timeline_ = new widgets::TimelineStrip(bar);
  layout->addWidget(timeline_);
  connect(slider_, &QSlider::valueChanged, this, [this](int f) {
    if (document_) document_->SetFrame(f);
  });
  connect(frame_box_, &QSpinBox::valueChanged, this, [this](int f) {
    if (document_) document_->SetFrame(f);
  });
  connect(timeline_, &widgets::TimelineStrip::frameClicked, this, [this](int f) {
    if (document_) document_->SetFrame(f);
  });
  auto* dock = new QDockWidget(tr("Frames"), this);
  dock->setObjectName("frames");
  dock->setWidget(bar);
  dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  dock->setTitleBarWidget(new QWidget(dock));
  addDockWidget(Qt::BottomDockWidgetArea, dock);
}

void MainWindow::BuildDocks() {
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  markers_ = new widgets::MarkerList(panel);
  layout->addWidget(markers_, 1);
  connect(markers_, &widgets::MarkerList::currentMarkerChanged, this, [this](int m) {
    if (document_) document_->SetCurrentMarker(m);
  });

  auto* options = new QFormLayout;
  auto* auto_advance = new QCheckBox(tr("Next marker after a click"), panel);
  auto* snap = new QCheckBox(tr("Snap to the blob centre"), panel);
  auto_advance->setChecked(QSettings().value("label/auto_advance", false).toBool());
  snap->setChecked(QSettings().value("label/snap", false).toBool());
  connect(auto_advance, &QCheckBox::toggled, this, [this](bool on) {
    if (document_) document_->SetAutoAdvance(on);
    QSettings().setValue("label/auto_advance", on);
  });
  connect(snap, &QCheckBox::toggled, this, [this](bool on) {
    if (document_) document_->SetSnap(on);
    QSettings().setValue("label/snap", on);
  });
  options->addRow(auto_advance);
  options->addRow(snap);
  layout->addLayout(options);

  // Brightness, contrast, gamma: every tile, at once.
  auto* image = new QFormLayout;
  auto slider = [&](const QString& name, int lo, int hi, int value) {
    auto* s = new QSlider(Qt::Horizontal, panel);
    s->setRange(lo, hi);
    s->setValue(value);
    image->addRow(name, s);
    return s;
  };
  QSlider* brightness = slider(tr("Brightness"), -100, 100, 0);
  QSlider* contrast = slider(tr("Contrast"), 10, 400, 100);
  QSlider* gamma = slider(tr("Gamma"), 20, 500, 100);
  auto apply = [this, brightness, contrast, gamma] {
    const widgets::ImageAdjust adjust{brightness->value() / 100.0, contrast->value() / 100.0, gamma->value() / 100.0};
    for (int k = 0; k < grid_->count(); ++k) grid_->tile(k)->SetAdjust(adjust);
  };
  for (QSlider* s : {brightness, contrast, gamma}) connect(s, &QSlider::valueChanged, this, apply);
  layout->addLayout(image);

  auto* dock = new QDockWidget(tr("Markers"), this);
  dock->setObjectName("markers");
  dock->setWidget(panel);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  skeleton_dock_ = new SkeletonDock(this);
  addDockWidget(Qt::RightDockWidgetArea, skeleton_dock_);
  splitDockWidget(dock, skeleton_dock_, Qt::Vertical);
  tuning_dock_ = new TuningDock(this);
  addDockWidget(Qt::RightDockWidgetArea, tuning_dock_);
  tabifyDockWidget(dock, tuning_dock_);
  dock->raise();  // the markers first; the estimator is a tab beside them
  plots_dock_ = new PlotsDock(this);
  addDockWidget(Qt::RightDockWidgetArea, plots_dock_);
  tabifyDockWidget(skeleton_dock_, plots_dock_);
  skeleton_dock_->raise();
  gpdm_dock_ = new GpdmDock(this);
  addDockWidget(Qt::RightDockWidgetArea, gpdm_dock_);
  tabifyDockWidget(tuning_dock_, gpdm_dock_);
  dock->raise();
  compared_runs_ = new ComparedRuns(this);
  connect(tuning_dock_, &TuningDock::runsChecked, compared_runs_, &ComparedRuns::SetRuns);
  connect(tuning_dock_, &TuningDock::liveAngles, compared_runs_, &ComparedRuns::SetLive);
  connect(plots_dock_, &PlotsDock::cameraRequested, this, &MainWindow::ShowCameraAlone);
  connect(gpdm_dock_, &GpdmDock::posePicked, skeleton_dock_, &SkeletonDock::SetExtraPose);
}

void MainWindow::Report(const QString& title, const QString& message) {
  reported_.push_back(message);
  if (scripted_) {
    std::fprintf(stderr, "chirotrack: %s: %s\n", qPrintable(title), qPrintable(message));
    status_->setText(message);
  } else {
    QMessageBox::warning(this, title, message);
  }
}

void MainWindow::RefreshTitle() {
  setWindowTitle(document_ ? QString("%1 — ChiroTrack").arg(QString::fromStdString(document_->project().path()))
                           : "ChiroTrack");
}

}  // namespace chiro::gui
