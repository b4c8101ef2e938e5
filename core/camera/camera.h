// A calibrated camera: a 3x4 projection onto linear pixels, then optional lens distortion.
//
//   linear pixel u = (P * [x_in_world; 1]) dehomogenised          (P: 3x4)
//   raw pixel      = lens.Distort(u)  (identity without a lens)
//
// Two models share this form (docs/conventions.md):
//   * Pinhole: P = K [R | t], cam_from_world = [R | t], the lens uses the same K
//     (OpenCV / Anipose). Depth() is the z of the point in the camera frame.
//   * DLT-11 (DLTdv, easyWand, Argus): P = [L1 L2 L3 L4; L5 L6 L7 L8; L9 L10 L11 1],
//     optionally with a distortion profile whose K is its own. Depth() is then
//     L9 X + L10 Y + L11 Z + 1, positive on the world origin's side.
//
// Pixel frames: every camera works in top-left pixels (lens_distortion.h) except a
// DLT whose image origin the file did not declare: it then acts on pixels "as
// digitised" and points meant for it are used unconverted (PixelFrame::kAsDigitised).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "core/camera/lens_distortion.h"
#include "core/camera/similarity.h"

namespace chiro::camera {

using Matrix34d = Eigen::Matrix<double, 3, 4>;
using Matrix23d = Eigen::Matrix<double, 2, 3>;
using Dlt11 = std::array<double, 11>;

enum class PixelFrame { kTopLeft, kAsDigitised };

struct ImageSize {
  int width = 0;
  int height = 0;
  bool Known() const { return width > 0 && height > 0; }
};

struct Ray {
  Eigen::Vector3d origin_in_world;
  Eigen::Vector3d direction_in_world;  // unit length, pointing in front of the camera
};

// K and cam_from_world of a finite camera; K(2,2) = 1, fx, fy > 0.
struct PinholeParameters {
  Eigen::Matrix3d K;
  Eigen::Isometry3d cam_from_world;
};

class Camera {
 public:
  static Camera Pinhole(std::string name, const Eigen::Matrix3d& K, const DistortionCoefficients& distortion,
                        ImageSize size, const Eigen::Isometry3d& cam_from_world);
  static Camera Dlt(std::string name, const Dlt11& coefficients, std::optional<LensDistortion> lens, ImageSize size,
                    PixelFrame frame);
  // A general projective camera (e.g. MultiCamSelfCal's P matrices), top-left pixels.
  static Camera Projective(std::string name, const Matrix34d& P, std::optional<LensDistortion> lens, ImageSize size);

  const std::string& name() const { return name_; }
  PixelFrame pixel_frame() const { return pixel_frame_; }
  ImageSize image_size() const { return size_; }
  const Matrix34d& P() const { return P_; }
  const std::optional<LensDistortion>& lens() const { return lens_; }

  Eigen::Vector2d ProjectLinear(const Eigen::Vector3d& x_in_world) const;
  Eigen::Vector2d Project(const Eigen::Vector3d& x_in_world) const;
  Matrix23d ProjectLinearJacobian(const Eigen::Vector3d& x_in_world) const;  // d linear / d x
  Matrix23d ProjectJacobian(const Eigen::Vector3d& x_in_world) const;        // d raw / d x
  double Depth(const Eigen::Vector3d& x_in_world) const;

  Eigen::Vector2d Distort(const Eigen::Vector2d& linear_px) const;
  // NaN where the lens model cannot be inverted.
  Eigen::Vector2d Undistort(const Eigen::Vector2d& raw_px) const;
  Ray BackProject(const Eigen::Vector2d& raw_px) const;
  Eigen::Vector3d Centre() const;

  // K, R, t of this camera where they exist: P's left 3x3 must be invertible.
  // Exact for pinhole cameras; an RQ decomposition otherwise.
  std::optional<PinholeParameters> Decompose() const;
  // The 11 DLT coefficients (P scaled so P(2,3) = 1); nullopt when P(2,3) = 0.
  std::optional<Dlt11> ToDlt11() const;

  // The same camera for points whose y origin is the bottom-left (y' = height - y).
  // Used to declare an as-digitised DLT as bottom-left: returns a top-left camera.
  Camera FromBottomLeft() const;
  // Declares an as-digitised camera's pixels to be top-left.
  Camera DeclaredTopLeft() const;
  // World coordinates multiplied by scale (e.g. 0.001 for millimetres to metres).
  Camera WithWorldScaled(double scale) const;
  // The same camera in a world moved by a similarity (x' = s R x + t): it projects
  // similarity.Apply(x) where this camera projects x, lens and pixel frame unchanged.
  Camera WithWorldTransformed(const Similarity& similarity) const;
  Camera Renamed(std::string name) const;

 private:
  Camera() = default;

  std::string name_;
  PixelFrame pixel_frame_ = PixelFrame::kTopLeft;
  ImageSize size_;
  Matrix34d P_ = Matrix34d::Zero();
  std::optional<LensDistortion> lens_;
  std::optional<PinholeParameters> pinhole_;  // kept exactly for pinhole cameras
};

// The pinhole K from focal lengths, principal point and skew.
Eigen::Matrix3d MakeK(double fx, double fy, double cx, double cy, double skew = 0);

}  // namespace chiro::camera
