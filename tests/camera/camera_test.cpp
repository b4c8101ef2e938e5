#include "core/camera/camera.h"

#include <gtest/gtest.h>

#include "core/math/rotation.h"
#include "tests/support/eigen_matchers.h"
#include "tests/support/finite_differences.h"
#include "tests/support/scene.h"

namespace chiro::camera {
namespace {

TEST(Camera, ProjectionJacobianMatchesFiniteDifferences) {
  const auto cameras = test::MakeTestRig(5);
  const auto points = test::RandomPointsInVolume(10, 3);
  for (const Camera& camera : cameras) {
    for (const Eigen::Vector3d& x : points) {
      const auto project = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd { return camera.Project(p); };
      EXPECT_TRUE(test::DerivativesAgree(camera.ProjectJacobian(x), test::NumericJacobian(project, x), 1e-6));
    }
  }
}

TEST(Camera, BackProjectedRayPassesThroughThePoint) {
  const auto cameras = test::MakeTestRig(4);
  for (const Camera& camera : cameras) {
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(10, 5)) {
      const Ray ray = camera.BackProject(camera.Project(x));
      const Eigen::Vector3d to_point = x - ray.origin_in_world;
      EXPECT_GT(to_point.dot(ray.direction_in_world), 0) << "ray points away from the point";
      EXPECT_LT((to_point - to_point.dot(ray.direction_in_world) * ray.direction_in_world).norm(), 1e-9);
    }
  }
}

TEST(Camera, PinholeDepthIsTheCameraFrameZ) {
  const Camera camera = test::MakeTestRig(1).front();
  const Eigen::Vector3d x = test::RandomPointsInVolume(1, 2).front();
  const auto pinhole = camera.Decompose();
  ASSERT_TRUE(pinhole);
  EXPECT_NEAR(camera.Depth(x), (pinhole->cam_from_world * x).z(), 1e-12);
  EXPECT_LT((camera.Centre() - pinhole->cam_from_world.inverse().translation()).norm(), 1e-12);
}

TEST(Camera, DltAndPinholeAgree) {
  for (const Camera& pinhole : test::MakeTestRig(6)) {
    const auto dlt11 = pinhole.ToDlt11();
    ASSERT_TRUE(dlt11);
    const Camera dlt = Camera::Dlt("dlt", *dlt11, pinhole.lens(), pinhole.image_size(), PixelFrame::kTopLeft);
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(20, 7)) {
      EXPECT_LT((dlt.Project(x) - pinhole.Project(x)).norm(), 1e-9);
      EXPECT_GT(dlt.Depth(x), 0);
    }
  }
}

TEST(Camera, DecomposingADltRecoversKRt) {
  const Eigen::Matrix3d K = MakeK(812.5, 790.25, 640.5, 355.0, 1.5);
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  cam_from_world.linear() = math::RotationFromRodrigues(Eigen::Vector3d(0.3, -1.2, 0.4));
  cam_from_world.translation() = Eigen::Vector3d(0.2, -0.1, 3.0);
  const Camera pinhole = Camera::Pinhole("p", K, {}, {1280, 720}, cam_from_world);
  const Camera dlt = Camera::Dlt("d", *pinhole.ToDlt11(), std::nullopt, {1280, 720}, PixelFrame::kTopLeft);
  const auto decomposed = dlt.Decompose();
  ASSERT_TRUE(decomposed);
  EXPECT_LT((decomposed->K - K).norm(), 1e-9);
  EXPECT_LT((decomposed->cam_from_world.matrix() - cam_from_world.matrix()).norm(), 1e-9);
}

TEST(Camera, DecomposeHandlesANegativeDltScale) {
  // World origin behind the camera: the DLT normalisation P(2,3) = 1 flips P's sign.
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  cam_from_world.translation() = Eigen::Vector3d(0, 0, -1);
  const Camera pinhole = Camera::Pinhole("p", MakeK(500, 500, 320, 240), {}, {640, 480}, cam_from_world);
  const Camera dlt = Camera::Dlt("d", *pinhole.ToDlt11(), std::nullopt, {640, 480}, PixelFrame::kTopLeft);
  const auto decomposed = dlt.Decompose();
  ASSERT_TRUE(decomposed);
  EXPECT_LT((decomposed->cam_from_world.matrix() - cam_from_world.matrix()).norm(), 1e-9);
}

