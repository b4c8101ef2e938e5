// One reader and one writer per calibration file format (used by ReadCalibration and
// WriteCalibration). Each writer's output reads back through its reader.
#pragma once

#include <string>

#include "core/camera/calibration.h"

namespace chiro::camera {

// How the formats that can say so mark a world known only up to a similarity
// (Anipose [metadata] world, the OpenCV YAML's top-level world).
inline constexpr const char* kWorldUpToSimilarity = "up to a similarity";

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

// Writers. Notes get what a format cannot hold exactly (writers of pinhole
// formats: pinhole_export.h).
// OpenCV FileStorage text (YAML, or XML when xml is true): a top-level map cam_N per
// camera holding camera_name, image_width, image_height, camera_matrix,
// distortion_coefficients (k1 k2 p1 p2 k3), R and T (world to camera).
util::Expected<std::string> FormatOpenCvYaml(const Calibration& calibration, bool xml, std::vector<std::string>& notes);

// DLT coefficient CSV (11 rows, a column per camera, P scaled so P(3,4) = 1) and,
// when a camera has a lens, its camera profile (empty otherwise). The coefficients
// act on top-left pixels unless the cameras are still as digitised.
struct DltFiles {
  std::string coefficients;
  std::string profile;
};
util::Expected<DltFiles> FormatDltCsv(const Calibration& calibration, std::vector<std::string>& notes);

// MultiCamSelfCal's output into a folder: camera%d.Pmat.cal (from 1), %d.rad for
// cameras with a lens (k3 is not in the format: noted with its pixel effect) and Res.dat.
// Returns the files written.
util::Expected<std::vector<std::string>> WriteMcsc(const Calibration& calibration, const std::string& folder,
                                                   std::vector<std::string>& notes);

}  // namespace chiro::camera
