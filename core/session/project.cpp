#include "core/session/project.h"

#include <algorithm>
#include <filesystem>

#include "core/camera/calibration_formats.h"
#include "core/kinematics/skeleton_file.h"
#include "core/session/project_schema.h"
#include "core/util/check.h"

namespace chiro::session {

using camera::LabelKey;
using camera::LabelProvenance;
using util::Error;
namespace fs = std::filesystem;

namespace {

constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

// Sets a label (replacing the one of the same frame, camera and marker), stamped now.
const std::string kUpsertLabel =
    std::string(
        "INSERT OR REPLACE INTO labels(frame, camera, marker, x, y, provenance, edited_at) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ") +
    kNow + ")";

const char* KindName(SourceKind kind) { return kind == SourceKind::kVideo ? "video" : "images"; }

// Relative to the project's folder when the source lies on the same root.
std::string StoredPath(const std::string& project_path, const std::string& source_path) {
  const fs::path folder = fs::absolute(project_path).parent_path();
  const fs::path source = fs::absolute(source_path);
  if (source.root_name() != folder.root_name()) return source.string();
  const fs::path relative = source.lexically_normal().lexically_relative(folder.lexically_normal());
  return relative.empty() ? source.string() : relative.generic_string();
}

}  // namespace

util::Expected<Project> Project::Create(const std::string& path, const ProjectSetup& setup) {
  if (fs::exists(path)) return Error{path + ": already exists (a project is never overwritten)"};
  if (setup.sources.size() != setup.calibration.cameras.size()) {
    return Error{path + ": the calibration has " + std::to_string(setup.calibration.cameras.size()) + " cameras but " +
                 std::to_string(setup.sources.size()) + " videos or image folders were given"};
  }
  std::vector<std::string> notes;
  auto toml = camera::FormatAniposeToml(setup.calibration, notes);
  if (!toml) return toml.error();
  const std::string skeleton_json = setup.skeleton_json.empty() ? kinematics::BuiltinBatJson() : setup.skeleton_json;
  if (auto skeleton = kinematics::ParseSkeletonJson(skeleton_json, "skeleton"); !skeleton) return skeleton.error();

  auto db = Database::Open(path, true);
  if (!db) return db.error();
  if (auto status = CreateSchema(*db); !status) return status.error();
  Transaction transaction(*db);
  if (!transaction.begun()) return transaction.begun().error();
  auto meta = db->Prepare("INSERT INTO meta(key, value) VALUES (?1, ?2)");
  if (!meta) return meta.error();
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"calibration_toml", *toml},
                                   {"skeleton_json", skeleton_json},
                                   {"created_by", "ChiroTrack"}}) {
    if (auto status = meta->Bind(1, key).Bind(2, value).Run(); !status) return status.error();
  }
  auto camera = db->Prepare(
      "INSERT INTO cameras(idx, name, source_kind, source_path, frame_count, fps, frame_offset) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  if (!camera) return camera.error();
  for (size_t k = 0; k < setup.sources.size(); ++k) {
    const CameraSource& source = setup.sources[k];
    auto status = camera->Bind(1, static_cast<std::int64_t>(k))
                      .Bind(2, setup.calibration.cameras[k].name())
                      .Bind(3, std::string(KindName(source.kind)))
                      .Bind(4, StoredPath(path, source.path))
                      .Bind(5, static_cast<std::int64_t>(source.frame_count))
                      .Bind(6, source.fps)
                      .Bind(7, static_cast<std::int64_t>(source.frame_offset))
                      .Run();
    if (!status) return status.error();
  }
  if (auto status = transaction.Commit(); !status) return status.error();
  return Open(path);
}

util::Expected<Project> Project::Open(const std::string& path) {
  if (!fs::exists(path)) return Error{path + ": no such project file"};
  auto db = Database::Open(path, false);
  if (!db) return db.error();
  auto version = CheckSchema(*db);
  if (!version) return version.error();
  if (*version < kSchemaVersion) {
    if (auto status = Migrate(*db, *version); !status) return status.error();
  }
  Project project(std::move(*db), kSchemaVersion);
  if (auto status = project.Load(); !status) return status.error();
  return project;
}

