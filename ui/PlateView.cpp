#include "PlateView.hpp"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

namespace ancf::ui {

void useVtkSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

PlateView::PlateView(const Model& model, render::RenderOptions options, QWidget* parent)
    : QOpenGLWidget(parent), pipe_(std::make_unique<render::SurfacePipeline>(model, std::move(options))) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->AddRenderer(pipe_->renderer());
  window_->SetMultiSamples(0);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  interactor_->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  interactor_->EnableRenderOff();  // we render in paintGL only
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
}

PlateView::~PlateView() {
  makeCurrent();
  window_->Finalize();
  doneCurrent();
}

void PlateView::initializeGL() {
  // VTK asks to make its context current: switch the OpenGL context only (see the header).
  auto makeCurrentCb = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrentCb->SetClientData(this);
  makeCurrentCb->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<PlateView*>(client);
    if (self->context() && QOpenGLContext::currentContext() != self->context())
      self->context()->makeCurrent(self->context()->surface());
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrentCb);
  auto isCurrentCb = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrentCb->SetClientData(this);
  isCurrentCb->SetCallback([](vtkObject*, unsigned long, void* client, void* callData) {
    auto* self = static_cast<PlateView*>(client);
    *static_cast<bool*>(callData) = QOpenGLContext::currentContext() == self->context();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrentCb);
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToBlitToCurrent();  // into the widget's framebuffer
  window_->SetReadyForRendering(false);
  window_->OpenGLInitContext();
  interactor_->Initialize();
}

void PlateView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  window_->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
  interactor_->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void PlateView::paintGL() {
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
}

void PlateView::showState(const VecX& e, double t) {
  pipe_->update(e, t);
  if (pendingFit_) {  // fit the camera once, then leave it to the user
    pipe_->fitCamera(std::vector<VecX>{e});
    pendingFit_ = false;
  }
  update();
}

void PlateView::forward(QMouseEvent* e, unsigned long vtkEvent) {
  const double dpr = devicePixelRatioF();
  const QPointF p = e->position();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
                                        (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, e);
  update();
}

void PlateView::mousePressEvent(QMouseEvent* e) {
  forward(e, e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonPressEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonPressEvent
                                              : vtkCommand::MiddleButtonPressEvent);
}

void PlateView::mouseReleaseEvent(QMouseEvent* e) {
  forward(e, e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonReleaseEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonReleaseEvent
                                              : vtkCommand::MiddleButtonReleaseEvent);
}

void PlateView::mouseMoveEvent(QMouseEvent* e) { forward(e, vtkCommand::MouseMoveEvent); }

void PlateView::wheelEvent(QWheelEvent* e) {
  interactor_->InvokeEvent(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, e);
  update();
}

}  // namespace ancf::ui
