// How markers look in every view: one colour per marker, hue by estimation
// group (body, then outward to the wing tips), shape by provenance.
#pragma once

#include <QColor>
#include <QPainter>
#include <QPointF>

#include "core/session/project.h"

namespace chiro::widgets {

QColor MarkerColor(int marker, int group, int num_groups);

// Manual: filled disc; accepted prediction: ring; snapped: filled diamond;
// imported: square; interpolated: triangle; untrackable: a cross.
void DrawLabelShape(QPainter& painter, const QPointF& at, double radius, session::LabelProvenance provenance,
                    const QColor& color);

}  // namespace chiro::widgets
