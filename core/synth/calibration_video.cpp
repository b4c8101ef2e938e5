#include "core/synth/calibration_video.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/synth/dot_light.h"
#include "core/synth/h264_writer.h"
#include "core/synth/sensor_noise.h"
#include "core/util/field_check.h"
#include "core/util/parallel_for.h"
#include "core/util/thread_progress.h"

namespace chiro::synth {
namespace {

constexpr int kSinusoids = 3;

// The light at time t: per axis, a fixed sum of sinusoids, divided by the sum of their amplitudes so it stays in
// [-1, 1], onto the box.
struct PathShape {
  Eigen::Array<double, 3, kSinusoids> amplitude, frequency_hz, phase;

  explicit PathShape(const CalibrationVideoOptions& o) {
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < kSinusoids; ++k) {
        amplitude(axis, k) = 0.5 + unit(random);
        frequency_hz(axis, k) = o.frequency_hz * (1 + 2 * unit(random));
        phase(axis, k) = 2 * std::numbers::pi * unit(random);
      }
    }
  }
  Eigen::Vector3d At(double t, const CalibrationVideoOptions& o) const {
    const Eigen::Array<double, 3, kSinusoids> waves =
        amplitude * (2 * std::numbers::pi * frequency_hz * t + phase).sin();
    const Eigen::Array3d unit = waves.rowwise().sum() / amplitude.rowwise().sum();
    return o.box_centre + (unit * o.box_half_size.array()).matrix();
  }
};

// In front of the camera, its centre inside the image, and where the lens model is one to one (barrel distortion
// folds points far outside the view back into the image).
bool SeenAt(const camera::Camera& camera, const Eigen::Vector3d& x, Eigen::Vector2d& px) {
  if (camera.Depth(x) <= 0) return false;
  px = camera.Project(x);
  const camera::ImageSize size = camera.image_size();
  const bool inside = px.x() >= -0.5 && px.y() >= -0.5 && px.x() <= size.width - 0.5 && px.y() <= size.height - 0.5;
  if (!inside) return false;
  const Eigen::Vector2d back = camera.Undistort(px);
  return back.allFinite() && (back - camera.ProjectLinear(x)).norm() < 1e-3;
}

unsigned FrameSeed(const camera::Camera& camera, int frame, unsigned seed) {
  return static_cast<unsigned>(std::hash<std::string>{}(camera.name())) * 2654435761u + seed * 7919u +
         static_cast<unsigned>(frame);
}

util::Status WriteOneVideo(const camera::Camera& camera, const Eigen::Matrix3Xd& path, const std::string& file,
                           const CalibrationVideoOptions& options, util::ThreadProgress& run) {
  const camera::ImageSize size = camera.image_size();
  if (!size.Known()) return util::Error{camera.name() + ": the camera has no image size; cannot render a video"};
  auto writer =
      H264Writer::Open(file, cv::Size(size.width, size.height), {options.fps, options.keyframe_interval, options.crf});
  if (!writer) return writer.error();
  for (int f = 0; f < path.cols() && !run.Stop(); ++f) {
    if (auto written = (*writer)->Write(RenderCalibrationFrame(camera, path, f, options)); !written) return written;
    run.StepDone();
  }
  return (*writer)->Finish();
}

}  // namespace

util::Status CalibrationVideoOptions::Check() const {
  return util::CheckFields({
      {"frames", frames >= 2, "must be at least 2", frames},
      {"fps", fps > 0 && std::isfinite(fps), "must be finite and positive", fps},
      {"box_half_size", (box_half_size.array() > 0).all() && box_half_size.allFinite(), "must be positive"},
      {"frequency_hz", frequency_hz > 0 && std::isfinite(frequency_hz), "must be finite and positive", frequency_hz},
      {"light_grey", light_grey > 0 && light_grey <= 1000, "must be in (0, 1000]", light_grey},
      {"light_radius_px", light_radius_px > 0 && light_radius_px < 50, "must be in (0, 50)", light_radius_px},
      {"psf_sigma_px", psf_sigma_px > 0 && psf_sigma_px < 20, "must be in (0, 20)", psf_sigma_px},
      {"exposure_s", exposure_s >= 0 && exposure_s * fps <= 1, "must be in [0, 1 / fps]", exposure_s},
      {"background_grey", background_grey >= 0 && background_grey <= 255, "must be in [0, 255]", background_grey},
      {"read_noise_grey", read_noise_grey >= 0 && read_noise_grey <= 50, "must be in [0, 50]", read_noise_grey},
      {"shot_gain", shot_gain >= 0 && shot_gain <= 10, "must be in [0, 10]", shot_gain},
      {"keyframe_interval", keyframe_interval >= 1, "must be at least 1", keyframe_interval},
      {"crf", crf >= 0 && crf <= 51, "must be in [0, 51]", crf},
  });
}

