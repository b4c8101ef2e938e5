#include "tests/support/labelling.h"

#include "core/kinematics/forward_kinematics.h"
#include "tests/support/label_key.h"

namespace chiro::test {

void LabelFrameFromTruth(labelling::LabellingSession& session, const camera::PointTracks2d& truth, int frame) {
  session.BeginFrame(frame);
  std::vector<labelling::FrameLabel> labels;
  for (int m = 0; m < truth.num_points(); ++m)
    for (int k = 0; k < truth.num_cameras; ++k)
      if (const Eigen::Vector2d px = truth.Get(Key(frame, m, k)); px.allFinite())
        labels.push_back({camera::MarkerIndex(m), camera::CameraIndex(k), px, camera::LabelProvenance::kManual});
  session.PutFrameLabels(labels);
  session.EndFrame();
}

double MarkerDistance(const kinematics::Skeleton& bat, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (kinematics::MarkerPositions(bat, a) - kinematics::MarkerPositions(bat, b)).colwise().norm().maxCoeff();
}

}  // namespace chiro::test