TEST(Camera, BottomLeftDltBecomesATopLeftCamera) {
  const Camera pinhole = test::MakeTestRig(1).front();
  const double height = pinhole.image_size().height;
  // DLT coefficients computed on bottom-left pixels: y_bl = height - y_tl.
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, height, 0, 0, 1;
  const Camera bottom_left = Camera::Projective("bl", flip * pinhole.P(), std::nullopt, pinhole.image_size());
  const Camera declared =
      Camera::Dlt("bl", *bottom_left.ToDlt11(), std::nullopt, pinhole.image_size(), PixelFrame::kAsDigitised)
          .FromBottomLeft();
  EXPECT_EQ(declared.pixel_frame(), PixelFrame::kTopLeft);
  for (const Eigen::Vector3d& x : test::RandomPointsInVolume(10, 9)) {
    EXPECT_LT((declared.ProjectLinear(x) - pinhole.ProjectLinear(x)).norm(), 1e-9);
  }
}

TEST(Camera, ScalingTheWorldKeepsTheImage) {
  for (const Camera& camera : test::MakeTestRig(2)) {
    const Camera dlt = Camera::Dlt("d", *camera.ToDlt11(), camera.lens(), camera.image_size(), PixelFrame::kTopLeft);
    const Camera pinhole_mm = camera.WithWorldScaled(1000), dlt_mm = dlt.WithWorldScaled(1000);
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(5, 4)) {
      EXPECT_LT((pinhole_mm.Project(1000 * x) - camera.Project(x)).norm(), 1e-8);
      EXPECT_LT((dlt_mm.Project(1000 * x) - camera.Project(x)).norm(), 1e-8);
    }
  }
}

Similarity SomeSimilarity() {
  return {0.37, Eigen::AngleAxisd(2.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix(),
          Eigen::Vector3d(0.4, -1.5, 2.25)};
}

TEST(Camera, MovingTheWorldBySimilarityKeepsTheImage) {
  const Similarity similarity = SomeSimilarity();
  for (const Camera& camera : test::MakeTestRig(3)) {
    const Camera dlt = Camera::Dlt("d", *camera.ToDlt11(), camera.lens(), camera.image_size(), PixelFrame::kTopLeft);
    const Camera projective = Camera::Projective("p", -2.5 * camera.P(), camera.lens(), camera.image_size());
    for (const Camera& original : {camera, dlt, projective}) {
      const Camera moved = original.WithWorldTransformed(similarity);
      EXPECT_THAT(moved.Centre(), test::EigenNear(similarity.Apply(original.Centre()), 1e-9));
      for (const Eigen::Vector3d& x : test::RandomPointsInVolume(5, 8)) {
        const Eigen::Vector3d x_moved = similarity.Apply(x);
        EXPECT_LT((moved.Project(x_moved) - original.Project(x)).norm(), 1e-8);
        EXPECT_GT(moved.Depth(x_moved) * original.Depth(x), 0) << "a point in front stays in front";
      }
    }
    // A pinhole camera stays one: its K and the lens are unchanged, the pose is a rotation.
    const auto pinhole = camera.WithWorldTransformed(similarity).Decompose();
    ASSERT_TRUE(pinhole);
    EXPECT_THAT(pinhole->K, test::EigenNear(camera.Decompose()->K, 1e-12));
    EXPECT_NEAR(pinhole->cam_from_world.linear().determinant(), 1, 1e-12);
  }
}

TEST(Similarity, AfterAppliesTheFirstThenThis) {
  const Similarity first = SomeSimilarity();
  const Similarity second{2.5, Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                          Eigen::Vector3d(1, 2, 3)};
  const Eigen::Vector3d x(0.3, -0.2, 1.1);
  EXPECT_THAT(second.After(first).Apply(x), test::EigenNear(second.Apply(first.Apply(x)), 1e-12));
  Eigen::Matrix3Xd points(3, 2);
  points << x, -x;
  EXPECT_THAT(first.Apply(points).col(1), test::EigenNear(first.Apply(Eigen::Vector3d(-x)), 1e-12));
}

}  // namespace
}  // namespace chiro::camera
