#include "core/calib/light_triangulation.h"

#include <algorithm>

#include "core/camera/triangulation.h"

namespace chiro::calib {

int TriangulateMissingFrames(const LightPoints& points, double threshold_px, BundleState& state) {
  std::vector<camera::Camera> cameras;
  std::vector<int> camera_of;  // index into points' cameras
  for (int c = 0; c < points.camera_count(); ++c) {
    if (!state.cameras[c]) continue;
    cameras.push_back(state.cameras[c]->ToCamera(points.cameras[c], points.sizes[c]));
    camera_of.push_back(c);
  }
  int gained = 0;
  for (int f = 0; f < points.frame_count(); ++f) {
    if (state.points[f]) continue;
    std::vector<camera::PixelObservation> views;
    for (size_t i = 0; i < camera_of.size(); ++i) {
      if (points.Seen(camera_of[i], f)) {
        views.push_back({static_cast<int>(i), {points.u(camera_of[i], f), points.v(camera_of[i], f)}});
      }
    }
    while (views.size() >= 2) {
      const camera::TriangulatedPoint point = camera::Triangulate(cameras, views);
      if (!point.valid) break;
      std::vector<double> errors;
      for (const Eigen::Vector2d& e : point.reprojection_errors_px) errors.push_back(e.norm());
      const auto worst = std::max_element(errors.begin(), errors.end());
      if (*worst < threshold_px) {
        state.points[f] = point.x_in_world;
        ++gained;
        break;
      }
      views.erase(views.begin() + (worst - errors.begin()));
    }
  }
  return gained;
}

}  // namespace chiro::calib
