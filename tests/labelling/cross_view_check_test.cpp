// Auto-labelling across views: a camera whose proposal disagrees with the others is dropped, the rest are kept.
#include "core/labelling/cross_view_check.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/support/scene.h"

namespace chiro::labelling {
namespace {

struct MarkerViews {
  std::vector<Proposal> proposals;
  std::vector<Proposal*> pointers;
};

// Proposals of one marker in the first `views` cameras, at its true pixel plus 0.3 px of noise.
MarkerViews ProposalsOfPoint(const std::vector<camera::Camera>& cameras, const Eigen::Vector3d& point, int views,
                             unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.3);
  MarkerViews out;
  out.proposals.resize(static_cast<size_t>(views));
  for (int k = 0; k < views; ++k) {
    Proposal& p = out.proposals[static_cast<size_t>(k)];
    p.camera = CameraIndex(k);
    p.px = cameras[static_cast<size_t>(k)].Project(point) + Eigen::Vector2d(noise(rng), noise(rng));
    p.status = ProposalStatus::kLabelled;
    p.confidence = 1;
  }
  for (Proposal& p : out.proposals) out.pointers.push_back(&p);
  return out;
}

TEST(CrossViewCheck, ACameraWhoseDotMoved20PxIsDroppedAndTheOthersKept) {
  const std::vector<camera::Camera> rig = test::MakeTestRig(21);
  for (int views : {4, 5, 8, 21}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Eigen::Vector3d point = test::RandomPointsInVolume(1, seed)[0];
      MarkerViews marker = ProposalsOfPoint(rig, point, views, seed);
      const int moved = static_cast<int>(seed) % views;
      marker.proposals[static_cast<size_t>(moved)].px += Eigen::Vector2d(12, 16);  // 20 px
      CheckAcrossViews(rig, {}, marker.pointers, {});
      for (const Proposal& p : marker.proposals) {
        const bool is_moved = p.camera.value == moved;
        EXPECT_EQ(p.status, is_moved ? ProposalStatus::kDoubtful : ProposalStatus::kLabelled)
            << views << " views, seed " << seed << ", camera " << p.camera.value;
        if (is_moved) {
          EXPECT_EQ(p.reason, ProposalReason::kCrossViewOutlier);
          EXPECT_NEAR(p.cross_view_px, 20, 3);
          EXPECT_LT(p.confidence, 0.1);
        }
      }
    }
  }
}

TEST(CrossViewCheck, WithThreeViewsTheMovedCameraIsNeverKept) {
  // Three views cannot always tell which one moved (an error along an epipolar line fits either end): then all
  // three are doubtful. The moved one is never kept.
  const std::vector<camera::Camera> rig = test::MakeTestRig(21);
  int found_alone = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    MarkerViews marker = ProposalsOfPoint(rig, test::RandomPointsInVolume(1, seed)[0], 3, seed);
    const int moved = static_cast<int>(seed) % 3;
    marker.proposals[static_cast<size_t>(moved)].px += Eigen::Vector2d(16, -12);
    CheckAcrossViews(rig, {}, marker.pointers, {});
    int doubtful = 0;
    for (const Proposal& p : marker.proposals) doubtful += p.status == ProposalStatus::kDoubtful;
    EXPECT_EQ(marker.proposals[static_cast<size_t>(moved)].status, ProposalStatus::kDoubtful) << "seed " << seed;
    EXPECT_TRUE(doubtful == 1 || doubtful == 3) << "seed " << seed;
    found_alone += doubtful == 1;
  }
  EXPECT_GE(found_alone, 10);
}

TEST(CrossViewCheck, ConsistentViewsAreAllKept) {
  const std::vector<camera::Camera> rig = test::MakeTestRig(21);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    MarkerViews marker = ProposalsOfPoint(rig, test::RandomPointsInVolume(1, seed)[0], 21, seed);
    CheckAcrossViews(rig, {}, marker.pointers, {});
    for (const Proposal& p : marker.proposals) {
      EXPECT_EQ(p.status, ProposalStatus::kLabelled) << "seed " << seed << ", camera " << p.camera.value;
      EXPECT_LT(p.cross_view_px, 1.5);
    }
  }
}

TEST(CrossViewCheck, ALabelOutvotesAProposalWhenOnlyTwoViewsDisagree) {
  const std::vector<camera::Camera> rig = test::MakeTestRig(4);
  const Eigen::Vector3d point = test::RandomPointsInVolume(1, 3)[0];
  MarkerViews marker = ProposalsOfPoint(rig, point, 1, 3);
  marker.proposals[0].px += Eigen::Vector2d(0, 20);
  CheckAcrossViews(rig, {{1, rig[1].Project(point)}}, marker.pointers, {});
  EXPECT_EQ(marker.proposals[0].status, ProposalStatus::kDoubtful);
  EXPECT_EQ(marker.proposals[0].reason, ProposalReason::kCrossViewOutlier);
}

}  // namespace
}  // namespace chiro::labelling
