#include "PlateView.hpp"

#include "EditRules.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QToolTip>
#include <QColor>
#include <QLabel>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vtkCallbackCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "PlateWindow.hpp"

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
    : QWidget(parent), pipe_(std::make_unique<render::SurfacePipeline>(model, std::move(options))), model_(model) {
  overlay_ = std::make_unique<render::HandleOverlay>(pipe_->renderer());
  pipe_->setTwoSidedLighting(true);
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetNumberOfLayers(2);
  window_->AddRenderer(pipe_->renderer());
  window_->AddRenderer(overlay_->renderer());
  window_->SetMultiSamples(0);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  interactor_->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  interactor_->EnableRenderOff();  // the interactor never draws: renderNow() renders into PlateWindow and swaps
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);  // hover
  surface_ = new PlateWindow(this);
  QWidget* container = QWidget::createWindowContainer(surface_, this);
  container->setFocusPolicy(Qt::StrongFocus);
  setFocusProxy(container);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);
  // The handles' legend, for a line beside the 3D view (the window puts it under the view), never
  // over the plate (drawn in the view it covered the plate of a small window). Not in this
  // widget's layout: the view's size is the native window's, which its projection uses.
  legend_ = new QLabel(this);
  legend_->hide();
  legend_->setObjectName("handle legend");
  legend_->setTextFormat(Qt::RichText);
  legend_->setWordWrap(true);
  legend_->setContentsMargins(6, 2, 6, 2);
  fullSampling_ = std::max(2, pipe_->options().sampling);
  // About 10k sampled points while dragging: n² per element.
  const int els = std::max(1, model.mesh.elementCount());
  dragSampling_ = std::clamp(static_cast<int>(std::sqrt(10000.0 / els)), 2, fullSampling_);
  maxDragSampling_ = fullSampling_;
  e_ = model.initialPositions;
  // The sampler's thread posts a queued call by name: the event is made, delivered and freed
  // inside Qt, whose own locks order it (a functor posted from the thread would be allocated by
  // our code and read on the UI thread through Qt's locks, which ThreadSanitizer cannot see).
  sampler_ = std::make_unique<FrameSampler>(
      *pipe_, [this] { QMetaObject::invokeMethod(this, "takeFrame", Qt::QueuedConnection); });
}

PlateView::~PlateView() {
  sampler_.reset();  // no frame comes after this
  if (context_ && context_->makeCurrent(surface_)) {
    window_->Finalize();
    context_->doneCurrent();
  }
}

bool PlateView::makeCurrent() {
  if (!surface_->handle()) surface_->create();
  if (context_) return context_->makeCurrent(surface_);
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(QSurfaceFormat::defaultFormat());
  if (!context_->create() || !context_->makeCurrent(surface_)) {
    context_.reset();
    return false;
  }
  // VTK asks to make its context current: switch the OpenGL context only; VTK tells whether
  // it is current by asking.
  auto makeCurrentCb = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrentCb->SetClientData(this);
  makeCurrentCb->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<PlateView*>(client);
    if (self->context_ && QOpenGLContext::currentContext() != self->context_.get())
      self->context_->makeCurrent(self->surface_);
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrentCb);
  auto isCurrentCb = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrentCb->SetClientData(this);
  isCurrentCb->SetCallback([](vtkObject*, unsigned long, void* client, void* callData) {
    auto* self = static_cast<PlateView*>(client);
    *static_cast<bool*>(callData) = self->context_ && QOpenGLContext::currentContext() == self->context_.get();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrentCb);
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToBlitToCurrent();  // into the window's back buffer
  window_->SetReadyForRendering(false);
  syncSize();
  window_->OpenGLInitContext();
  interactor_->Initialize();
  return true;
}

void PlateView::syncSize() {
  const double dpr = surface_->devicePixelRatio();
  const int w = std::max(1, static_cast<int>(surface_->width() * dpr));
  const int h = std::max(1, static_cast<int>(surface_->height() * dpr));
  const int* now = window_->GetSize();
  if (now[0] != w || now[1] != h) {
    window_->SetSize(w, h);
    interactor_->SetSize(w, h);
  }
}

void PlateView::renderVtk() {
  syncSize();
  const auto t0 = std::chrono::steady_clock::now();
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
  stats_.lastPaintSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats_.paintSecondsTotal += stats_.lastPaintSeconds;
}

