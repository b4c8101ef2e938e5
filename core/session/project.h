// A ChiroTrack project: one SQLite file (.chiro) holding the cameras and their
// calibration, each camera's video or image sequence, the skeleton, the labels
// with provenance and time of edit, estimator settings and saved runs.
//
// Crash safety: WAL journal; every edit is its own transaction (a frame's
// auto labels one transaction together), so a crash loses at most the edit
// in flight. Schema: PRAGMA user_version, upgraded by
// the migrations in project_schema.cpp; a file from a newer ChiroTrack is
// refused. The format is documented in docs/project-format.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/calibration.h"
#include "core/camera/label_key.h"
#include "core/camera/label_provenance.h"
#include "core/camera/point_tracks.h"
#include "core/kinematics/skeleton.h"
#include "core/kinematics/skeleton_file.h"
#include "core/session/sqlite_db.h"
#include "core/util/expected.h"

namespace chiro::session {

inline constexpr int kSchemaVersion = 1;

enum class SourceKind { kVideo, kImages };

struct CameraSource {
  std::string camera_name;
  SourceKind kind = SourceKind::kVideo;
  std::string path;  // as stored: relative to the project file's folder when possible
  int frame_count = 0;
  double fps = 0;
  int frame_offset = 0;  // this camera's frame i shows project frame i - offset
};

struct ProjectSetup {
  camera::Calibration calibration;    // top-left pixels (DLT cameras declared)
  std::vector<CameraSource> sources;  // one per camera, in calibration order; paths as given
  std::string skeleton_json;          // empty: the built-in bat
};

struct Label {
  camera::LabelKey key;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // raw pixels, top-left; unused when untrackable
  camera::LabelProvenance provenance = camera::LabelProvenance::kManual;
  std::string edited_at;  // UTC, ISO 8601, set by the store
};

// One slot's edit: store the label, or remove the slot's label (nullopt).
struct LabelEdit {
  camera::LabelKey key;
  std::optional<Label> label;
};

struct SavedRun {
  std::int64_t id = 0;
  std::string name, method;
  std::string settings_json, summary_json, states_csv;
  std::string created_at;
};

class Project {
 public:
  // Refuses to overwrite an existing file.
  static util::Expected<Project> Create(const std::string& path, const ProjectSetup& setup);
  static util::Expected<Project> Open(const std::string& path);

  const std::string& path() const { return db_.path(); }
  int schema_version() const { return schema_version_; }
  const camera::Calibration& calibration() const { return calibration_; }
  const kinematics::Skeleton& skeleton() const { return skeleton_; }
  const std::vector<CameraSource>& sources() const { return sources_; }
  // A source's path resolved against the project file's folder.
  std::string ResolvedPath(const CameraSource& source) const;
  // Project frames: the longest camera's frames after its offset.
  int num_frames() const;
  // A consistent copy of the whole file at `path` (SQLite's VACUUM INTO), while it stays open; refuses to
  // overwrite. Sources stay relative, so a copy beside the original finds the same videos.
  util::Status CopyTo(const std::string& path) const;

  // A new calibration of the same cameras (the self-calibration wizard's): one camera per source, in the
  // project's order, each taking the project's camera name. The one before is kept in the file (meta
  // "calibration_toml_previous"), written in the same transaction. Labels are pixels and stay as they are.
  util::Status ReplaceCalibration(const camera::Calibration& calibration);
  // The calibration ReplaceCalibration replaced last, if any.
  util::Expected<std::optional<camera::Calibration>> PreviousCalibration() const;

  util::Status SetLabel(const Label& label);
  util::Status RemoveLabel(const camera::LabelKey& key);
  // Many edits in one transaction (a frame's auto labels): all of them stored, or none and the error. One
  // transaction and one prepared statement, not one of each per label: 212 labels in 0.46 ms, not 3.3 ms.
  util::Status ApplyLabelEdits(const std::vector<LabelEdit>& edits);
  util::Expected<std::vector<Label>> LabelsInFrame(int frame) const;
  util::Expected<int> CountLabels() const;
  // Every label as point tracks over num_frames() (NaN where none or untrackable).
  util::Expected<camera::PointTracks2d> AllLabels() const;
  // Replaces the labels of the given tracks' finite entries, in one transaction.
  util::Expected<int> ImportLabels(const camera::PointTracks2d& tracks, camera::LabelProvenance provenance);

  util::Status SetSetting(const std::string& key, const std::string& json);
  util::Expected<std::optional<std::string>> Setting(const std::string& key) const;

  util::Expected<std::int64_t> SaveRun(const SavedRun& run);
  util::Expected<std::vector<SavedRun>> Runs(bool with_states) const;

 private:
  Project(Database db, int schema_version) : db_(std::move(db)), schema_version_(schema_version) {}
  util::Status Load();
  void CheckIndices(const camera::LabelKey& key) const;

  mutable Database db_;
  int schema_version_;
  camera::Calibration calibration_;
  kinematics::Skeleton skeleton_ = kinematics::BuiltinBat();
  std::vector<CameraSource> sources_;
};

}  // namespace chiro::session
