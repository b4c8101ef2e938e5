#include "app/gui/tile_overlays.h"

#include <optional>

#include "core/camera/epipolar.h"
#include "core/camera/triangulation.h"

namespace chiro::gui {

QColor MarkerColour(const kinematics::Skeleton& skeleton, int marker) {
  const auto& c = skeleton.markers()[static_cast<size_t>(marker)].colour;
  return QColor(c[0], c[1], c[2]);
}

std::optional<widgets::ClickHint> ClickHintIn(const WorkbenchDocument& document,
                                              const std::optional<labelling::ClickSuggestion>& next_click, int camera) {
  if (!next_click || next_click->camera.value != camera) return std::nullopt;
  const labelling::Prediction& p = document.PredictionAt(next_click->marker, next_click->camera);
  return widgets::ClickHint{next_click->marker.value, p.mean_px, next_click->gain_nats};
}

std::vector<widgets::TileOverlay> BuildTileOverlays(const WorkbenchDocument& document,
                                                    const widgets::OverlayVisibility& show,
                                                    const std::optional<labelling::ClickSuggestion>& next_click) {
  const int frame = document.frame();
  const int marker = document.current_marker();
  const kinematics::Skeleton& skeleton = document.skeleton();
  const auto& cameras = document.cameras();

  std::vector<QString> names;
  std::vector<QColor> colours;
  for (int m = 0; m < document.num_markers(); ++m) {
    names.push_back(QString::fromStdString(skeleton.markers()[static_cast<size_t>(m)].name));
    colours.push_back(MarkerColour(skeleton, m));
  }
  // The current marker where it has a position, and its triangulation from them.
  const std::vector<camera::PixelObservation> seen = document.Observations(FrameIndex(frame), MarkerIndex(marker));
  const std::optional<Eigen::Vector3d> marker_in_world =
      show.reprojection ? document.TriangulateLabels(FrameIndex(frame), MarkerIndex(marker)) : std::nullopt;
  camera::EpipolarOptions epipolar;
  epipolar.samples = 200;  // smooth at tile size, cheap enough for 20 cameras per click

  std::vector<widgets::TileOverlay> overlays(static_cast<size_t>(document.num_cameras()));
  for (int camera = 0; camera < document.num_cameras(); ++camera) {
    widgets::TileOverlay& overlay = overlays[static_cast<size_t>(camera)];
    overlay.show = show;
    overlay.current_marker = marker;
    overlay.marker_names = names;
    for (int m = 0; m < document.num_markers(); ++m) {
      const QColor& colour = colours[static_cast<size_t>(m)];
      const LabelKey key{FrameIndex(frame), MarkerIndex(m), CameraIndex(camera)};
      if (const auto label = document.LabelAt(key)) {
        overlay.labels.push_back({m, label->px, label->provenance, colour, document.Flagged(key)});
      } else if (const labelling::Prediction& p = document.PredictionAt(key.marker, key.camera); p.shown) {
        overlay.predictions.push_back({m, p.mean_px, p.cov_px2, colour});
      }
    }
    for (const labelling::Proposal& p : document.proposals().proposals) {
      if (p.camera.value != camera || !document.DoubtfulAt(p.marker, p.camera)) continue;
      overlay.doubtful.push_back({p.marker.value, labelling::ShownAt(p),
                                  QString::fromUtf8(labelling::ProposalReasonText(p.reason)),
                                  labelling::ProposesHidden(p)});
    }
    overlay.next_click = ClickHintIn(document, next_click, camera);
    const camera::Camera& here = cameras[static_cast<size_t>(camera)];
    std::optional<Eigen::Vector2d> label_here;
    for (const camera::PixelObservation& observation : seen) {
      if (observation.camera == camera) {
        label_here = observation.raw_px;
      } else if (show.epipolar) {
        for (auto& curve : camera::EpipolarCurve(cameras[static_cast<size_t>(observation.camera)], observation.raw_px,
                                                 here, epipolar))
          overlay.epipolar.push_back(std::move(curve));
      }
    }
    if (marker_in_world && here.Depth(*marker_in_world) > 0) {
      overlay.reprojection = widgets::Reprojection{here.Project(*marker_in_world), label_here};
    }
  }
  return overlays;
}

}  // namespace chiro::gui
