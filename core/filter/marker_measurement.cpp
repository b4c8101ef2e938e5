#include "core/filter/marker_measurement.h"

#include <utility>

namespace chiro::filter {

std::vector<FrameMeasurements> PrepareMeasurements(const camera::PointTracks2d& tracks,
                                                   const std::vector<camera::Camera>& cameras) {
  std::vector<FrameMeasurements> frames(static_cast<size_t>(tracks.num_frames()));
  for (int f = 0; f < tracks.num_frames(); ++f) {
    std::vector<double> values;
    FrameMeasurements& frame = frames[static_cast<size_t>(f)];
    for (int m = 0; m < tracks.num_points(); ++m) {
      for (int k = 0; k < tracks.num_cameras; ++k) {
        const Eigen::Vector2d raw = tracks.Get(camera::FrameIndex(f), camera::MarkerIndex(m), camera::CameraIndex(k));
        if (!raw.allFinite()) continue;
        const Eigen::Vector2d linear = cameras[static_cast<size_t>(k)].Undistort(raw);
        if (!linear.allFinite()) continue;
        frame.rows.push_back({m, k});
        values.push_back(linear.x());
        values.push_back(linear.y());
      }
    }
    frame.z = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  }
  return frames;
}

FrameMeasurements SelectMarkers(const FrameMeasurements& all, const std::vector<bool>& markers) {
  FrameMeasurements selected;
  std::vector<double> values;
  for (size_t r = 0; r < all.rows.size(); ++r) {
    if (!markers[static_cast<size_t>(all.rows[r].marker)]) continue;
    selected.rows.push_back(all.rows[r]);
    values.push_back(all.z(static_cast<Eigen::Index>(2 * r)));
    values.push_back(all.z(static_cast<Eigen::Index>(2 * r + 1)));
  }
  selected.z = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  return selected;
}

MarkerProjector::MarkerProjector(const kinematics::Skeleton& skeleton, std::vector<camera::Camera> cameras)
    : skeleton_(std::make_shared<const kinematics::Skeleton>(skeleton)),
      cameras_(std::move(cameras)),
      kinematics_(*skeleton_) {}

void MarkerProjector::PredictSigmaPoints(const Eigen::VectorXd& base, const std::vector<int>& dofs,
                                         const Eigen::MatrixXd& sigma, const std::vector<MeasurementRow>& rows,
                                         Eigen::MatrixXd& predicted) const {
  std::vector<bool> markers(skeleton_->markers().size(), false);
  for (const MeasurementRow& row : rows) markers[static_cast<size_t>(row.marker)] = true;
  const std::vector<bool> needed = kinematics_.LinksFor(markers);
  Eigen::VectorXd q = base;
  for (Eigen::Index c = 0; c < sigma.cols(); ++c) {
    for (size_t i = 0; i < dofs.size(); ++i) q(dofs[i]) = sigma(static_cast<Eigen::Index>(i), c);
    kinematics_.LinkPoses(q, needed, link_poses_);
    int last_marker = -1;
    Eigen::Vector4d x_in_world;
    for (size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].marker != last_marker) {  // rows come marker by marker
        last_marker = rows[r].marker;
        const kinematics::Marker& marker = skeleton_->markers()[static_cast<size_t>(last_marker)];
        x_in_world << link_poses_[static_cast<size_t>(marker.link)] * marker.x_in_link, 1.0;
      }
      const Eigen::Vector3d h = cameras_[static_cast<size_t>(rows[r].camera)].P() * x_in_world;
      predicted.block<2, 1>(static_cast<Eigen::Index>(2 * r), c) = h.head<2>() / h.z();
    }
  }
}

}  // namespace chiro::filter
