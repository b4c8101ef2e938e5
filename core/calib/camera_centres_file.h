// Camera centres measured on site, as MultiCamSelfCal's Align-Existing reads them
// (original_cam_centers.dat): one line "X Y Z" per camera, in metres, in camera order.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/util/expected.h"

namespace chiro::calib {

// 3 x cameras. Blank lines and lines starting with '#' are skipped.
util::Expected<Eigen::Matrix3Xd> ReadCameraCentres(const std::string& path);

}  // namespace chiro::calib
