#include "core/camera/epipolar.h"

#include <gtest/gtest.h>

#include "core/synth/camera_rig.h"

namespace chiro::camera {
namespace {

double DistanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d a = line[i], b = line[i + 1];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(EpipolarCurve, PassesThroughTheSamePointSeenByTheOtherDistortedCamera) {
  const std::vector<Camera> rig = synth::MakeCameraRig({});  // barrel distortion k1 = -0.25
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.1, -0.2, 1.6), Eigen::Vector3d(-0.4, 0.3, 1.2)}) {
    const Eigen::Vector2d seen = rig[0].Project(x);
    for (size_t k = 1; k < rig.size(); k += 4) {
      const auto curves = EpipolarCurve(rig[0], seen, rig[k]);
      ASSERT_FALSE(curves.empty()) << rig[k].name();
      double best = INFINITY;
      for (const auto& curve : curves) best = std::min(best, DistanceToPolyline(rig[k].Project(x), curve));
      EXPECT_LT(best, 0.5) << rig[k].name();
    }
  }
}

TEST(EpipolarCurve, BendsWithTheLens) {
  const std::vector<Camera> rig = synth::MakeCameraRig({});
  const auto curves = EpipolarCurve(rig[0], Eigen::Vector2d(100, 80), rig[3]);
  ASSERT_FALSE(curves.empty());
  const auto& c = curves.front();
  ASSERT_GT(c.size(), 10u);
  // The largest distance of the curve from the chord between its ends: a straight line would give 0.
  double bend = 0;
  for (const Eigen::Vector2d& p : c) bend = std::max(bend, DistanceToPolyline(p, {c.front(), c.back()}));
  EXPECT_GT(bend, 2.0);
}

}  // namespace
}  // namespace chiro::camera
