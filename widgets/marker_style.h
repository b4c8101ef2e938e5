// How a label looks in every view: its shape tells its provenance (the
// colour is the marker's, from the skeleton file).
#pragma once

#include <QColor>
#include <QPainter>
#include <QPointF>

#include "core/camera/label_provenance.h"

namespace chiro::widgets {

// Manual: filled disc; accepted prediction: ring; snapped: filled diamond;
// imported: square; interpolated: triangle; untrackable: a cross.
void DrawLabelShape(QPainter& painter, const QPointF& at, double radius, camera::LabelProvenance provenance,
                    const QColor& color);

}  // namespace chiro::widgets
