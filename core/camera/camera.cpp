#include "core/camera/camera.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "core/util/check.h"

namespace chiro::camera {
namespace {

// RQ decomposition M = K R with K upper triangular (positive diagonal) and R orthogonal,
// through a QR decomposition of the row-reversed transpose.
void DecomposeRq(const Eigen::Matrix3d& M, Eigen::Matrix3d& K, Eigen::Matrix3d& R) {
  Eigen::Matrix3d flip;
  flip << 0, 0, 1, 0, 1, 0, 1, 0, 0;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((flip * M).transpose());
  const Eigen::Matrix3d q = qr.householderQ();
  const Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
  K = flip * r.transpose() * flip;
  R = flip * q.transpose();
  for (int i = 0; i < 3; ++i) {
    if (K(i, i) < 0) {
      K.col(i) *= -1;
      R.row(i) *= -1;
    }
  }
}

Eigen::Matrix3d BottomLeftFlip(double height) {
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, height, 0, 0, 1;
  return flip;
}

}  // namespace

Eigen::Matrix3d MakeK(double fx, double fy, double cx, double cy, double skew) {
  Eigen::Matrix3d K;
  K << fx, skew, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

Camera Camera::Pinhole(std::string name, const Eigen::Matrix3d& K, const DistortionCoefficients& distortion,
                       ImageSize size, const Eigen::Isometry3d& cam_from_world) {
  Camera camera;
  camera.name_ = std::move(name);
  camera.size_ = size;
  camera.P_ = K * cam_from_world.matrix().topRows<3>();
  if (!distortion.IsZero()) camera.lens_ = LensDistortion(K, distortion);
  camera.pinhole_ = PinholeParameters{K, cam_from_world};
  return camera;
}

Camera Camera::Dlt(std::string name, const Dlt11& c, std::optional<LensDistortion> lens, ImageSize size,
                   PixelFrame frame) {
  Camera camera;
  camera.name_ = std::move(name);
  camera.pixel_frame_ = frame;
  camera.size_ = size;
  camera.P_ << c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], 1.0;
  camera.lens_ = std::move(lens);
  return camera;
}

Camera Camera::Projective(std::string name, const Matrix34d& P, std::optional<LensDistortion> lens, ImageSize size) {
  Camera camera;
  camera.name_ = std::move(name);
  camera.size_ = size;
  // Scale so that points in front have positive depth (P's 3x3 with positive determinant).
  camera.P_ = P.leftCols<3>().determinant() < 0 ? Matrix34d(-P) : P;
  camera.lens_ = std::move(lens);
  return camera;
}

Eigen::Vector2d Camera::ProjectLinear(const Eigen::Vector3d& x_in_world) const {
  return (P_ * x_in_world.homogeneous()).hnormalized();
}

Eigen::Vector2d Camera::Project(const Eigen::Vector3d& x_in_world) const { return Distort(ProjectLinear(x_in_world)); }

Matrix23d Camera::ProjectLinearJacobian(const Eigen::Vector3d& x_in_world) const {
  const Eigen::Vector3d h = P_ * x_in_world.homogeneous();
  const Eigen::Vector2d u = h.head<2>() / h.z();
  return (P_.block<2, 3>(0, 0) - u * P_.block<1, 3>(2, 0)) / h.z();
}

Matrix23d Camera::ProjectJacobian(const Eigen::Vector3d& x_in_world) const {
  const Matrix23d linear = ProjectLinearJacobian(x_in_world);
  if (!lens_) return linear;
  return lens_->DistortJacobian(ProjectLinear(x_in_world)) * linear;
}

double Camera::Depth(const Eigen::Vector3d& x_in_world) const { return P_.row(2).dot(x_in_world.homogeneous()); }

Eigen::Vector2d Camera::Distort(const Eigen::Vector2d& linear_px) const {
  return lens_ ? lens_->Distort(linear_px) : linear_px;
}

Eigen::Vector2d Camera::Undistort(const Eigen::Vector2d& raw_px) const {
  return lens_ ? lens_->Undistort(raw_px) : raw_px;
}

Eigen::Vector3d Camera::Centre() const { return -P_.leftCols<3>().lu().solve(P_.col(3)); }

Ray Camera::BackProject(const Eigen::Vector2d& raw_px) const {
  const Eigen::Vector2d u = Undistort(raw_px);
  Eigen::Vector3d direction = P_.leftCols<3>().lu().solve(u.homogeneous());
  // Depth grows along the ray: P's third row . direction > 0.
  if (P_.block<1, 3>(2, 0).dot(direction) < 0) direction = -direction;
  return {Centre(), direction.normalized()};
}

std::optional<PinholeParameters> Camera::Decompose() const {
  if (pinhole_) return pinhole_;
  const Eigen::Matrix3d M = P_.leftCols<3>();
  if (!(std::abs(M.determinant()) > 1e-12 * std::pow(M.norm(), 3))) return std::nullopt;
  // Scale P so that det(M) > 0 (then the decomposed R is proper) and depth stays positive.
  const Matrix34d P = M.determinant() < 0 ? Matrix34d(-P_) : P_;
  Eigen::Matrix3d K, R;
  DecomposeRq(P.leftCols<3>(), K, R);
  const double scale = K(2, 2);
  K /= scale;
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  cam_from_world.linear() = R;
  cam_from_world.translation() = K.inverse() * P.col(3) / scale;
  return PinholeParameters{K, cam_from_world};
}

std::optional<Dlt11> Camera::ToDlt11() const {
  if (!(std::abs(P_(2, 3)) > 1e-300)) return std::nullopt;
  const Matrix34d normalised = P_ / P_(2, 3);
  Dlt11 c{};
  for (int i = 0; i < 11; ++i) c[static_cast<size_t>(i)] = normalised(i / 4, i % 4);
  return c;
}

Camera Camera::FromBottomLeft() const {
  CHIRO_CHECK(size_.Known(), "FromBottomLeft needs the image height");
  Camera flipped = *this;
  flipped.P_ = BottomLeftFlip(size_.height) * P_;
  flipped.pixel_frame_ = PixelFrame::kTopLeft;
  flipped.pinhole_.reset();
  return flipped;
}

Camera Camera::DeclaredTopLeft() const {
  Camera declared = *this;
  declared.pixel_frame_ = PixelFrame::kTopLeft;
  return declared;
}

Camera Camera::WithWorldScaled(double scale) const {
  CHIRO_CHECK(scale > 0, "world scale must be positive");
  Camera scaled = *this;
  if (pinhole_) {
    // Only the translation carries length: t' = scale * t.
    scaled.pinhole_->cam_from_world.translation() *= scale;
    scaled.P_ = pinhole_->K * scaled.pinhole_->cam_from_world.matrix().topRows<3>();
  } else {
    // x' = scale * x, so P' = P * diag(1/scale, 1/scale, 1/scale, 1); P(2,3) is unchanged.
    scaled.P_.leftCols<3>() /= scale;
  }
  return scaled;
}

Camera Camera::WithWorldTransformed(const Similarity& similarity) const {
  const double s = similarity.scale;
  const Eigen::Matrix3d& R = similarity.rotation;
  CHIRO_CHECK(s > 0, "a similarity's scale must be positive");
  CHIRO_CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 && R.determinant() > 0,
              "a similarity's rotation must be a proper rotation");
  const Eigen::Vector3d& t = similarity.translation;
  Camera moved = *this;
  if (pinhole_) {
    // x = R^T (x' - t) / s; the camera frame scaled by s projects the same: R_c' = R_c R^T, t_c' = s t_c - R_c' t.
    Eigen::Isometry3d& cam_from_world = moved.pinhole_->cam_from_world;
    cam_from_world.linear() = pinhole_->cam_from_world.linear() * R.transpose();
    cam_from_world.translation() = s * pinhole_->cam_from_world.translation() - cam_from_world.linear() * t;
    moved.P_ = pinhole_->K * cam_from_world.matrix().topRows<3>();
  } else {
    // P' = P [R^T, -R^T t; 0, s], i.e. P times the inverse similarity times s > 0 (depth keeps its sign).
    Eigen::Matrix4d world_from_moved = Eigen::Matrix4d::Zero();
    world_from_moved.topLeftCorner<3, 3>() = R.transpose();
    world_from_moved.topRightCorner<3, 1>() = -R.transpose() * t;
    world_from_moved(3, 3) = s;
    moved.P_ = P_ * world_from_moved;
  }
  return moved;
}

Camera Camera::Renamed(std::string name) const {
  Camera renamed = *this;
  renamed.name_ = std::move(name);
  return renamed;
}

}  // namespace chiro::camera
