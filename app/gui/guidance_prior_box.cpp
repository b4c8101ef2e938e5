#include "app/gui/guidance_prior_box.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "app/gui/workbench_document.h"
#include "core/gpdm/model_file.h"

namespace chiro::gui {
namespace {

// The choice's items, in GuidancePrior::Mode's order.
constexpr int kGivenGpdmItem = static_cast<int>(GuidancePrior::Mode::kGivenGpdm);

}  // namespace

GuidancePriorBox::GuidancePriorBox(QWidget* parent) : QGroupBox(tr("Labelling guidance: joint angles"), parent) {
  auto* layout = new QVBoxLayout(this);
  choice_ = new QComboBox(this);
  choice_->addItems({tr("constant velocity"), tr("periodic, learned while labelling"),
                     tr("GPDM, learned while labelling"), tr("GPDM from a file…")});
  choice_->setToolTip(
      tr("How the grid's predictions move the joint angles to the next frame. A learned prior is fitted in the "
         "background once a quarter of a second of flight and 8 frames more are labelled (38 frames at 120 fps), "
         "and again every 10 more; a fit that predicts the latest 8 frames much worse than constant velocity is "
         "refused. A GPDM file (chiro gpdm train) trained on another trial predicts from the start, and is "
         "dropped for a learned GPDM once it predicts the latest 8 frames worse than constant velocity, or "
         "with errors well beyond those it claims"));
  choice_->setEnabled(false);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(choice_);
  layout->addWidget(status_);
  connect(choice_, &QComboBox::activated, this,
          &GuidancePriorBox::Chosen);  // picking the file item again loads another
}

void GuidancePriorBox::SetDocument(WorkbenchDocument* document) {
  if (document_) disconnect(&document_->guidance_prior(), nullptr, this, nullptr);
  document_ = document;
  choice_->setEnabled(document != nullptr);
  if (document) connect(&document->guidance_prior(), &GuidancePrior::changed, this, &GuidancePriorBox::ShowStatus);
  ShowMode();
  ShowStatus();
}

void GuidancePriorBox::Chosen(int index) {
  if (!document_) return;
  if (index == kGivenGpdmItem) {
    LoadGpdmFile();
    ShowMode();  // back to the mode in use when no file was loaded
    return;
  }
  document_->guidance_prior().SetMode(static_cast<GuidancePrior::Mode>(index));
}

bool GuidancePriorBox::LoadGpdmFile() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("A GPDM trained on another trial"), QString(), tr("GPDM models (*.json)"));
  if (path.isEmpty() || !document_) return false;
  auto model = gpdm::ReadModelFile(path.toStdString());
  util::Status used = model ? document_->guidance_prior().UseGpdm(std::move(*model), QFileInfo(path).fileName())
                            : util::Status(model.error());
  if (!used) status_->setText(tr("Not loaded: %1").arg(QString::fromStdString(used.error().message)));
  return used.ok();
}

void GuidancePriorBox::ShowMode() {
  const QSignalBlocker quiet(choice_);
  choice_->setCurrentIndex(document_ ? static_cast<int>(document_->guidance_prior().mode()) : 0);
}

void GuidancePriorBox::ShowStatus() {
  status_->setText(document_ ? tr("Guiding: %1").arg(document_->guidance_prior().status()) : QString());
}

}  // namespace chiro::gui
