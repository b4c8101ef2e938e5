// Labelling completeness per frame, as a strip under the frame slider: the
// height and colour of each frame's bar is the fraction of marker x camera
// slots with a label (untrackable counts as done). Click or drag to jump.
#pragma once

#include <QWidget>
#include <vector>

namespace chiro::widgets {

class TimelineStrip : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineStrip(QWidget* parent = nullptr);
  void SetCompleteness(std::vector<float> fraction_per_frame);
  void SetCompleteness(int frame, float fraction);
  void SetCurrentFrame(int frame);
  const std::vector<float>& completeness() const { return completeness_; }
  QSize sizeHint() const override { return {400, 22}; }

 signals:
  void frameClicked(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  int FrameAt(double x) const;
  std::vector<float> completeness_;
  int current_ = 0;
};

}  // namespace chiro::widgets