void PlateView::adaptDragSampling(double latency) {
  // An average over the last frames or so; a change waits for 8 frames at the new level.
  dragLatency_ = dragFramesAtLevel_ == 0 ? latency : 0.8 * dragLatency_ + 0.2 * latency;
  if (++dragFramesAtLevel_ < 8) return;
  const int before = dragSampling_;
  // Fewer points only where there are many: a few thousand cost little to sample and draw, and
  // a slow frame then has other causes (a one-element plate keeps its full sampling).
  const long points = static_cast<long>(model_.mesh.elementCount()) * dragSampling_ * dragSampling_;
  if (dragLatency_ > kSlowDrag && dragSampling_ > 2 && points > 4000) --dragSampling_;
  else if (dragLatency_ < kFastDrag && dragSampling_ < maxDragSampling_) ++dragSampling_;
  if (dragSampling_ != before) dragFramesAtLevel_ = 0;
}

void PlateView::requestRender() {
  if (renderPending_) return;
  renderPending_ = true;
  QMetaObject::invokeMethod(
      this,
      [this] {
        if (renderPending_) renderNow();
      },
      Qt::QueuedConnection);
}

bool PlateView::renderNow() {
  renderPending_ = false;
  if (!surface_->isExposed() || !makeCurrent()) return false;
  renderVtk();
  context_->swapBuffers(surface_);
  const auto t1 = std::chrono::steady_clock::now();
  if (unpaintedFrameAt_) {
    const double l = std::chrono::duration<double>(t1 - *unpaintedFrameAt_).count();
    if ((drag_.valid() || liveDrag_) && stats_.lastSampling == dragSampling_) adaptDragSampling(l);
    ++stats_.latency.frames;
    stats_.latency.sum += l;
    stats_.latency.max = std::max(stats_.latency.max, l);
    unpaintedFrameAt_.reset();
  }
  ++stats_.paints;
  return true;
}

QWindow* PlateView::nativeWindow() const { return surface_; }

QImage PlateView::grabFramebuffer() {
  if (!makeCurrent()) return {};
  renderVtk();
  const int* size = window_->GetSize();
  const int w = size[0], h = size[1];
  auto rgba = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window_->SetReadyForRendering(true);                         // VTK reads only from a window ready for rendering
  window_->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, rgba);  // VTK's render framebuffer
  window_->SetReadyForRendering(false);
  QImage img(w, h, QImage::Format_RGBA8888);
  const unsigned char* src = rgba->GetPointer(0);
  for (int y = 0; y < h; ++y)  // OpenGL's rows go up
    std::copy(src + 4 * static_cast<size_t>(w) * (h - 1 - y), src + 4 * static_cast<size_t>(w) * (h - y),
              img.scanLine(y));
  return img;
}

VecX PlateView::drawnState() const {
  if (geometry_.deformationScale == 1) return e_;
  const VecX e0 = model_.mesh.referenceVector();
  return e0 + geometry_.deformationScale * (e_ - e0);
}

long PlateView::requestFrame(int sampling) { return sampler_->request(e_, t_, sampling, geometry_); }

void PlateView::placeOverlays() {
  placeHandles();
  placeMarker();
  pipe_->setArrows(drawnState());
}

void PlateView::placeHandles() {
  const std::vector<Vec3> pos = handlePositions(drawnState(), model_.mesh.nodeCount(), pipe_->arrowScale());
  std::vector<render::HandleMark> marks(pos.size());
  for (size_t i = 0; i < pos.size(); ++i) {
    const int node = nodeOfColumn(static_cast<int>(i)), q = vectorOfColumn(static_cast<int>(i));
    const auto free = freeComponents(model_, node, q);
    marks[i] = {pos[i], q, !(free[0] || free[1] || free[2])};
  }
  overlay_->set(marks);
  updateLegend();
}

void PlateView::updateLegend() {
  auto color = [](int q) {
    const auto c = render::handleColor(q);
    return QColor(c[0], c[1], c[2]).name();
  };
  QStringList items = {QString("<span style=\"color:%1\">&#9679;</span>&nbsp;node r").arg(color(0))};
  for (int q = 1; q < 4; ++q)
    items << QString("<span style=\"color:%1\">&#8594;&nbsp;%2</span>").arg(color(q), kNodalVectorNames[q]);
  if (overlay_->anyFixed())
    items << QString("<span style=\"color:%1\">&#9632;</span>&nbsp;grey squares: fixed by a constraint").arg(color(-1));
  legend_->setText(items.join(" &nbsp; "));
}

void PlateView::showState(const VecX& e, double t) {
  e_ = e;
  t_ = t;
  if (follow_ && !editable_) pipe_->centreCameraOn(drawnState());
  placeOverlays();
  requestFrame(liveDrag_ ? dragSampling_ : fullSampling_);
  requestRender();
}

