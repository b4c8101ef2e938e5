// MultiCamSelfCal's lens files (<basename><i>.rad), shared by its calibration reader (mcsc.cpp) and its point
// files (core/calib/mcsc_points.h).
//
// Nine lines "K11 = v" .. "K33 = v" (K row-major), a blank line, then "kc1 = v" .. "kc4 = v": k1 k2 p1 p2 in
// OpenCV's order, applied with the file's own K (lens_distortion.h); the format has no k3. A trailing ';' (MATLAB
// scripts write one) and Octave's '#' header lines are accepted.
#pragma once

#include <string>

#include "core/camera/lens_distortion.h"
#include "core/util/expected.h"

namespace chiro::camera {

// GNU Octave heads its matrices with "# Created by Octave ...", "# name: Pmat", "# rows: 3" and so on.
bool IsOctaveComment(const std::string& line);

util::Expected<LensDistortion> ReadMcscRad(const std::string& path);
// The file's text; refuses a lens with k3 != 0 (path names it in the message), which the format cannot hold.
util::Expected<std::string> FormatMcscRad(const LensDistortion& lens, const std::string& path);

}  // namespace chiro::camera
