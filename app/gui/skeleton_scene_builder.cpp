#include "app/gui/skeleton_scene_builder.h"

#include "app/gui/tile_overlays.h"
#include "core/kinematics/forward_kinematics.h"

namespace chiro::gui {
namespace {

constexpr double kFrustumDepthM = 0.2;  // how far the drawn camera pyramids reach

// A group's colour: that of its first marker, as in the marker list.
QColor GroupColour(const kinematics::Skeleton& skeleton, int group) {
  for (size_t m = 0; m < skeleton.markers().size(); ++m)
    if (skeleton.links()[static_cast<size_t>(skeleton.markers()[m].link)].group == group)
      return MarkerColour(skeleton, static_cast<int>(m));
  return Qt::white;
}

void AddSkeleton(const kinematics::Skeleton& skeleton, const Eigen::VectorXd& q,
                 std::vector<widgets::SceneSegment>& bones, std::vector<Eigen::Vector3d>* joints) {
  const kinematics::KinematicState state = kinematics::ForwardKinematics(skeleton, q);
  const std::vector<kinematics::Link>& links = skeleton.links();
  for (size_t l = 0; l < links.size(); ++l) {
    const Eigen::Vector3d origin = state.world_from_link[l].translation();
    if (joints) joints->push_back(origin);
    if (links[l].parent >= 0) {
      bones.push_back({state.world_from_link[static_cast<size_t>(links[l].parent)].translation(), origin,
                       GroupColour(skeleton, links[l].group)});
    }
  }
}

}  // namespace

std::vector<widgets::SceneCamera> SceneCameras(const std::vector<camera::Camera>& cameras, double frustum_depth) {
  std::vector<widgets::SceneCamera> out;
  for (const camera::Camera& camera : cameras) {
    widgets::SceneCamera c{camera.name(), camera.Centre(), {}};
    const camera::ImageSize size = camera.image_size();
    if (size.Known()) {
      const double w = size.width - 0.5, h = size.height - 0.5;
      for (const Eigen::Vector2d& corner :
           {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(w, -0.5), Eigen::Vector2d(w, h), Eigen::Vector2d(-0.5, h)}) {
        const camera::Ray ray = camera.BackProject(corner);
        c.corners.push_back(ray.origin_in_world + frustum_depth * ray.direction_in_world);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Eigen::Vector3d> FlightTrajectory::Points(const WorkbenchDocument& doc) {
  points_.resize(static_cast<size_t>(doc.num_frames()));
  const kinematics::Skeleton& skeleton = doc.skeleton();
  std::vector<Eigen::Vector3d> out;
  for (int f = 0; f < doc.num_frames(); ++f) {
    auto& cached = points_[static_cast<size_t>(f)];
    if (!cached) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int n = 0;
      if (doc.DoneSlots(f) > 0) {
        for (int m = 0; m < doc.num_markers(); ++m) {
          if (skeleton.links()[static_cast<size_t>(skeleton.markers()[static_cast<size_t>(m)].link)].group != 1)
            continue;
          if (const auto x = doc.TriangulateLabels(FrameIndex(f), MarkerIndex(m))) sum += *x, ++n;
        }
      }
      cached = n > 0 ? std::optional<Eigen::Vector3d>(sum / n) : std::nullopt;
    }
    if (*cached) out.push_back(**cached);
  }
  return out;
}

widgets::SkeletonScene BuildSkeletonScene(const WorkbenchDocument& doc, FlightTrajectory& trajectory,
                                          const std::vector<OverlaidPose>& overlays) {
  widgets::SkeletonScene scene;
  const kinematics::Skeleton& skeleton = doc.skeleton();
  const labelling::LabellingSession& guidance = doc.guidance();
  if (const auto& q = guidance.pose()) {
    AddSkeleton(skeleton, *q, scene.bones, &scene.joints);
    const Eigen::Matrix3Xd markers = kinematics::MarkerPositions(skeleton, *q);
    for (int m = 0; m < doc.num_markers(); ++m) scene.markers.push_back({markers.col(m), MarkerColour(skeleton, m)});
    scene.current_marker = doc.current_marker();
  }
  for (const auto* ghost : {&guidance.previous_pose(), &guidance.next_pose()})
    if (*ghost) AddSkeleton(skeleton, **ghost, scene.ghost_bones, nullptr);
  for (const OverlaidPose& overlay : overlays) {
    if (overlay.q.size() != skeleton.num_dof()) continue;
    const size_t first = scene.overlay_bones.size();
    AddSkeleton(skeleton, overlay.q, scene.overlay_bones, nullptr);
    for (size_t i = first; i < scene.overlay_bones.size(); ++i) scene.overlay_bones[i].colour = overlay.colour;
  }
  for (int m = 0; m < doc.num_markers(); ++m)
    if (const auto x = doc.TriangulateLabels(FrameIndex(doc.frame()), MarkerIndex(m))) scene.labelled.push_back(*x);
  scene.trajectory = trajectory.Points(doc);
  scene.cameras = SceneCameras(doc.cameras(), kFrustumDepthM);
  return scene;
}

}  // namespace chiro::gui
