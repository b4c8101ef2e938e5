// The controls a dock runs its long work with, the same in every dock: a start
// button beside Cancel, a progress bar that shows what the work says it is
// doing, and a status line for the outcome. The dock runs the work (on a
// BackgroundJob) and tells the row where it stands.
#pragma once

#include <QString>
#include <QWidget>
#include <string>

#include "core/util/progress.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace chiro::gui {

class JobRow : public QWidget {
  Q_OBJECT

 public:
  enum class End { kDone, kCancelled, kFailed };

  JobRow(const QString& start_text, QWidget* parent = nullptr);

  QPushButton* start_button() const { return start_; }
  QPushButton* cancel_button() const { return cancel_; }
  QLabel* status() const { return status_; }

  void SetBusy(bool busy);  // start off and Cancel on while work runs
  // Busy, the bar at 0 showing bar_text (empty: the percentage), the status line saying what runs.
  void Began(const QString& status, const QString& bar_text = {});
  void ShowProgress(double fraction, const std::string& message);  // message empty: the percentage
  util::ProgressCallback Reporter();  // ShowProgress as a callback, for BackgroundJob (on the GUI thread)
  // Idle again: done fills the bar (bar_text, else the percentage); cancelled says so; failed clears it.
  void Ended(End end, const QString& status, const QString& bar_text = {});

 private:
  QPushButton *start_, *cancel_;
  QProgressBar* bar_;
  QLabel* status_;
};

}  // namespace chiro::gui
