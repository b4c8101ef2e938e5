// Pairing a calibration with one video or image folder per camera, as
// `chiro project new` and the workbench's New project dialog both do: every
// source is probed for its frame count and rate, in the calibration's camera order.
#pragma once

#include <string>
#include <vector>

#include "core/session/project.h"
#include "core/util/expected.h"

namespace chiro::session {

struct SourceRequest {
  std::vector<std::string> paths;  // one per camera, in calibration order
  SourceKind kind = SourceKind::kVideo;
  double fps = 0;            // 0: each video's own (image folders need it)
  std::vector<int> offsets;  // empty: all 0; else one per camera
};

util::Expected<ProjectSetup> MakeProjectSetup(camera::Calibration calibration, const SourceRequest& request,
                                              std::string skeleton_json = {});

// "0,3,-1": one whole number of frames per camera; empty text: none (all 0).
util::Expected<std::vector<int>> ParseFrameOffsets(const std::string& text);

// "3 to 5 frames" when the frame counts disagree, else empty.
std::string FrameCountMismatch(const std::vector<int>& frame_counts);

}  // namespace chiro::session
