#include "widgets/camera_grid.h"

#include <algorithm>
#include <cmath>

namespace chiro::widgets {

CameraGrid::CameraGrid(QWidget* parent) : QWidget(parent), layout_(new QGridLayout(this)) {
  layout_->setSpacing(2);
  layout_->setContentsMargins(0, 0, 0, 0);
}

void CameraGrid::SetCameraCount(int count) {
  for (CameraTile* tile : tiles_) delete tile;
  tiles_.clear();
  for (int k = 0; k < count; ++k) {
    auto* tile = new CameraTile(k, this);
    connect(tile, &CameraTile::clicked, this, &CameraGrid::tileClicked);
    connect(tile, &CameraTile::labelMoved, this, &CameraGrid::labelMoved);
    connect(tile, &CameraTile::hovered, this, &CameraGrid::tileHovered);
    connect(tile, &CameraTile::viewMovedByHand, this, &CameraGrid::tileViewMovedByHand);
    connect(tile, &CameraTile::doubleClicked, this,
            [this](int camera) { ShowSingle(single_ == camera ? -1 : camera); });
    tiles_.push_back(tile);
  }
  single_ = -1;
  columns_ = 0;
  Relayout();
}

void CameraGrid::ShowSingle(int camera) {
  single_ = camera;
  columns_ = 0;
  Relayout();
}

int CameraGrid::BestColumns() const {
  const int n = std::max(1, count());
  int best = 1;
  double best_area = 0;
  for (int columns = 1; columns <= n; ++columns) {
    const int rows = (n + columns - 1) / columns;
    const double tile_scale = std::min(width() / (16.0 * columns), height() / (9.0 * rows));
    if (tile_scale > best_area + 1e-9) {
      best_area = tile_scale;
      best = columns;
    }
  }
  return best;
}

void CameraGrid::Relayout() {
  const int columns = single_ >= 0 ? 1 : BestColumns();
  if (columns == columns_) return;
  columns_ = columns;
  for (CameraTile* tile : tiles_) layout_->removeWidget(tile);
  // Stretch factors of the previous layout would linger on unused rows and columns.
  for (int i = 0; i < layout_->rowCount(); ++i) layout_->setRowStretch(i, 0);
  for (int i = 0; i < layout_->columnCount(); ++i) layout_->setColumnStretch(i, 0);
  for (int k = 0; k < count(); ++k) {
    CameraTile* tile = tiles_[static_cast<size_t>(k)];
    const bool shown = single_ < 0 || single_ == k;
    tile->setVisible(shown);
    if (!shown) continue;
    const int slot = single_ >= 0 ? 0 : k;
    layout_->addWidget(tile, slot / columns, slot % columns);
    layout_->setRowStretch(slot / columns, 1);
    layout_->setColumnStretch(slot % columns, 1);
  }
}

void CameraGrid::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  Relayout();
}

}  // namespace chiro::widgets
