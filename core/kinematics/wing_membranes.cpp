#include "core/kinematics/wing_membranes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

namespace chiro::kinematics {
namespace {

// Möller-Trumbore: the ray parameter t (origin + t * direction) where the ray crosses the triangle, if it does.
std::optional<double> CrossTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d p = direction.cross(ac);
  const double det = ab.dot(p);
  if (std::abs(det) < 1e-14) return std::nullopt;  // the ray runs along the triangle's plane
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Eigen::Vector3d q = s.cross(ab);
  const double v = direction.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  return ac.dot(q) / det;
}

}  // namespace

std::string Sided(const std::string& name, const std::string& side) { return name + "_" + side; }

std::vector<std::string> WingMembraneOutline(const std::string& side) {
  std::vector<std::string> names;
  for (const char* name :
       {"shoulder", "elbow", "wrist", "D3_mcp", "D3_ip", "D3_tip", "D4_tip", "D5_tip", "foot", "hip"})
    names.push_back(Sided(name, side));
  return names;
}

bool MarkerOnSide(const Skeleton& skeleton, Eigen::Index marker, const std::string& side) {
  const std::string& name = skeleton.markers()[static_cast<size_t>(marker)].name;
  return name.size() > side.size() && name.compare(name.size() - side.size() - 1, std::string::npos, "_" + side) == 0;
}

std::vector<Eigen::Index> WingMembraneMarkers(const Skeleton& skeleton, const std::string& side) {
  std::vector<Eigen::Index> markers;
  for (const std::string& name : WingMembraneOutline(side)) {
    const std::optional<int> m = skeleton.FindMarker(name);
    if (!m) return {};
    markers.push_back(*m);
  }
  return markers;
}

bool MembraneHides(const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& eye,
                   const Eigen::Vector3d& point, double margin_m) {
  if (outline.size() < 3) return false;
  const Eigen::Vector3d direction = point - eye;  // t = 1 at the point
  const double before = 1 - margin_m / direction.norm();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : outline) mean += x;
  mean /= static_cast<double>(outline.size());
  const size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    const auto t = CrossTriangle(eye, direction, mean, outline[i], outline[(i + 1) % n]);
    if (t && *t > 0 && *t < before) return true;
  }
  return false;
}

}  // namespace chiro::kinematics
