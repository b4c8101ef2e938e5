// The measurement model: markers projected by a pure pinhole into undistorted pixels.
//
// After the authors (paper eq. 6): measured pixels are undistorted first, then
// phi = K Pi_0 H_cam_from_world H_world_from_link(q) x_link / depth, i.e. each
// camera's linear projection P of the marker positions from forward kinematics.
// Only the markers labelled this frame give rows; missing rows are simply absent
// (the authors remove them from z, from the predicted sigma points and from R).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/point_tracks.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/skeleton.h"

namespace chiro::filter {

struct MeasurementRow {
  int marker = 0;
  int camera = 0;
  double noise_scale = 1;  // this label's pixel noise in units of the estimator's (e.g. accepted predictions)

  bool operator==(const MeasurementRow&) const = default;
};

// One frame's labels, undistorted: rows and the stacked measurement z (2 per row).
struct FrameMeasurements {
  std::vector<MeasurementRow> rows;
  Eigen::VectorXd z;  // linear pixels: u0, v0, u1, v1, ...
};

// Undistorts the labels of every frame once (labels the lens cannot invert are dropped).
std::vector<FrameMeasurements> PrepareMeasurements(const camera::PointTracks2d& tracks,
                                                   const std::vector<camera::Camera>& cameras);

// The rows of a frame whose marker is in the given set (markers[m] true).
FrameMeasurements SelectMarkers(const FrameMeasurements& all, const std::vector<bool>& markers);

// Owns what it projects with, so it outlives its caller's skeleton and cameras: copying them once costs
// microseconds, a filter frame milliseconds (docs/filters.md). The skeleton is shared so that a copy of the
// projector keeps its kinematics pointing at a skeleton that stays put.
class MarkerProjector {
 public:
  MarkerProjector(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras);

  // Predicted linear pixels (2 per row) for every sigma point: column c of
  // `predicted` for the joint vector base with q(dofs[i]) = sigma(i, c).
  void PredictSigmaPoints(const Eigen::VectorXd& base, const std::vector<int>& dofs, const Eigen::MatrixXd& sigma,
                          const std::vector<MeasurementRow>& rows, Eigen::MatrixXd& predicted) const;

  const kinematics::Skeleton& skeleton() const { return *skeleton_; }
  const std::vector<camera::Camera>& cameras() const { return cameras_; }

 private:
  std::shared_ptr<const kinematics::Skeleton> skeleton_;
  std::vector<camera::Camera> cameras_;
  kinematics::FastKinematics kinematics_;
  mutable std::vector<Eigen::Isometry3d> link_poses_;  // reused buffer: one projector per thread
};

}  // namespace chiro::filter
