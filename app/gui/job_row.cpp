#include "app/gui/job_row.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace chiro::gui {
namespace {

constexpr int kBarSteps = 1000;
const QString kPercentage = QStringLiteral("%p%");

}  // namespace

JobRow::JobRow(const QString& start_text, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(start_text, this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setToolTip(tr("Stop the work at its next step"));
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, kBarSteps);
  bar_->setTextVisible(true);
  bar_->setFormat(QString());
  layout->addWidget(bar_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  SetBusy(false);
}

void JobRow::SetBusy(bool busy) {
  start_->setEnabled(!busy);
  cancel_->setEnabled(busy);
}

void JobRow::Began(const QString& status, const QString& bar_text) {
  SetBusy(true);
  bar_->setValue(0);
  bar_->setFormat(bar_text.isEmpty() ? kPercentage : bar_text);
  status_->setText(status);
}

void JobRow::ShowProgress(double fraction, const std::string& message) {
  bar_->setValue(static_cast<int>(kBarSteps * fraction));
  bar_->setFormat(message.empty() ? kPercentage : QString::fromStdString(message));
}

util::ProgressCallback JobRow::Reporter() {
  return [this](double fraction, const std::string& message) { ShowProgress(fraction, message); };
}

void JobRow::Ended(End end, const QString& status, const QString& bar_text) {
  SetBusy(false);
  switch (end) {
    case End::kDone:
      bar_->setValue(kBarSteps);
      bar_->setFormat(bar_text.isEmpty() ? kPercentage : bar_text);
      break;
    case End::kCancelled: bar_->setFormat(tr("cancelled")); break;
    case End::kFailed: bar_->setFormat(QString()); break;
  }
  status_->setText(status);
}

}  // namespace chiro::gui
