#include "tests/support/test_data.h"

namespace chiro::test {

std::string TestDataPath(const std::string& relative) { return std::string(CHIRO_TEST_DATA_DIR) + "/" + relative; }

util::Expected<io::MotionChannels> ReadCmuWalk() {
  const auto skeleton = io::ReadAsf(TestDataPath("cmu/07-walk.asf"));
  if (!skeleton) return skeleton.error();
  return io::ReadAmc(TestDataPath("cmu/07_01.amc"), *skeleton);
}

util::Expected<io::MotionChannels> ReferenceWalkingData() {
  const auto motion = ReadCmuWalk();
  if (!motion) return motion.error();
  io::MotionSelection selection;
  if (const auto range = io::ParseFrameRange("1:2:260", selection); !range) return range.error();
  selection.exclude = {"rhand", "rfingers", "rthumb", "lhand", "lfingers", "lthumb", "rtoes", "ltoes"};
  selection.root_differences = true;
  return io::SelectMotion(*motion, selection);
}

}  // namespace chiro::test
