// The phase of each point of a latent trajectory around its cycle, in [0, 1):
// the angle about the trajectory's centroid in the plane of its two leading
// principal directions, 0 at the first point and growing the way the
// trajectory turns. For a flapping cycle it is the wingbeat phase.
#pragma once

#include <Eigen/Core>

namespace chiro::gpdm {

Eigen::VectorXd LatentPhase(const Eigen::MatrixXd& X);  // one per row; zeros for fewer than 3 rows or 2 columns

}  // namespace chiro::gpdm
