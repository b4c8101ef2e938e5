#include "core/camera/lens_distortion.h"

#include <gtest/gtest.h>

#include "core/camera/camera.h"
#include "tests/support/finite_differences.h"

namespace chiro::camera {
namespace {

// GoPro-class barrel distortion on a 1280x720 image.
LensDistortion GoProLens() {
  return LensDistortion(MakeK(700, 700, 639.5, 359.5), {-0.25, 0.08, 0.0005, -0.0003, -0.01});
}

TEST(LensDistortion, UndistortThenDistortRoundTripsOverTheWholeImage) {
  const LensDistortion lens = GoProLens();
  double worst = 0;
  for (double x = 0; x <= 1279; x += 1279.0 / 64) {
    for (double y = 0; y <= 719; y += 719.0 / 36) {
      const Eigen::Vector2d raw(x, y);
      const Eigen::Vector2d linear = lens.Undistort(raw);
      ASSERT_TRUE(linear.allFinite()) << "at " << raw.transpose();
      worst = std::max(worst, (lens.Distort(linear) - raw).norm());
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(LensDistortion, DistortThenUndistortRoundTrips) {
  const LensDistortion lens = GoProLens();
  for (double x = -100; x <= 1380; x += 37) {
    for (double y = -60; y <= 780; y += 29) {
      const Eigen::Vector2d linear(x, y);
      EXPECT_LT((lens.Undistort(lens.Distort(linear)) - linear).norm(), 1e-6) << linear.transpose();
    }
  }
}

TEST(LensDistortion, DistortionIsActuallyApplied) {
  // A corner moves by tens of pixels: the round trips above are not trivially true.
  const LensDistortion lens = GoProLens();
  EXPECT_GT((lens.Distort({0, 0}) - Eigen::Vector2d(0, 0)).norm(), 20);
}

TEST(LensDistortion, JacobianMatchesFiniteDifferences) {
  const LensDistortion lens = GoProLens();
  for (const Eigen::Vector2d& u : {Eigen::Vector2d(100, 50), Eigen::Vector2d(640, 360), Eigen::Vector2d(1200, 700)}) {
    const auto distort = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd { return lens.Distort(p); };
    // Pixel-sized inputs: a step of 1e-4 px keeps the rounding (|u| eps / h) small.
    EXPECT_TRUE(test::DerivativesAgree(lens.DistortJacobian(u), test::NumericJacobian(distort, u, 1e-4), 1e-6))
        << u.transpose();
  }
}

TEST(LensDistortion, ZeroCoefficientsAreIdentity) {
  const LensDistortion lens(MakeK(500, 500, 320, 240), {});
  const Eigen::Vector2d p(12.5, 400.25);
  EXPECT_EQ(lens.Distort(p), p);
  EXPECT_EQ(lens.Undistort(p), p);
}

}  // namespace
}  // namespace chiro::camera
