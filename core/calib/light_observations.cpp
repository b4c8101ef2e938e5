#include "core/calib/light_observations.h"

namespace chiro::calib {

std::vector<LightObservation> ObservationsOf(const LightPoints& points) {
  std::vector<LightObservation> observations;
  for (int c = 0; c < points.camera_count(); ++c) {
    for (int f = 0; f < points.frame_count(); ++f) {
      if (points.Seen(c, f)) observations.push_back({c, f, Eigen::Vector2d(points.u(c, f), points.v(c, f))});
    }
  }
  return observations;
}

ImageNormalisation ImageNormalisation::Of(camera::ImageSize size) {
  // Pixel centres are at integers (docs/conventions.md), so the centre of a W-wide image is (W - 1) / 2.
  return {Eigen::Vector2d((size.width - 1) / 2.0, (size.height - 1) / 2.0), (size.width + size.height) / 4.0};
}

}  // namespace chiro::calib
