#include "widgets/marker_style.h"

#include <QPolygonF>

namespace chiro::widgets {

void DrawLabelShape(QPainter& painter, const QPointF& at, double r, camera::LabelProvenance provenance,
                    const QColor& color) {
  using P = camera::LabelProvenance;
  painter.setPen(QPen(Qt::black, 1));
  painter.setBrush(color);
  switch (provenance) {
    case P::kManual: painter.drawEllipse(at, r, r); break;
    case P::kAcceptedPrediction:
      painter.setBrush(Qt::NoBrush);
      painter.setPen(QPen(color, 2));
      painter.drawEllipse(at, r, r);
      break;
    case P::kSnapped:
      painter.drawPolygon(
          QPolygonF({at + QPointF(0, -r), at + QPointF(r, 0), at + QPointF(0, r), at + QPointF(-r, 0)}));
      break;
    case P::kImported: painter.drawRect(QRectF(at - QPointF(r, r), at + QPointF(r, r))); break;
    case P::kInterpolated:
      painter.drawPolygon(QPolygonF({at + QPointF(0, -r), at + QPointF(r, r), at + QPointF(-r, r)}));
      break;
    case P::kAuto:  // a hexagon: found in the image, not by hand
      painter.drawPolygon(QPolygonF({at + QPointF(r, 0), at + QPointF(r / 2, -r), at + QPointF(-r / 2, -r),
                                     at + QPointF(-r, 0), at + QPointF(-r / 2, r), at + QPointF(r / 2, r)}));
      break;
    case P::kUntrackable:
      painter.setPen(QPen(color, 2));
      painter.drawLine(at + QPointF(-r, -r), at + QPointF(r, r));
      painter.drawLine(at + QPointF(-r, r), at + QPointF(r, -r));
      break;
  }
}

}  // namespace chiro::widgets
