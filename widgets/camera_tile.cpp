#include "widgets/camera_tile.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/math/confidence_ellipse.h"
#include "widgets/marker_style.h"

namespace chiro::widgets {
namespace {

constexpr double kClickSlopPx = 3;   // a press that moves less is a click
constexpr double kGrabRadiusPx = 8;  // a press this near a label drags it
constexpr double kMaxZoom = 40;
constexpr int kMagnifierPx = 160;
constexpr double kMagnification = 6;                      // image pixels to magnifier pixels
const double kEllipseChi2 = math::ChiSquareTwoDof(0.95);  // the predictions' 95% ellipses
const QColor kDoubtColour(255, 150, 0);
const QColor kNextClickColour(60, 255, 120);  // the next-best click: apart from the doubt's orange                   // doubtful proposals: apart from every marker's colour

QImage WrapBgr(const cv::Mat& bgr) {
  return QImage(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step), QImage::Format_BGR888);
}

}  // namespace

CameraTile::CameraTile(int camera, QWidget* parent) : QWidget(parent), camera_(camera) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);  // a click in a tile takes the keys back from the lists
  setMinimumSize(120, 68);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void CameraTile::SetImage(const cv::Mat& bgr) {
  // The same buffer is the same frame: the cache recycles only buffers nobody holds.
  if (bgr.data == image_.data && bgr.size() == image_.size()) return;
  image_ = bgr;
  adjusted_ = ApplyAdjust(image_, adjust_);
  display_scale_ = 0;
  update();
}

void CameraTile::SetLoading(bool loading) {
  if (loading_ == loading) return;
  loading_ = loading;
  update();
}

void CameraTile::SetHeader(const QString& title, const QString& detail) {
  title_ = title;
  detail_ = detail;
  update();
}

void CameraTile::SetOverlay(TileOverlay overlay) {
  overlay_ = std::move(overlay);
  update();
}

void CameraTile::SetNextClick(std::optional<ClickHint> hint) {
  overlay_.next_click = std::move(hint);
  update();
}

void CameraTile::SetAdjust(const ImageAdjust& adjust) {
  if (adjust == adjust_) return;
  adjust_ = adjust;
  adjusted_ = ApplyAdjust(image_, adjust_);
  display_scale_ = 0;
  update();
}

void CameraTile::SetMagnifier(bool on) {
  magnifier_ = on;
  update();
}

void CameraTile::ResetView() {
  zoom_ = 1;
  centre_px_ = Eigen::Vector2d::Constant(-1);
  update();
}

void CameraTile::ZoomBy(double factor) {
  zoom_ = std::clamp(zoom_ * factor, 1.0, kMaxZoom);
  if (zoom_ == 1) centre_px_ = Eigen::Vector2d::Constant(-1);
  update();
}

void CameraTile::ZoomAt(double zoom, const Eigen::Vector2d& centre_px) {
  zoom_ = std::clamp(zoom, 1.0, kMaxZoom);
  centre_px_ = zoom_ == 1 ? Eigen::Vector2d::Constant(-1) : centre_px;
  update();
}

double CameraTile::ZoomToFit(const Eigen::Vector2d& size_px) const {
  const double whole = Scale() / zoom_;  // widget pixels per image pixel at zoom 1
  const double fit = std::min(width() / (whole * size_px.x()), height() / (whole * size_px.y()));
  return std::clamp(fit, 1.0, kMaxZoom);
}

Eigen::Vector2d CameraTile::ImageSize() const {
  return image_.empty() ? Eigen::Vector2d(1280, 720)
                        : Eigen::Vector2d(image_.cols, image_.rows);  // 720p until a frame arrives
}

Eigen::Vector2d CameraTile::CentrePx() const {
  return centre_px_.x() < 0 ? Eigen::Vector2d(ImageSize() / 2 - Eigen::Vector2d::Constant(0.5)) : centre_px_;
}

double CameraTile::Scale() const {
  const Eigen::Vector2d size = ImageSize();
  return std::min(width() / size.x(), height() / size.y()) * zoom_;
}

QPointF CameraTile::WidgetFromImage(const Eigen::Vector2d& image_px) const {
  const Eigen::Vector2d p = (image_px - CentrePx()) * Scale();
  return QPointF(width() / 2.0 + p.x(), height() / 2.0 + p.y());
}

Eigen::Vector2d CameraTile::ImageFromWidget(const QPointF& widget_px) const {
  return CentrePx() + Eigen::Vector2d(widget_px.x() - width() / 2.0, widget_px.y() - height() / 2.0) / Scale();
}

