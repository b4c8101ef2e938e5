// The "Estimator" dock: the filter's settings (method, pixel noise, process
// noise per group and for the body translation, sigma points, translation
// model, joint-angle model: the random walk, constant velocity, or the periodic
// or GPDM prior, named in the run's figures), "Run over the sequence" in the
// background with progress and Cancel, the runs stored in the project, "Smooth" on a stored run (its settings run
// again over the current labels, then RTS-smoothed and stored as a run of its
// own naming its source), and an optional live re-run over the labelled frames
// whenever a setting changes (its figures shown, not stored).
// Above them, the labelling guidance's prior (guidance_prior_box.h).
// Runs go through a BackgroundJob: a live run gives way to the next setting's
// live run, while a stored run is never cut short by one.
#pragma once

#include <QDockWidget>
#include <QTimer>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/gui/background_job.h"
#include "app/gui/workbench_document.h"
#include "core/export/project_export.h"
#include "core/tracking/prior_tracking.h"
#include "core/tracking/track_labels.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace chiro::gui {

class GuidancePriorBox;
class JobRow;

class TuningDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit TuningDock(QWidget* parent = nullptr);
  void SetDocument(WorkbenchDocument* document);  // abandons a run of the previous one

  tracking::EstimatorSettings Settings() const;
  // Runs over every frame (stored as `name`, empty: the method) or, live, over the labelled frames only.
  void RunOverSequence();
  void CancelRun();
  // The run selected in the list, run again with its stored settings and smoothed (core/filter/smoother.h).
  void SmoothSelectedRun();
  bool running() const { return job_.running(); }

  QComboBox* method_box() const { return method_; }
  QComboBox* rotation_box() const { return rotation_model_; }
  QListWidget* runs_list() const { return runs_; }
  QPushButton* smooth_button() const { return smooth_; }
  GuidancePriorBox* guidance_prior_box() const { return guidance_box_; }
  QLabel* status() const;

 signals:
  void runStored(std::int64_t id);
  void runsChecked(const std::vector<std::int64_t>& ids);  // the runs to compare, in the list's order
  // After each live re-run, its angles over the project's frames; nullptr when live is turned off.
  void liveAngles(std::shared_ptr<const exporting::RunAngles> angles);

 private:
  // What a run was started with, for its finishing step.
  struct Request {
    bool live = false;
    std::string name;
    tracking::EstimatorSettings settings;
    int first_frame = 0;                           // the project frame of the run's first row
    std::optional<tracking::SmoothedFrom> smooth;  // smooth the run, made from this stored run's settings
  };

  void AddSettings(QWidget* panel, QFormLayout* form);
  void AddSigmaPoints(QWidget* panel, QFormLayout* form);
  void ConnectControls();
  void Start(bool live);
  void Launch(Request request);
  void Finished(const Request& request, const util::Expected<tracking::TrackOutcome>& outcome);
  void Store(const Request& request, const tracking::TrackOutcome& result, const QString& figures);
  QString Figures(const tracking::TrackOutcome& result) const;
  void RefreshRuns();
  void EmitLiveAngles(const Request& request, const tracking::TrackOutcome& result);
  void SettingChanged();
  void LiveToggled(bool on);
  std::vector<std::int64_t> CheckedRuns() const;

  WorkbenchDocument* document_ = nullptr;
  QComboBox *method_, *preset_, *sigma_points_, *translation_model_, *rotation_model_;
  QDoubleSpinBox* pixel_noise_;
  std::vector<QDoubleSpinBox*> group_noise_;                   // degrees per group; 0: the preset's
  QDoubleSpinBox* translation_noise_;                          // mm; 0: the preset's
  QDoubleSpinBox *sigma_alpha_, *sigma_beta_, *sigma_spread_;  // lowest value: the sigma-point set's own
  QLineEdit* name_;
  QCheckBox* live_;
  JobRow* row_;
  QListWidget* runs_;
  QPushButton* smooth_;
  GuidancePriorBox* guidance_box_;
  QTimer live_timer_;
  std::set<std::int64_t> checked_;  // kept across list refreshes
  BackgroundJob job_;               // last: it stops before the rest goes
};

}  // namespace chiro::gui
