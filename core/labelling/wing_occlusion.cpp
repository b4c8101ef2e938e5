#include "core/labelling/wing_occlusion.h"

#include <array>
#include <iterator>
#include <optional>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/wing_membranes.h"

namespace chiro::labelling {
namespace {

// The membrane must lie this far before the marker, not the drawing's 1 cm: near the wing's root (hip, foot, chest)
// the surface passes within millimetres of the other side's markers, and there the filter's pose (and a real
// membrane's billow) decide nothing.
constexpr double kDecisiveMarginM = 0.03;

// Even-odd rule: a non-convex outline (the membrane's trailing edge) is handled as drawn.
bool InsidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

// The wings' outline markers and which markers lie on each wing, looked up by name once: per sigma point and
// camera that took most of the hidden proposals' time.
struct WingModel {
  explicit WingModel(const kinematics::Skeleton& skeleton) {
    for (size_t s = 0; s < std::size(kinematics::kWingSides); ++s) {
      outline[s] = kinematics::WingMembraneMarkers(skeleton, kinematics::kWingSides[s]);
      for (Eigen::Index m = 0; m < static_cast<Eigen::Index>(skeleton.markers().size()); ++m)
        on_side[s].push_back(kinematics::MarkerOnSide(skeleton, m, kinematics::kWingSides[s]));
    }
  }
  std::array<std::vector<Eigen::Index>, std::size(kinematics::kWingSides)> outline;
  std::array<std::vector<bool>, std::size(kinematics::kWingSides)> on_side;
};

struct WingInView {
  std::vector<Eigen::Vector3d> outline_m;
  std::vector<Eigen::Vector2d> outline_px;  // empty when part of it is behind the camera
};

std::vector<WingInView> WingsInView(const WingModel& model, const camera::Camera& camera,
                                    const Eigen::Matrix3Xd& positions) {
  std::vector<WingInView> wings;
  for (const std::vector<Eigen::Index>& outline : model.outline) {
    WingInView wing;
    for (Eigen::Index m : outline) wing.outline_m.push_back(positions.col(m));
    bool in_front = !wing.outline_m.empty();
    for (const Eigen::Vector3d& x : wing.outline_m) in_front = in_front && camera.Depth(x) > 0;
    if (in_front)
      for (const Eigen::Vector3d& x : wing.outline_m) wing.outline_px.push_back(camera.Project(x));
    wings.push_back(std::move(wing));
  }
  return wings;
}

bool Behind(const WingModel& model, const camera::Camera& camera, const std::vector<WingInView>& wings,
            const Eigen::Matrix3Xd& positions, Eigen::Index marker) {
  const Eigen::Vector3d x = positions.col(marker);
  if (camera.Depth(x) <= 0) return false;
  for (size_t s = 0; s < wings.size(); ++s) {
    const WingInView& wing = wings[s];
    if (wing.outline_px.empty() || model.on_side[s][static_cast<size_t>(marker)]) continue;
    if (InsidePolygon(wing.outline_px, camera.Project(x)) &&
        kinematics::MembraneHides(wing.outline_m, camera.Centre(), x, kDecisiveMarginM))
      return true;
  }
  return false;
}

}  // namespace

std::vector<bool> BehindWing(const kinematics::Skeleton& skeleton, const camera::Camera& camera,
                             const Eigen::Matrix3Xd& positions) {
  const WingModel model(skeleton);
  const std::vector<WingInView> wings = WingsInView(model, camera, positions);
  std::vector<bool> behind(static_cast<size_t>(positions.cols()));
  for (Eigen::Index m = 0; m < positions.cols(); ++m)
    behind[static_cast<size_t>(m)] = Behind(model, camera, wings, positions, m);
  return behind;
}

std::vector<double> ShareBehindWing(const kinematics::Skeleton& skeleton, const std::vector<camera::Camera>& cameras,
                                    const filter::SigmaPoints& sigma_points,
                                    const std::vector<std::pair<camera::MarkerIndex, camera::CameraIndex>>& slots) {
  std::vector<double> share(slots.size(), 0);
  if (slots.empty()) return share;
  const WingModel model(skeleton);
  const Eigen::Index n = sigma_points.points.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Matrix3Xd positions =
        kinematics::MarkerPositions(skeleton, Eigen::VectorXd(sigma_points.points.col(i)));
    std::vector<std::optional<std::vector<WingInView>>> in_camera(cameras.size());  // the wings, once per camera
    for (size_t j = 0; j < slots.size(); ++j) {
      const auto k = static_cast<size_t>(slots[j].second.value);
      if (!in_camera[k]) in_camera[k] = WingsInView(model, cameras[k], positions);
      share[j] += Behind(model, cameras[k], *in_camera[k], positions, slots[j].first.value);
    }
  }
  for (double& s : share) s /= static_cast<double>(n);
  return share;
}

}  // namespace chiro::labelling
