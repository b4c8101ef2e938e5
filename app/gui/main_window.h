// The workbench window: the camera grid, the frame controls and completeness
// timeline, the marker list, image and labelling options, menus and shortcuts.
// It shows one WorkbenchDocument and turns what the person does into its calls.
// The menus and their dialogs are in main_window_menus.cpp; auto-labelling
// (a frame, the doubtful proposals, Track forward) in main_window_auto_label.cpp.
#pragma once

#include <QMainWindow>
#include <QStringList>
#include <QTimer>
#include <memory>
#include <set>

#include "app/gui/bat_follower.h"
#include "app/gui/track_forward.h"
#include "app/gui/workbench_document.h"
#include "core/export/project_export.h"
#include "core/labelling/next_best_click.h"
#include "widgets/tile_overlay.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QAction;
class QMenu;

namespace chiro::widgets {
class CameraGrid;
class MarkerList;
class TimelineStrip;
}  // namespace chiro::widgets

namespace chiro::gui {
class SkeletonDock;
class TuningDock;
class PlotsDock;
class ComparedRuns;
class GpdmDock;
class SelfCalWizard;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow();
  ~MainWindow() override;

  // Replaces the open project; a failure is shown and the current one stays.
  bool OpenProject(const QString& path);
  WorkbenchDocument* document() const { return document_.get(); }
  widgets::CameraGrid* grid() const { return grid_; }
  SkeletonDock* skeleton_dock() const { return skeleton_dock_; }
  TuningDock* tuning_dock() const { return tuning_dock_; }
  PlotsDock* plots_dock() const { return plots_dock_; }
  GpdmDock* gpdm_dock() const { return gpdm_dock_; }
  // What File > Export does after its dialog; false (and reported) on failure.
  bool Export(exporting::ExportKind kind, const QString& path);
  // File > Export > Camera grid as PNG: the tiles as shown, overlays included.
  bool SaveGridImage(const QString& path);
  // Every visible tile shows the current frame (decoded and handed to the tile).
  bool VisibleFramesShown() const;
  // The camera the keyboard acts on: the one shown alone, else the last the mouse was over.
  int ActiveCamera() const;
  void ShowCameraAlone(int camera);  // -1: the grid
  // Zooms every tile about the mean of its labels and predictions (for screenshots).
  void ZoomOnTheBat(double zoom);
  const BatFollower& follower() const { return follower_; }
  TrackForward* track_forward() const { return track_; }
  SelfCalWizard* selfcal_wizard() const { return selfcal_; }  // the open one, or null
  // The next-best click the tiles show (nullopt: none, or its toggle is off).
  const std::optional<labelling::ClickSuggestion>& next_click() const { return next_click_; }
  QString status_text() const;  // the status bar's message
  // Scripted runs (tests, --screenshot) report problems on stderr, not in dialogs.
  void SetScripted(bool on) { scripted_ = on; }
  const QStringList& reported() const { return reported_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void BuildMenus();
  void BuildDocks();
  void BuildFrameBar();
  void ConnectDocument();
  void ShowFrame(int frame);
  void RefreshTileImage(int camera);
  void RefreshOverlays();
  void RefreshNextClick();  // only the next-best click, on this frame's overlays
  std::optional<labelling::ClickSuggestion> SuggestedClick() const;  // none where hidden or while tracking
  void RefreshMarkerStatus();
  void RefreshTitle();
  void Report(const QString& title, const QString& message);
  void AddRecent(const QString& path);
  void RebuildRecentMenu();
  void ShowShortcuts();
  void ShowSettings();
  void ShowSelfCalibration();
  void OpenDialog();
  void OpenDemo();
  void StepFrame(int delta);
  void TogglePlay();
  void BuildTrackingBar();
  void AutoLabelFrame();
  void NextDoubtful();
  void GoToNextClick();
  void StartTracking();

  std::unique_ptr<WorkbenchDocument> document_;
  widgets::CameraGrid* grid_ = nullptr;
  widgets::MarkerList* markers_ = nullptr;
  SkeletonDock* skeleton_dock_ = nullptr;
  TuningDock* tuning_dock_ = nullptr;
  PlotsDock* plots_dock_ = nullptr;
  GpdmDock* gpdm_dock_ = nullptr;
  ComparedRuns* compared_runs_ = nullptr;  // the runs checked in the estimator dock
  widgets::TimelineStrip* timeline_ = nullptr;
  QSlider* slider_ = nullptr;
  QSpinBox* frame_box_ = nullptr;
  QLabel* status_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* undo_action_ = nullptr;
  QAction* redo_action_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* follow_action_ = nullptr;
  TrackForward* track_ = nullptr;
  SelfCalWizard* selfcal_ = nullptr;  // File > Calibrate from a moving light, while open
  QProgressBar* track_bar_ = nullptr;  // and Cancel: shown while Track forward runs
  QPushButton* track_cancel_ = nullptr;
  int doubt_cursor_ = -1;  // into this frame's DoubtOrder(), of the proposal N selected last
  std::optional<labelling::ClickSuggestion> next_click_;  // drawn in its tile; G goes to it
  int overlay_frame_ = -1;  // the frame the tiles' overlays were built for (Track forward leaves them behind)
  widgets::OverlayVisibility show_;
  BatFollower follower_;
  QTimer play_timer_;
  QTimer decoded_timer_;
  std::set<int> decoded_tiles_;  // cameras whose current frame arrived since the last batch
  int last_camera_ = 0;
  bool scripted_ = false;
  QStringList reported_;
};

}  // namespace chiro::gui
