#include "app/gui/tuning_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/guidance_prior_box.h"
#include "app/gui/job_row.h"
#include "core/export/flight_gpdm.h"
#include "core/export/project_export.h"

namespace chiro::gui {
namespace {

QComboBox* Choice(QWidget* parent, const QStringList& values, const QString& tip) {
  auto* box = new QComboBox(parent);
  box->addItems(values);
  box->setToolTip(tip);
  return box;
}

QDoubleSpinBox* Number(QWidget* parent, double lo, double hi, double value, const QString& suffix, const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(lo, hi);
  box->setDecimals(2);
  box->setValue(value);
  box->setSuffix(suffix);
  box->setToolTip(tip);
  return box;
}

// Only the frames from the first labelled one to the last (the live re-run's
// range); first_frame says where they start.
camera::PointTracks2d LabelledRange(const camera::PointTracks2d& tracks, int& first_frame) {
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index f = 0; f < tracks.values.rows(); ++f) {
    if (!tracks.values.row(f).array().isFinite().any()) continue;
    if (first < 0) first = f;
    last = f;
  }
  first_frame = static_cast<int>(std::max<Eigen::Index>(first, 0));
  camera::PointTracks2d range = tracks;
  range.values = first < 0 ? Eigen::MatrixXd(0, tracks.values.cols())
                           : Eigen::MatrixXd(tracks.values.middleRows(first, last - first + 1));
  return range;
}

}  // namespace

TuningDock::TuningDock(QWidget* parent) : QDockWidget(tr("Estimator"), parent) {
  setObjectName("estimator");
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  guidance_box_ = new GuidancePriorBox(panel);
  layout->addWidget(guidance_box_);
  auto* form = new QFormLayout;
  AddSettings(panel, form);
  name_ = new QLineEdit(panel);
  name_->setPlaceholderText(tr("the method"));
  form->addRow(tr("Run name"), name_);
  layout->addLayout(form);
  live_ = new QCheckBox(tr("Re-run on the labelled frames when a setting changes"), panel);
  layout->addWidget(live_);
  row_ = new JobRow(tr("Run over the sequence"), panel);
  layout->addWidget(row_);
  layout->addWidget(new QLabel(tr("Runs in the project"), panel));
  runs_ = new QListWidget(panel);
  runs_->setMinimumHeight(80);
  layout->addWidget(runs_, 1);
  smooth_ = new QPushButton(tr("Smooth"), panel);
  smooth_->setToolTip(
      tr("Run the selected run's settings again over the labels, smooth it backwards "
         "(Rauch-Tung-Striebel: every frame then uses the later ones, gaps are filled) "
         "and store it as a run of its own"));
  smooth_->setEnabled(false);
  layout->addWidget(smooth_);
  // Scrolls rather than making the window taller than the screen allows.
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  setWidget(scroll);
  ConnectControls();
}

void TuningDock::AddSettings(QWidget* panel, QFormLayout* form) {
  method_ = Choice(panel, {"isc", "ci", "std"},
                   tr("ISC: groups in turn, each re-correcting the ones inboard; CI: groups in turn; "
                      "std: all 51 states at once"));
  pixel_noise_ = Number(panel, 0.1, 50, 3, " px", tr("Standard deviation of a label (the paper: 3 px)"));
  preset_ =
      Choice(panel, {"code", "paper"}, tr("Process noise: the authors' script, or the paper's 15 mm and 12 degrees"));
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Pixel noise"), pixel_noise_);
  form->addRow(tr("Process noise"), preset_);
  for (int group = 1; group <= 5; ++group) {
    auto* box =
        Number(panel, 0, 90, 0, tr(" deg"), tr("Process noise of group %1 per frame (0: the preset's)").arg(group));
    box->setSpecialValueText(tr("preset"));
    group_noise_.push_back(box);
    form->addRow(tr("  group %1").arg(group), box);
  }
  translation_noise_ =
      Number(panel, 0, 200, 0, " mm", tr("Process noise of the body translation per frame (0: the preset's)"));
  translation_noise_->setSpecialValueText(tr("preset"));
  form->addRow(tr("  translation"), translation_noise_);
  AddSigmaPoints(panel, form);
  translation_model_ = Choice(panel, {"random-walk", "damped-velocity"}, tr("How the body moves between frames"));
  form->addRow(tr("Body translation"), translation_model_);
  rotation_model_ = Choice(panel, {"random-walk", "constant-velocity", "periodic", "gpdm"},
                           tr("How the joint angles move between frames: periodic fits the wingbeat as it goes; gpdm "
                              "uses the project's GPDM (GPDM dock), or learns one from a first pass"));
  form->addRow(tr("Joint angles"), rotation_model_);
}

