#include "tests/support/labelling.h"

#include "core/kinematics/forward_kinematics.h"
#include "tests/support/label_key.h"

namespace chiro::test {

void LabelFrameFromTruth(labelling::LabellingSession& session, const FlightScene& scene, int frame) {
  session.BeginFrame(frame);
  for (int m = 0; m < scene.tracks.num_points(); ++m)
    for (int k = 0; k < scene.tracks.num_cameras; ++k)
      if (const Eigen::Vector2d px = scene.tracks.Get(Key(frame, m, k)); px.allFinite())
        session.Click(camera::MarkerIndex(m), camera::CameraIndex(k), px);
  session.EndFrame();
}

double MarkerDistance(const kinematics::Skeleton& bat, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (kinematics::MarkerPositions(bat, a) - kinematics::MarkerPositions(bat, b)).colwise().norm().maxCoeff();
}

}  // namespace chiro::test
