// chiro project export: a project's 3D markers (TRC, C3D) and a run's joint
// angles with sigmas (CSV); the labels go out with chiro project export-points.
#include <fmt/core.h>

#include <memory>

#include "app/cli/cli_support.h"
#include "core/export/project_export.h"
#include "core/io/c3d.h"
#include "core/io/trc.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct ExportOptions {
  std::string project, trc, c3d, angles, run, from;
};

// The markers to export: a run's (the default when the project has one) or the triangulated labels.
camera::PointTracks3d Markers(const session::Project& project, const ExportOptions& o, bool has_runs) {
  const std::string from = o.from.empty() ? (has_runs ? "run" : "labels") : o.from;
  if (from == "labels") {
    if (o.from.empty()) fmt::print(stderr, "no run stored: exporting the triangulated labels (see chiro project track)\n");
    return OrThrow(exporting::MarkersOfLabels(project));
  }
  const session::SavedRun run = OrThrow(exporting::FindRun(project, o.run));
  fmt::print(stderr, "markers of run {} '{}'\n", run.id, run.name);
  return exporting::MarkersOfRun(project.skeleton(), OrThrow(exporting::ReadRunAngles(project, run)));
}

void Export(const ExportOptions& o) {
  if (o.trc.empty() && o.c3d.empty() && o.angles.empty()) {
    throw CommandError("nothing to export: give --trc, --c3d or --angles");
  }
  const session::Project project = OrThrow(session::Project::Open(o.project));
  const bool has_runs = !OrThrow(project.Runs(/*with_states=*/false)).empty();
  const double fps = exporting::FrameRate(project);
  if (!o.trc.empty() || !o.c3d.empty()) {
    const camera::PointTracks3d markers = Markers(project, o, has_runs);
    if (!o.trc.empty()) {
      OrThrow(io::WriteTrc(o.trc, markers, fps));
      fmt::print("wrote {} ({} frames, {} markers)\n", o.trc, markers.xyz.rows(), markers.point_names.size());
    }
    if (!o.c3d.empty()) {
      OrThrow(io::WriteC3d(o.c3d, markers, fps));
      fmt::print("wrote {} ({} frames, {} markers)\n", o.c3d, markers.xyz.rows(), markers.point_names.size());
    }
  }
  if (!o.angles.empty()) {
    // The run's states as stored: frame, time, then each DOF's mean and sigma.
    const session::SavedRun run = OrThrow(exporting::FindRun(project, o.run));
    OrThrow(util::WriteTextFile(o.angles, run.states_csv));
    fmt::print("wrote {} (run {} '{}')\n", o.angles, run.id, run.name);
  }
}

}  // namespace

void AddProjectExportCommand(CLI::App& project) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* command = project.add_subcommand("export", "Write 3D markers (TRC, C3D) or a run's joint angles (CSV)");
  command->add_option("project", o->project, "P.chiro")->required();
  command->add_option("--trc", o->trc, "3D marker trajectories, OpenSim TRC (mm)");
  command->add_option("--c3d", o->c3d, "3D marker trajectories, C3D (mm, float)");
  command->add_option("--angles", o->angles, "A run's joint angles and sigmas, CSV (rad; m for the translations)");
  command->add_option("--run", o->run, "The run's id or name (default: the latest)");
  command->add_option("--from", o->from, "Markers from a run or the triangulated labels (default: run if one is stored)")
      ->check(CLI::IsMember({"run", "labels"}));
  command->callback([o] { Export(*o); });
}

}  // namespace chiro::cli