void TuningDock::AddSigmaPoints(QWidget* panel, QFormLayout* form) {
  sigma_points_ = Choice(panel, {"authors", "merwe"},
                         tr("Sigma points: the authors' (lambda 2, alpha 0.25, beta 2) or van der Merwe's"));
  form->addRow(tr("Sigma points"), sigma_points_);
  auto sigma_number = [&](double hi, const QString& tip) {
    auto* box = Number(panel, -0.01, hi, -0.01, QString(), tip);
    box->setDecimals(3);
    box->setSingleStep(0.05);
    box->setSpecialValueText(tr("set's"));  // the lowest value: the chosen set's own
    return box;
  };
  sigma_alpha_ = sigma_number(
      1, tr("Sigma-point alpha, in (0, 1]: the spread's effect on the centre weight (set's: 0.25 authors, 1 merwe)"));
  sigma_beta_ = sigma_number(10, tr("Sigma-point beta, >= 0 (set's: 2, best for Gaussians)"));
  sigma_spread_ = sigma_number(100, tr("lambda of the authors' set (set's: 2) or kappa of van der Merwe's (set's: 0)"));
  auto* sigma_row = new QHBoxLayout;
  for (auto [label, box] :
       {std::pair{tr("alpha"), sigma_alpha_}, {tr("beta"), sigma_beta_}, {tr("lambda/kappa"), sigma_spread_}}) {
    sigma_row->addWidget(new QLabel(label, panel));
    sigma_row->addWidget(box, 1);
  }
  form->addRow(QString(), sigma_row);
}

void TuningDock::ConnectControls() {
  connect(row_->start_button(), &QPushButton::clicked, this, &TuningDock::RunOverSequence);
  connect(row_->cancel_button(), &QPushButton::clicked, this, &TuningDock::CancelRun);
  connect(smooth_, &QPushButton::clicked, this, &TuningDock::SmoothSelectedRun);
  connect(runs_, &QListWidget::currentItemChanged, this,
          [this](QListWidgetItem* item) { smooth_->setEnabled(item != nullptr); });
  connect(runs_, &QListWidget::itemChanged, this, [this] {
    const std::vector<std::int64_t> ids = CheckedRuns();
    checked_ = std::set<std::int64_t>(ids.begin(), ids.end());
    emit runsChecked(ids);
  });
  live_timer_.setSingleShot(true);
  live_timer_.setInterval(300);  // a burst of spin-box steps starts one run
  connect(&live_timer_, &QTimer::timeout, this, [this] { Start(/*live=*/true); });
  for (QComboBox* box : {method_, preset_, sigma_points_, translation_model_, rotation_model_})
    connect(box, &QComboBox::currentIndexChanged, this, &TuningDock::SettingChanged);
  for (QDoubleSpinBox* box : group_noise_)
    connect(box, &QDoubleSpinBox::valueChanged, this, &TuningDock::SettingChanged);
  for (QDoubleSpinBox* box : {pixel_noise_, translation_noise_, sigma_alpha_, sigma_beta_, sigma_spread_})
    connect(box, &QDoubleSpinBox::valueChanged, this, &TuningDock::SettingChanged);
  connect(live_, &QCheckBox::toggled, this, &TuningDock::LiveToggled);
}

QLabel* TuningDock::status() const { return row_->status(); }

void TuningDock::SetDocument(WorkbenchDocument* document) {
  live_timer_.stop();
  job_.Abandon();  // its report, still queued, must not land in the new document
  row_->SetBusy(false);
  document_ = document;
  guidance_box_->SetDocument(document);
  checked_.clear();
  RefreshRuns();
}

