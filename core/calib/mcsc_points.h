// MultiCamSelfCal's point files in and out: points.dat, IdMat.dat, Res.dat and the cameras' .rad lens files
// (docs/calibration.md, "MultiCamSelfCal's files").
//
// Camera i (1-based in the toolbox) is row i of IdMat.dat and Res.dat and rows 3i-2 .. 3i (x, y, 1) of points.dat;
// frame j is column j. Pixels are used as the toolbox writes them, as top-left pixels without a shift (as
// camera::ReadMcsc reads its calibrations). Numbers are free format ("4.986962e+02", "92.678574", "nan"); Octave's
// '#' header lines and blank lines are skipped.
//
// Checks: points.dat has 3 rows per IdMat row, every row as many columns as IdMat, Res.dat one "width height" line
// per camera, IdMat holds only 0 and 1, and one .rad file per camera when any is given. Where IdMat is 1 the point
// must be finite with a non-zero third row (x and y are divided by it); where IdMat is 0 the point is taken as not
// seen, whatever points.dat holds (the toolbox selects by IdMat alone), so a point with IdMat 0 is dropped.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/calib/light_points.h"
#include "core/camera/lens_distortion.h"
#include "core/util/expected.h"

namespace chiro::calib {

struct McscPoints {
  LightPoints points;  // cameras named camera1, camera2, ... as ReadMcsc names them
  std::vector<std::optional<camera::LensDistortion>> lenses;  // one per camera; none without .rad files
};

// rad_paths: empty, or one per camera in camera order.
util::Expected<McscPoints> ReadMcscPoints(const std::string& points_path, const std::string& idmat_path,
                                          const std::string& res_path, const std::vector<std::string>& rad_paths);

// Writes folder/points.dat, IdMat.dat, Res.dat and camera<i>.rad for every camera with a lens, with every digit a
// double needs (the toolbox reads free format), so reading them back gives the same numbers. The folder must exist.
util::Status WriteMcscPoints(const McscPoints& points, const std::string& folder);

}  // namespace chiro::calib