util::Status Project::Load() {
  auto meta = db_.Prepare("SELECT key, value FROM meta");
  if (!meta) return meta.error();
  std::string toml, skeleton_json;
  while (meta->Step()) {
    if (meta->Text(0) == "calibration_toml") toml = meta->Text(1);
    if (meta->Text(0) == "skeleton_json") skeleton_json = meta->Text(1);
  }
  if (!meta->status()) return meta->status();
  auto calibration = camera::ParseAniposeToml(toml, path() + " (calibration)");
  if (!calibration) return calibration.error();
  calibration_ = std::move(*calibration);
  auto skeleton = kinematics::ParseSkeletonJson(skeleton_json, path() + " (skeleton)");
  if (!skeleton) return skeleton.error();
  skeleton_ = std::move(*skeleton);

  auto cameras =
      db_.Prepare("SELECT name, source_kind, source_path, frame_count, fps, frame_offset FROM cameras ORDER BY idx");
  if (!cameras) return cameras.error();
  while (cameras->Step()) {
    sources_.push_back({cameras->Text(0), cameras->Text(1) == "images" ? SourceKind::kImages : SourceKind::kVideo,
                        cameras->Text(2), static_cast<int>(cameras->Int(3)), cameras->Double(4),
                        static_cast<int>(cameras->Int(5))});
  }
  if (!cameras->status()) return cameras->status();
  if (sources_.size() != calibration_.cameras.size()) {
    return Error{path() + ": damaged project: " + std::to_string(sources_.size()) + " camera sources for " +
                 std::to_string(calibration_.cameras.size()) + " calibrated cameras"};
  }
  return util::Ok{};
}

util::Status Project::ReplaceCalibration(const camera::Calibration& calibration) {
  if (calibration.cameras.size() != sources_.size()) {
    return Error{path() + ": the new calibration has " + std::to_string(calibration.cameras.size()) +
                 " cameras but the project has " + std::to_string(sources_.size())};
  }
  camera::Calibration renamed = calibration;
  for (size_t k = 0; k < sources_.size(); ++k)
    renamed.cameras[k] = calibration.cameras[k].Renamed(calibration_.cameras[k].name());
  std::vector<std::string> notes;
  auto toml = camera::FormatAniposeToml(renamed, notes);
  if (!toml) return toml.error();
  auto previous = camera::FormatAniposeToml(calibration_, notes);
  if (!previous) return previous.error();
  auto stored = camera::ParseAniposeToml(*toml, path() + " (new calibration)");  // as Load will read it
  if (!stored) return stored.error();
  Transaction transaction(db_);
  if (!transaction.begun()) return transaction.begun().error();
  auto meta = db_.Prepare("INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
  if (!meta) return meta.error();
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"calibration_toml_previous", *previous}, {"calibration_toml", *toml}}) {
    if (auto status = meta->Bind(1, key).Bind(2, value).Run(); !status) return status.error();
  }
  if (auto status = transaction.Commit(); !status) return status.error();
  calibration_ = std::move(*stored);
  return util::Ok{};
}

util::Expected<std::optional<camera::Calibration>> Project::PreviousCalibration() const {
  auto meta = db_.Prepare("SELECT value FROM meta WHERE key = 'calibration_toml_previous'");
  if (!meta) return meta.error();
  if (!meta->Step()) {
    if (!meta->status()) return meta->status().error();
    return std::optional<camera::Calibration>{};
  }
  auto calibration = camera::ParseAniposeToml(meta->Text(0), path() + " (previous calibration)");
  if (!calibration) return calibration.error();
  return std::optional<camera::Calibration>(std::move(*calibration));
}

std::string Project::ResolvedPath(const CameraSource& source) const {
  const fs::path stored(source.path);
  if (stored.is_absolute()) return stored.string();
  return (fs::absolute(path()).parent_path() / stored).lexically_normal().string();
}

int Project::num_frames() const {
  int frames = 0;
  for (const CameraSource& source : sources_)
    frames = std::max(frames, source.frame_count - source.frame_offset);  // as FrameLoader decodes them
  return frames;
}

void Project::CheckIndices(const LabelKey& key) const {
  CHIRO_CHECK(key.camera.value >= 0 && static_cast<size_t>(key.camera.value) < sources_.size(),
              "camera index out of range");
  CHIRO_CHECK(key.marker.value >= 0 && static_cast<size_t>(key.marker.value) < skeleton_.markers().size(),
              "marker index out of range");
}

