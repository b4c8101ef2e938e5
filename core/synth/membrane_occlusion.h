// Whether a wing's membrane hides a point from a camera.
//
// The membrane is drawn as its outline of markers, each edge a straight 3D line sampled and projected; its
// surface is taken as the fan of triangles from the outline's mean to each edge. A point is hidden when its pixel
// lies inside the drawn outline and the ray from the camera centre to the point crosses the fan more than
// kMembraneMarginM before the point (a marker on the membrane's own surface is not hidden by it).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/camera.h"

namespace chiro::synth {

constexpr double kMembraneMarginM = 0.01;

struct MembraneView {
  std::vector<Eigen::Vector3d> outline_m{};  // the outline's markers in order
  std::vector<cv::Point> drawn{};            // the polygon as drawn, in 1/(2^shift) px; empty: not drawn
  int shift = 0;
};

bool HiddenByMembrane(const MembraneView& membrane, const camera::Camera& camera, const Eigen::Vector3d& point,
                      const Eigen::Vector2d& pixel);

}  // namespace chiro::synth
