// The moving light's image in every camera and frame: the input of self-calibration.
//
// Rows are cameras, columns frames (MultiCamSelfCal's layout). Coordinates are raw
// (distorted) top-left pixels, the camera module's convention; NaN where a camera did
// not see the light in that frame.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/camera/camera.h"

namespace chiro::calib {

struct LightPoints {
  std::vector<std::string> cameras;       // one name per row
  std::vector<camera::ImageSize> sizes;   // one image size per row
  Eigen::MatrixXd u;                      // cameras x frames, NaN = not seen
  Eigen::MatrixXd v;                      // cameras x frames, NaN = not seen

  int camera_count() const { return static_cast<int>(u.rows()); }
  int frame_count() const { return static_cast<int>(u.cols()); }
  bool Seen(int camera, int frame) const { return !std::isnan(u(camera, frame)) && !std::isnan(v(camera, frame)); }
  // A rows x frames pair of NaN matrices with default names cam_0, cam_1, ...
  static LightPoints Empty(int cameras, int frames);
};

}  // namespace chiro::calib
