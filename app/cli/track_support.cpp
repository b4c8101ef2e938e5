#include "app/cli/track_support.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/util/text.h"

namespace chiro::cli {

camera::PointTracks2d AlignToSkeleton(const camera::PointTracks2d& tracks, const kinematics::Skeleton& s,
                                      const std::string& path) {
  const size_t markers = s.markers().size();
  camera::PointTracks2d aligned = camera::PointTracks2d::Empty({}, tracks.num_cameras, tracks.num_frames());
  std::vector<int> source;
  for (const auto& marker : s.markers()) {
    const auto it = std::find(tracks.point_names.begin(), tracks.point_names.end(), marker.name);
    if (it == tracks.point_names.end()) break;
    source.push_back(static_cast<int>(it - tracks.point_names.begin()));
  }
  if (source.size() != markers) {
    if (static_cast<size_t>(tracks.num_points()) != markers) {
      throw CommandError(fmt::format("{} has {} points but the skeleton has {} markers, and the point names are not "
                                     "the marker names", path, tracks.num_points(), markers));
    }
    source.resize(markers);
    for (size_t m = 0; m < markers; ++m) source[m] = static_cast<int>(m);
  }
  for (const auto& marker : s.markers()) aligned.point_names.push_back(marker.name);
  aligned.values.resize(tracks.num_frames(), 2 * static_cast<Eigen::Index>(markers) * tracks.num_cameras);
  for (size_t m = 0; m < markers; ++m) {
    for (int k = 0; k < tracks.num_cameras; ++k) {
      aligned.values.middleCols(aligned.Column(static_cast<int>(m), k), 2) =
          tracks.values.middleCols(tracks.Column(source[m], k), 2);
    }
  }
  return aligned;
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

void AddEstimatorOptions(CLI::App& command, EstimatorFlags& f) {
  command.add_option("--method", f.method, "std | ci | isc")->check(CLI::IsMember({"std", "ci", "isc"}))->capture_default_str();
  command.add_option("--pixel-noise", f.pixel_noise, "Pixel noise standard deviation (paper: 3)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command.add_option("--noise-preset", f.noise_preset, "Process noise: code (the authors' script) or paper (15 mm, 12 deg)")
      ->check(CLI::IsMember({"code", "paper"}))->capture_default_str();
  command.add_option("--process-noise", f.process_noise, "Overrides, e.g. 2=8,5=4,translation=10 (degrees; mm)");
  command.add_option("--sigma-points", f.sigma_points, "authors (lambda 2, alpha 0.25, beta 2) or merwe")
      ->check(CLI::IsMember({"authors", "merwe"}))->capture_default_str();
  command.add_option("--square-root", f.square_root, "Sigma-point square root: symmetric (the authors') or cholesky")
      ->check(CLI::IsMember({"symmetric", "cholesky"}))->capture_default_str();
  command.add_option("--translation", f.translation, "Body translation model: random-walk or damped-velocity")
      ->check(CLI::IsMember({"random-walk", "damped-velocity"}))->capture_default_str();
  command.add_option("--rotation", f.rotation, "Joint angle model: random-walk (the paper) or constant-velocity")
      ->check(CLI::IsMember({"random-walk", "constant-velocity"}))->capture_default_str();
}

filter::TranslationModel ParseTranslationModel(const std::string& name) {
  return name == "damped-velocity" ? filter::TranslationModel::kDampedVelocity : filter::TranslationModel::kRandomWalk;
}

filter::RotationModel ParseRotationModel(const std::string& name) {
  return name == "constant-velocity" ? filter::RotationModel::kConstantVelocity : filter::RotationModel::kRandomWalk;
}

filter::EstimatorOptions ToEstimatorOptions(const EstimatorFlags& f) {
  filter::EstimatorOptions options;
  options.method = *filter::ParseMethod(f.method);
  options.pixel_noise_px = f.pixel_noise;
  options.process.preset = f.noise_preset == "paper" ? filter::NoisePreset::kPaper : filter::NoisePreset::kAuthorsCode;
  options.process.translation_model = ParseTranslationModel(f.translation);
  options.process.rotation_model = ParseRotationModel(f.rotation);
  OrThrow(filter::ParseProcessNoiseOverrides(f.process_noise, options.process));
  options.sigma.weights = f.sigma_points == "merwe" ? filter::SigmaWeights::kMerwe : filter::SigmaWeights::kAuthors;
  if (options.sigma.weights == filter::SigmaWeights::kMerwe) options.sigma.alpha = 1;
  options.sigma.square_root =
      f.square_root == "cholesky" ? filter::MatrixSquareRoot::kCholesky : filter::MatrixSquareRoot::kSymmetric;
  return options;
}

nlohmann::json ToJson(const EstimatorFlags& f) {
  return {{"method", f.method},           {"pixel_noise_px", f.pixel_noise}, {"process_noise", f.process_noise},
          {"noise_preset", f.noise_preset}, {"sigma_points", f.sigma_points}, {"square_root", f.square_root},
          {"translation", f.translation},   {"rotation", f.rotation}};
}

TrackOutcome TrackLabels(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                         const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options) {
  Eigen::VectorXd q0;
  const int start = filter::InitialPoseFromLabels(s, cameras, tracks, q0);
  if (start < 0) throw CommandError("no frame has 6 or more markers seen by 2 cameras: cannot find a start pose");
  fmt::print(stderr, "start pose fitted to the markers of frame {}\n", start);

  TrackOutcome outcome;
  outcome.run = filter::RunTracker(s, cameras, tracks, options, q0, StderrProgress("tracking"));
  fmt::print(stderr, "\n");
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
                     {"start_pose_frame", start},
                     {"median_ms_per_frame", Median(run.frame_ms)},
                     {"reprojection_rmse_px", reprojection.rmse_px},
                     {"reprojection_rmse_px_per_camera", per_camera},
                     {"labels", reprojection.labels},
                     {"divergence_events", events}};
  fmt::print(stderr, "{}: {} frames, median {:.2f} ms per frame, reprojection RMSE {:.3g} px, {} divergence events\n",
             filter::MethodName(options.method), run.frames.size(), Median(run.frame_ms), reprojection.rmse_px,
             run.events.size());
  for (size_t i = 0; i < std::min<size_t>(run.events.size(), 5); ++i) {
    fmt::print(stderr, "  frame {} group {}: {}\n", run.events[i].frame, run.events[i].group, run.events[i].reason);
  }
  return outcome;
}

}  // namespace chiro::cli
