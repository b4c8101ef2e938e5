// A calibration video: one light moved through the rig's volume in the dark, filmed by every camera with its lens
// distortion (docs/synth.md, "The calibration video"), and the truth it was drawn from.
//
// The light's path is smooth and random and fills a box: on each axis a sum of three sinusoids of random frequency
// (frequency_hz times 1 to 3) and phase, scaled into [-1, 1] and onto the box's half size, so the light sweeps
// the whole box and some of it, near the box's corners, leaves some views. Each frame draws the light as a dot
// (dot_light.h) smeared over the exposure, centred on the frame's time, on a flat dark background with read and
// shot noise (sensor_noise.h). World frame: z up, metres.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::synth {

struct CalibrationVideoOptions {
  int frames = 600;
  double fps = 120;
  Eigen::Vector3d box_centre = Eigen::Vector3d(0, 0, 1.5);  // the demo rig's target
  Eigen::Vector3d box_half_size = Eigen::Vector3d(1.4, 1.4, 0.9);
  double frequency_hz = 0.07;    // of the slowest sinusoid: with the box above, the light moves at about 1 m/s
  double light_grey = 220;       // added at a still dot's centre
  double light_radius_px = 1.2;  // the light's disc
  double psf_sigma_px = 0.7;
  double exposure_s = 1.0 / 480;
  double background_grey = 14;
  double read_noise_grey = 2;
  double shot_gain = 0.05;
  int keyframe_interval = 30;
  int crf = 18;  // x264's constant quality: action cameras record 720p at high bit rates
  unsigned seed = 1;

  // At least 2 frames, positive rate, box, frequency, light, radius and psf; greys in [0, 255]; noise and exposure
  // >= 0; a positive keyframe interval; crf in [0, 51].
  util::Status Check() const;
};

// The light's position in every frame: 3 x frames.
Eigen::Matrix3Xd CalibrationLightPath(const CalibrationVideoOptions& options);

// Where each camera sees the light: cameras x frames of raw pixels (the full camera model), NaN where the light is
// behind the camera or its centre is outside the image.
void CalibrationLightPixels(const std::vector<camera::Camera>& cameras, const Eigen::Matrix3Xd& path,
                            Eigen::MatrixXd& u, Eigen::MatrixXd& v);

// Frame `frame` of the path as the camera films it (BGR, the camera's image size).
cv::Mat RenderCalibrationFrame(const camera::Camera& camera, const Eigen::Matrix3Xd& path, int frame,
                               const CalibrationVideoOptions& options);

// One H.264 video per camera, folder/<camera name>.mp4, the cameras rendered in parallel; progress is the share of
// frames written, called one at a time from the rendering threads. The folder must exist.
util::Status WriteCalibrationVideos(const std::vector<camera::Camera>& cameras, const Eigen::Matrix3Xd& path,
                                    const std::string& folder, const CalibrationVideoOptions& options,
                                    const util::ProgressCallback& progress = {},
                                    const util::CancelToken* cancel = nullptr);

}  // namespace chiro::synth
