// Shared by chiro track and chiro project track: labels to markers, states to CSV.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/point_tracks.h"
#include "core/filter/track.h"
#include "core/kinematics/skeleton.h"

namespace chiro::cli {

// Matches the tracks' points to the skeleton's markers: by name when every
// marker name is there, else by order when the counts agree.
camera::PointTracks2d AlignToSkeleton(const camera::PointTracks2d& tracks, const kinematics::Skeleton& s,
                                      const std::string& path);

// One row per frame: frame, time, every DOF's value and sigma, NIS and rows.
std::string StatesCsv(const kinematics::Skeleton& s, const filter::TrackResult& run, double fps);

// The estimator's command-line settings, shared by every command that tracks.
struct EstimatorFlags {
  std::string method = "isc";
  double pixel_noise = 3;
  std::string process_noise;
  std::string noise_preset = "code";
  std::string sigma_points = "authors";
  std::string square_root = "symmetric";
  std::string translation = "random-walk";
  std::string rotation = "random-walk";
};
void AddEstimatorOptions(CLI::App& command, EstimatorFlags& flags);
// "damped-velocity" | "random-walk"; "constant-velocity" | "random-walk" (checked by the options).
filter::TranslationModel ParseTranslationModel(const std::string& name);
filter::RotationModel ParseRotationModel(const std::string& name);
filter::EstimatorOptions ToEstimatorOptions(const EstimatorFlags& flags);
nlohmann::json ToJson(const EstimatorFlags& flags);

struct TrackOutcome {
  filter::TrackResult run;
  nlohmann::json summary;  // method, frames, start frame, timing, reprojection, divergence events
};
// Fits the start pose to the labels, runs the estimator with progress on
// stderr, and measures the reprojection. Throws CommandError when no frame
// has enough markers to start.
TrackOutcome TrackLabels(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                         const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options);

}  // namespace chiro::cli
