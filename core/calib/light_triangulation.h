// Re-triangulation of the light with the current cameras (lens included), dropping the worst view until every
// remaining view is within a threshold: brings back the frames the projective start could not use, such as
// those near the image corners where the uncorrected distortion exceeded its tolerance.
#pragma once

#include "core/calib/bundle_adjustment.h"
#include "core/calib/light_points.h"

namespace chiro::calib {

// Triangulates every frame without a point in state from the cameras state holds; keeps it when at least two
// views agree within threshold_px. Returns how many frames gained a point.
int TriangulateMissingFrames(const LightPoints& points, double threshold_px, BundleState& state);

}  // namespace chiro::calib
