#include "core/io/mocap_amc.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/scene.h"

namespace chiro::io {
namespace {

const std::string kCmu = std::string(CHIRO_SHARED_DIR) + "/data/cmu";

TEST(MocapAmc, ReproducesTheReferenceWalkingData) {
  ASSERT_TRUE(std::filesystem::exists(kCmu + "/07_01.amc")) << "the CMU trial ships in ../shared/data/cmu";
  const auto skeleton = ReadAsf(kCmu + "/07-walk.asf");
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().message;
  const auto motion = ReadAmc(kCmu + "/07_01.amc", *skeleton);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  EXPECT_EQ(motion->values.cols(), 62);
  EXPECT_EQ(motion->values.rows(), 316);
  EXPECT_TRUE(motion->values.allFinite());
  // Frame 1, root: 8.87208 15.7511 -31.7081 5.5217 4.9122 3.70117.
  EXPECT_DOUBLE_EQ(motion->values(0, 0), 8.87208);
  EXPECT_DOUBLE_EQ(motion->values(0, 5), 3.70117);
  MotionSelection selection;
  ASSERT_TRUE(ParseFrameRange("1:2:260", selection).ok());
  selection.exclude = {"rhand", "rfingers", "rthumb", "lhand", "lfingers", "lthumb", "rtoes", "ltoes"};
  selection.root_differences = true;
  const auto walk = SelectMotion(*motion, selection);
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  EXPECT_EQ(walk->values.rows(), 130);
  EXPECT_EQ(walk->values.cols(), 50);
  EXPECT_EQ(walk->names[0], "root_tx");
  // Differences of frames 3 and 1 (every second frame).
  EXPECT_NEAR(walk->values(1, 0), motion->values(2, 0) - motion->values(0, 0), 1e-12);
  EXPECT_NEAR(walk->values(1, 3), motion->values(2, 3), 1e-12);  // rotations stay
}

TEST(MocapAmc, BadFilesAreReportedWithTheLine) {
  const std::string dir = test::MakeTempDir();
  test::WriteFile(dir + "/s.asf", ":root\n order TX TY TZ RX RY RZ\n:bonedata\n begin\n name arm\n dof rx ry\n end\n");
  test::WriteFile(dir + "/m.amc", ":FULLY-SPECIFIED\n1\nroot 0 0 0 0 0 0\narm 1\n");
  const auto skeleton = ReadAsf(dir + "/s.asf");
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().message;
  auto motion = ReadAmc(dir + "/m.amc", *skeleton);
  ASSERT_FALSE(motion.ok());
  EXPECT_NE(motion.error().message.find("m.amc:4: bone 'arm' has 1 values, the ASF gives it 2"), std::string::npos)
      << motion.error().message;
  test::WriteFile(dir + "/n.amc", "1\nroot 0 0 0 0 0 0\nleg 1 2\n");
  motion = ReadAmc(dir + "/n.amc", *skeleton);
  ASSERT_FALSE(motion.ok());
  EXPECT_NE(motion.error().message.find("n.amc:3: bone 'leg' is not in the ASF"), std::string::npos);
  MotionSelection selection;
  EXPECT_FALSE(ParseFrameRange("5:1", selection).ok());
  EXPECT_FALSE(ParseFrameRange("a:b", selection).ok());
}

}  // namespace
}  // namespace chiro::io
