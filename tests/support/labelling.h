// Labelling-session helpers shared by the labelling tests.
#pragma once

#include <Eigen/Core>

#include "core/kinematics/skeleton.h"
#include "core/labelling/labelling_session.h"
#include "tests/support/scene.h"

namespace chiro::test {

// Begins the frame, clicks every visible marker in every camera at its true pixel, and ends the frame.
void LabelFrameFromTruth(labelling::LabellingSession& session, const FlightScene& scene, int frame);
// The largest distance between the markers of two joint vectors, in metres.
double MarkerDistance(const kinematics::Skeleton& bat, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace chiro::test
