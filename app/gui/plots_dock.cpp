#include "app/gui/plots_dock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace chiro::gui {
namespace {

const QColor kRunColours[] = {QColor(30, 120, 220), QColor(230, 90, 40), QColor(40, 160, 70), QColor(150, 70, 200),
                              QColor(200, 160, 0)};

}  // namespace

PlotsDock::PlotsDock(QWidget* parent) : QDockWidget(tr("Plots"), parent) {
  setObjectName("plots");
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(2, 2, 2, 2);
  dof_ = new QComboBox(panel);
  dof_->setToolTip(tr("The joint coordinate to plot"));
  layout->addWidget(dof_);
  note_ = new QLabel(tr("Check runs in the Estimator dock to plot them."), panel);
  layout->addWidget(note_);
  plot_ = new widgets::AnglePlot(panel);
  layout->addWidget(plot_, 1);
  auto* save = new QPushButton(tr("Save image…"), panel);
  save->setToolTip(tr("Save the plot as a PNG"));
  connect(save, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Save the plot"), "plot.png", tr("PNG images (*.png)"));
    if (!file.isEmpty() && !plot_->grab().save(file, "PNG")) QMessageBox::warning(this, tr("Save image"), tr("Cannot write %1").arg(file));
  });
  layout->addWidget(save, 0, Qt::AlignRight);
  setWidget(panel);
  connect(dof_, &QComboBox::currentIndexChanged, this, &PlotsDock::Redraw);
  connect(plot_, &widgets::AnglePlot::frameClicked, this, [this](int frame) {
    if (document_) document_->SetFrame(frame);
  });
}

void PlotsDock::SetDocument(WorkbenchDocument* document) {
  document_ = document;
  runs_.clear();
  ids_.clear();
  const QSignalBlocker block(dof_);
  dof_->clear();
  if (document) {
    const kinematics::Skeleton& skeleton = document->skeleton();
    for (int d = 0; d < skeleton.num_dof(); ++d) {
      dof_->addItem(tr("group %1 · %2").arg(skeleton.dof_group(d)).arg(QString::fromStdString(skeleton.dof_name(d))));
    }
    connect(document, &WorkbenchDocument::frameChanged, plot_, &widgets::AnglePlot::SetCurrentFrame);
  }
  Redraw();
}

void PlotsDock::SetDof(int dof) { dof_->setCurrentIndex(dof); }

void PlotsDock::SetRuns(const std::vector<std::int64_t>& ids) {
  ids_ = ids;
  const bool all_loaded = std::all_of(ids.begin(), ids.end(), [&](std::int64_t id) { return runs_.count(id) > 0; });
  if (document_ && !all_loaded) {  // the states of every run are read only for a run not loaded yet
    const auto stored = document_->project().Runs(/*with_states=*/true);
    if (stored) {
      for (const session::SavedRun& run : *stored) {
        if (runs_.count(run.id) || std::find(ids.begin(), ids.end(), run.id) == ids.end()) continue;
        auto angles = exporting::ReadRunAngles(document_->project(), run);
        if (angles) runs_[run.id] = {run.name, std::move(*angles)};
      }
    }
  }
  Redraw();
}

void PlotsDock::Redraw() {
  const int dof = dof_->currentIndex();
  note_->setVisible(ids_.empty());
  if (!document_ || dof < 0) {
    plot_->SetSeries(QString(), QString(), {});
    return;
  }
  const kinematics::Skeleton& skeleton = document_->skeleton();
  const bool prismatic = skeleton.dof_row(dof).type == kinematics::JointType::kPrismatic;
  const double scale = prismatic ? 1000 : 180 / M_PI;  // mm or degrees
  std::vector<widgets::AngleSeries> series;
  for (size_t i = 0; i < ids_.size(); ++i) {
    const auto found = runs_.find(ids_[i]);
    if (found == runs_.end()) continue;
    const exporting::RunAngles& angles = found->second.second;
    widgets::AngleSeries s{QString("%1 '%2'").arg(ids_[i]).arg(QString::fromStdString(found->second.first)),
                           kRunColours[i % std::size(kRunColours)], {}, {}};
    for (Eigen::Index f = 0; f < angles.mean.rows(); ++f) {
      s.mean.push_back(scale * angles.mean(f, dof));
      s.sigma.push_back(scale * angles.sigma(f, dof));
    }
    series.push_back(std::move(s));
  }
  plot_->SetSeries(QString::fromStdString(skeleton.dof_name(dof)), prismatic ? tr("mm") : tr("degrees"), series);
  plot_->SetCurrentFrame(document_->frame());
}

}  // namespace chiro::gui
