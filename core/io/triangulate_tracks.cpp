#include "core/io/triangulate_tracks.h"

#include <limits>

#include "core/util/check.h"

namespace chiro::io {

PointTracks3d TriangulateTracks(const std::vector<camera::Camera>& cameras, const PointTracks2d& tracks,
                                const camera::TriangulationOptions& options) {
  CHIRO_CHECK(tracks.num_cameras == static_cast<int>(cameras.size()), "tracks and cameras disagree");
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  PointTracks3d result;
  result.point_names = tracks.point_names;
  result.xyz = Eigen::MatrixXd::Constant(tracks.num_frames(), 3 * tracks.num_points(), kNaN);
  result.residual = Eigen::MatrixXd::Constant(tracks.num_frames(), tracks.num_points(), kNaN);
  std::vector<camera::PixelObservation> observations;
  for (int f = 0; f < tracks.num_frames(); ++f) {
    for (int p = 0; p < tracks.num_points(); ++p) {
      observations.clear();
      for (int k = 0; k < tracks.num_cameras; ++k) {
        const Eigen::Vector2d px = tracks.Get(f, p, k);
        if (px.allFinite()) observations.push_back({k, px});
      }
      const camera::TriangulatedPoint point = camera::Triangulate(cameras, observations, options);
      if (!point.valid) continue;
      result.xyz.block<1, 3>(f, 3 * p) = point.x_in_world.transpose();
      result.residual(f, p) = point.dltdv_residual;
    }
  }
  return result;
}

}  // namespace chiro::io