QRectF CameraTile::ImageRect() const {
  return QRectF(WidgetFromImage(Eigen::Vector2d(-0.5, -0.5)),
                WidgetFromImage(Eigen::Vector2d(image_.cols - 0.5, image_.rows - 0.5)));
}

const QImage& CameraTile::DisplayImage() {
  const double scale = Scale();
  if (display_scale_ == scale) return display_;
  display_scale_ = scale;
  if (scale >= 1) {
    display_ = WrapBgr(adjusted_);  // drawn magnified, pixel by pixel
  } else {
    // Halving with INTER_AREA has a fast vector path (0.1 ms per 1280x720
    // step here, where one INTER_AREA by 5 takes 0.8 ms and by 5.2 takes 2.4):
    // halve while the image stays larger than the tile, then interpolate.
    const cv::Size target(std::max(1, static_cast<int>(std::lround(adjusted_.cols * scale))),
                          std::max(1, static_cast<int>(std::lround(adjusted_.rows * scale))));
    cv::Mat averaged = adjusted_, small;
    while (averaged.cols / 2 >= target.width && averaged.rows / 2 >= target.height) {
      cv::Mat half;
      cv::resize(averaged, half, cv::Size(averaged.cols / 2, averaged.rows / 2), 0, 0, cv::INTER_AREA);
      averaged = half;
    }
    cv::resize(averaged, small, target, 0, 0, cv::INTER_LINEAR);
    // In the window's own pixel format, so each paint is a plain copy.
    cv::Mat bgrx;
    cv::cvtColor(small, bgrx, cv::COLOR_BGR2BGRA);
    display_ = QImage(bgrx.data, bgrx.cols, bgrx.rows, static_cast<qsizetype>(bgrx.step), QImage::Format_RGB32).copy();
  }
  return display_;
}

void CameraTile::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(12, 12, 14));
  if (!image_.empty()) {
    const QImage& shown = DisplayImage();
    const QRectF target = ImageRect();
    if (display_scale_ < 1) {
      painter.drawImage(target.topLeft().toPoint(), shown);  // unscaled: a blit
    } else {
      // Only the visible part, or a 40x zoom would scale the whole frame.
      const QRectF visible = target.intersected(QRectF(rect()));
      const Eigen::Vector2d a = ImageFromWidget(visible.topLeft()), b = ImageFromWidget(visible.bottomRight());
      const QRect source(
          QPoint(static_cast<int>(std::floor(a.x() + 0.5)), static_cast<int>(std::floor(a.y() + 0.5))),
          QPoint(static_cast<int>(std::ceil(b.x() + 0.5)) - 1, static_cast<int>(std::ceil(b.y() + 0.5)) - 1));
      const QRect clipped = source.intersected(shown.rect());
      const QRectF drawn(WidgetFromImage(Eigen::Vector2d(clipped.left() - 0.5, clipped.top() - 0.5)),
                         WidgetFromImage(Eigen::Vector2d(clipped.right() + 0.5, clipped.bottom() + 0.5)));
      painter.drawImage(drawn, shown, clipped);
    }
  }
  painter.setRenderHint(QPainter::Antialiasing);
  DrawOverlay(painter);

  // Header: camera name and frame, then the detail line.
  QFont bold = font();
  bold.setBold(true);
  painter.setFont(bold);
  const QFontMetrics metrics(bold);
  const int line = metrics.height();
  const int header_width = std::max(metrics.horizontalAdvance(title_), metrics.horizontalAdvance(detail_)) + 8;
  painter.fillRect(QRect(0, 0, header_width, 2 * line + 4), QColor(0, 0, 0, 150));
  painter.setPen(Qt::white);
  painter.drawText(QPoint(4, line), title_);
  painter.setFont(font());
  painter.setPen(QColor(200, 200, 200));
  painter.drawText(QPoint(4, 2 * line), detail_);
  if (loading_) {
    const QString text = image_.empty() ? tr("loading…") : tr("loading frame…");
    const int w = metrics.horizontalAdvance(text) + 10;
    painter.fillRect(QRect(width() - w, 0, w, line + 4), QColor(200, 110, 0, 200));
    painter.setPen(Qt::white);
    painter.drawText(QPoint(width() - w + 5, line), text);
  }
  if (magnifier_ && mouse_ && !image_.empty()) DrawMagnifier(painter);
}

