// A VTK scene in a Qt 6 widget. Debian's VTK Qt module is built for Qt 5, so
// VTK's vtkGenericOpenGLRenderWindow renders with an OpenGL context of Qt's
// own: offscreen, into a framebuffer object, read back and drawn as an image.
// Not a QOpenGLWidget: one of those makes Qt composite the whole window with
// OpenGL on every repaint, which under a software renderer cost the camera
// grid 15-20 ms a frame (docs/architecture.md). Mouse input goes to VTK's
// trackball camera: left drag orbits, middle (or Shift+left) pans, right drag
// and the wheel zoom. VTK types stay in the .cpp files (widgets/vtk_view_impl.h).
#pragma once

#include <Eigen/Core>
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>

namespace chiro::widgets {

// Call before the QApplication is built: VTK needs OpenGL 3.2 core and a depth buffer.
void UseVtkSurfaceFormat();

enum class ViewPreset { kTop, kSide, kFront };

class VtkView : public QWidget {
  Q_OBJECT

 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  // Looks at the box [lo, hi] from above (-z), the side (+y) or the front (-x,
  // the flight direction's head-on view), fitting it to the view.
  void LookFrom(ViewPreset preset, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  // Moves the eye and its focus by the same world offset (orbit and zoom kept).
  void Translate(const Eigen::Vector3d& offset);
  // Where a world point appears in widget pixels (nullopt: behind the camera).
  std::optional<QPointF> WidgetFromWorld(const Eigen::Vector3d& x) const;
  // The picture as shown (rendered now if the scene changed).
  QImage Snapshot();
  int renders() const { return renders_; }  // how many pictures so far
  // Empty while OpenGL works; else why the view stays blank.
  const QString& problem() const { return problem_; }

  struct Impl;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

  Impl& impl() { return *impl_; }
  void SceneChanged();  // for subclasses: render again before the next paint

 private:
  bool EnsureContext();
  void Render();
  void Forward(const QPointF& position, Qt::KeyboardModifiers modifiers, unsigned long vtk_event);

  std::unique_ptr<Impl> impl_;
  QImage image_;
  bool dirty_ = true;
  int renders_ = 0;
  QString problem_;
};

}  // namespace chiro::widgets
