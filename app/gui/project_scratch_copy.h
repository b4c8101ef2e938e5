// A scratch copy of a project, made beside it (so its relative video paths
// resolve to the same files) and removed with the object: the benchmark labels
// and undoes, and a run killed half-way must not leave its labels in the
// user's project.
#pragma once

#include <QString>

namespace chiro::gui {

class ProjectScratchCopy {
 public:
  explicit ProjectScratchCopy(const QString& project);  // see error() on failure
  ~ProjectScratchCopy();
  ProjectScratchCopy(const ProjectScratchCopy&) = delete;
  ProjectScratchCopy& operator=(const ProjectScratchCopy&) = delete;

  const QString& path() const { return path_; }  // empty on failure
  const QString& error() const { return error_; }

 private:
  QString path_, error_;
};

}  // namespace chiro::gui
