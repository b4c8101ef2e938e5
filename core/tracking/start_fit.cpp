#include "core/tracking/start_fit.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/filter/track.h"

namespace chiro::tracking {
namespace {

camera::PointTracks2d OneFrame(const camera::PointTracks2d& tracks, int frame) {
  camera::PointTracks2d one = camera::PointTracks2d::Empty(tracks.point_names, tracks.num_cameras, 1);
  one.values.row(0) = tracks.values.row(frame);
  return one;
}

// The start fit of one frame's labels (a fresh fit on these cameras); NaN when it has too few markers.
double FitRmse(const kinematics::Skeleton& skeleton, const std::vector<camera::Camera>& cameras,
               const camera::PointTracks2d& frame) {
  const StartFit fit = FitStartPose(skeleton, cameras, frame);
  return fit.frame < 0 ? std::nan("") : fit.rmse_px;
}

std::vector<camera::Camera> Scaled(const std::vector<camera::Camera>& cameras, double scale) {
  std::vector<camera::Camera> scaled;
  scaled.reserve(cameras.size());
  for (const camera::Camera& c : cameras) scaled.push_back(c.WithWorldScaled(scale));
  return scaled;
}

// y' = height - y: the same pixels read with the other origin (docs/conventions.md); false
// when a camera's height is unknown.
bool FlipOrigin(const std::vector<camera::Camera>& cameras, camera::PointTracks2d& frame) {
  for (int k = 0; k < frame.num_cameras; ++k) {
    const int height = cameras[static_cast<size_t>(k)].image_size().height;
    if (height <= 0) return false;
    for (int m = 0; m < frame.num_points(); ++m) {
      const camera::LabelKey key{camera::FrameIndex(0), camera::MarkerIndex(m), camera::CameraIndex(k)};
      const Eigen::Vector2d px = frame.Get(key);
      if (px.allFinite()) frame.Set(key, {px.x(), height - px.y()});
    }
  }
  return true;
}

// "12.3 px"
std::string Px(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << value << " px";
  return out.str();
}

const char* OriginName(camera::PixelOrigin origin) {
  return origin == camera::PixelOrigin::kTopLeft ? "top-left" : "bottom-left";
}

}  // namespace

StartFit FitStartPose(const kinematics::Skeleton& skeleton, const std::vector<camera::Camera>& cameras,
                      const camera::PointTracks2d& tracks) {
  StartFit fit;
  fit.frame = filter::InitialPoseFromLabels(skeleton, cameras, tracks, fit.q0);
  if (fit.frame < 0) return fit;
  filter::FrameEstimate pose;
  pose.mean = fit.q0;
  fit.rmse_px = filter::Reprojection(skeleton, cameras, OneFrame(tracks, fit.frame), {pose}).rmse_px;
  return fit;
}

double PoorStartFitThresholdPx(double pixel_noise_px) {
  return std::max(kPoorStartFitFactor * pixel_noise_px, kPoorStartFitFloorPx);
}

StartFitDiagnosis DiagnoseStartFit(const StartFit& fit, const kinematics::Skeleton& skeleton,
                                   const std::vector<camera::Camera>& cameras, const camera::PointTracks2d& tracks,
                                   double pixel_noise_px, camera::PixelOrigin points_origin) {
  StartFitDiagnosis d;
  d.rmse_px = fit.rmse_px;
  const double threshold = PoorStartFitThresholdPx(pixel_noise_px);
  if (fit.frame < 0 || fit.rmse_px <= threshold) return d;
  const std::string poor = "the start pose fitted to frame " + std::to_string(fit.frame) + " explains its labels to " +
                           Px(fit.rmse_px) + ", far above the pixel noise (" + Px(pixel_noise_px) +
                           "; accepted up to " + Px(threshold) + ")";
  const camera::PointTracks2d frame = OneFrame(tracks, fit.frame);
  for (const auto& [scale, unit] : {std::pair{"0.001", "millimetres"}, std::pair{"0.01", "centimetres"}}) {
    const double scaled = FitRmse(skeleton, Scaled(cameras, std::stod(scale)), frame);
    if (!(scaled <= threshold)) continue;
    d = {StartFitProblem::kWorldScale, fit.rmse_px, scaled,
         poor + "; read in " + unit + " the calibration fits to " + Px(scaled) + ": the calibration looks to be in " +
             unit + ", convert it to metres with chiro calib convert --scale " + scale};
    return d;
  }
  camera::PointTracks2d flipped = frame;
  const double other = FlipOrigin(cameras, flipped) ? FitRmse(skeleton, cameras, flipped) : std::nan("");
  if (other <= threshold) {
    const camera::PixelOrigin origin = points_origin == camera::PixelOrigin::kTopLeft ? camera::PixelOrigin::kBottomLeft
                                                                                      : camera::PixelOrigin::kTopLeft;
    d = {StartFitProblem::kOtherOrigin, fit.rmse_px, other,
         poor + "; with y flipped they fit to " + Px(other) + ": these points look " + OriginName(origin) +
             ": pass --origin " + OriginName(origin)};
    return d;
  }
  d = {StartFitProblem::kPoor, fit.rmse_px, std::nan(""),
       poor +
           "; neither a calibration in millimetres or centimetres nor the other image origin explains it: check that "
           "the calibration, the points and the skeleton belong together"};
  return d;
}

}  // namespace chiro::tracking
