// The projective start and the linear Euclidean upgrade on exact data: the rig comes back up to a similarity.
#include "core/calib/euclidean_upgrade.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/calib/light_observations.h"
#include "core/calib/projective_reconstruction.h"
#include "core/synth/camera_rig.h"
#include "tests/calib/light_scene.h"

namespace chiro::calib {
namespace {

TEST(EuclideanUpgrade, RecoversAnExactRigUpToASimilarityTo1e6) {
  synth::RigOptions rig{.num_cameras = 6, .distortion = {}};
  const test::LightScene scene =
      test::MakeLightScene(synth::MakeCameraRig(rig), {.frames = 200, .noise_px = 0, .missing_fraction = 0.3});
  const auto projective = ReconstructProjective(scene.points, {});
  ASSERT_TRUE(projective.ok()) << projective.error().message;
  const auto euclidean = UpgradeToEuclidean(*projective);
  ASSERT_TRUE(euclidean.ok()) << euclidean.error().message;

  Eigen::Matrix3Xd solved(3, 6), truth(3, 6);
  for (int c = 0; c < 6; ++c) {
    ASSERT_TRUE(euclidean->cameras[c].has_value()) << "camera " << c;
    solved.col(c) = euclidean->cameras[c]->cam_from_world.inverse().translation();
    truth.col(c) = scene.cameras[c].Centre();
  }
  const Eigen::Matrix4d similarity = Eigen::umeyama(solved, truth, true);
  const double scale = similarity.block<3, 1>(0, 0).norm();
  const Eigen::Matrix3d rotation = similarity.topLeftCorner<3, 3>() / scale;
  const double size = (truth.colwise() - truth.rowwise().mean()).norm();
  for (int c = 0; c < 6; ++c) {
    const Eigen::Vector3d aligned = (similarity * solved.col(c).homogeneous()).head<3>();
    EXPECT_LT((aligned - truth.col(c)).norm() / size, 1e-6) << "camera " << c;
    const Eigen::Matrix3d solved_world_from_cam = rotation * euclidean->cameras[c]->cam_from_world.linear().transpose();
    const Eigen::Matrix3d true_world_from_cam = scene.cameras[c].Decompose()->cam_from_world.linear().transpose();
    EXPECT_LT(test::AngleBetweenDeg(solved_world_from_cam, true_world_from_cam), 1e-4) << "camera " << c;
    const double focal_px = euclidean->cameras[c]->focal * ImageNormalisation::Of(rig.image_size).scale;
    EXPECT_NEAR(focal_px, rig.focal_px, 1e-6 * rig.focal_px) << "camera " << c;
  }
  for (size_t f = 0; f < scene.light.size(); ++f) {
    if (!euclidean->points[f]) continue;
    const Eigen::Vector3d aligned = (similarity * euclidean->points[f]->homogeneous()).head<3>();
    EXPECT_LT((aligned - scene.light[f]).norm() / size, 1e-6) << "frame " << f;
  }
}

TEST(EuclideanUpgrade, NeedsThreeCameras) {
  ProjectiveReconstruction two;
  two.cameras = {camera::Matrix34d::Identity(), camera::Matrix34d::Identity(), std::nullopt};
  two.inlier = decltype(two.inlier)::Zero(3, 0);
  const auto upgraded = UpgradeToEuclidean(two);
  ASSERT_FALSE(upgraded.ok());
  EXPECT_NE(upgraded.error().message.find("3 cameras"), std::string::npos);
}

}  // namespace
}  // namespace chiro::calib
