// Runs an estimator over labels and describes the run: one path for chiro
// track, chiro project track and the workbench's estimator tuning dock.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/point_tracks.h"
#include "core/filter/track.h"
#include "core/kinematics/skeleton.h"
#include "core/session/project.h"
#include "core/tracking/start_fit.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::tracking {

// The estimator's settings as a person gives them (command-line flags, the
// tuning dock), stored with each run as JSON.
struct EstimatorSettings {
  std::string method = "isc";            // std | ci | isc
  double pixel_noise = 3;                // px, standard deviation
  std::string process_noise;             // overrides, e.g. "2=8,5=4,translation=10" (degrees; mm)
  std::string noise_preset = "code";     // code (the authors' script) | paper
  std::string sigma_points = "authors";  // authors | merwe
  // The sigma-point parameters; negative: the set's (authors: lambda 2, alpha
  // 0.25, beta 2; merwe: alpha 1, beta 2, kappa 0). lambda is the authors' set's, kappa van der Merwe's.
  double sigma_alpha = -1, sigma_beta = -1, sigma_lambda = -1, sigma_kappa = -1;
  std::string square_root = "symmetric"; // symmetric | cholesky
  std::string translation = "random-walk";  // random-walk | damped-velocity
  std::string rotation = "random-walk";     // random-walk | constant-velocity
};

util::Expected<filter::EstimatorOptions> ToEstimatorOptions(const EstimatorSettings& settings);
// "damped-velocity" | else random walk; "constant-velocity" | else random walk.
filter::TranslationModel ParseTranslationModel(const std::string& name);
filter::RotationModel ParseRotationModel(const std::string& name);
nlohmann::json ToJson(const EstimatorSettings& settings);

// What a run does with a start pose that fits far worse than the pixel noise
// (start_fit.h): refuse with the diagnosis, unless forced.
struct StartFitPolicy {
  camera::PixelOrigin points_origin = camera::PixelOrigin::kTopLeft;  // the origin the points were given in
  bool force = false;
  std::string how_to_force = "force the run to track anyway";  // the refusal's last words (chiro: --force)
};

struct TrackOutcome {
  filter::TrackResult run;
  int start_frame = -1;         // the frame the start pose was fitted to
  StartFitDiagnosis start_fit;  // a problem only when forced past it
  nlohmann::json summary;       // method, frames, start frame and fit, timing, reprojection, divergence events
};

// Fits the start pose to the labels, checks it, runs the estimator (progress and
// cancel passed on) and measures the reprojection. An error when no frame has
// enough markers to start, or when the start fit is poor and not forced (the
// message names the likely cause); a cancelled run comes back with run.cancelled set.
util::Expected<TrackOutcome> TrackLabels(const kinematics::Skeleton& skeleton, const std::vector<camera::Camera>& cameras,
                                         const camera::PointTracks2d& tracks, const filter::EstimatorOptions& options,
                                         const util::ProgressCallback& progress = {},
                                         const util::CancelToken* cancel = nullptr, const StartFitPolicy& policy = {});

// One row per frame: frame, time, every DOF's value and sigma, NIS and rows.
std::string StatesCsv(const kinematics::Skeleton& skeleton, const filter::TrackResult& run, double fps);

// The run as a project stores it.
session::SavedRun MakeSavedRun(const std::string& name, const EstimatorSettings& settings, const TrackOutcome& outcome,
                               const kinematics::Skeleton& skeleton, double fps);

}  // namespace chiro::tracking
