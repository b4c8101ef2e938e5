// Shared by chiro track and chiro project track: labels to markers, the estimator flags, tracking with progress.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/point_tracks.h"
#include "core/filter/track.h"
#include "core/kinematics/skeleton.h"
#include "core/tracking/track_labels.h"

namespace chiro::cli {

// Matches the tracks' points to the skeleton's markers: by name when every
// marker name is there, else by order when the counts agree.
camera::PointTracks2d AlignToSkeleton(const camera::PointTracks2d& tracks, const kinematics::Skeleton& s,
                                      const std::string& path);

// The estimator's command-line settings, shared by every command that tracks.
using EstimatorFlags = tracking::EstimatorSettings;
void AddEstimatorOptions(CLI::App& command, EstimatorFlags& flags);

using tracking::TrackOutcome;
// --force: track even when the start pose fits far worse than the pixel noise.
void AddForceOption(CLI::App& command, bool& force);

// tracking::TrackLabels with progress and a summary on stderr; a CommandError
// when the settings are wrong, no frame has enough markers to start, or the
// start fit is poor and not forced (a warning on stderr when forced).
TrackOutcome TrackLabels(const kinematics::Skeleton& s, const std::vector<camera::Camera>& cameras,
                         const camera::PointTracks2d& tracks, const EstimatorFlags& flags,
                         const tracking::StartFitPolicy& policy);

}  // namespace chiro::cli
