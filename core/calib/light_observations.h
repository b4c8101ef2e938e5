// The seen entries of LightPoints as a flat list, the form every solver stage works on.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/calib/light_points.h"

namespace chiro::calib {

struct LightObservation {
  int camera = 0;
  int frame = 0;
  Eigen::Vector2d px;  // raw (distorted) top-left pixel
};

// Every (camera, frame) where the light was seen, camera-major.
std::vector<LightObservation> ObservationsOf(const LightPoints& points);

// The isotropic map from a camera's pixels to coordinates centred on the image centre, scaled by
// (width + height) / 4: square pixels and a centred principal point stay so (the Euclidean upgrade needs both).
struct ImageNormalisation {
  Eigen::Vector2d centre;
  double scale = 1;  // pixels per normalised unit

  Eigen::Vector2d ToNormalised(const Eigen::Vector2d& px) const { return (px - centre) / scale; }
  static ImageNormalisation Of(camera::ImageSize size);
};

}  // namespace chiro::calib