namespace {

constexpr const char* kDeleteLabel = "DELETE FROM labels WHERE frame = ?1 AND camera = ?2 AND marker = ?3";

Statement& BindKey(Statement& statement, const LabelKey& key) {
  return statement.Bind(1, static_cast<std::int64_t>(key.frame.value))
      .Bind(2, static_cast<std::int64_t>(key.camera.value))
      .Bind(3, static_cast<std::int64_t>(key.marker.value));
}

// kUpsertLabel with the label bound; an error for a pixel label without a finite pixel.
util::Status RunUpsert(Statement& statement, const Label& label, const std::string& path) {
  BindKey(statement, label.key).Bind(6, std::string(camera::ProvenanceName(label.provenance)));
  if (label.provenance == LabelProvenance::kUntrackable) {
    statement.BindNull(4).BindNull(5);
  } else {
    if (!label.px.allFinite()) return Error{path + ": a label needs a finite pixel (mark it untrackable instead)"};
    statement.Bind(4, label.px.x()).Bind(5, label.px.y());
  }
  return statement.Run();
}

}  // namespace

util::Status Project::SetLabel(const Label& label) {
  CheckIndices(label.key);
  auto statement = db_.Prepare(kUpsertLabel);
  if (!statement) return statement.error();
  return RunUpsert(*statement, label, path());  // autocommit: one edit, one transaction
}

util::Status Project::RemoveLabel(const LabelKey& key) {
  CheckIndices(key);
  auto statement = db_.Prepare(kDeleteLabel);
  if (!statement) return statement.error();
  return BindKey(*statement, key).Run();
}

util::Status Project::ApplyLabelEdits(const std::vector<LabelEdit>& edits) {
  for (const LabelEdit& edit : edits) {
    CheckIndices(edit.key);
    CHIRO_CHECK(!edit.label || edit.label->key == edit.key, "an edit's label is of its own slot");
  }
  Transaction transaction(db_);
  if (!transaction.begun()) return transaction.begun().error();
  auto upsert = db_.Prepare(kUpsertLabel);
  if (!upsert) return upsert.error();
  auto remove = db_.Prepare(kDeleteLabel);
  if (!remove) return remove.error();
  for (const LabelEdit& edit : edits) {
    const util::Status status = edit.label ? RunUpsert(*upsert, *edit.label, path()) : BindKey(*remove, edit.key).Run();
    if (!status) return status.error();
  }
  return transaction.Commit();
}

util::Expected<std::vector<Label>> Project::LabelsInFrame(int frame) const {
  auto statement = db_.Prepare(
      "SELECT frame, marker, camera, x, y, provenance, edited_at FROM labels WHERE frame = ?1 ORDER BY marker, camera");
  if (!statement) return statement.error();
  statement->Bind(1, static_cast<std::int64_t>(frame));
  std::vector<Label> labels;
  while (statement->Step()) {
    Label label;
    label.key = {camera::FrameIndex(static_cast<int>(statement->Int(0))),
                 camera::MarkerIndex(static_cast<int>(statement->Int(1))),
                 camera::CameraIndex(static_cast<int>(statement->Int(2)))};
    label.px = {statement->Double(3), statement->Double(4)};
    label.provenance = camera::ParseProvenance(statement->Text(5)).value_or(LabelProvenance::kManual);
    label.edited_at = statement->Text(6);
    labels.push_back(label);
  }
  if (!statement->status()) return statement->status().error();
  return labels;
}

util::Expected<int> Project::CountLabels() const {
  auto statement = db_.Prepare("SELECT COUNT(*) FROM labels WHERE provenance != 'untrackable'");
  if (!statement) return statement.error();
  if (!statement->Step()) return Error{path() + ": cannot count the labels"};
  return static_cast<int>(statement->Int(0));
}

util::Expected<camera::PointTracks2d> Project::AllLabels() const {
  std::vector<std::string> names;
  for (const auto& marker : skeleton_.markers()) names.push_back(marker.name);
  camera::PointTracks2d tracks =
      camera::PointTracks2d::Empty(names, static_cast<int>(sources_.size()), std::max(1, num_frames()));
  auto statement = db_.Prepare("SELECT frame, camera, marker, x, y FROM labels WHERE provenance != 'untrackable'");
  if (!statement) return statement.error();
  while (statement->Step()) {
    const int frame = static_cast<int>(statement->Int(0));
    if (frame < 0 || frame >= tracks.num_frames()) continue;  // beyond every video: kept, not shown
    tracks.Set(camera::FrameIndex(frame), camera::MarkerIndex(static_cast<int>(statement->Int(2))),
               camera::CameraIndex(static_cast<int>(statement->Int(1))), {statement->Double(3), statement->Double(4)});
  }
  if (!statement->status()) return statement->status().error();
  return tracks;
}

