// The native window of PlateView (see PlateWindow.hpp).
#include "PlateWindow.hpp"

#include <QApplication>
#include <QEvent>

#include "PlateView.hpp"

namespace ancf::ui {

PlateWindow::PlateWindow(PlateView* view) : view_(view) { setSurfaceType(QWindow::OpenGLSurface); }

bool PlateWindow::event(QEvent* e) {
  switch (e->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Leave:
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::DragLeave:
    case QEvent::Drop:
      // The window lies exactly over the view: positions are the view's. Keys the view does not
      // take, and a scene dropped here, go on from it to the main window as from any widget.
      QApplication::sendEvent(view_, e);
      return true;
    default: return QWindow::event(e);
  }
}

void PlateWindow::exposeEvent(QExposeEvent*) {
  // Coalesced: without a compositor, a tooltip that follows a drag over the window exposes a
  // part of it at every move.
  if (isExposed()) view_->requestRender();
}

void PlateWindow::resizeEvent(QResizeEvent*) { view_->requestRender(); }

}  // namespace ancf::ui