void CameraTile::DrawOverlay(QPainter& painter) {
  const double scale = Scale();
  const TileOverlay& o = overlay_;
  if (o.show.epipolar) {
    QPen pen(QColor(255, 230, 90, 200), 1, Qt::DashLine);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    for (const auto& curve : o.epipolar) {
      QPainterPath path;
      for (size_t i = 0; i < curve.size(); ++i) {
        const QPointF p = WidgetFromImage(curve[i]);
        if (i == 0) path.moveTo(p);
        else path.lineTo(p);
      }
      painter.drawPath(path);
    }
  }
  if (o.show.predictions) {
    for (const PredictionMark& p : o.predictions) {
      const bool current = p.marker == o.current_marker;
      const QPointF at = WidgetFromImage(p.px);
      QColor color = p.color;
      color.setAlpha(current ? 255 : 170);
      painter.setPen(QPen(current ? QColor(Qt::white) : color, current ? 2 : 1, Qt::DashLine));
      painter.setBrush(Qt::NoBrush);
      if (p.cov_px2.trace() > 0) {
        const math::Ellipse2d e = math::ConfidenceEllipse(p.cov_px2, kEllipseChi2);
        painter.save();
        painter.translate(at);
        painter.rotate(e.angle_rad * 180 / M_PI);  // y down: clockwise on screen, as the image's +x to +y
        painter.drawEllipse(QPointF(0, 0), std::max(1.5, e.semi_major * scale), std::max(1.5, e.semi_minor * scale));
        painter.restore();
      }
      painter.setPen(QPen(color, current ? 2 : 1));
      const double r = current ? 5 : 3;
      painter.drawLine(at + QPointF(-r, 0), at + QPointF(r, 0));
      painter.drawLine(at + QPointF(0, -r), at + QPointF(0, r));
    }
  }
  if (o.show.predictions) {
    for (const DoubtMark& doubt : o.doubtful) {
      const QPointF at = WidgetFromImage(doubt.px);
      const bool current = doubt.marker == o.current_marker;
      painter.setPen(QPen(kDoubtColour, current ? 3 : 2, Qt::DashLine));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(at, 10, 10);
      if (doubt.hidden) painter.drawText(at + QPointF(11, 15), tr("hidden?"));  // below: the residual sits above
      else painter.drawText(at + QPointF(11, -9), QStringLiteral("?"));
    }
  }
  if (o.show.next_click && o.next_click) DrawNextClick(painter, *o.next_click);
  if (o.show.reprojection && o.reprojection) {
    const QPointF at = WidgetFromImage(o.reprojection->px);
    painter.setPen(QPen(QColor(255, 0, 255), 2));
    painter.drawLine(at + QPointF(-4, -4), at + QPointF(4, 4));
    painter.drawLine(at + QPointF(-4, 4), at + QPointF(4, -4));
    if (o.reprojection->label_px) {
      const QPointF label = WidgetFromImage(*o.reprojection->label_px);
      painter.drawLine(at, label);
      const double residual = (*o.reprojection->label_px - o.reprojection->px).norm();
      painter.drawText(at + QPointF(6, -6), QString::number(residual, 'f', 1) + " px");
    }
  }
  if (o.show.labels) {
    for (const LabelMark& label : o.labels) {
      if (!camera::HasPixel(label.provenance)) continue;  // no position; listed in the marker list
      const bool current = label.marker == o.current_marker;
      const QPointF at = WidgetFromImage(label.px);
      DrawLabelShape(painter, at, current ? 6 : 4, label.provenance, label.color);
      if (current) {
        painter.setPen(QPen(Qt::white, 1));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(at, 9, 9);
      }
      if (label.flagged) {
        painter.setPen(QPen(QColor(255, 40, 40), 2));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(at, 12, 12);
        painter.drawText(at + QPointF(12, -10), "!");
      }
      if (o.show.names && label.marker < static_cast<int>(o.marker_names.size())) {
        painter.setPen(label.color);
        painter.drawText(at + QPointF(7, 4), o.marker_names[static_cast<size_t>(label.marker)]);
      }
    }
  }
}

// Where the person's eye should go next in a grid of 21 tiles: the tile's frame, and two rings on the slot.
void CameraTile::DrawNextClick(QPainter& painter, const ClickHint& hint) {
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(kNextClickColour, 3));
  painter.drawRect(QRectF(rect()).adjusted(1.5, 1.5, -1.5, -1.5));
  const QPointF at = WidgetFromImage(hint.px);
  painter.setPen(QPen(kNextClickColour, 2));
  painter.drawEllipse(at, 13, 13);
  painter.drawEllipse(at, 17, 17);
  painter.drawText(at + QPointF(18, 16), tr("next"));
}

