#include "core/export/project_export.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/io/c3d.h"
#include "core/io/csv_matrix.h"
#include "core/io/dltdv_points.h"
#include "core/io/trc.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/util/text.h"

namespace chiro::exporting {

util::Expected<session::SavedRun> FindRun(const session::Project& project, const std::string& which) {
  auto runs = project.Runs(/*with_states=*/true);
  if (!runs) return runs.error();
  if (runs->empty())
    return util::Error{project.path() + ": no run stored yet (chiro project track, or Run in the workbench)"};
  if (which.empty()) return runs->back();
  for (auto run = runs->rbegin(); run != runs->rend(); ++run) {
    if (run->name == which || std::to_string(run->id) == which) return *run;
  }
  std::string known;
  for (const session::SavedRun& run : *runs)
    known += (known.empty() ? "" : ", ") + std::to_string(run.id) + " '" + run.name + "'";
  return util::Error{project.path() + ": no run '" + which + "'; stored: " + known};
}

util::Expected<RunAngles> ReadRunAngles(const session::Project& project, const session::SavedRun& run) {
  const std::string source = project.path() + " run " + std::to_string(run.id);
  auto table = io::ParseCsvMatrix(run.states_csv, source);
  if (!table) return table.error();
  const kinematics::Skeleton& skeleton = project.skeleton();
  // The stored layout: frame, time_s, then mean and sigma of each DOF, then more.
  const Eigen::Index dofs = skeleton.num_dof();
  if (table->values.cols() < 2 + 2 * dofs) {
    return util::Error{source + ": " + std::to_string(table->values.cols()) + " columns; expected frame, time and " +
                       std::to_string(2 * dofs) + " for the skeleton's " + std::to_string(dofs) + " DOF"};
  }
  RunAngles angles;
  angles.columns = table->names;
  angles.mean.resize(table->values.rows(), dofs);
  angles.sigma.resize(table->values.rows(), dofs);
  for (Eigen::Index d = 0; d < dofs; ++d) {
    angles.mean.col(d) = table->values.col(2 + 2 * d);
    angles.sigma.col(d) = table->values.col(3 + 2 * d);
  }
  return angles;
}

std::string DescribeRun(const session::SavedRun& run) {
  const std::string self = "run " + std::to_string(run.id) + " '" + run.name + "'";
  const nlohmann::json summary = nlohmann::json::parse(run.summary_json, nullptr, /*allow_exceptions=*/false);
  if (!summary.is_object()) return self;
  const nlohmann::json from = summary.value("smoothed_from", nlohmann::json());
  if (!from.is_object()) return self + " (filtered, " + run.method + ")";
  std::string source = "'" + from.value("run_name", std::string("?")) + "'";
  const std::int64_t id = from.value("run_id", std::int64_t{0});
  if (id > 0) source = "run " + std::to_string(id) + " " + source;
  return self + " (RTS-smoothed from " + source + ")";
}

camera::PointTracks3d MarkersOfRun(const kinematics::Skeleton& skeleton, const RunAngles& angles) {
  camera::PointTracks3d points;
  for (const kinematics::Marker& marker : skeleton.markers()) points.point_names.push_back(marker.name);
  const auto markers = static_cast<Eigen::Index>(points.point_names.size());
  points.xyz = Eigen::MatrixXd::Constant(angles.mean.rows(), 3 * markers, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index f = 0; f < angles.mean.rows(); ++f) {
    const Eigen::VectorXd q = angles.mean.row(f).transpose();
    if (!q.allFinite()) continue;  // no estimate in this frame: a gap
    const Eigen::Matrix3Xd xyz = kinematics::MarkerPositions(skeleton, q);
    for (Eigen::Index m = 0; m < markers; ++m) points.xyz.block<1, 3>(f, 3 * m) = xyz.col(m).transpose();
  }
  return points;
}

util::Expected<camera::PointTracks3d> MarkersOfLabels(const session::Project& project) {
  auto labels = project.AllLabels();
  if (!labels) return labels.error();
  return camera::TriangulateTracks(project.calibration().cameras, *labels);
}

double FrameRate(const session::Project& project) {
  return project.sources().empty() ? 0 : project.sources().front().fps;
}

util::Expected<std::string> ExportProject(const session::Project& project, ExportKind kind, const std::string& path,
                                          const ExportChoice& choice) {
  if (kind == ExportKind::kXypts) {
    auto labels = project.AllLabels();
    if (!labels) return labels.error();
    if (auto written = io::WriteXypts(path, *labels); !written) return written.error();
    return "the labels (" + std::to_string(labels->num_frames()) + " frames, " + std::to_string(labels->num_points()) +
           " markers, " + std::to_string(labels->num_cameras) + " cameras)";
  }
  if (kind == ExportKind::kAngles) {
    auto run = FindRun(project, choice.run);
    if (!run) return run.error();
    if (auto written = util::WriteTextFile(path, run->states_csv); !written) return written.error();
    return "the angles of " + DescribeRun(*run);
  }
  if (project.calibration().up_to_similarity) {
    return util::Error{path +
                       ": the project's calibration is up to a similarity (self-calibrated without a known length), "
                       "so its 3D points have no unit and TRC and C3D hold millimetres; calibrate with a known "
                       "length (chiro calib selfcal --wand-length or --camera-centres)"};
  }
  auto runs = project.Runs(/*with_states=*/false);
  if (!runs) return runs.error();
  const std::string from = choice.from.empty() ? (runs->empty() ? "labels" : "run") : choice.from;
  camera::PointTracks3d markers;
  std::string what, source;
  if (from == "labels") {
    auto triangulated = MarkersOfLabels(project);
    if (!triangulated) return triangulated.error();
    markers = std::move(*triangulated);
    source = "ChiroTrack triangulated labels";
    what = runs->empty() && choice.from.empty() ? "the triangulated labels (no run stored yet)"
                                                : "the triangulated labels";
  } else {
    auto run = FindRun(project, choice.run);
    if (!run) return run.error();
    auto angles = ReadRunAngles(project, *run);
    if (!angles) return angles.error();
    markers = MarkersOfRun(project.skeleton(), *angles);
    source = "ChiroTrack " + DescribeRun(*run);
    what = "the markers of " + DescribeRun(*run);
  }
  const util::Status written = kind == ExportKind::kTrc ? io::WriteTrc(path, markers, FrameRate(project), source)
                                                        : io::WriteC3d(path, markers, FrameRate(project), source);
  if (!written) return written.error();
  return what + " (" + std::to_string(markers.xyz.rows()) + " frames, " + std::to_string(markers.point_names.size()) +
         " markers)";
}

}  // namespace chiro::exporting
