#include "core/tracking/track_labels.h"

#include <cmath>
#include <sstream>

#include "core/filter/process_model.h"
#include "core/util/statistics.h"
#include "core/util/text.h"

namespace chiro::tracking {

filter::TranslationModel ParseTranslationModel(const std::string& name) {
  return name == "damped-velocity" ? filter::TranslationModel::kDampedVelocity : filter::TranslationModel::kRandomWalk;
}

filter::RotationModel ParseRotationModel(const std::string& name) {
  return name == "constant-velocity" ? filter::RotationModel::kConstantVelocity : filter::RotationModel::kRandomWalk;
}

util::Expected<filter::EstimatorOptions> ToEstimatorOptions(const EstimatorSettings& s) {
  filter::EstimatorOptions options;
  const auto method = filter::ParseMethod(s.method);
  if (!method) return util::Error{"unknown method '" + s.method + "': expected std, ci or isc"};
  if (!(s.pixel_noise > 0)) return util::Error{"the pixel noise must be positive"};
  options.method = *method;
  options.pixel_noise_px = s.pixel_noise;
  options.process.preset = s.noise_preset == "paper" ? filter::NoisePreset::kPaper : filter::NoisePreset::kAuthorsCode;
  options.process.translation_model = ParseTranslationModel(s.translation);
  options.process.rotation_model = ParseRotationModel(s.rotation);
  if (auto parsed = filter::ParseProcessNoiseOverrides(s.process_noise, options.process); !parsed) return parsed.error();
  options.sigma.weights = s.sigma_points == "merwe" ? filter::SigmaWeights::kMerwe : filter::SigmaWeights::kAuthors;
  if (options.sigma.weights == filter::SigmaWeights::kMerwe) options.sigma.alpha = 1;
  if (s.sigma_alpha >= 0) {
    if (!(s.sigma_alpha > 0 && s.sigma_alpha <= 1)) return util::Error{"sigma-point alpha must be in (0, 1]"};
    options.sigma.alpha = s.sigma_alpha;
  }
  if (s.sigma_beta >= 0) options.sigma.beta = s.sigma_beta;
  if (s.sigma_lambda >= 0) options.sigma.lambda = s.sigma_lambda;
  if (s.sigma_kappa >= 0) options.sigma.kappa = s.sigma_kappa;
  options.sigma.square_root =
      s.square_root == "cholesky" ? filter::MatrixSquareRoot::kCholesky : filter::MatrixSquareRoot::kSymmetric;
  return options;
}

nlohmann::json ToJson(const EstimatorSettings& s) {
  return {{"method", s.method},           {"pixel_noise_px", s.pixel_noise}, {"process_noise", s.process_noise},
          {"noise_preset", s.noise_preset}, {"sigma_points", s.sigma_points}, {"square_root", s.square_root},
          {"translation", s.translation},   {"rotation", s.rotation},
          {"sigma_alpha", s.sigma_alpha},   {"sigma_beta", s.sigma_beta}, {"sigma_lambda", s.sigma_lambda},
          {"sigma_kappa", s.sigma_kappa}};
}

util::Expected<TrackOutcome> TrackLabels(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                                         const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options,
                                         const util::ProgressCallback& progress, const util::CancelToken* cancel,
                                         const StartFitPolicy& policy) {
  TrackOutcome outcome;
  const StartFit start = FitStartPose(s, cameras, tracks);
  outcome.start_frame = start.frame;
  if (outcome.start_frame < 0) return util::Error{"no frame has 6 or more markers seen by 2 cameras: cannot find a start pose"};
  outcome.start_fit = DiagnoseStartFit(start, s, cameras, tracks, options.pixel_noise_px, policy.points_origin);
  if (outcome.start_fit.problem != StartFitProblem::kNone && !policy.force) {
    return util::Error{outcome.start_fit.message + " (" + policy.how_to_force + ")"};
  }
  outcome.run = filter::RunTracker(s, cameras, tracks, options, start.q0, progress, cancel);
  const filter::TrackResult& run = outcome.run;
  const filter::ReprojectionStats reprojection = filter::Reprojection(s, cameras, tracks, run.frames);
  nlohmann::json per_camera = nlohmann::json::array();  // in calibration order (natural), not sorted as text
  for (size_t k = 0; k < cameras.size(); ++k) {
    const double rmse = reprojection.camera_rmse_px[k];
    per_camera.push_back({{"camera", cameras[k].name()},
                          {"rmse_px", std::isfinite(rmse) ? nlohmann::json(rmse) : nlohmann::json(nullptr)}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : run.events) events.push_back({{"frame", e.frame}, {"group", e.group}, {"reason", e.reason}});
  outcome.summary = {{"method", filter::MethodName(options.method)},
                     {"frames", run.frames.size()},
                     {"start_pose_frame", outcome.start_frame},
                     {"start_pose_rmse_px", outcome.start_fit.rmse_px},
                     {"start_pose_warning", outcome.start_fit.message},
                     {"median_ms_per_frame", run.frame_ms.empty() ? 0.0 : util::Median(run.frame_ms)},
                     {"reprojection_rmse_px", reprojection.rmse_px},
                     {"reprojection_rmse_px_per_camera", per_camera},
                     {"labels", reprojection.labels},
                     {"divergence_events", events}};
  return outcome;
}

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
  run.name = name.empty() ? settings.method : name;
  run.method = settings.method;
  run.settings_json = ToJson(settings).dump();
  run.summary_json = outcome.summary.dump();
  run.states_csv = StatesCsv(skeleton, outcome.run, fps);
  return run;
}

}  // namespace chiro::tracking