Eigen::Matrix3Xd CalibrationLightPath(const CalibrationVideoOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  const PathShape shape(options);
  Eigen::Matrix3Xd path(3, options.frames);
  for (int f = 0; f < options.frames; ++f) path.col(f) = shape.At(f / options.fps, options);
  return path;
}

void CalibrationLightPixels(const std::vector<camera::Camera>& cameras, const Eigen::Matrix3Xd& path,
                            Eigen::MatrixXd& u, Eigen::MatrixXd& v) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  u = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(cameras.size()), path.cols(), nan);
  v = u;
  for (size_t c = 0; c < cameras.size(); ++c) {
    for (Eigen::Index f = 0; f < path.cols(); ++f) {
      Eigen::Vector2d px;
      if (!SeenAt(cameras[c], path.col(f), px)) continue;
      u(static_cast<Eigen::Index>(c), f) = px.x();
      v(static_cast<Eigen::Index>(c), f) = px.y();
    }
  }
}

cv::Mat RenderCalibrationFrame(const camera::Camera& camera, const Eigen::Matrix3Xd& path, int frame,
                               const CalibrationVideoOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  const camera::ImageSize size = camera.image_size();
  cv::Mat image(size.height, size.width, CV_8UC3, cv::Scalar::all(options.background_grey));
  Eigen::Vector2d px;
  if (SeenAt(camera, path.col(frame), px)) {
    // The exposure's positions, centred on the frame's time, between this frame's and its neighbours' positions.
    const PathShape shape(options);
    const double t = frame / options.fps, half = options.exposure_s / 2;
    std::vector<Eigen::Vector2d> smear;
    const Eigen::Vector2d start = camera.Project(shape.At(t - half, options));
    const Eigen::Vector2d end = camera.Project(shape.At(t + half, options));
    const int steps = std::max(1, static_cast<int>(std::ceil((end - start).norm() / kDotPathSpacingPx)));
    for (int s = 0; s <= steps; ++s) {
      smear.push_back(camera.Project(shape.At(t - half + options.exposure_s * s / steps, options)));
    }
    AddDotLight(image, smear, options.light_radius_px, options.psf_sigma_px, options.light_grey);
  }
  AddSensorNoise(image, options.read_noise_grey, options.shot_gain, FrameSeed(camera, frame, options.seed));
  return image;
}

util::Status WriteCalibrationVideos(const std::vector<camera::Camera>& cameras, const Eigen::Matrix3Xd& path,
                                    const std::string& folder, const CalibrationVideoOptions& options,
                                    const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  if (auto status = options.Check(); !status) return util::Error{folder + ": " + status.error().message};
  util::ThreadProgress run(progress, cancel, static_cast<long>(cameras.size()) * path.cols(),
                           "rendering the calibration videos", 16);
  std::vector<util::Status> statuses(cameras.size(), util::Ok{});
  util::ParallelFor(cameras.size(), 0, [&](size_t c) {
    statuses[c] = WriteOneVideo(cameras[c], path, folder + "/" + cameras[c].name() + ".mp4", options, run);
    if (!statuses[c]) run.Fail();
  });
  for (const util::Status& status : statuses) {
    if (!status) return status;
  }
  if (cancel && cancel->cancelled()) return util::Error{folder + ": cancelled"};
  return util::Ok{};
}

}  // namespace chiro::synth