void PlateView::setLiveDrag(bool on) {
  if (on == liveDrag_) return;
  liveDrag_ = on;
  if (on) return;
  requestFrame(fullSampling_);  // in full now
  requestRender();
}

void PlateView::showStateNow(const VecX& e, double t) {
  e_ = e;
  t_ = t;
  placeHandles();
  const long serial = requestFrame(fullSampling_);  // later frames than this one…
  (void)serial;
  pipe_->show(*pipe_->prepare(e, t, fullSampling_, geometry_), false);
  pipe_->setArrows(drawnState());
  if (pendingFit_) {
    fitShown();
    pendingFit_ = false;
  }
  requestRender();
}

void PlateView::setBodies(const render::BodySet& set) {
  pipe_->setBodies(set);
  bodies_.resize(0);
  showBodies(VecX());
}

void PlateView::showBodies(const VecX& q) {
  render::BodyMarks* b = pipe_->bodies();
  if (!b) return;
  bodies_ = q.size() ? q : b->set().initial();
  b->place(bodies_);
  requestRender();
}

void PlateView::fitShown() {
  const std::vector<VecX> shown{drawnState()};
  render::BodyMarks* b = pipe_->bodies();
  if (!b || bodies_.size() == 0) return pipe_->fitCamera(shown);
  std::array<double, 6> box = pipe_->statesBounds(shown);
  const std::array<double, 6> c = b->set().bounds(bodies_);
  for (int k = 0; k < 3; ++k) {
    box[2 * k] = std::min(box[2 * k], c[2 * k]);
    box[2 * k + 1] = std::max(box[2 * k + 1], c[2 * k + 1]);
  }
  pipe_->fitCamera(box);
}

bool PlateView::waitForFrame(int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < timeoutMs) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    if (sampler_->finished() == sampler_->requested() && !sampler_->untaken()) {
      QApplication::processEvents();
      if (renderNow()) return true;  // else the window is not exposed yet
    }
  }
  return false;
}

void PlateView::takeFrame() {
  const auto r = sampler_->take();
  if (!r || !r->frame) return requestRender();  // the handles may have moved
  pipe_->show(*r->frame, false);                // the arrows follow e_, which may be newer than the frame
  pipe_->setArrows(drawnState());
  stats_.lastSampleSeconds = r->seconds;
  stats_.sampleSecondsTotal += r->seconds;
  stats_.lastSampling = r->sampling;
  unpaintedFrameAt_ = r->requestedAt;
  ++stats_.framesShown;
  if (pendingFit_) {  // fit the camera once, then leave it to the user
    fitShown();
    pendingFit_ = false;
  }
  // Queued, not drawn here: the mouse moves waiting now go first, so that the worker samples
  // the next step while this one is drawn (drawing here halved the frame rate on 32 × 32).
  requestRender();
}

void PlateView::setThickness(double factor) {
  geometry_.thickness = factor > 0 ? factor : 0;
  requestFrame(fullSampling_);
  requestRender();
}

void PlateView::setDeformationScale(double scale) {
  if (!(scale > 0)) throw std::invalid_argument("the deformation scale must be > 0");
  geometry_.deformationScale = scale;
  placeOverlays();
  requestFrame(fullSampling_);
  requestRender();
}

void PlateView::setNodeLabels(bool on) {
  pipe_->marks().setNodeLabels(on);
  pipe_->setArrows(drawnState());
  requestRender();
}

void PlateView::setConstraintSymbols(bool on) {
  pipe_->marks().setConstraints(on);
  pipe_->setArrows(drawnState());
  requestRender();
}

void PlateView::setLoadSymbols(bool on) {
  pipe_->marks().setLoads(on);
  pipe_->setArrows(drawnState());
  requestRender();
}

void PlateView::setColorMap(const std::string& name) {
  pipe_->setColorMap(name);
  requestRender();
}

void PlateView::setEditable(bool on) { editable_ = on; }

void PlateView::setArrowFactor(double f) {
  pipe_->setArrowFactor(f);
  pipe_->setArrows(drawnState());
  placeHandles();
  requestRender();
}

void PlateView::setEdgesVisible(bool on) {
  pipe_->setEdgesVisible(on);
  requestRender();
}

void PlateView::markElement(int el) {
  el = el >= 0 && el < model_.mesh.elementCount() ? el : -1;
  if (el == markedElement_) return;
  markedElement_ = el;
  placeMarker();
  requestRender();
}

