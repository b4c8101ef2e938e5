#include "core/synth/flight_video.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/kinematics/forward_kinematics.h"
#include "core/synth/bat_view.h"
#include "core/synth/distractors.h"
#include "core/synth/dot_light.h"
#include "core/synth/h264_writer.h"
#include "core/synth/sensor_noise.h"
#include "core/util/field_check.h"

namespace chiro::synth {
namespace {

constexpr int kMaxPathSamples = 256;

// Where the bat's markers are over one exposure: at the frame, and at the frames before and after it.
struct Motion {
  Eigen::Matrix3Xd before{}, now{}, after{};
  double exposure_s = 0;
  double exposure_frames = 0;  // the exposure in frame intervals
  double t_s = 0;
};

Motion FlightMotion(const kinematics::Skeleton& skeleton, const Flight& flight, int frame, double fps,
                    const VideoRenderOptions& options) {
  CHIRO_CHECK(frame >= 0 && frame < flight.num_frames(), "frame " + std::to_string(frame) + " is not in the flight");
  CHIRO_CHECK(fps > 0 && std::isfinite(fps), "the frame rate must be positive");
  const auto at = [&](int f) { return kinematics::MarkerPositions(skeleton, flight.q.row(f).transpose()); };
  Motion motion{.exposure_s = options.realism.exposure_s,
                .exposure_frames = options.realism.exposure_s * fps,
                .t_s = flight.times_s[static_cast<size_t>(frame)]};
  motion.now = at(frame);
  const bool first = frame == 0, last = frame + 1 == flight.num_frames();
  // At an end of the flight, the motion continues as it came (and a single frame stands still).
  motion.after = !last ? at(frame + 1) : first ? motion.now : Eigen::Matrix3Xd(2 * motion.now - at(frame - 1));
  motion.before = !first ? at(frame - 1) : Eigen::Matrix3Xd(2 * motion.now - motion.after);
  return motion;
}

double DotRadius(const VideoRenderOptions& options, double depth_m) {
  const double reference = options.realism.reference_depth_m;
  return reference > 0 ? options.marker_radius_px * reference / depth_m : options.marker_radius_px;
}

// The marker's pixels over the exposure, its 3D path taken straight between frames; one pixel without motion.
std::vector<Eigen::Vector2d> MarkerPath(const Motion& motion, Eigen::Index m, const camera::Camera& camera,
                                        const Eigen::Vector2d& pixel) {
  const double half = motion.exposure_frames / 2;
  const Eigen::Vector3d now = motion.now.col(m);
  const auto at = [&](double tau) -> Eigen::Vector3d {
    return tau < 0 ? Eigen::Vector3d(now + tau * (now - motion.before.col(m)))
                   : Eigen::Vector3d(now + tau * (motion.after.col(m) - now));
  };
  const Eigen::Vector3d first = at(-half), last = at(half);
  if (half == 0 || camera.Depth(first) <= 0 || camera.Depth(last) <= 0) return {pixel};
  const double length = (camera.Project(first) - pixel).norm() + (camera.Project(last) - pixel).norm();
  const int samples = std::min(kMaxPathSamples, 1 + static_cast<int>(std::ceil(length / kDotPathSpacingPx)));
  if (samples == 1) return {pixel};
  std::vector<Eigen::Vector2d> path;
  for (int s = 0; s < samples; ++s) path.push_back(camera.Project(at(-half + 2 * half * s / (samples - 1))));
  return path;
}

// Translucent, drawn on the polygon's bounding box only (the rest of the image would come back unchanged).
void PaintMembrane(cv::Mat& image, const MembraneView& membrane) {
  if (membrane.drawn.empty()) return;
  const cv::Rect bounds = cv::boundingRect(membrane.drawn);  // in 1/16 px
  constexpr int kMargin = 3;                                 // px: the anti-aliased edge reaches 1.5 px out
  const cv::Point low((bounds.x >> kDrawShift) - kMargin, (bounds.y >> kDrawShift) - kMargin);
  const cv::Point high(((bounds.x + bounds.width) >> kDrawShift) + kMargin,
                       ((bounds.y + bounds.height) >> kDrawShift) + kMargin);
  const cv::Rect roi = cv::Rect(low, high) & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.empty()) return;
  std::vector<cv::Point> local;
  for (const cv::Point& p : membrane.drawn) local.push_back(p - cv::Point(roi.x << kDrawShift, roi.y << kDrawShift));
  cv::Mat window = image(roi);
  cv::Mat layer = window.clone();
  cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{local}, cv::Scalar(95, 105, 120), cv::LINE_AA, kDrawShift);
  cv::addWeighted(layer, 0.7, window, 0.3, 0, window);
}

