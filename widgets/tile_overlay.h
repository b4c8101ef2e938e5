// What a camera tile draws over its image, in the camera's raw pixels
// (top-left origin, pixel centres at integer coordinates). Filled in by the
// application from the document; the tile only draws it.
#pragma once

#include <Eigen/Core>
#include <QColor>
#include <QString>
#include <optional>
#include <vector>

#include "core/camera/label_provenance.h"

namespace chiro::widgets {

struct LabelMark {
  int marker = 0;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  camera::LabelProvenance provenance = camera::LabelProvenance::kManual;
  QColor color;
  bool flagged = false;  // far outside the prediction it was given (Mahalanobis gate)
};

struct PredictionMark {
  int marker = 0;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_px2 = Eigen::Matrix2d::Zero();  // zero: a reprojection, no ellipse
  QColor color;
};

// A blob auto-labelling found but does not trust (a shared blob, a crowded gate, a cross-view outlier): drawn
// apart, as an orange dashed ring with "?", for a person to accept or correct.
struct DoubtMark {
  int marker = 0;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  QString reason;       // the status bar's words
  bool hidden = false;  // proposed hidden: drawn on its prediction, marked "hidden?"
};

// The next-best click (core/labelling/next_best_click.h): the unlabelled slot whose click would tell most about
// the others, drawn as a green double ring on its prediction, with the tile's frame in the same green.
struct ClickHint {
  int marker = 0;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double gain_nats = 0;
};

struct Reprojection {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // the triangulated current marker, projected
  std::optional<Eigen::Vector2d> label_px;       // its label here, for the residual
};

struct OverlayVisibility {
  bool labels = true, predictions = true, epipolar = true, reprojection = true, names = false, next_click = true;
};

struct TileOverlay {
  int current_marker = -1;
  std::vector<LabelMark> labels;
  std::vector<PredictionMark> predictions;             // unlabelled markers only
  std::vector<DoubtMark> doubtful;                     // unlabelled markers only, with the predictions
  std::vector<std::vector<Eigen::Vector2d>> epipolar;  // curves of the current marker
  std::optional<Reprojection> reprojection;
  std::optional<ClickHint> next_click;  // in one tile of the grid at most
  std::vector<QString> marker_names;  // for OverlayVisibility::names
  OverlayVisibility show;
};

}  // namespace chiro::widgets