void PlateView::placeMarker() {
  if (markedElement_ < 0) return overlay_->setMarker(nullptr);
  const Vec3 c = materialPosition(model_, drawnState(), markedElement_, 0.5, 0.5, 0.0);
  overlay_->setMarker(&c);
}

void PlateView::setHandlesVisible(bool on) {
  overlay_->setVisible(on);
  requestRender();
}

void PlateView::setSelectedNode(int node) {
  overlay_->setSelected(node >= 0 ? HandleId{node, 0}.index() : -1);
  requestRender();
}

void PlateView::setField(const std::string& field) {
  pipe_->setField(field);
  pipe_->setAnnotation(t_);
  requestRender();
}

void PlateView::setCameraPreset(const std::string& name) {
  pipe_->setCameraPreset(name);
  fitView();
}

void PlateView::fitView() {
  fitShown();
  requestRender();
}

ViewProjection PlateView::viewProjection() const {
  const double w = std::max(1, width()), h = std::max(1, height());
  return ViewProjection::fromRowMajor(pipe_->worldToClip(w / h), w, h);
}

QPointF PlateView::handleScreenPosition(int node, int vector) const {
  const VecX d = drawnState();
  const Vec3 r = d.segment<3>(positionIndex(node));
  const Vec3 p = vector == 0 ? r : Vec3(r + pipe_->arrowScale() * d.segment<3>(coordinateIndex(node, vector)));
  const Eigen::Vector3d s = project(viewProjection(), p);
  return {s.x(), s.y()};
}

HandleId PlateView::pick(const QPointF& p) const {
  const std::vector<Vec3> pos = handlePositions(drawnState(), model_.mesh.nodeCount(), pipe_->arrowScale());
  const int i = pickNearest(viewProjection(), pos, p.x(), p.y(), kPickRadius);
  if (i < 0) return {};
  return HandleId::at(i);
}

void PlateView::setHover(HandleId h, const QPointF& globalPos) {
  const bool changed = h.node != hover_.node || h.vector != hover_.vector;
  hover_ = h;
  overlay_->setHighlight(h.valid() ? h.index() : -1);
  hoverText_ = h.valid() ? QString::fromStdString(handleDescription(model_, e_, h)) : QString();
  if (h.valid()) QToolTip::showText(globalPos.toPoint(), hoverText_, this);
  else if (changed) QToolTip::hideText();
  if (changed) requestRender();
}

void PlateView::placeDragLabel(const QPointF& p) {
  // Right of the mouse and above it, or left of it (or below it) where it would not fit: about
  // 7.5 pixels a character at the label's 13-point font.
  const double dpr = surface_->devicePixelRatio();
  const double textWidth = 7.5 * hoverText_.size() + 12, textHeight = 22;
  const bool left = p.x() + 16 + textWidth > width() && p.x() - 16 - textWidth >= 0;
  const double x = left ? p.x() - 16 : p.x() + 16;
  const double up = height() - p.y() + 12;  // VTK's y goes up from the bottom
  const double y = up + textHeight > height() ? height() - p.y() - 12 - textHeight : up;
  // Its text changes at most 10 times a second (each change is rasterized again; the status line
  // has every value), its place at every move.
  if (labelText_.isEmpty() || !labelClock_.isValid() || labelClock_.elapsed() >= 100) {
    labelText_ = hoverText_;
    labelClock_.start();
  }
  overlay_->setLabel(labelText_.toStdString(), x * dpr, y * dpr, left);
}

void PlateView::forward(QMouseEvent* e, unsigned long vtkEvent) {
  const double dpr = surface_->devicePixelRatio();
  const QPointF p = e->position();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
                                        (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, e);
  requestRender();
}

void PlateView::mousePressEvent(QMouseEvent* e) {
  if (mouseHook_ && mouseHook_->viewMouse(0, e)) return;
  if (e->button() == Qt::LeftButton) {
    const HandleId h = pick(e->position());
    if (h.valid()) {
      emit nodePicked(h.node);
      overlay_->setSelected(HandleId{h.node, 0}.index());
      const auto free = freeComponents(model_, h.node, h.vector);
      if (!editable_) {
        emit dragRefused(kRunShownRefusal);
      } else if (geometry_.deformationScale != 1) {
        emit dragRefused("the deformation is drawn scaled: set View → Deformation scale to ×1 to drag");
      } else if (!(free[0] || free[1] || free[2])) {
        emit dragRefused(QString::fromStdString(handleDescription(model_, e_, h)));
      } else {
        drag_ = h;
        dragFrom_ = e->position();
        dragAnchor_ = e_.segment<3>(positionIndex(h.node));
        dragVector0_ = e_.segment<3>(coordinateIndex(h.node, h.vector));
        QToolTip::hideText();  // the readout is drawn in the view while dragging
        hoverText_ = QString::fromStdString(handleDescription(model_, e_, h));
        placeDragLabel(e->position());
        pipe_->holdRange(true);  // refitted on release
        emit dragStarted(h.node, h.vector);
      }
      requestRender();
      return;  // a handle, not the camera
    }
  }
  forward(e, e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonPressEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonPressEvent
                                              : vtkCommand::MiddleButtonPressEvent);
}

