// One reader per calibration file format (used by ReadCalibration).
#pragma once

#include <string>

#include "core/camera/calibration.h"

namespace chiro::camera {

// Anipose: [cam_N] tables with name, size, matrix, distortions (k1 k2 p1 p2 k3),
// rotation (Rodrigues, world to camera) and translation.
util::Expected<Calibration> ReadAniposeToml(const std::string& path);
// The same from text; source names it in messages (a path, or "project file").
util::Expected<Calibration> ParseAniposeToml(const std::string& text, const std::string& source);

// OpenCV FileStorage: a camera at the top level (camera_matrix / K, distortion
// coefficients, R or rvec, T or tvec, image size) or several top-level maps that
// each hold one; ROS camera_info style {rows, cols, data} maps are accepted.
util::Expected<Calibration> ReadOpenCvYaml(const std::string& path);

// DLT coefficient CSV: 11 rows, one column per camera, no header. An optional
// profile (one line per camera: index f width height cx cy aspect k1 k2 t1 t2 k3)
// adds image sizes and lens distortion with fy = f * aspect.
util::Expected<Calibration> ReadDltCsv(const std::string& path, const std::string& profile_path, ImageSize size);

// MultiCamSelfCal: a folder holding camera%d.Pmat.cal (3x4, ASCII) and optional
// %d.rad (K11..K33, kc1..kc4 = k1 k2 p1 p2), or one of those Pmat files.
util::Expected<Calibration> ReadMcsc(const std::string& path);

}  // namespace chiro::camera