tracking::EstimatorSettings TuningDock::Settings() const {
  // The choices hold the parsers' own names, so a refusal is a programming error.
  auto name = [](const QComboBox* box) { return box->currentText().toStdString(); };
  tracking::EstimatorSettings s;
  s.method = tracking::ParseMethodName(name(method_)).value();
  s.pixel_noise_px = pixel_noise_->value();
  s.noise_preset = tracking::ParseNoisePreset(name(preset_)).value();
  for (size_t g = 0; g < group_noise_.size(); ++g)
    if (group_noise_[g]->value() > 0) s.group_noise_deg[static_cast<int>(g + 1)] = group_noise_[g]->value();
  if (translation_noise_->value() > 0) s.translation_noise_mm = translation_noise_->value();
  s.sigma_points = tracking::ParseSigmaPoints(name(sigma_points_)).value();
  auto given = [](const QDoubleSpinBox* box) {
    return box->value() > box->minimum() ? std::optional<double>(box->value()) : std::nullopt;
  };
  s.sigma_alpha = given(sigma_alpha_);
  s.sigma_beta = given(sigma_beta_);
  (s.sigma_points == filter::SigmaWeights::kMerwe ? s.sigma_kappa : s.sigma_lambda) = given(sigma_spread_);
  s.translation = tracking::ParseTranslationModel(name(translation_model_)).value();
  s.rotation = tracking::ParseRotationModel(name(rotation_model_)).value();
  return s;
}

void TuningDock::RunOverSequence() { Start(/*live=*/false); }

void TuningDock::CancelRun() {
  live_timer_.stop();
  job_.Cancel();
}

void TuningDock::SettingChanged() {
  if (!live_->isChecked() || !document_) return;
  if (job_.running() && !job_.running_supersedable()) return;  // a stored run is never cut short by a live one
  CancelRun();
  live_timer_.start();
}

void TuningDock::LiveToggled(bool on) {
  if (on) return SettingChanged();  // the current settings, at once
  live_timer_.stop();
  if (job_.running_supersedable()) job_.Cancel();
  emit liveAngles(nullptr);
}

void TuningDock::Start(bool live) {
  if (!document_) return;
  // One run at a time; only a live run gives way, to a newer live one.
  if (job_.running() && !(live && job_.running_supersedable())) return;
  Launch({live, name_->text().toStdString(), Settings(), 0, std::nullopt});
}

void TuningDock::SmoothSelectedRun() {
  if (!document_ || !runs_->currentItem() || job_.running()) return;
  const std::int64_t id = runs_->currentItem()->data(Qt::UserRole).toLongLong();
  const auto runs = document_->project().Runs(/*with_states=*/false);
  if (!runs) return row_->status()->setText(QString::fromStdString(runs.error().message));
  const auto run = std::find_if(runs->begin(), runs->end(), [id](const session::SavedRun& r) { return r.id == id; });
  if (run == runs->end()) return;
  const auto settings = tracking::RunSettings(*run);
  if (!settings) return row_->status()->setText(QString::fromStdString(settings.error().message));
  Launch({false, tracking::SmoothedRunName(run->name), *settings, 0, tracking::SmoothedFrom{id, run->name}});
}

void TuningDock::Launch(Request request) {
  const auto options = tracking::ToEstimatorOptions(request.settings);
  if (!options) return row_->status()->setText(QString::fromStdString(options.error().message));
  auto tracks = document_->project().AllLabels();
  if (!tracks) return row_->status()->setText(QString::fromStdString(tracks.error().message));
  camera::PointTracks2d input = request.live ? LabelledRange(*tracks, request.first_frame) : std::move(*tracks);
  tracking::PriorTrackingOptions prior{.fps = exporting::FrameRate(document_->project())};
  if (request.settings.rotation == filter::RotationModel::kGpdm) {
    auto project_gpdm = exporting::LoadProjectGpdm(document_->project());
    if (!project_gpdm) return row_->status()->setText(QString::fromStdString(project_gpdm.error().message));
    if (*project_gpdm) prior.gpdm_model = (*project_gpdm)->model;
  }
  const bool live = request.live;
  row_->Began(live             ? tr("Re-running on the labelled frames…")
              : request.smooth ? tr("Running and smoothing…")
                               : tr("Running over the sequence…"));
  // The worker has copies of what it reads; only the finishing step, on the GUI thread, touches the dock.
  BackgroundJob::Work work = [this, request, skeleton = document_->skeleton(), cameras = document_->cameras(),
                              input = std::move(input), prior = std::move(prior)](
                                 const util::ProgressCallback& progress, const util::CancelToken& cancel) {
    auto outcome = std::make_shared<util::Expected<tracking::TrackOutcome>>(
        tracking::TrackWithRotationPrior(skeleton, cameras, input, request.settings, prior, progress, &cancel));
    if (request.smooth && *outcome && !(*outcome)->run.cancelled)
      *outcome = tracking::SmoothOutcome(skeleton, cameras, input, **outcome, *request.smooth);
    return std::function<void()>([this, request, outcome] { Finished(request, *outcome); });
  };
  if (live) job_.Supersede(std::move(work), row_->Reporter());
  else job_.Start(std::move(work), row_->Reporter());
}

