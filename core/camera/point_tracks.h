// Marker pixels per frame, point and camera (2D), and triangulated points (3D).
//
// The column layout is DLTdv's (point-major, then camera, X before Y), so the
// tables read from and write to xypts.csv without reshuffling. NaN marks a
// missing observation. Pixels are raw (distorted) pixels.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/triangulation.h"

namespace chiro::camera {

struct PointTracks2d {
  std::vector<std::string> point_names;  // as in the header ("pt1", ...)
  int num_cameras = 0;
  Eigen::MatrixXd values;  // frames x (2 * points * cameras), DLTdv column order

  int num_points() const { return static_cast<int>(point_names.size()); }
  int num_frames() const { return static_cast<int>(values.rows()); }
  Eigen::Index Column(int point, int camera) const { return 2 * (static_cast<Eigen::Index>(point) * num_cameras + camera); }
  Eigen::Vector2d Get(int frame, int point, int camera) const;
  void Set(int frame, int point, int camera, const Eigen::Vector2d& px);
  static PointTracks2d Empty(std::vector<std::string> point_names, int num_cameras, int num_frames);
};

struct PointTracks3d {
  std::vector<std::string> point_names;
  Eigen::MatrixXd xyz;       // frames x (3 * points), NaN where missing
  Eigen::MatrixXd residual;  // frames x points (DLTdv's residual), NaN where missing
};

// Triangulates every point of every frame; points seen in fewer than two
// cameras come back as NaN (missing), as in DLTdv.
PointTracks3d TriangulateTracks(const std::vector<Camera>& cameras, const PointTracks2d& tracks,
                                const TriangulationOptions& options = {});

}  // namespace chiro::camera
