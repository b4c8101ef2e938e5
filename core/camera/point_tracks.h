// Marker pixels per frame, point and camera (2D), and triangulated points (3D).
//
// The column layout is DLTdv's (point-major, then camera, X before Y), so the
// tables read from and write to xypts.csv without reshuffling. NaN marks a
// missing observation. Pixels are raw (distorted) pixels. Indices are typed
// (label_key.h) and in that order: frame, point (marker), camera.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/label_key.h"
#include "core/camera/triangulation.h"

namespace chiro::camera {

struct PointTracks2d {
  std::vector<std::string> point_names;  // as in the header ("pt1", ...)
  int num_cameras = 0;
  Eigen::MatrixXd values;  // frames x (2 * points * cameras), DLTdv column order

  int num_points() const { return static_cast<int>(point_names.size()); }
  int num_frames() const { return static_cast<int>(values.rows()); }
  Eigen::Index Column(MarkerIndex point, CameraIndex camera) const {
    return 2 * (static_cast<Eigen::Index>(point.value) * num_cameras + camera.value);
  }
  Eigen::Vector2d Get(FrameIndex frame, MarkerIndex point, CameraIndex camera) const;
  void Set(FrameIndex frame, MarkerIndex point, CameraIndex camera, const Eigen::Vector2d& px);
  Eigen::Vector2d Get(const LabelKey& key) const { return Get(key.frame, key.marker, key.camera); }
  void Set(const LabelKey& key, const Eigen::Vector2d& px) { Set(key.frame, key.marker, key.camera, px); }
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
