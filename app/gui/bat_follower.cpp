#include "app/gui/bat_follower.h"

#include <algorithm>

#include "widgets/camera_grid.h"

namespace chiro::gui {
namespace {

constexpr double kMarginPx = 24;        // around the outermost markers: room for their dots and ellipses
constexpr double kMarginShare = 0.25;   // of the box's larger side, each way: room for the next frames' motion
constexpr double kTighterToRezoom = 1.4;  // rezoom in only once the bat fits this much tighter

}  // namespace

std::optional<Eigen::AlignedBox2d> BatBox(const widgets::TileOverlay& overlay) {
  Eigen::AlignedBox2d box;
  for (const widgets::LabelMark& label : overlay.labels)
    if (camera::HasPixel(label.provenance)) box.extend(label.px);
  for (const widgets::PredictionMark& prediction : overlay.predictions) box.extend(prediction.px);
  if (box.isEmpty()) return std::nullopt;
  const double margin = kMarginPx + kMarginShare * box.sizes().maxCoeff();
  return Eigen::AlignedBox2d(box.min() - Eigen::Vector2d::Constant(margin),
                             box.max() + Eigen::Vector2d::Constant(margin));
}

double FollowZoom(double shown, double fitting) {
  if (fitting < shown || fitting > kTighterToRezoom * shown) return fitting;
  return shown;
}

void BatFollower::SetOn(bool on) {
  on_ = on;
  left_alone_.clear();
}

void BatFollower::LeaveAlone(int camera) {
  if (on_) left_alone_.insert(camera);
}

void BatFollower::Follow(widgets::CameraGrid& grid) const {
  if (!on_) return;
  for (int k = 0; k < grid.count(); ++k) {
    widgets::CameraTile* tile = grid.tile(k);
    if (left_alone(k)) continue;
    const std::optional<Eigen::AlignedBox2d> box = BatBox(tile->overlay());
    if (!box) continue;
    tile->ZoomAt(FollowZoom(tile->zoom(), tile->ZoomToFit(box->sizes())), box->center());
  }
}

}  // namespace chiro::gui
