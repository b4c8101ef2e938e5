// Motion capture: Acclaim ASF skeletons with AMC motions (the CMU library), and BVH.
//
// The ASF gives the channels: the root's `order` (e.g. TX TY TZ RX RY RZ) and each
// bone's `dof` list; the AMC has a frame number line, then "bone v1 v2 ..." per
// bone with one value per channel (degrees for rotations, ASF length units for
// the root translation). Channels are named "<bone>_<dof>" in lower case.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace chiro::io {

struct AsfSkeleton {
  struct Bone {
    std::string name;
    std::vector<std::string> dofs;  // lower case: tx, ty, tz, rx, ry, rz
  };
  std::vector<Bone> bones;  // root first, then in file order
};

struct MotionChannels {
  std::vector<std::string> names;  // "<bone>_<dof>"
  Eigen::MatrixXd values;          // frames x channels
};

util::Expected<AsfSkeleton> ReadAsf(const std::string& path);
util::Expected<MotionChannels> ReadAmc(const std::string& path, const AsfSkeleton& skeleton);
// BVH: the HIERARCHY's CHANNELS (Xposition -> tx, Zrotation -> rz, ...) per joint, then
// the MOTION rows. Channels are named "<joint>_<dof>" in lower case.
util::Expected<MotionChannels> ReadBvh(const std::string& path);

struct MotionSelection {
  int first = 1, step = 1, last = -1;  // 1-based frames, inclusive; last -1: to the end
  std::vector<std::string> exclude;    // bones (all their channels) or channel names
  bool root_differences = false;       // replace the first bone's tx/ty/tz by frame-to-frame differences
};

// "START:END" or "START:STEP:END" (MATLAB style, 1-based, inclusive).
util::Status ParseFrameRange(const std::string& text, MotionSelection& selection);

util::Expected<MotionChannels> SelectMotion(const MotionChannels& motion, const MotionSelection& selection);

}  // namespace chiro::io
