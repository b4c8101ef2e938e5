// How a label looks in every view: its shape tells its provenance (the
// colour is the marker's, from the skeleton file).
#pragma once

#include <QColor>
#include <QPainter>
#include <QPointF>

#include "core/session/project.h"

namespace chiro::widgets {

// Manual: filled disc; accepted prediction: ring; snapped: filled diamond;
// imported: square; interpolated: triangle; untrackable: a cross.
void DrawLabelShape(QPainter& painter, const QPointF& at, double radius, session::LabelProvenance provenance,
                    const QColor& color);

}  // namespace chiro::widgets
