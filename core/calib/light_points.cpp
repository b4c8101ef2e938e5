#include "core/calib/light_points.h"

#include <limits>

namespace chiro::calib {

LightPoints LightPoints::Empty(int cameras, int frames) {
  LightPoints points;
  for (int c = 0; c < cameras; ++c) points.cameras.push_back("cam_" + std::to_string(c));
  points.sizes.assign(cameras, camera::ImageSize{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  points.u = Eigen::MatrixXd::Constant(cameras, frames, nan);
  points.v = Eigen::MatrixXd::Constant(cameras, frames, nan);
  return points;
}

}  // namespace chiro::calib
