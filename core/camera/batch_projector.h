// Many points through one camera: Camera::Project and Camera::Depth with the camera's constants folded together.
//
// The guidance projects every marker's sigma points into every camera on each refresh (34 markers, 21 cameras,
// about 100 sigma points: 70 000 points), where Camera::Project goes from world to linear pixels with P, back to
// normalised coordinates with the lens's K^-1, through the distortion, and out with K. With an affine lens K
// (last row 0 0 1, as every calibration format here builds it) the normalised point is N x with N = K^-1 P, and
// the raw pixel A d + c with A, c the top two rows of K: one 3x4 product and one 2x2, all inline.
// A lens K that is not affine is projected by Camera::Project itself.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/camera/camera.h"

namespace chiro::camera {

class BatchProjector {
 public:
  // The camera must outlive the projector.
  explicit BatchProjector(const Camera& camera);

  // pixels (2 x N) = Camera::Project of each column of points (3 x N), to rounding. Returns whether every point
  // lies in front of the camera (Camera::Depth > 0); behind it, the pixel is still the projection's.
  bool Project(const Eigen::Matrix3Xd& points, Eigen::Matrix2Xd& pixels) const;

 private:
  struct FoldedLens {
    DistortionCoefficients coefficients;
    Matrix34d normalised_from_world;  // K^-1 P: its last row is P's, so its z is Camera::Depth
    Eigen::Matrix2d A;                // K's top-left 2x2
    Eigen::Vector2d c;                // K's principal point column
  };

  const Camera& camera_;
  std::optional<FoldedLens> lens_;  // none without a lens, or with a lens K that is not affine
};

}  // namespace chiro::camera
