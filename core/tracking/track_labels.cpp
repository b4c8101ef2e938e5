#include "core/tracking/track_labels.h"

#include <cmath>
#include <sstream>

#include "core/filter/process_model.h"
#include "core/filter/smoother.h"
#include "core/util/statistics.h"
#include "core/util/text.h"

namespace chiro::tracking {
namespace {

void MeasureReprojection(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                         const camera::PointTracks2d& tracks, const filter::TrackResult& run, TrackSummary& summary) {
  const filter::ReprojectionStats reprojection = filter::Reprojection(s, cameras, tracks, run.frames);
  auto finite = [](double value) { return std::isfinite(value) ? std::optional<double>(value) : std::nullopt; };
  summary.per_camera.clear();
  for (size_t k = 0; k < cameras.size(); ++k) {  // in calibration order (natural), not sorted as text
    summary.per_camera.push_back({cameras[k].name(), finite(reprojection.camera_rmse_px[k])});
  }
  summary.reprojection_rmse_px = finite(reprojection.rmse_px);
  summary.labels = reprojection.labels;
}

}  // namespace

util::Expected<TrackOutcome> TrackLabels(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                                         const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options,
                                         const util::ProgressCallback& progress, const util::CancelToken* cancel,
                                         const StartFitPolicy& policy, const filter::PriorRefit& refit) {
  // A process-noise override of a group the skeleton lacks would change nothing: say so.
  for (const auto& [group, sigma] : options.process.group_sigma_deg) {
    if (group > s.num_groups())
      return util::Error{"process noise given for group " + std::to_string(group) + ", but the skeleton has " +
                         std::to_string(s.num_groups()) + " groups"};
  }
  TrackOutcome outcome;
  const StartFit start = FitStartPose(s, cameras, tracks);
  if (start.frame < 0) return util::Error{"no frame has 6 or more markers seen by 2 cameras: cannot find a start pose"};
  outcome.start_fit = DiagnoseStartFit(start, s, cameras, tracks, options.pixel_noise_px, policy.points_origin);
  if (outcome.start_fit.problem != StartFitProblem::kNone && !policy.force) {
    return util::Error{outcome.start_fit.message + " (" + policy.how_to_force + ")"};
  }
  outcome.run = filter::RunTracker(s, cameras, tracks, options, start.q0, progress, cancel, refit);
  const filter::TrackResult& run = outcome.run;
  TrackSummary& summary = outcome.summary;
  MeasureReprojection(s, cameras, tracks, run, summary);
  summary.method = options.method;
  summary.frames = static_cast<int>(run.frames.size());
  summary.start_pose_frame = start.frame;
  summary.start_pose_rmse_px = start.rmse_px;
  summary.start_pose_warning = outcome.start_fit.message;
  summary.median_ms_per_frame = run.frame_ms.empty() ? 0.0 : util::Median(run.frame_ms);
  summary.divergence_events = run.events;
  return outcome;
}

util::Expected<TrackOutcome> SmoothOutcome(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                                           const camera::PointTracks2d& tracks, const TrackOutcome& filtered,
                                           const SmoothedFrom& source) {
  auto run = filter::SmoothRun(filtered.run);
  if (!run) return run.error();
  TrackOutcome smoothed{std::move(*run), filtered.start_fit, filtered.summary};
  MeasureReprojection(s, cameras, tracks, smoothed.run, smoothed.summary);
  smoothed.summary.smoothed_from = source;
  return smoothed;
}

std::string SmoothedRunName(const std::string& source_name) { return source_name + " smoothed"; }

std::string StatesCsv(const kinematics::Skeleton& s, const filter::TrackResult& run, double fps) {
  std::ostringstream out;
  out << "frame,time_s";
  for (int d = 0; d < s.num_dof(); ++d) {
    const char* unit = s.dof_row(d).type == kinematics::JointType::kPrismatic ? "_m" : "_rad";
    out << "," << s.dof_name(d) << unit << "," << s.dof_name(d) << "_sigma" << unit;
  }
  out << ",nis,rows\n";
  for (size_t f = 0; f < run.frames.size(); ++f) {
    out << f << "," << util::FormatDouble(static_cast<double>(f) / fps);
    for (int d = 0; d < s.num_dof(); ++d) {
      out << "," << util::FormatDouble(run.frames[f].mean(d)) << ","
          << util::FormatDouble(std::sqrt(std::max(0.0, run.frames[f].cov(d, d))));
    }
    out << "," << util::FormatDouble(run.frames[f].nis) << "," << run.frames[f].rows << "\n";
  }
  return out.str();
}

session::SavedRun MakeSavedRun(const std::string& name, const EstimatorSettings& settings, const TrackOutcome& outcome,
                               const kinematics::Skeleton& skeleton, double fps) {
  session::SavedRun run;
  run.method = filter::MethodName(settings.method);
  run.name = name.empty() ? run.method : name;
  run.settings_json = ToJson(settings).dump();
  run.summary_json = ToJson(outcome.summary).dump();
  run.states_csv = StatesCsv(skeleton, outcome.run, fps);
  return run;
}

namespace {

util::Expected<nlohmann::json> ParseStored(const session::SavedRun& run, const std::string& text, const char* what) {
  nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded())
    return util::Error{"run " + std::to_string(run.id) + " '" + run.name + "': its " + what + " are not JSON"};
  return json;
}

template <typename T>
util::Expected<T> WithRunName(const session::SavedRun& run, util::Expected<T> read) {
  if (!read) return util::Error{"run " + std::to_string(run.id) + " '" + run.name + "': " + read.error().message};
  return read;
}

}  // namespace

util::Expected<EstimatorSettings> RunSettings(const session::SavedRun& run) {
  auto json = ParseStored(run, run.settings_json, "settings");
  if (!json) return json.error();
  return WithRunName(run, SettingsFromJson(*json));
}

util::Expected<TrackSummary> RunSummary(const session::SavedRun& run) {
  auto json = ParseStored(run, run.summary_json, "figures");
  if (!json) return json.error();
  return WithRunName(run, SummaryFromJson(*json));
}

}  // namespace chiro::tracking
