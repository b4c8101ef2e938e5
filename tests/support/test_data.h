// The real data files in tests/data (tests/data/README.md says where each comes from).
#pragma once

#include <string>

#include "core/io/motion_capture.h"
#include "core/util/expected.h"

namespace chiro::test {

// A file under tests/data, e.g. TestDataPath("cmu/07_01.amc").
std::string TestDataPath(const std::string& relative);

// CMU subject 7's walking trial 1 (tests/data/cmu): 316 frames of 62 channels.
util::Expected<io::MotionChannels> ReadCmuWalk();

// The GPDM reference code's selection of that trial (its example.m, docs/gpdm.md):
// frames 1:2:260 without the hand, finger and toe channels, the root translation
// as frame differences; 130 x 50.
util::Expected<io::MotionChannels> ReferenceWalkingData();

}  // namespace chiro::test
