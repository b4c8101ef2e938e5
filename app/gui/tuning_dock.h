// The "Estimator" dock: the filter's settings (method, pixel noise, process
// noise per group and for the body translation, sigma points, translation
// model), "Run over the sequence" on a worker thread with progress and
// Cancel, the runs stored in the project, and an optional live re-run over
// the labelled frames whenever a setting changes (its figures shown, not stored).
#pragma once

#include <QDockWidget>
#include <QTimer>
#include <memory>
#include <set>
#include <vector>
#include <thread>

#include "app/gui/workbench_document.h"
#include "core/export/project_export.h"
#include "core/tracking/track_labels.h"
#include "core/util/progress.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;

namespace chiro::gui {

class TuningDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit TuningDock(QWidget* parent = nullptr);
  ~TuningDock() override;
  void SetDocument(WorkbenchDocument* document);  // cancels and waits for a run of the previous one

  tracking::EstimatorSettings Settings() const;
  // Runs over every frame (stored as `name`, empty: the method) or, live, over the labelled frames only.
  void RunOverSequence();
  void CancelRun();
  bool running() const { return worker_.joinable(); }

  QComboBox* method_box() const { return method_; }
  QListWidget* runs_list() const { return runs_; }
  QLabel* status() const { return status_; }

 signals:
  void runStored(std::int64_t id);
  void runsChecked(const std::vector<std::int64_t>& ids);  // the runs to compare, in the list's order
  // After each live re-run, its angles over the project's frames; nullptr when live is turned off.
  void liveAngles(std::shared_ptr<const exporting::RunAngles> angles);

 private:
  void Start(bool live);
  void Finished(int sequence, bool live, std::shared_ptr<util::Expected<tracking::TrackOutcome>> outcome);
  void Join();
  void RefreshRuns();
  void EmitLiveAngles(const tracking::TrackOutcome& result);
  void SettingChanged();
  std::vector<std::int64_t> CheckedRuns() const;

  WorkbenchDocument* document_ = nullptr;
  QComboBox *method_, *preset_, *sigma_points_, *translation_model_;
  QDoubleSpinBox* pixel_noise_;
  std::vector<QDoubleSpinBox*> group_noise_;  // degrees per group; 0: the preset's
  QDoubleSpinBox* translation_noise_;          // mm; 0: the preset's
  QDoubleSpinBox *sigma_alpha_, *sigma_beta_, *sigma_spread_;  // lowest value: the sigma-point set's own
  QLineEdit* name_;
  QCheckBox* live_;
  QPushButton *run_, *cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QListWidget* runs_;
  QTimer live_timer_;
  std::thread worker_;
  std::shared_ptr<util::CancelToken> cancel_token_;  // one per run: a token stays cancelled
  tracking::EstimatorSettings running_settings_;
  std::set<std::int64_t> checked_;  // kept across list refreshes
  bool running_live_ = false;
  int live_first_frame_ = 0;  // the project frame of the live run's first row
  int sequence_ = 0;  // of the latest run: reports of a cancelled, replaced one are dropped
};

}  // namespace chiro::gui
