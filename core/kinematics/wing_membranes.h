// The bat's two wing membranes, as the skeleton's markers outline them, and whether one hides a point.
//
// A membrane spans shoulder, elbow, wrist, the third digit, the digit tips, foot and hip of its side. Its surface
// is taken as the fan of triangles from the outline's mean to each edge. A point is hidden from an eye when the
// ray from the eye to the point crosses the other wing's fan more than margin_m before the point; a wing's own
// markers lie on it and are never hidden by it. The renderer (core/synth) draws with this model and the
// auto-labeller (core/labelling) predicts, from the filter's pose, which markers a wing will hide.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/kinematics/skeleton.h"

namespace chiro::kinematics {

inline const char* const kWingSides[] = {"R", "L"};
constexpr double kMembraneMarginM = 0.01;

std::string Sided(const std::string& name, const std::string& side);    // "wrist", "R" -> "wrist_R"
std::vector<std::string> WingMembraneOutline(const std::string& side);  // marker names, in order round the edge
bool MarkerOnSide(const Skeleton& skeleton, Eigen::Index marker, const std::string& side);  // its name ends in _side

// The outline's marker indices, in order; empty when the skeleton lacks one of its markers.
std::vector<Eigen::Index> WingMembraneMarkers(const Skeleton& skeleton, const std::string& side);

// The ray from eye to point crosses the fan of `outline` more than margin_m before the point.
bool MembraneHides(const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& eye,
                   const Eigen::Vector3d& point, double margin_m = kMembraneMarginM);

}  // namespace chiro::kinematics
