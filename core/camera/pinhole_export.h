// A camera as K, lens coefficients and pose, for the writers of pinhole formats
// (Anipose calibration.toml, OpenCV YAML), with what the conversion approximates.
#pragma once

#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/util/expected.h"

namespace chiro::camera {

struct ExportedPinhole {
  Eigen::Matrix3d K;
  DistortionCoefficients distortion;
  Eigen::Isometry3d cam_from_world;
};

// Fails, saying what to pass, for an as-digitised DLT, an unknown image size or a
// camera without a finite centre. Notes: a lens whose K is not the camera's (the
// largest pixel error over the image) and a skew that OpenCV-based tools ignore.
util::Expected<ExportedPinhole> PinholeForExport(const Camera& camera, std::vector<std::string>& notes);

// Largest raw-pixel difference, over a grid on the image, between a lens and another.
double LensDifferencePx(const LensDistortion& lens, const LensDistortion& other, ImageSize size);

}  // namespace chiro::camera
