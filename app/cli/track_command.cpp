// chiro track: estimate the skeleton over a labelled sequence with std, CI or ISC.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli_support.h"
#include "core/filter/track.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct TrackOptions {
  CalibrationInput input;
  std::string points;
  std::string skeleton;
  std::string method = "isc";
  double fps = 120;
  std::string origin;
  double pixel_noise = 3;
  std::string process_noise;
  std::string noise_preset = "code";
  std::string sigma_points = "authors";
  std::string square_root = "symmetric";
  std::string translation = "random-walk";
  std::string rotation = "random-walk";
  std::string out;
  std::string summary;
};

// Matches the tracks' points to the skeleton's markers: by name when every
// marker name is there, else by order when the counts agree.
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

void Run(const TrackOptions& o) {
  const kinematics::Skeleton s = LoadSkeleton(o.skeleton);
  auto [calibration, labels] = LoadCalibrationAndPoints(o.input, o.points, o.origin);
  const camera::PointTracks2d tracks = AlignToSkeleton(labels, s, o.points);

  filter::EstimatorOptions options;
  options.method = *filter::ParseMethod(o.method);
  options.pixel_noise_px = o.pixel_noise;
  options.process.preset = o.noise_preset == "paper" ? filter::NoisePreset::kPaper : filter::NoisePreset::kAuthorsCode;
  options.process.translation_model =
      o.translation == "damped-velocity" ? filter::TranslationModel::kDampedVelocity : filter::TranslationModel::kRandomWalk;
  options.process.rotation_model =
      o.rotation == "constant-velocity" ? filter::RotationModel::kConstantVelocity : filter::RotationModel::kRandomWalk;
  OrThrow(filter::ParseProcessNoiseOverrides(o.process_noise, options.process));
  options.sigma.weights = o.sigma_points == "merwe" ? filter::SigmaWeights::kMerwe : filter::SigmaWeights::kAuthors;
  if (options.sigma.weights == filter::SigmaWeights::kMerwe) options.sigma.alpha = 1;
  options.sigma.square_root =
      o.square_root == "cholesky" ? filter::MatrixSquareRoot::kCholesky : filter::MatrixSquareRoot::kSymmetric;

  Eigen::VectorXd q0;
  const int start = filter::InitialPoseFromLabels(s, calibration.cameras, tracks, q0);
  if (start < 0) throw CommandError("no frame has 6 or more markers seen by 2 cameras: cannot find a start pose");
  fmt::print(stderr, "start pose fitted to the markers of frame {}\n", start);

  const filter::TrackResult run = filter::RunTracker(
      s, calibration.cameras, tracks, options, q0, StderrProgress("tracking"));
  fmt::print(stderr, "\n");
  OrThrow(util::WriteTextFile(o.out, StatesCsv(s, run, o.fps)));

  const filter::ReprojectionStats reprojection = filter::Reprojection(s, calibration.cameras, tracks, run.frames);
  nlohmann::json cameras = nlohmann::json::array();  // in calibration order (natural), not sorted as text
  for (size_t k = 0; k < calibration.cameras.size(); ++k) {
    const double rmse = reprojection.camera_rmse_px[k];
    cameras.push_back({{"camera", calibration.cameras[k].name()},
                       {"rmse_px", std::isfinite(rmse) ? nlohmann::json(rmse) : nlohmann::json(nullptr)}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : run.events) events.push_back({{"frame", e.frame}, {"group", e.group}, {"reason", e.reason}});
  const nlohmann::json summary = {{"method", filter::MethodName(options.method)},
                                  {"frames", run.frames.size()},
                                  {"start_pose_frame", start},
                                  {"median_ms_per_frame", Median(run.frame_ms)},
                                  {"reprojection_rmse_px", reprojection.rmse_px},
                                  {"reprojection_rmse_px_per_camera", cameras},
                                  {"labels", reprojection.labels},
                                  {"divergence_events", events}};
  if (!o.summary.empty()) OrThrow(util::WriteTextFile(o.summary, summary.dump(2) + "\n"));
  fmt::print(stderr, "{}: {} frames, median {:.2f} ms per frame, reprojection RMSE {:.3g} px, {} divergence events; wrote {}\n",
             filter::MethodName(options.method), run.frames.size(), summary["median_ms_per_frame"].get<double>(),
             reprojection.rmse_px, run.events.size(), o.out);
  for (size_t i = 0; i < std::min<size_t>(run.events.size(), 5); ++i) {
    fmt::print(stderr, "  frame {} group {}: {}\n", run.events[i].frame, run.events[i].group, run.events[i].reason);
  }
}

}  // namespace

void AddTrackCommand(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* track = app.add_subcommand("track", "Estimate the skeleton from labelled markers (std, CI or ISC UKF)");
  AddCalibrationInputOptions(*track, o->input, /*positional=*/false);
  track->add_option("--points", o->points, "DLTdv xypts.csv with the markers' labels")->required();
  track->add_option("--skeleton", o->skeleton, "Skeleton JSON (default: the built-in bat)");
  track->add_option("--method", o->method, "std | ci | isc")->check(CLI::IsMember({"std", "ci", "isc"}))->capture_default_str();
  track->add_option("--fps", o->fps, "Frame rate, for the time column")->check(CLI::PositiveNumber)->capture_default_str();
  track->add_option("--origin", o->origin, "Image origin of the points: top-left or bottom-left")
      ->check(CLI::IsMember({"top-left", "bottom-left"}));
  track->add_option("--pixel-noise", o->pixel_noise, "Pixel noise standard deviation (paper: 3)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  track->add_option("--noise-preset", o->noise_preset, "Process noise: code (the authors' script) or paper (15 mm, 12 deg)")
      ->check(CLI::IsMember({"code", "paper"}))->capture_default_str();
  track->add_option("--process-noise", o->process_noise, "Overrides, e.g. 2=8,5=4,translation=10 (degrees; mm)");
  track->add_option("--sigma-points", o->sigma_points, "authors (lambda 2, alpha 0.25, beta 2) or merwe")
      ->check(CLI::IsMember({"authors", "merwe"}))->capture_default_str();
  track->add_option("--square-root", o->square_root, "Sigma-point square root: symmetric (the authors') or cholesky")
      ->check(CLI::IsMember({"symmetric", "cholesky"}))->capture_default_str();
  track->add_option("--translation", o->translation, "Body translation model: random-walk or damped-velocity")
      ->check(CLI::IsMember({"random-walk", "damped-velocity"}))->capture_default_str();
  track->add_option("--rotation", o->rotation, "Joint angle model: random-walk (the paper) or constant-velocity")
      ->check(CLI::IsMember({"random-walk", "constant-velocity"}))->capture_default_str();
  track->add_option("--out", o->out, "STATES.csv: per frame, every DOF and its sigma")->required();
  track->add_option("--summary", o->summary, "SUMMARY.json");
  track->callback([o] { Run(*o); });
}

}  // namespace chiro::cli
