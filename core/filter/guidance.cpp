#include "core/filter/guidance.h"

#include "core/camera/batch_projector.h"
#include "core/filter/joint_limits.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/util/parallel_for.h"

namespace chiro::filter {

SigmaPoints GuidanceSigmaPoints(const kinematics::Skeleton& skeleton, const FrameEstimate& prediction,
                                const SigmaPointOptions& sigma, bool joint_limits) {
  SigmaPoints s = MakeSigmaPoints(prediction.mean, prediction.cov, sigma);
  if (joint_limits) ConstrainSigmaPoints(SkeletonLimits(skeleton), s);
  return s;
}

PixelPredictions PredictMarkerPixels(const kinematics::Skeleton& skeleton, const std::vector<camera::Camera>& cameras,
                                     const FrameEstimate& prediction, const SigmaPointOptions& sigma,
                                     bool joint_limits) {
  const SigmaPoints s = GuidanceSigmaPoints(skeleton, prediction, sigma, joint_limits);
  const size_t markers = skeleton.markers().size();
  const Eigen::Index L = s.points.cols();
  // The markers of every sigma point, then each camera's pixels and moments on a thread of their own (a prediction
  // refresh is on the path of every click and of every auto-labelling round).
  // Stored per marker (3 x L), as the projector takes them; each thread writes its own sigma points' columns.
  std::vector<Eigen::Matrix3Xd> sigma_points_of_marker(markers, Eigen::Matrix3Xd(3, L));
  util::ParallelFor(static_cast<size_t>(L), 0, [&](size_t c) {
    const auto column = static_cast<Eigen::Index>(c);
    const Eigen::Matrix3Xd positions = kinematics::MarkerPositions(skeleton, Eigen::VectorXd(s.points.col(column)));
    for (size_t m = 0; m < markers; ++m)
      sigma_points_of_marker[m].col(column) = positions.col(static_cast<Eigen::Index>(m));
  });
  PixelPredictions out(markers, std::vector<PixelPrediction>(cameras.size()));
  util::ParallelFor(cameras.size(), 0, [&](size_t k) {
    const camera::BatchProjector projector(cameras[k]);
    Eigen::Matrix2Xd pixels(2, L);
    for (size_t m = 0; m < markers; ++m) {
      PixelPrediction& p = out[m][k];
      p.in_front = projector.Project(sigma_points_of_marker[m], pixels);
      p.mean_px = pixels * s.wm;
      const Eigen::Matrix2Xd d = pixels.colwise() - p.mean_px;
      p.cov_px2 = d * s.wc.asDiagonal() * d.transpose();
    }
  });
  return out;
}

}  // namespace chiro::filter
