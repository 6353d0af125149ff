// The native OpenGL window in which PlateView's VTK scene is drawn (hosted by
// QWidget::createWindowContainer). VTK renders straight into this window's back buffer and the
// buffers are swapped: no QOpenGLWidget framebuffer and no composition of the whole top-level
// window as a texture each frame, which on a software rasterizer (llvmpipe) cost half of every
// frame. Input the window receives (mouse, wheel, keys, drag and drop) goes to its PlateView,
// so that the view handles real and synthetic (QTest) events alike and what it does not take
// reaches the main window; exposure and resizing ask the view to draw.
#pragma once
#include <QWindow>

namespace ancf::ui {

class PlateView;

class PlateWindow : public QWindow {
 public:
  explicit PlateWindow(PlateView* view);

 protected:
  bool event(QEvent* e) override;
  void exposeEvent(QExposeEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  PlateView* view_;
};

}  // namespace ancf::ui
