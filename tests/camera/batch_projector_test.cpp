#include "core/camera/batch_projector.h"

#include <gtest/gtest.h>

#include "tests/support/scene.h"

namespace chiro::camera {
namespace {

Eigen::Matrix3Xd AsColumns(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd columns(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) columns.col(static_cast<Eigen::Index>(i)) = points[i];
  return columns;
}

// Every column within 1e-9 px of Camera::Project, and the returned flag Camera::Depth's.
void ExpectSameAsCamera(const Camera& camera, const Eigen::Matrix3Xd& points) {
  Eigen::Matrix2Xd pixels;
  const bool in_front = BatchProjector(camera).Project(points, pixels);
  ASSERT_EQ(pixels.cols(), points.cols());
  bool all_in_front = true;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    all_in_front = all_in_front && camera.Depth(points.col(i)) > 0;
    EXPECT_LT((pixels.col(i) - camera.Project(points.col(i))).norm(), 1e-9) << camera.name() << " point " << i;
  }
  EXPECT_EQ(in_front, all_in_front) << camera.name();
}

TEST(BatchProjector, AgreesWithCameraProjectThroughTheRigsDistortedLenses) {
  const std::vector<Camera> rig = test::MakeTestRig(6);
  ASSERT_TRUE(rig.front().lens()) << "the test rig's cameras have lenses";
  const Eigen::Matrix3Xd points = AsColumns(test::RandomPointsInVolume(200, 11, 1.0));
  for (const Camera& camera : rig) ExpectSameAsCamera(camera, points);
}

TEST(BatchProjector, AgreesWithoutALensAndWithADltsOwnLens) {
  const Camera pinhole = test::MakeTestRig(1).front();
  const Eigen::Matrix3Xd points = AsColumns(test::RandomPointsInVolume(50, 12, 1.0));
  ExpectSameAsCamera(Camera::Projective("no lens", pinhole.P(), std::nullopt, pinhole.image_size()), points);
  // A DLT whose distortion profile has a K of its own, not P's.
  const LensDistortion own(MakeK(700, 705, 630, 370, 0.5), {-0.3, 0.1, 0.001, -0.002, 0.01});
  ExpectSameAsCamera(Camera::Dlt("dlt", *pinhole.ToDlt11(), own, pinhole.image_size(), PixelFrame::kTopLeft), points);
}

TEST(BatchProjector, ALensKThatIsNotAffineIsProjectedAsTheCameraDoes) {
  const Camera pinhole = test::MakeTestRig(1).front();
  Eigen::Matrix3d K = MakeK(700, 705, 630, 370);
  K(2, 0) = 1e-5;  // not affine: the folded form does not hold
  const Camera camera = Camera::Projective("projective K", pinhole.P(), LensDistortion(K, {-0.2, 0.05, 0, 0, 0}),
                                           pinhole.image_size());
  ExpectSameAsCamera(camera, AsColumns(test::RandomPointsInVolume(50, 13, 1.0)));
}

TEST(BatchProjector, SaysWhenAPointIsBehindTheCamera) {
  const Camera camera = test::MakeTestRig(1).front();
  Eigen::Matrix3Xd points = AsColumns(test::RandomPointsInVolume(5, 14, 0.5));
  Eigen::Matrix2Xd pixels;
  EXPECT_TRUE(BatchProjector(camera).Project(points, pixels));
  // Mirrored through the camera centre: behind it.
  points.col(2) = 2 * camera.Centre() - points.col(2);
  ASSERT_LT(camera.Depth(points.col(2)), 0);
  EXPECT_FALSE(BatchProjector(camera).Project(points, pixels));
  ExpectSameAsCamera(camera, points);
}

}  // namespace
}  // namespace chiro::camera