void PaintBat(cv::Mat& image, const BatView& bat) {
  const auto bone = [&](const std::vector<std::string>& names, int thickness, const cv::Scalar& colour) {
    const std::vector<cv::Point> line = bat.Chain(names, false);
    if (!line.empty()) cv::polylines(image, line, false, colour, thickness, cv::LINE_AA, kDrawShift);
  };
  for (size_t i = 0; i < bat.membranes().size(); ++i) {
    const std::string side = kWingSides[i];
    const auto n = [&](const std::string& name) { return Sided(name, side); };
    PaintMembrane(image, bat.membranes()[i]);
    const cv::Scalar colour(150, 160, 170);
    bone({n("shoulder"), n("elbow"), n("wrist")}, 2, colour);
    for (const std::string d : {"D3", "D4", "D5"})
      bone({n("wrist"), n(d + "_mcp"), n(d + "_ip"), n(d + "_tip")}, 1, colour);
    bone({n("hip"), n("foot")}, 1, colour);
  }
  bone({"nose", "head", "chest", "back", "rump"}, 6, cv::Scalar(60, 75, 95));
  bone({"rump", "tail_tip"}, 2, cv::Scalar(60, 75, 95));
}

void PaintMarkers(cv::Mat& image, const BatView& bat, const Motion& motion, const VideoRenderOptions& options) {
  const std::vector<MarkerView> views = ViewMarkers(bat, options.realism.occlusion);
  const RenderRealism& realism = options.realism;
  for (Eigen::Index m = 0; m < bat.positions().cols(); ++m) {
    const MarkerView& view = views[static_cast<size_t>(m)];
    if (!view.drawn) continue;
    const double radius = DotRadius(options, bat.camera().Depth(bat.positions().col(m)));
    if (realism.additive_dots) {
      AddDotLight(image, MarkerPath(motion, m, bat.camera(), view.pixel), radius, realism.psf_sigma_px,
                  realism.dot_light_grey);
    } else {
      cv::circle(image, ToDrawPoint(view.pixel), static_cast<int>(radius * (1 << kDrawShift)),
                 cv::Scalar(245, 250, 255), cv::FILLED, cv::LINE_AA, kDrawShift);
    }
  }
}

void PaintDistractors(cv::Mat& image, const camera::Camera& camera, const Motion& motion,
                      const VideoRenderOptions& options) {
  for (const Distractor& d : MakeDistractors(options.realism, camera, options.marker_radius_px, options.seed)) {
    AddDotLight(image, DistractorPath(d, motion.t_s, motion.exposure_s, camera.image_size()), d.radius_px,
                options.realism.psf_sigma_px, d.light_grey);
  }
}

cv::Mat Render(const kinematics::Skeleton& skeleton, const Motion& motion, const camera::Camera& camera,
               const VideoRenderOptions& options, unsigned frame_seed) {
  CHIRO_CHECK_OPTIONS(options);
  const camera::ImageSize size = camera.image_size();
  cv::Mat image(size.height, size.width, CV_8UC3);
  const unsigned noise_seed = options.seed * 7919u + frame_seed;
  if (options.realism.sensor_noise) {
    image.setTo(cv::Scalar::all(options.background_grey));
  } else {
    cv::setRNGSeed(static_cast<int>(noise_seed));
    cv::randn(image, cv::Scalar::all(options.background_grey), cv::Scalar::all(options.noise_grey));
  }
  PaintDistractors(image, camera, motion, options);
  const BatView bat(skeleton, motion.now, camera);
  PaintBat(image, bat);
  PaintMarkers(image, bat, motion, options);
  if (options.realism.sensor_noise) {
    AddSensorNoise(image, options.noise_grey, options.realism.shot_noise_gain, CameraSeed(noise_seed, camera));
  }
  return image;
}

}  // namespace

