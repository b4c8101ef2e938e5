// DLTdv point files: xypts.csv (2D, per camera), xyzpts.csv and xyzres.csv (3D),
// offsets.csv (per-camera frame offsets). Also written by Argus and XMALab.
//
// xypts.csv: header pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,...,ptK_camN_Y (point-major,
// then camera), one row per frame, NaN for missing. Coordinates are raw pixels in
// the convention they were digitised in; ConvertOrigin maps between top-left and
// bottom-left (y' = height - y) per camera.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/calibration.h"
#include "core/camera/point_tracks.h"
#include "core/util/expected.h"

namespace chiro::io {

using camera::PointTracks2d;
using camera::PointTracks3d;

util::Expected<PointTracks2d> ReadXypts(const std::string& path);
util::Status WriteXypts(const std::string& path, const PointTracks2d& tracks);
util::Status WriteXyzpts(const std::string& path, const PointTracks3d& tracks);
util::Status WriteXyzres(const std::string& path, const PointTracks3d& tracks);
// frames x cameras offsets (integers in the file).
util::Expected<Eigen::MatrixXi> ReadOffsets(const std::string& path);

// Converts the y coordinates of the tracks between origins for every camera whose
// pixel frame is known (top-left); as-digitised DLT cameras keep the points as they
// are, since those coefficients act on the digitised convention.
util::Status ConvertOrigin(PointTracks2d& tracks, const std::vector<camera::Camera>& cameras, camera::PixelOrigin from,
                           camera::PixelOrigin to);

}  // namespace chiro::io
