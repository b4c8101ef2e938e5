#include "core/gpdm/latent_phase.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace chiro::gpdm {

Eigen::VectorXd LatentPhase(const Eigen::MatrixXd& X) {
  Eigen::VectorXd phase = Eigen::VectorXd::Zero(X.rows());
  if (X.rows() < 3 || X.cols() < 2) return phase;
  const Eigen::MatrixXd centred = X.rowwise() - X.colwise().mean();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(centred.transpose() * centred);
  // Coordinates in the leading principal plane (eigenvalues ascend: the last two, largest first).
  const Eigen::MatrixXd plane = centred * eigen.eigenvectors().rightCols(2).rowwise().reverse();
  Eigen::VectorXd angle(X.rows());
  for (Eigen::Index t = 0; t < X.rows(); ++t) angle(t) = std::atan2(plane(t, 1), plane(t, 0));
  // The turning direction: the sign of the summed unwrapped steps.
  double turned = 0;
  for (Eigen::Index t = 1; t < X.rows(); ++t) turned += std::remainder(angle(t) - angle(t - 1), 2 * M_PI);
  const double sign = turned < 0 ? -1 : 1;
  for (Eigen::Index t = 0; t < X.rows(); ++t) {
    const double a = sign * (angle(t) - angle(0)) / (2 * M_PI);
    const double fraction = a - std::floor(a);
    phase(t) = fraction < 1 ? fraction : 0;  // a hair below a whole turn rounds to 1
  }
  return phase;
}

}  // namespace chiro::gpdm
