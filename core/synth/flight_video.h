// Renders a synthetic flight as one camera's video: a dark background, the wing membranes spanning the digits, the
// body and bones, and bright marker dots centred on the flight's distorted marker pixels.
//
// Every 3D line is sampled finely and each sample projected through the full camera model, so bones and membranes
// bend with the lens distortion as the markers do. Marker names of the built-in bat give the body, bones and
// membranes; a skeleton with other names is drawn as its markers only. The realism settings (render_realism.h,
// docs/synth.md) make it look like GoPro footage: dots sized by depth and smeared by their motion over the
// exposure, sensor noise, bright distractors, markers hidden behind a membrane, dots that merge.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/point_tracks.h"
#include "core/kinematics/skeleton.h"
#include "core/synth/flight.h"
#include "core/synth/render_realism.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::synth {

struct VideoRenderOptions {
  double background_grey = 22;
  double noise_grey = 5;          // standard deviation of the read noise (without sensor noise: the background's)
  double marker_radius_px = 1.8;  // of a dot at realism.reference_depth_m
  unsigned seed = 1;
  int keyframe_interval = 30;  // frames; a jump decodes from the keyframe before it
  RenderRealism realism{};     // the defaults look like GoPro footage (docs/synth.md)

  util::Status Check() const;  // greys in [0, 255], noise >= 0, a positive radius and interval, realism's checks
  static VideoRenderOptions RealismOff();  // the clean drawing from before realism, to its exact pixels
};

// Frame `frame` of the flight, filmed at fps: the neighbouring frames give each marker's path over the exposure.
cv::Mat RenderFlightFrame(const kinematics::Skeleton& skeleton, const Flight& flight, int frame, double fps,
                          const camera::Camera& camera, const VideoRenderOptions& options, unsigned frame_seed);
// One pose without motion: no blur, the distractors where they are at time 0.
cv::Mat RenderFlightFrame(const kinematics::Skeleton& skeleton, const Eigen::VectorXd& q, const camera::Camera& camera,
                          const VideoRenderOptions& options, unsigned frame_seed);

// Per marker, whether its dot is drawn and seen in that frame: in front of the camera, its centre in the image
// (as ObserveFlight keeps it) and not hidden by a membrane. The drawing asks the same question, so the two agree.
std::vector<bool> MarkersSeen(const kinematics::Skeleton& skeleton, const Flight& flight, int frame,
                              const camera::Camera& camera, const VideoRenderOptions& options);
// What a person could label in the rendered videos: the exact distorted pixels where MarkersSeen, NaN elsewhere.
camera::PointTracks2d SeenMarkerPixels(const kinematics::Skeleton& skeleton, const Flight& flight,
                                       const std::vector<camera::Camera>& cameras, const VideoRenderOptions& options);

// H.264 in MP4 (libx264 through libavcodec); the frame rate is the flight's.
util::Status WriteFlightVideo(const kinematics::Skeleton& skeleton, const Flight& flight, const camera::Camera& camera,
                              double fps, const std::string& path, const VideoRenderOptions& options = {},
                              const util::CancelToken* cancel = nullptr);

}  // namespace chiro::synth
