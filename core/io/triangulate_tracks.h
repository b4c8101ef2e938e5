// Triangulates every point of every frame of a DLTdv-style track table.
#pragma once

#include <vector>

#include "core/camera/camera.h"
#include "core/camera/triangulation.h"
#include "core/io/dltdv_points.h"

namespace chiro::io {

// Points seen in fewer than two cameras come back as NaN (missing), as in DLTdv.
PointTracks3d TriangulateTracks(const std::vector<camera::Camera>& cameras, const PointTracks2d& tracks,
                                const camera::TriangulationOptions& options = {});

}  // namespace chiro::io
