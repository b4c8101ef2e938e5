#include "core/camera/pinhole_export.h"

#include <algorithm>
#include <cmath>

#include "core/util/text.h"

namespace chiro::camera {

double LensDifferencePx(const LensDistortion& lens, const LensDistortion& other, ImageSize size) {
  double worst = 0;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const Eigen::Vector2d raw(size.width * i / 20.0, size.height * j / 20.0);
      const Eigen::Vector2d linear = lens.Undistort(raw);
      if (!linear.allFinite()) continue;
      worst = std::max(worst, (other.Distort(linear) - raw).norm());
    }
  }
  return worst;
}

util::Expected<ExportedPinhole> PinholeForExport(const Camera& camera, std::vector<std::string>& notes) {
  const std::string who = "camera '" + camera.name() + "'";
  if (camera.pixel_frame() == PixelFrame::kAsDigitised) {
    return util::Error{who +
                       ": the DLT coefficients do not say which image origin they were computed in; pass "
                       "--origin top-left (DLTdv8) or --origin bottom-left (DLTdv 5-7, Argus)"};
  }
  if (!camera.image_size().Known()) {
    return util::Error{who + ": image size unknown; give a camera profile or --image-size WIDTHxHEIGHT"};
  }
  const auto pinhole = camera.Decompose();
  if (!pinhole) return util::Error{who + ": the projection has no finite camera centre, so no K, R, t exist"};
  ExportedPinhole exported{pinhole->K, {}, pinhole->cam_from_world};
  const Eigen::Matrix3d& K = pinhole->K;
  if (camera.lens()) {
    exported.distortion = camera.lens()->coefficients();
    const double relative = (camera.lens()->K() - K).norm() / K.norm();
    if (relative > 1e-9) {
      const LensDistortion approximation(K, exported.distortion);
      notes.push_back(who +
                      ": the distortion profile's K differs from the DLT's K; the exported lens is off by up to " +
                      util::FormatDouble(LensDifferencePx(*camera.lens(), approximation, camera.image_size())) + " px");
    }
  }
  if (std::abs(K(0, 1)) > 1e-6 * K(0, 0)) {
    notes.push_back(who + ": K has a skew of " + util::FormatDouble(K(0, 1)) +
                    " px, which OpenCV-based tools (Anipose) ignore");
  }
  return exported;
}

}  // namespace chiro::camera