util::Expected<int> Project::ImportLabels(const camera::PointTracks2d& tracks, LabelProvenance provenance) {
  if (tracks.num_cameras != static_cast<int>(sources_.size()) ||
      tracks.num_points() != static_cast<int>(skeleton_.markers().size())) {
    return Error{path() + ": the points have " + std::to_string(tracks.num_points()) + " markers in " +
                 std::to_string(tracks.num_cameras) + " cameras; the project has " +
                 std::to_string(skeleton_.markers().size()) + " markers in " + std::to_string(sources_.size())};
  }
  Transaction transaction(db_);
  if (!transaction.begun()) return transaction.begun().error();
  auto statement = db_.Prepare(kUpsertLabel);
  if (!statement) return statement.error();
  int imported = 0;
  for (int f = 0; f < tracks.num_frames(); ++f) {
    for (int m = 0; m < tracks.num_points(); ++m) {
      for (int k = 0; k < tracks.num_cameras; ++k) {
        const Eigen::Vector2d px = tracks.Get(camera::FrameIndex(f), camera::MarkerIndex(m), camera::CameraIndex(k));
        if (!px.allFinite()) continue;
        auto status = statement->Bind(1, static_cast<std::int64_t>(f))
                          .Bind(2, static_cast<std::int64_t>(k))
                          .Bind(3, static_cast<std::int64_t>(m))
                          .Bind(4, px.x())
                          .Bind(5, px.y())
                          .Bind(6, std::string(camera::ProvenanceName(provenance)))
                          .Run();
        if (!status) return status.error();
        ++imported;
      }
    }
  }
  if (auto status = transaction.Commit(); !status) return status.error();
  return imported;
}

util::Status Project::CopyTo(const std::string& path) const {
  if (fs::exists(path)) return Error{path + ": exists already; a project copy does not overwrite it"};
  auto statement = db_.Prepare("VACUUM INTO ?1");
  if (!statement) return statement.error();
  return statement->Bind(1, path).Run();
}

util::Status Project::SetSetting(const std::string& key, const std::string& json) {
  auto statement = db_.Prepare("INSERT OR REPLACE INTO settings(key, value) VALUES (?1, ?2)");
  if (!statement) return statement.error();
  return statement->Bind(1, key).Bind(2, json).Run();
}

util::Expected<std::optional<std::string>> Project::Setting(const std::string& key) const {
  auto statement = db_.Prepare("SELECT value FROM settings WHERE key = ?1");
  if (!statement) return statement.error();
  statement->Bind(1, key);
  if (statement->Step()) return std::optional<std::string>(statement->Text(0));
  if (!statement->status()) return statement->status().error();
  return std::optional<std::string>();
}

util::Expected<std::int64_t> Project::SaveRun(const SavedRun& run) {
  auto statement = db_.Prepare(std::string("INSERT INTO runs(name, method, settings, summary, states_csv, created_at) "
                                           "VALUES (?1, ?2, ?3, ?4, ?5, ") +
                               kNow + ")");
  if (!statement) return statement.error();
  auto status = statement->Bind(1, run.name)
                    .Bind(2, run.method)
                    .Bind(3, run.settings_json)
                    .Bind(4, run.summary_json)
                    .Bind(5, run.states_csv)
                    .Run();
  if (!status) return status.error();
  return db_.LastInsertId();
}

util::Expected<std::vector<SavedRun>> Project::Runs(bool with_states) const {
  auto statement = db_.Prepare(std::string("SELECT id, name, method, settings, summary, created_at") +
                               (with_states ? ", states_csv" : ", ''") + " FROM runs ORDER BY id");
  if (!statement) return statement.error();
  std::vector<SavedRun> runs;
  while (statement->Step()) {
    runs.push_back({statement->Int(0), statement->Text(1), statement->Text(2), statement->Text(3), statement->Text(4),
                    statement->Text(6), statement->Text(5)});
  }
  if (!statement->status()) return statement->status().error();
  return runs;
}

}  // namespace chiro::session