void PlateView::mouseMoveEvent(QMouseEvent* e) {
  if (mouseHook_ && mouseHook_->viewMouse(1, e)) return;
  if (drag_.valid()) {
    const ViewProjection vp = viewProjection();
    const QPointF p = e->position();
    Vec3 v;
    if (drag_.vector == 0) {
      v = axis_ >= 0 ? dragAlongAxis(vp, dragAnchor_, axis_, dragFrom_.x(), dragFrom_.y(), p.x(), p.y())
                     : dragInViewPlane(vp, dragAnchor_, dragFrom_.x(), dragFrom_.y(), p.x(), p.y());
    } else {
      v = dragGradient(vp, dragAnchor_, dragVector0_, pipe_->arrowScale(), p.x(), p.y(),
                       e->modifiers() & Qt::ShiftModifier, e->modifiers() & Qt::ControlModifier);
    }
    const Vec3 before = drag_.vector == 0 ? dragAnchor_ : dragVector0_;
    v = keepFixed(freeComponents(model_, drag_.node, drag_.vector), before, v);
    e_.segment<3>(coordinateIndex(drag_.node, drag_.vector)) = v;
    const std::vector<Vec3> pos = handlePositions(e_, model_.mesh.nodeCount(), pipe_->arrowScale());
    for (int q = 0; q < kVectorsPerNode; ++q)
      overlay_->move(nodalColumn(drag_.node, q), pos[nodalColumn(drag_.node, q)]);
    pipe_->setArrows(e_);
    requestFrame(dragSampling_);
    hoverText_ = QString::fromStdString(handleDescription(model_, e_, drag_));
    placeDragLabel(p);
    emit vectorDragged(drag_.node, drag_.vector, v.x(), v.y(), v.z());
    // No frame now: the handles and arrows are drawn with the recolored surface when the worker
    // has sampled it (takeFrame), one frame per move instead of two.
    return;
  }
  if (e->buttons() == Qt::NoButton) setHover(pick(e->position()), e->globalPosition());
  forward(e, vtkCommand::MouseMoveEvent);
}

void PlateView::mouseReleaseEvent(QMouseEvent* e) {
  if (mouseHook_ && mouseHook_->viewMouse(2, e)) return;
  if (drag_.valid() && e->button() == Qt::LeftButton) {
    const HandleId h = drag_;
    drag_ = {};
    overlay_->setLabel("", 0, 0);
    labelText_.clear();
    pipe_->holdRange(false);
    requestFrame(fullSampling_);  // in full now
    emit dragFinished(h.node, h.vector);
    requestRender();
    return;
  }
  forward(e, e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonReleaseEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonReleaseEvent
                                              : vtkCommand::MiddleButtonReleaseEvent);
}

void PlateView::wheelEvent(QWheelEvent* e) {
  interactor_->InvokeEvent(
      e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, e);
  if (!drag_.valid()) setHover(pick(e->position()), e->globalPosition());  // the handles moved under the mouse
  requestRender();
}

void PlateView::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_X: axis_ = 0; return;
    case Qt::Key_Y: axis_ = 1; return;
    case Qt::Key_Z:
      if (e->modifiers() & Qt::ControlModifier) break;  // Ctrl+Z is undo
      axis_ = 2;
      return;
    case Qt::Key_F: fitView(); return;
    default: break;
  }
  QWidget::keyPressEvent(e);
}

void PlateView::keyReleaseEvent(QKeyEvent* e) {
  if (!e->isAutoRepeat() && ((e->key() == Qt::Key_X && axis_ == 0) || (e->key() == Qt::Key_Y && axis_ == 1) ||
                             (e->key() == Qt::Key_Z && axis_ == 2))) {
    axis_ = -1;
    return;
  }
  QWidget::keyReleaseEvent(e);
}

void PlateView::leaveEvent(QEvent* e) {
  if (!drag_.valid()) setHover({}, QPointF());
  QWidget::leaveEvent(e);
}

}  // namespace ancf::ui