util::Status VideoRenderOptions::Check() const {
  if (auto status = util::CheckFields({
          {"background_grey", background_grey >= 0 && background_grey <= 255, "must be in [0, 255]", background_grey},
          {"noise_grey", noise_grey >= 0 && noise_grey <= 255, "must be in [0, 255]", noise_grey},
          {"marker_radius_px", marker_radius_px > 0 && std::isfinite(marker_radius_px), "must be finite and positive",
           marker_radius_px},
          {"keyframe_interval", keyframe_interval >= 1, "must be at least 1", keyframe_interval},
      });
      !status) {
    return status;
  }
  return util::CheckMember("realism", realism.Check());
}

VideoRenderOptions VideoRenderOptions::RealismOff() {
  return {.noise_grey = 4, .marker_radius_px = 2.2, .realism = RenderRealism::Off()};
}

cv::Mat RenderFlightFrame(const kinematics::Skeleton& skeleton, const Flight& flight, int frame, double fps,
                          const camera::Camera& camera, const VideoRenderOptions& options, unsigned frame_seed) {
  return Render(skeleton, FlightMotion(skeleton, flight, frame, fps, options), camera, options, frame_seed);
}

cv::Mat RenderFlightFrame(const kinematics::Skeleton& skeleton, const Eigen::VectorXd& q, const camera::Camera& camera,
                          const VideoRenderOptions& options, unsigned frame_seed) {
  Motion still;
  still.now = kinematics::MarkerPositions(skeleton, q);
  still.before = still.after = still.now;
  return Render(skeleton, still, camera, options, frame_seed);
}

std::vector<bool> MarkersSeen(const kinematics::Skeleton& skeleton, const Flight& flight, int frame,
                              const camera::Camera& camera, const VideoRenderOptions& options) {
  CHIRO_CHECK(frame >= 0 && frame < flight.num_frames(), "frame " + std::to_string(frame) + " is not in the flight");
  const BatView bat(skeleton, kinematics::MarkerPositions(skeleton, flight.q.row(frame).transpose()), camera);
  std::vector<bool> seen;
  for (const MarkerView& view : ViewMarkers(bat, options.realism.occlusion)) seen.push_back(view.seen);
  return seen;
}

camera::PointTracks2d SeenMarkerPixels(const kinematics::Skeleton& skeleton, const Flight& flight,
                                       const std::vector<camera::Camera>& cameras, const VideoRenderOptions& options) {
  std::vector<std::string> names;
  for (const auto& marker : skeleton.markers()) names.push_back(marker.name);
  camera::PointTracks2d tracks =
      camera::PointTracks2d::Empty(names, static_cast<int>(cameras.size()), flight.num_frames());
  for (int f = 0; f < flight.num_frames(); ++f) {
    const Eigen::Matrix3Xd positions = kinematics::MarkerPositions(skeleton, flight.q.row(f).transpose());
    for (int k = 0; k < static_cast<int>(cameras.size()); ++k) {
      const BatView bat(skeleton, positions, cameras[static_cast<size_t>(k)]);
      const std::vector<MarkerView> views = ViewMarkers(bat, options.realism.occlusion);
      for (int m = 0; m < static_cast<int>(views.size()); ++m) {
        const MarkerView& view = views[static_cast<size_t>(m)];
        if (view.seen) tracks.Set(camera::FrameIndex(f), camera::MarkerIndex(m), camera::CameraIndex(k), view.pixel);
      }
    }
  }
  return tracks;
}

util::Status WriteFlightVideo(const kinematics::Skeleton& skeleton, const Flight& flight, const camera::Camera& camera,
                              double fps, const std::string& path, const VideoRenderOptions& options,
                              const util::CancelToken* cancel) {
  if (auto status = options.Check(); !status) return util::Error{path + ": " + status.error().message};
  const camera::ImageSize size = camera.image_size();
  if (!size.Known()) return util::Error{camera.name() + ": the camera has no image size; cannot render a video"};
  auto writer = H264Writer::Open(path, cv::Size(size.width, size.height), {fps, options.keyframe_interval});
  if (!writer) return writer.error();
  for (int f = 0; f < flight.num_frames(); ++f) {
    if (cancel && cancel->cancelled()) return util::Error{path + ": cancelled"};
    const cv::Mat frame = RenderFlightFrame(skeleton, flight, f, fps, camera, options, static_cast<unsigned>(f));
    if (auto written = (*writer)->Write(frame); !written) return written;
  }
  return (*writer)->Finish();
}

}  // namespace chiro::synth
