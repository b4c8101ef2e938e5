// One camera's view in the grid: the frame, zoom and pan, and the overlays.
//
// Images are shown downscaled to the tile (one cv::resize per new frame or
// size, INTER_AREA) and at full resolution once zoomed in past 1:1. A tile
// whose frame is still decoding keeps the previous image and says "loading".
// Intent goes out through signals in image pixels; the tile changes nothing.
// Mouse: left click labels, left drag on a label moves it, right or middle
// drag pans, the wheel zooms about the cursor, a double click on the header
// (name and frame) enlarges. The wheel and a pan say so (viewMovedByHand), so
// what zooms the tile by itself (following the bat) leaves it alone after.
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <opencv2/core.hpp>

#include "core/camera/label_key.h"
#include "widgets/image_adjust.h"
#include "widgets/tile_overlay.h"

namespace chiro::widgets {

class CameraTile : public QWidget {
  Q_OBJECT

 public:
  explicit CameraTile(int camera, QWidget* parent = nullptr);

  int camera() const { return camera_; }
  void SetImage(const cv::Mat& bgr);  // shared with the cache, not copied
  void SetLoading(bool loading);
  void SetHeader(const QString& title, const QString& detail);
  void SetOverlay(TileOverlay overlay);
  void SetNextClick(std::optional<ClickHint> hint);  // the overlay otherwise as it was
  void SetAdjust(const ImageAdjust& adjust);
  void SetMagnifier(bool on);
  void ResetView();
  void ZoomBy(double factor);
  void ZoomAt(double zoom, const Eigen::Vector2d& centre_px);  // zoom 1: the whole image
  double ZoomToFit(const Eigen::Vector2d& size_px) const;      // the largest zoom that shows this many image pixels

  const TileOverlay& overlay() const { return overlay_; }
  bool loading() const { return loading_; }
  bool has_image() const { return !image_.empty(); }
  double zoom() const { return zoom_; }
  QPointF WidgetFromImage(const Eigen::Vector2d& image_px) const;
  Eigen::Vector2d ImageFromWidget(const QPointF& widget_px) const;

 signals:
  void clicked(int camera, Eigen::Vector2d image_px);
  void labelMoved(camera::MarkerIndex marker, camera::CameraIndex camera, Eigen::Vector2d image_px);
  void doubleClicked(int camera);
  void hovered(int camera);  // the mouse moved over this tile
  void viewMovedByHand(int camera);  // the wheel zoomed or a drag panned

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  Eigen::Vector2d ImageSize() const;
  Eigen::Vector2d CentrePx() const;  // the image pixel at the tile's centre
  double Scale() const;              // widget pixels per image pixel
  QRectF ImageRect() const;
  const QImage& DisplayImage();  // adjusted, at the scale shown
  void DrawOverlay(QPainter& painter);
  void DrawNextClick(QPainter& painter, const ClickHint& hint);
  void DrawMagnifier(QPainter& painter);
  int LabelNear(const QPointF& widget_px) const;  // marker index or -1

  int camera_;
  cv::Mat image_, adjusted_;  // full resolution, as decoded / adjusted
  QImage display_;
  double display_scale_ = 0;  // of display_, 0: stale
  ImageAdjust adjust_;
  bool loading_ = false;
  QString title_, detail_;
  TileOverlay overlay_;
  double zoom_ = 1;                                            // 1: the whole image fits
  Eigen::Vector2d centre_px_ = Eigen::Vector2d::Constant(-1);  // image pixel at the tile centre; <0: the image centre
  bool magnifier_ = false;
  std::optional<QPointF> mouse_;
  // A press: where, which button, and the label it grabbed.
  std::optional<QPointF> press_;
  Qt::MouseButton press_button_ = Qt::NoButton;
  int dragged_marker_ = -1;
  Eigen::Vector2d press_centre_px_ = Eigen::Vector2d::Zero();
};

}  // namespace chiro::widgets
