// The main window's auto-labelling: Auto-label frame (Ctrl+L), the doubtful
// proposals one by one (N), the next-best click (G), and Track forward (T; Esc or Cancel stops it) with
// its progress bar in the status bar.
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "widgets/camera_grid.h"

namespace chiro::gui {
namespace {

QString Summary(const labelling::AutoLabelResult& result, int frame) {
  if (!result.guided) return QObject::tr("Frame %1: no predictions to search from yet").arg(frame);
  QString text = QObject::tr("Auto-labelled frame %1: %2 labelled, %3 doubtful, %4 behind a wing, %5 not found · %6 ms")
                     .arg(frame)
                     .arg(result.labelled)
                     .arg(result.doubtful)
                     .arg(result.hidden)
                     .arg(result.dropped)
                     .arg(result.ms, 0, 'f', 0);
  if (result.doubtful > 0) text += QObject::tr(" · N goes through the doubtful ones");
  return text;
}

}  // namespace

QString MainWindow::status_text() const { return status_->text(); }

void MainWindow::BuildTrackingBar() {
  track_ = new TrackForward(this);
  track_bar_ = new QProgressBar(this);
  track_bar_->setMaximumWidth(320);
  track_bar_->setTextVisible(true);
  track_cancel_ = new QPushButton(tr("Cancel"), this);
  track_cancel_->setToolTip(tr("Stop tracking (Esc)"));
  statusBar()->addPermanentWidget(track_bar_);
  statusBar()->addPermanentWidget(track_cancel_);
  track_bar_->hide();
  track_cancel_->hide();
  connect(track_cancel_, &QPushButton::clicked, track_, &TrackForward::Stop);
  connect(track_, &TrackForward::progress, this, [this](int done, int frame, int labelled) {
    track_bar_->setValue(done);
    track_bar_->setFormat(tr("Track forward: frame %1, %2 labelled").arg(frame).arg(labelled));
  });
  connect(track_, &TrackForward::finished, this, [this](TrackForward::End, const QString& message) {
    track_bar_->hide();
    track_cancel_->hide();
    if (overlay_frame_ == document_->frame()) {
      RefreshNextClick();  // the frame's auto labels rebuilt the rest (labelsChanged)
    } else {               // a frame it stepped to and did not label, or one the person went to meanwhile
      RefreshOverlays();
      RefreshMarkerStatus();
    }
    status_->setText(message);
  });
}

void MainWindow::AutoLabelFrame() {
  if (!document_ || track_->running()) return;
  if (!document_->FrameReady()) {
    status_->setText(
        tr("Frame %1 is still decoding, or the filter is catching up: try again in a moment").arg(document_->frame()));
    return;
  }
  const labelling::AutoLabelResult& result = document_->AutoLabel();
  doubt_cursor_ = -1;
  status_->setText(Summary(result, document_->frame()));
}

// The next doubtful proposal still without a label, most doubtful first, wrapping round.
void MainWindow::NextDoubtful() {
  if (!document_) return;
  const std::vector<const labelling::Proposal*> order = document_->proposals().DoubtOrder();
  const int n = static_cast<int>(order.size());
  for (int i = 1; i <= n; ++i) {
    const int at = ((doubt_cursor_ + i) % n + n) % n;
    const labelling::Proposal& p = *order[static_cast<size_t>(at)];
    if (!document_->DoubtfulAt(p.marker, p.camera)) continue;  // labelled since
    doubt_cursor_ = at;
    last_camera_ = p.camera.value;
    if (grid_->single() >= 0) grid_->ShowSingle(p.camera.value);
    document_->SetCurrentMarker(p.marker.value);
    status_->setText(
        tr("Doubtful: %1 in %2, %3 (confidence %4) · A accepts it, a click corrects it")
            .arg(QString::fromStdString(document_->skeleton().markers()[static_cast<size_t>(p.marker.value)].name),
                 QString::fromStdString(document_->cameras()[static_cast<size_t>(p.camera.value)].name()),
                 QString::fromUtf8(labelling::ProposalReasonText(p.reason)))
            .arg(p.confidence, 0, 'f', 2));
    return;
  }
  status_->setText(tr("No doubtful proposals left in frame %1").arg(document_->frame()));
}

// The slot the tiles show as the next-best click made current, its camera the active one (and shown alone in
// single view), so the next click labels it.
void MainWindow::GoToNextClick() {
  if (!document_) return;
  if (!next_click_) {
    status_->setText(
        !document_->guidance().guidance_estimate()
            ? tr("No next-best click: the filter does not guide frame %1 yet").arg(document_->frame())
            : tr("No next-best click: every shown prediction of frame %1 has a label").arg(document_->frame()));
    return;
  }
  const labelling::ClickSuggestion suggestion = *next_click_;
  last_camera_ = suggestion.camera.value;
  if (grid_->single() >= 0) grid_->ShowSingle(suggestion.camera.value);
  document_->SetCurrentMarker(suggestion.marker.value);
  status_->setText(
      tr("Next-best click: %1 in %2 (%3 nats about the other slots) · click its dot, or A accepts the "
         "prediction")
          .arg(QString::fromStdString(
                   document_->skeleton().markers()[static_cast<size_t>(suggestion.marker.value)].name),
               QString::fromStdString(document_->cameras()[static_cast<size_t>(suggestion.camera.value)].name()))
          .arg(suggestion.gain_nats, 0, 'f', 1));
}

void MainWindow::StartTracking() {
  if (!document_ || track_->running()) return;
  if (play_timer_.isActive()) TogglePlay();
  track_bar_->setRange(0, document_->num_frames() - document_->frame());
  track_bar_->setValue(0);
  track_bar_->setFormat(tr("Track forward from frame %1").arg(document_->frame()));
  track_bar_->show();
  track_cancel_->show();
  track_->Start(document_.get());
}

}  // namespace chiro::gui
