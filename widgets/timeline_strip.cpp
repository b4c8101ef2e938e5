#include "widgets/timeline_strip.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

namespace chiro::widgets {

TimelineStrip::TimelineStrip(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(18);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(tr("Labelled fraction per frame (green: complete). Click to jump."));
}

void TimelineStrip::SetCompleteness(std::vector<float> fraction_per_frame) {
  completeness_ = std::move(fraction_per_frame);
  update();
}

void TimelineStrip::SetCompleteness(int frame, float fraction) {
  if (frame < 0 || frame >= static_cast<int>(completeness_.size())) return;
  completeness_[static_cast<size_t>(frame)] = fraction;
  update();
}

void TimelineStrip::SetCurrentFrame(int frame) {
  current_ = frame;
  update();
}

int TimelineStrip::FrameAt(double x) const {
  const int n = static_cast<int>(completeness_.size());
  if (n == 0) return 0;
  return std::clamp(static_cast<int>(x / width() * n), 0, n - 1);
}

void TimelineStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(30, 30, 34));
  const int n = static_cast<int>(completeness_.size());
  if (n == 0) return;
  const double w = static_cast<double>(width()) / n;
  for (int f = 0; f < n; ++f) {
    const float c = completeness_[static_cast<size_t>(f)];
    if (c <= 0) continue;
    const QColor color = c >= 1 ? QColor(60, 200, 90) : QColor::fromHsvF(0.12f * c, 0.9f, 0.9f);
    const double h = 3 + (height() - 3) * static_cast<double>(c);
    painter.fillRect(QRectF(f * w, height() - h, std::max(1.0, w - (w > 3 ? 1 : 0)), h), color);
  }
  painter.setPen(QPen(Qt::white, 2));
  const double x = (current_ + 0.5) * w;
  painter.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void TimelineStrip::mousePressEvent(QMouseEvent* event) { emit frameClicked(FrameAt(event->position().x())); }

void TimelineStrip::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) emit frameClicked(FrameAt(event->position().x()));
}

}  // namespace chiro::widgets