void CameraTile::DrawMagnifier(QPainter& painter) {
  const Eigen::Vector2d at = ImageFromWidget(*mouse_);
  const double half = kMagnifierPx / (2 * kMagnification);
  const QRect source(static_cast<int>(std::floor(at.x() - half + 0.5)),
                     static_cast<int>(std::floor(at.y() - half + 0.5)), static_cast<int>(2 * half),
                     static_cast<int>(2 * half));
  const QRect box(width() - kMagnifierPx - 4, height() - kMagnifierPx - 4, kMagnifierPx, kMagnifierPx);
  painter.fillRect(box, Qt::black);
  painter.drawImage(box, WrapBgr(adjusted_), source);
  painter.setPen(QPen(Qt::white, 1));
  painter.drawRect(box);
  // The cursor's image position inside the box (the box starts at source's left pixel edge).
  const QPointF centre(box.left() + (at.x() + 0.5 - source.left()) * kMagnification,
                       box.top() + (at.y() + 0.5 - source.top()) * kMagnification);
  painter.setPen(QPen(QColor(0, 255, 255), 1));
  painter.drawLine(centre + QPointF(-8, 0), centre + QPointF(8, 0));
  painter.drawLine(centre + QPointF(0, -8), centre + QPointF(0, 8));
}

int CameraTile::LabelNear(const QPointF& widget_px) const {
  int best = -1;
  double best_distance = kGrabRadiusPx;
  for (const LabelMark& label : overlay_.labels) {
    if (!camera::HasPixel(label.provenance)) continue;
    double d = QLineF(WidgetFromImage(label.px), widget_px).length();
    if (label.marker == overlay_.current_marker) d -= 2;  // the current marker wins ties
    if (d < best_distance) {
      best_distance = d;
      best = label.marker;
    }
  }
  return best;
}

void CameraTile::mousePressEvent(QMouseEvent* event) {
  press_ = event->position();
  press_button_ = event->button();
  press_centre_px_ = ImageFromWidget(QPointF(width() / 2.0, height() / 2.0));
  dragged_marker_ = event->button() == Qt::LeftButton ? LabelNear(event->position()) : -1;
}

void CameraTile::mouseMoveEvent(QMouseEvent* event) {
  if (!mouse_) emit hovered(camera_);
  mouse_ = event->position();
  if (press_ && (press_button_ == Qt::RightButton || press_button_ == Qt::MiddleButton) && zoom_ > 1) {
    const QPointF moved = event->position() - *press_;
    centre_px_ = press_centre_px_ - Eigen::Vector2d(moved.x(), moved.y()) / Scale();
    emit viewMovedByHand(camera_);
  } else if (press_ && dragged_marker_ >= 0 && QLineF(*press_, event->position()).length() > kClickSlopPx) {
    for (LabelMark& label : overlay_.labels)
      if (label.marker == dragged_marker_) label.px = ImageFromWidget(event->position());  // feedback only
  }
  update();
}

void CameraTile::mouseReleaseEvent(QMouseEvent* event) {
  if (!press_ || event->button() != press_button_) return;
  const bool moved = QLineF(*press_, event->position()).length() > kClickSlopPx;
  const bool on_header = press_->y() <= 2 * fontMetrics().height() + 4 && press_->x() <= width() / 2.0;
  if (press_button_ == Qt::LeftButton && !image_.empty() && !on_header) {
    if (dragged_marker_ >= 0 && moved) {
      emit labelMoved(camera::MarkerIndex(dragged_marker_), camera::CameraIndex(camera_),
                      ImageFromWidget(event->position()));
    } else if (!moved) {
      emit clicked(camera_, ImageFromWidget(event->position()));
    }
  }
  press_.reset();
  dragged_marker_ = -1;
}

void CameraTile::mouseDoubleClickEvent(QMouseEvent* event) {
  // Only on the header: a double click on the image would first have labelled.
  const int header = 2 * fontMetrics().height() + 4;
  if (event->button() == Qt::LeftButton && (event->position().y() <= header || image_.empty()))
    emit doubleClicked(camera_);
}

void CameraTile::wheelEvent(QWheelEvent* event) {
  const Eigen::Vector2d anchor = ImageFromWidget(event->position());
  zoom_ = std::clamp(zoom_ * std::pow(1.0015, event->angleDelta().y()), 1.0, kMaxZoom);
  if (zoom_ == 1) {
    centre_px_ = Eigen::Vector2d::Constant(-1);
  } else {
    const QPointF offset = event->position() - QPointF(width() / 2.0, height() / 2.0);
    centre_px_ = anchor - Eigen::Vector2d(offset.x(), offset.y()) / Scale();
  }
  update();
  emit viewMovedByHand(camera_);
}

void CameraTile::leaveEvent(QEvent*) {
  mouse_.reset();
  update();
}

}  // namespace chiro::widgets
