// The "GPDM" dock: trains a Gaussian process dynamical model of the current
// run (the first run checked in the estimator dock; its 48 rotational DOFs,
// over a frame range), latent dimension 2, 3 or 4, balanced or not, in the
// background with the objective in the progress bar and Cancel (the row the
// estimator dock has too); the model is saved in the project and opens with
// it. The latent view shows the trajectory (coloured by time or
// wingbeat phase), the mean simulation and HMC samples; the current frame's
// latent point follows the slider; a picked or scrubbed latent point's
// projected pose is drawn in the 3D view (posePicked).
#pragma once

#include <QDockWidget>
#include <memory>
#include <optional>

#include "app/gui/background_job.h"
#include "app/gui/compared_runs.h"
#include "app/gui/latent_scene_builder.h"
#include "core/gpdm/prediction.h"
#include "core/gpdm/sampling.h"
#include "core/gpdm/trainer.h"
#include "widgets/latent_view.h"

class QBoxLayout;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace chiro::gui {

class JobRow;

class GpdmDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit GpdmDock(QWidget* parent = nullptr);
  void SetDocument(WorkbenchDocument* document, const ComparedRuns* runs);  // loads the project's model

  void Train();   // from the current run, in the background
  void Sample();  // HMC trajectories, in the background
  void Cancel() { job_.Cancel(); }
  bool running() const { return job_.running(); }
  void PickLatent(const Eigen::VectorXd& latent);  // shows its pose, as a click does

  const std::optional<exporting::ProjectGpdm>& model() const { return gpdm_; }
  widgets::LatentView* view() const { return view_; }
  QComboBox* latent_dim_box() const { return latent_dim_; }
  void SetFrameRange(int first, int last);  // of the training data
  QComboBox* colouring_box() const { return colouring_; }
  QSlider* scrub_slider() const { return scrub_; }
  QLabel* status() const;

 signals:
  void posePicked(const Eigen::VectorXd& q);  // every DOF; empty: none

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  // What a training was started from and what it came to, for its finishing step.
  struct Training {
    std::int64_t run_id = 0;
    QString run_title;
    std::shared_ptr<const exporting::FlightPoses> poses;
  };
  struct Trained {
    util::Expected<gpdm::Model> model;
    gpdm::TrainSummary summary;
    bool cancelled = false;
  };

  void AddTrainingForm(QWidget* panel, QBoxLayout* layout);
  void AddDisplayRow(QWidget* panel, QBoxLayout* layout);
  void AddSamplingRow(QWidget* panel, QBoxLayout* layout);
  void AddScrubRow(QWidget* panel, QBoxLayout* layout);
  void ConnectControls();
  gpdm::TrainOptions TrainingOptions() const;
  void FinishTraining(const Training& training, Trained& trained);
  QString TrainingReport(const exporting::ProjectGpdm& model, const Training& training,
                         const gpdm::TrainSummary& summary) const;
  void FinishSampling(const util::Expected<gpdm::HmcResult>& result);
  void SaveImage();
  void SetModel(std::optional<exporting::ProjectGpdm> gpdm);
  void Resimulate();
  void ReadSourceRun();
  void Redraw();
  void Busy(bool busy);
  Eigen::VectorXd BasePose() const;  // the source run's pose at the shown frame (else its first)

  WorkbenchDocument* document_ = nullptr;
  const ComparedRuns* runs_ = nullptr;
  QLabel* source_;
  QComboBox *latent_dim_, *colouring_;
  std::array<QComboBox*, 3> dims_;
  QCheckBox* balanced_;
  QSpinBox *first_frame_, *last_frame_, *max_iterations_, *simulate_steps_, *samples_;
  QPushButton* sample_;
  JobRow* row_;
  QSlider* scrub_;
  widgets::LatentView* view_;
  std::optional<exporting::ProjectGpdm> gpdm_;
  std::unique_ptr<gpdm::Predictor> predictor_;  // of gpdm_->model
  exporting::RunAngles source_angles_;          // the model's run: the body translations of a picked pose
  Eigen::MatrixXd simulated_;
  std::vector<Eigen::MatrixXd> samples_drawn_;
  std::optional<Eigen::VectorXd> picked_;
  BackgroundJob job_;  // last: it stops before the rest goes
};

}  // namespace chiro::gui