void TuningDock::Finished(const Request& request, const util::Expected<tracking::TrackOutcome>& outcome) {
  if (!outcome) return row_->Ended(JobRow::End::kFailed, QString::fromStdString(outcome.error().message));
  const tracking::TrackOutcome& result = *outcome;
  if (result.run.cancelled) return row_->Ended(JobRow::End::kCancelled, tr("Cancelled; nothing stored."));
  const QString figures = Figures(result);
  if (!request.live) return Store(request, result, figures);
  row_->Ended(JobRow::End::kDone, tr("Live, on the labelled frames: %1").arg(figures));
  EmitLiveAngles(request, result);
}

QString TuningDock::Figures(const tracking::TrackOutcome& result) const {
  QString figures = tr("%1 frames, reprojection RMSE %2 px, %3 divergence events, %4 ms per frame")
                        .arg(result.run.frames.size())
                        .arg(result.summary.reprojection_rmse_px.value_or(std::nan("")), 0, 'f', 3)
                        .arg(result.run.events.size())
                        .arg(result.summary.median_ms_per_frame, 0, 'f', 2);
  if (!result.summary.rotation_prior.empty())
    figures += tr("; joint angles by %1").arg(QString::fromStdString(result.summary.rotation_prior));
  return figures;
}

void TuningDock::Store(const Request& request, const tracking::TrackOutcome& result, const QString& figures) {
  const session::SavedRun run = tracking::MakeSavedRun(request.name, request.settings, result, document_->skeleton(),
                                                       exporting::FrameRate(document_->project()));
  const auto id = document_->SaveRun(run);
  if (!id) return row_->Ended(JobRow::End::kFailed, QString::fromStdString(id.error().message));
  row_->Ended(JobRow::End::kDone, tr("Stored run %1 '%2': %3").arg(*id).arg(QString::fromStdString(run.name), figures));
  checked_.insert(*id);  // a new run is plotted beside the ones checked
  RefreshRuns();
  emit runStored(*id);
}

// The live run's angles over the project's frames (NaN outside the labelled range), for the plots and the 3D view.
void TuningDock::EmitLiveAngles(const Request& request, const tracking::TrackOutcome& result) {
  const session::SavedRun run = tracking::MakeSavedRun("live", request.settings, result, document_->skeleton(),
                                                       exporting::FrameRate(document_->project()));
  auto angles = exporting::ReadRunAngles(document_->project(), run);
  if (!angles) return;
  auto aligned = std::make_shared<exporting::RunAngles>();
  aligned->columns = angles->columns;
  const Eigen::Index frames = document_->num_frames(), dofs = angles->mean.cols();
  aligned->mean = Eigen::MatrixXd::Constant(frames, dofs, std::nan(""));
  aligned->sigma = aligned->mean;
  const Eigen::Index rows = std::min<Eigen::Index>(angles->mean.rows(), frames - request.first_frame);
  if (rows > 0) {
    aligned->mean.middleRows(request.first_frame, rows) = angles->mean.topRows(rows);
    aligned->sigma.middleRows(request.first_frame, rows) = angles->sigma.topRows(rows);
  }
  emit liveAngles(aligned);
}

void TuningDock::RefreshRuns() {
  const QSignalBlocker block(runs_);
  runs_->clear();
  if (document_) {
    const auto runs = document_->project().Runs(/*with_states=*/false);
    for (const session::SavedRun& run : runs ? *runs : std::vector<session::SavedRun>{}) {
      const auto summary = tracking::RunSummary(run);
      const double rmse = summary && summary->reprojection_rmse_px ? *summary->reprojection_rmse_px : std::nan("");
      auto* item = new QListWidgetItem(tr("%1 · %2 · %3 · RMSE %4 px · %5")
                                           .arg(run.id)
                                           .arg(QString::fromStdString(run.name), QString::fromStdString(run.method))
                                           .arg(rmse, 0, 'f', 3)
                                           .arg(QString::fromStdString(run.created_at)),
                                       runs_);
      item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(run.id));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(checked_.count(run.id) ? Qt::Checked : Qt::Unchecked);
    }
  }
  emit runsChecked(CheckedRuns());
}

std::vector<std::int64_t> TuningDock::CheckedRuns() const {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < runs_->count(); ++i)
    if (runs_->item(i)->checkState() == Qt::Checked) ids.push_back(runs_->item(i)->data(Qt::UserRole).toLongLong());
  return ids;
}

}  // namespace chiro::gui
