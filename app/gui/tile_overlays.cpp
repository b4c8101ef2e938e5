#include "app/gui/tile_overlays.h"

#include "core/camera/epipolar.h"
#include "core/camera/triangulation.h"

namespace chiro::gui {

QColor MarkerColour(const kinematics::Skeleton& skeleton, int marker) {
  const auto& c = skeleton.markers()[static_cast<size_t>(marker)].colour;
  return QColor(c[0], c[1], c[2]);
}

widgets::TileOverlay BuildTileOverlay(const WorkbenchDocument& document, int camera,
                                      const widgets::OverlayVisibility& show) {
  widgets::TileOverlay overlay;
  overlay.show = show;
  overlay.current_marker = document.current_marker();
  const int frame = document.frame();
  const kinematics::Skeleton& skeleton = document.skeleton();
  for (int m = 0; m < document.num_markers(); ++m) {
    const QColor colour = MarkerColour(skeleton, m);
    overlay.marker_names.push_back(QString::fromStdString(skeleton.markers()[static_cast<size_t>(m)].name));
    if (const auto label = document.LabelAt(frame, camera, m)) {
      overlay.labels.push_back({m, label->px, label->provenance, colour, document.Flagged(frame, camera, m)});
    } else if (const labelling::Prediction& p = document.PredictionAt(camera, m); p.shown) {
      overlay.predictions.push_back({m, p.mean_px, p.cov_px2, colour});
    }
  }

  const int marker = document.current_marker();
  const auto& cameras = document.cameras();
  std::vector<camera::PixelObservation> seen;
  camera::EpipolarOptions epipolar;
  epipolar.samples = 200;  // smooth at tile size, cheap enough for 20 cameras per click
  for (int k = 0; k < document.num_cameras(); ++k) {
    const auto label = document.LabelAt(frame, k, marker);
    if (!label || label->provenance == session::LabelProvenance::kUntrackable) continue;
    seen.push_back({k, label->px});
    if (k != camera && show.epipolar) {
      for (auto& curve : camera::EpipolarCurve(cameras[static_cast<size_t>(k)], label->px, cameras[static_cast<size_t>(camera)], epipolar))
        overlay.epipolar.push_back(std::move(curve));
    }
  }
  if (show.reprojection && seen.size() >= 2) {
    const camera::TriangulatedPoint point = camera::Triangulate(cameras, seen);
    const camera::Camera& here = cameras[static_cast<size_t>(camera)];
    if (point.valid && here.Depth(point.x_in_world) > 0) {
      widgets::Reprojection reprojection;
      reprojection.px = here.Project(point.x_in_world);
      if (const auto label = document.LabelAt(frame, camera, marker);
          label && label->provenance != session::LabelProvenance::kUntrackable) {
        reprojection.label_px = label->px;
      }
      overlay.reprojection = reprojection;
    }
  }
  return overlay;
}

}  // namespace chiro::gui
