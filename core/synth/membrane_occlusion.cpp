#include "core/synth/membrane_occlusion.h"

#include <opencv2/imgproc.hpp>
#include <optional>

namespace chiro::synth {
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

bool HiddenByMembrane(const MembraneView& membrane, const camera::Camera& camera, const Eigen::Vector3d& point,
                      const Eigen::Vector2d& pixel) {
  if (membrane.drawn.empty() || membrane.outline_m.size() < 3) return false;
  const double scale = 1 << membrane.shift;
  const cv::Point2f at(static_cast<float>(pixel.x() * scale), static_cast<float>(pixel.y() * scale));
  if (cv::pointPolygonTest(membrane.drawn, at, false) < 0) return false;
  const Eigen::Vector3d centre = camera.Centre();
  const Eigen::Vector3d direction = point - centre;  // t = 1 at the point
  const double before = 1 - kMembraneMarginM / direction.norm();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : membrane.outline_m) mean += x;
  mean /= static_cast<double>(membrane.outline_m.size());
  const size_t n = membrane.outline_m.size();
  for (size_t i = 0; i < n; ++i) {
    const auto t = CrossTriangle(centre, direction, mean, membrane.outline_m[i], membrane.outline_m[(i + 1) % n]);
    if (t && *t > 0 && *t < before) return true;
  }
  return false;
}

}  // namespace chiro::synth
