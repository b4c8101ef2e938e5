#include "app/gui/demo_builder.h"

#include <QApplication>
#include <QDir>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QThread>
#include <atomic>
#include <mutex>
#include <thread>

#include "core/demo/demo_project.h"

namespace chiro::gui {

QString DemoFolder() {
  const QByteArray custom = qgetenv("CHIRO_DEMO_DIR");
  if (!custom.isEmpty()) return QString::fromLocal8Bit(custom);
  // The number changes with the demo's content, so an older cached demo is not
  // reused (2: the videos have a keyframe every 30 frames; 3: rendered with the
  // GoPro-like realism, blur, noise, distractors and membranes).
  return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/demo-3";
}

QString EnsureDemoWithProgress(QWidget* parent) {
  const std::string folder = DemoFolder().toStdString();
  QDir().mkpath(DemoFolder());
  QProgressDialog dialog(QObject::tr("Building the demo project…"), QObject::tr("Cancel"), 0, 1000, parent);
  dialog.setWindowTitle(QObject::tr("ChiroTrack demo"));
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(300);  // an already built demo opens without a flash

  util::CancelToken cancel;
  std::atomic<double> fraction{0};
  std::mutex message_mutex;
  std::string message;
  std::atomic<bool> done{false};
  util::Expected<std::string> result = util::Error{"not built"};
  std::thread worker([&] {
    result = demo::EnsureDemoProject(
        folder, {},
        [&](double f, const std::string& what) {
          fraction = f;
          std::lock_guard lock(message_mutex);
          message = what;
        },
        &cancel);
    done = true;
  });
  while (!done) {
    if (dialog.wasCanceled()) cancel.Cancel();
    dialog.setValue(static_cast<int>(fraction * 1000));
    {
      std::lock_guard lock(message_mutex);
      if (!message.empty()) dialog.setLabelText(QString::fromStdString(message) + "…");
    }
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(20);
  }
  worker.join();
  dialog.reset();
  if (!result) {
    if (!cancel.cancelled()) {
      QMessageBox::critical(parent, QObject::tr("Demo"), QString::fromStdString(result.error().message));
    }
    return {};
  }
  return QString::fromStdString(*result);
}

}  // namespace chiro::gui
