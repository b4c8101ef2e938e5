#include "core/camera/point_tracks.h"

#include <limits>

#include "core/util/check.h"

namespace chiro::camera {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Eigen::Vector2d PointTracks2d::Get(FrameIndex frame, MarkerIndex point, CameraIndex camera) const {
  const Eigen::Index c = Column(point, camera);
  return {values(frame.value, c), values(frame.value, c + 1)};
}

void PointTracks2d::Set(FrameIndex frame, MarkerIndex point, CameraIndex camera, const Eigen::Vector2d& px) {
  const Eigen::Index c = Column(point, camera);
  values(frame.value, c) = px.x();
  values(frame.value, c + 1) = px.y();
}

PointTracks2d PointTracks2d::Empty(std::vector<std::string> point_names, int num_cameras, int num_frames) {
  PointTracks2d tracks;
  tracks.point_names = std::move(point_names);
  tracks.num_cameras = num_cameras;
  tracks.values = Eigen::MatrixXd::Constant(num_frames, 2 * tracks.num_points() * num_cameras, kNaN);
  return tracks;
}

PointTracks3d TriangulateTracks(const std::vector<Camera>& cameras, const PointTracks2d& tracks,
                                const TriangulationOptions& options) {
  CHIRO_CHECK(tracks.num_cameras == static_cast<int>(cameras.size()), "tracks and cameras disagree");
  PointTracks3d result;
  result.point_names = tracks.point_names;
  result.xyz = Eigen::MatrixXd::Constant(tracks.num_frames(), 3 * tracks.num_points(), kNaN);
  result.residual = Eigen::MatrixXd::Constant(tracks.num_frames(), tracks.num_points(), kNaN);
  std::vector<PixelObservation> observations;
  for (int f = 0; f < tracks.num_frames(); ++f) {
    for (int p = 0; p < tracks.num_points(); ++p) {
      observations.clear();
      for (int k = 0; k < tracks.num_cameras; ++k) {
        const Eigen::Vector2d px = tracks.Get(FrameIndex(f), MarkerIndex(p), CameraIndex(k));
        if (px.allFinite()) observations.push_back({k, px});
      }
      const TriangulatedPoint point = Triangulate(cameras, observations, options);
      if (!point.valid) continue;
      result.xyz.block<1, 3>(f, 3 * p) = point.x_in_world.transpose();
      result.residual(f, p) = point.dltdv_residual;
    }
  }
  return result;
}

}  // namespace chiro::camera
