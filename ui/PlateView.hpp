// The plate scene (render::SurfacePipeline) in a Qt6 QOpenGLWidget: VTK draws into the widget's
// own context through a vtkGenericOpenGLRenderWindow (NOTES.md: VTK's make-current callback only
// switches the OpenGL context; it must not call QOpenGLWidget::makeCurrent(), which would rebind
// Qt's framebuffer and leave the widget blank). Mouse events go to a VTK trackball interactor.
// No OSMesa in this process.
#pragma once
#include <QOpenGLWidget>
#include <memory>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include "SurfacePipeline.hpp"

namespace ancf::ui {

/// The OpenGL format VTK 9.1 needs (3.2 core, depth and stencil); call before QApplication.
void useVtkSurfaceFormat();

class PlateView : public QOpenGLWidget {
  Q_OBJECT
 public:
  PlateView(const Model& model, render::RenderOptions options, QWidget* parent = nullptr);
  ~PlateView() override;
  /// Show coordinates e at time t (re-samples; repaints on the next frame).
  void showState(const VecX& e, double t);
  render::SurfacePipeline& pipeline() { return *pipe_; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void forward(QMouseEvent* e, unsigned long vtkEvent);
  std::unique_ptr<render::SurfacePipeline> pipe_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool pendingFit_ = true;
};

}  // namespace ancf::ui
