// Labelling-session helpers shared by the labelling tests.
#pragma once

#include <Eigen/Core>

#include "core/camera/point_tracks.h"
#include "core/kinematics/skeleton.h"
#include "core/labelling/labelling_session.h"
#include "tests/support/scene.h"

namespace chiro::test {

// Begins the frame, labels every visible marker in every camera at its true pixel (kManual, in one batch: one
// filter correction) and ends the frame.
void LabelFrameFromTruth(labelling::LabellingSession& session, const camera::PointTracks2d& truth, int frame);
inline void LabelFrameFromTruth(labelling::LabellingSession& session, const FlightScene& scene, int frame) {
  LabelFrameFromTruth(session, scene.tracks, frame);
}
// The largest distance between the markers of two joint vectors, in metres.
double MarkerDistance(const kinematics::Skeleton& bat, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace chiro::test
