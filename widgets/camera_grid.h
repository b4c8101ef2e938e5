// All cameras' tiles, in natural order, laid out to give each tile the largest
// 16:9 area; or one camera alone (ShowSingle). Tiles report through the grid.
#pragma once

#include <QGridLayout>
#include <QWidget>
#include <vector>

#include "widgets/camera_tile.h"

namespace chiro::widgets {

class CameraGrid : public QWidget {
  Q_OBJECT

 public:
  explicit CameraGrid(QWidget* parent = nullptr);

  void SetCameraCount(int count);
  int count() const { return static_cast<int>(tiles_.size()); }
  CameraTile* tile(int camera) const { return tiles_[static_cast<size_t>(camera)]; }
  void ShowSingle(int camera);  // -1: all
  int single() const { return single_; }
  int columns() const { return columns_; }

 signals:
  void tileClicked(int camera, Eigen::Vector2d image_px);
  void labelMoved(camera::MarkerIndex marker, camera::CameraIndex camera, Eigen::Vector2d image_px);
  void tileHovered(int camera);
  void tileViewMovedByHand(int camera);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void Relayout();
  int BestColumns() const;

  QGridLayout* layout_;
  std::vector<CameraTile*> tiles_;
  int single_ = -1;
  int columns_ = 0;
};

}  // namespace chiro::widgets
