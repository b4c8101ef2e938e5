#include "core/camera/batch_projector.h"

#include <Eigen/LU>

namespace chiro::camera {

BatchProjector::BatchProjector(const Camera& camera) : camera_(camera) {
  if (!camera.lens()) return;
  const Eigen::Matrix3d& K = camera.lens()->K();
  if (K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1) return;
  FoldedLens lens;
  lens.coefficients = camera.lens()->coefficients();
  lens.A = K.topLeftCorner<2, 2>();
  lens.c = K.topRightCorner<2, 1>();
  const Matrix34d& P = camera.P();
  // K^-1 = [A^-1, -A^-1 c; 0 0 1], so K^-1 P = [A^-1 (P_top - c P_z); P_z].
  lens.normalised_from_world.topRows<2>() = lens.A.inverse() * (P.topRows<2>() - lens.c * P.row(2));
  lens.normalised_from_world.row(2) = P.row(2);
  lens_ = lens;
}

bool BatchProjector::Project(const Eigen::Matrix3Xd& points, Eigen::Matrix2Xd& pixels) const {
  pixels.resize(2, points.cols());
  bool in_front = true;
  if (camera_.lens() && !lens_) {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      in_front = in_front && camera_.Depth(points.col(i)) > 0;
      pixels.col(i) = camera_.Project(points.col(i));
    }
    return in_front;
  }
  const Matrix34d& to_image = lens_ ? lens_->normalised_from_world : camera_.P();
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d h = to_image.leftCols<3>() * points.col(i) + to_image.col(3);
    in_front = in_front && h.z() > 0;
    const Eigen::Vector2d n = h.head<2>() / h.z();
    pixels.col(i) = lens_ ? Eigen::Vector2d(lens_->A * DistortNormalized(lens_->coefficients, n) + lens_->c) : n;
  }
  return in_front;
}

}  // namespace chiro::camera
