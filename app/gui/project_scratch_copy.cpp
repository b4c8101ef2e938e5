#include "app/gui/project_scratch_copy.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "core/session/project.h"

namespace chiro::gui {

ProjectScratchCopy::ProjectScratchCopy(const QString& project) {
  const QFileInfo original(project);
  const QString copy = original.absoluteDir().filePath(
      QStringLiteral(".%1.scratch-%2.chiro").arg(original.completeBaseName()).arg(QCoreApplication::applicationPid()));
  auto opened = session::Project::Open(project.toStdString());
  if (!opened) {
    error_ = QString::fromStdString(opened.error().message);
    return;
  }
  if (const util::Status status = opened->CopyTo(copy.toStdString()); !status) {
    error_ = QString::fromStdString(status.error().message);
    return;
  }
  path_ = copy;
}

ProjectScratchCopy::~ProjectScratchCopy() {
  if (path_.isEmpty()) return;
  for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
    QFile::remove(path_ + suffix);
}

}  // namespace chiro::gui
