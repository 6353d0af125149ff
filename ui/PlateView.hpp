// The plate scene (render::SurfacePipeline) in a Qt6 widget. VTK draws through a
// vtkGenericOpenGLRenderWindow into a native OpenGL window (PlateWindow) that fills the widget,
// with a context of its own: a frame is drawn on request (requestRender, coalesced) or at once
// (renderNow), straight into the window's back buffer, then swapped. (A QOpenGLWidget costs a
// framebuffer copy and a composition of the whole top-level window per frame: half of each frame
// on llvmpipe.) VTK's make-current callback only switches the OpenGL context.
//
// Direct manipulation: every node and the tip of each of its gradient arrows is a handle
// (render::HandleOverlay). Hover highlights one and shows a tooltip (while dragging, the same
// readout is drawn in the view beside the mouse); a left drag on a node moves
// r in the view plane (X, Y or Z held: along that axis), on an arrow tip swings the gradient on
// a sphere around the node (Shift: its length only; Ctrl: snapped to 0.05). Coordinates fixed by
// a constraint do not move. Elsewhere the mouse goes to a VTK trackball (rotate, Shift+drag pan,
// wheel zoom). The surface is sampled on a worker (FrameSampler): coarser while dragging, in
// full on release; a drag step is drawn once, when its recolored surface arrives, with the
// handles and arrows where the mouse put them.
#pragma once
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QWidget>
#include <chrono>
#include <memory>
#include <optional>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include "FrameSampler.hpp"
#include "BodyMarks.hpp"
#include "HandleOverlay.hpp"
#include "Manipulation.hpp"
#include "ModelMarks.hpp"
#include "SurfacePipeline.hpp"

class QOpenGLContext;
class QWindow;

namespace ancf::ui {

class PlateWindow;

/// The OpenGL format VTK 9.1 needs (3.2 core, depth and stencil); call before QApplication.
void useVtkSurfaceFormat();

class PlateView : public QWidget {
  Q_OBJECT
 public:
  PlateView(const Model& model, render::RenderOptions options, QWidget* parent = nullptr);
  ~PlateView() override;
  /// Show coordinates e at time t: handles and arrows at once, the surface when the worker has
  /// sampled it (in full).
  void showState(const VecX& e, double t);
  /// A tool drives the shape shown (the static drag, the pull): while on, showState samples at
  /// dragSampling() (adapted to the frames' latency as a handle drag is); off, the shape shown
  /// is sampled in full again.
  void setLiveDrag(bool on);
  bool liveDrag() const { return liveDrag_; }
  /// The same, sampled here and now (exports, tests).
  void showStateNow(const VecX& e, double t);
  /// Draw the rigid bodies and joints of a multibody scene (render::BodyMarks; nothing for a
  /// scene without them), where they are at t = 0 until showBodies.
  void setBodies(const render::BodySet& set);
  /// The bodies at their coordinates q (a run's State::bodies.q; empty: where they are at t = 0).
  void showBodies(const VecX& q);
  /// Wait (processing events) until the newest requested frame is on screen; false on timeout.
  bool waitForFrame(int timeoutMs = 10000);
  /// Draw a frame soon (once for any number of requests before it), or now: VTK's render, then
  /// the buffer swap. renderNow returns false (and draws nothing) while the window is not exposed.
  void requestRender();
  bool renderNow();
  /// The view as an image: the scene rendered now and read back from VTK's framebuffer (also
  /// when the window is hidden).
  QImage grabFramebuffer();
  /// The native window the scene is drawn in; real mouse and key events arrive there.
  QWindow* nativeWindow() const;
  render::SurfacePipeline& pipeline() { return *pipe_; }
  const VecX& state() const { return e_; }
  /// Whether handles can be dragged (the editable shape is shown, not a frame of a run).
  void setEditable(bool on);
  bool editable() const { return editable_; }
  /// Mark element el (−1: none) with a red square at its centre, following the shape shown
  /// (an inverted element).
  void markElement(int el);
  int markedElement() const { return markedElement_; }
  /// Arrow length: factor × a quarter of the largest element side per unit gradient (handles follow).
  void setArrowFactor(double factor);
  void setEdgesVisible(bool on);
  /// Show or hide the handles (a movie hides them).
  void setHandlesVisible(bool on);
  /// View options. Thickness: 0 the mid-surface, else the top and bottom faces and side walls with
  /// the thickness × factor. Deformation scale: the shape drawn as e0 + s (e − e0) (a small
  /// deflection made visible; the handles follow the drawn shape and cannot be dragged unless
  /// s = 1). Node labels, constraint symbols, load symbols (render::ModelMarks). The color map:
  /// "auto" or a name of render::colorMapNames().
  void setThickness(double factor);
  void setDeformationScale(double scale);
  double deformationScale() const { return geometry_.deformationScale; }
  const render::FrameGeometry& geometry() const { return geometry_; }
  void setNodeLabels(bool on);
  void setConstraintSymbols(bool on);
  void setLoadSymbols(bool on);
  void setColorMap(const std::string& name);
  /// The state as drawn (e with the deformation scale applied).
  VecX drawnState() const;
  /// Mark a node as selected (−1: none), as the table's selected row.
  void setSelectedNode(int node);
  /// Color by another field (each frame holds every field: nothing is sampled again).
  void setField(const std::string& field);
  /// Fit the camera to the shape shown.
  void fitView();
  /// iso, top, front, side: the camera direction, then fit.
  void setCameraPreset(const std::string& name);
  /// Keep the plate in view during a run (the camera moves with the centre of the nodes).
  void setFollow(bool on) { follow_ = on; }
  bool follows() const { return follow_; }
  /// The legend of the handles' colors (the grey squares named where there are any), for the
  /// window to place beside the view (hidden until it does; a child of the view until then).
  QLabel* legend() const { return legend_; }
  /// The camera as a projection to widget pixels, and where handle (node, vector) is on screen.
  ViewProjection viewProjection() const;
  QPointF handleScreenPosition(int node, int vector) const;
  HandleId hovered() const { return hover_; }
  /// A filter of the mouse before the handles and the camera (the pull, PullTool): phase 0
  /// press, 1 move, 2 release; returns true where it took the event. Not owned (null: none).
  struct MouseHook {
    virtual bool viewMouse(int phase, QMouseEvent* e) = 0;

   protected:
    ~MouseHook() = default;
  };
  void setMouseHook(MouseHook* hook) { mouseHook_ = hook; }
  MouseHook* mouseHook() const { return mouseHook_; }
  /// The axis a node drag follows while X, Y or Z is held (0, 1, 2), or −1 (the view plane).
  int heldAxis() const { return axis_; }
  /// How near the mouse a handle is picked [pixels].
  static constexpr double kPickRadius = 9;
  QString hoverText() const { return hoverText_; }
  /// Samples per element edge while dragging: at first about 10k points in all (≤ the full
  /// sampling), then adapted to the machine: one less (down to 2, and only while a frame has
  /// more than 4000 points) while the mean time from a mouse move to its recolored frame on
  /// screen exceeds 40 ms, one more (up to the full sampling) while it is under 20 ms; kept
  /// from drag to drag.
  int dragSampling() const { return dragSampling_; }
  /// Take the latency of one drag frame into the adaptation above (called as each is shown).
  void adaptDragSampling(double latency);
  /// Latency of the recolored frames painted so far: from the request (the mouse move, the
  /// snapshot) to the buffer swap of the frame that first showed it [s]; resetLatency clears.
  struct Latency {
    long frames = 0;
    double sum = 0, max = 0;
  };
  /// What the benchmarks read (bench_gui): the view's telemetry in one value.
  struct Stats {
    double lastSampleSeconds = 0;   ///< sampling time of the last frame shown [s]
    double sampleSecondsTotal = 0;  ///< the sampling time of every frame shown so far [s]
    int lastSampling = 0;           ///< its samples per element edge
    long framesShown = 0;           ///< recolored frames shown
    double lastPaintSeconds = 0;    ///< the last VTK render, without the swap [s]
    double paintSecondsTotal = 0;   ///< every render so far [s]
    long paints = 0;                ///< frames drawn
    Latency latency;
  };
  const Stats& stats() const { return stats_; }
  void resetLatency() { stats_.latency = {}; }

 signals:
  void dragStarted(int node, int vector);
  /// During a drag: vector (0 r, 1 r_x, 2 r_y, 3 r_z) of node now has this value.
  void vectorDragged(int node, int vector, double x, double y, double z);
  void dragFinished(int node, int vector);
  /// A handle was clicked or grabbed (also when not editable).
  void nodePicked(int node);
  /// A drag was refused (a fixed handle, or a frame of a run is shown), with the reason.
  void dragRefused(const QString& why);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  friend class PlateWindow;
  /// Create the context and initialize VTK in it (the first frame); make it current.
  bool makeCurrent();
  /// VTK's window and interactor at the native window's size in device pixels.
  void syncSize();
  void renderVtk();
  void forward(QMouseEvent* e, unsigned long vtkEvent);
  /// The drag's readout (hoverText) beside the mouse at p (view pixels), drawn in the view.
  void placeDragLabel(const QPointF& p);
  QString labelText_;  ///< the readout's text on screen
  QElapsedTimer labelClock_;
  /// Show the sampler's newest frame (queued from its thread, by name).
  Q_INVOKABLE void takeFrame();
  void placeHandles();
  HandleId pick(const QPointF& p) const;
  void setHover(HandleId h, const QPointF& globalPos);
  std::unique_ptr<render::SurfacePipeline> pipe_;
  std::unique_ptr<render::HandleOverlay> overlay_;
  const Model& model_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  PlateWindow* surface_ = nullptr;  ///< owned by its container, a child of this widget
  std::unique_ptr<QOpenGLContext> context_;
  bool renderPending_ = false;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool pendingFit_ = true;
  VecX e_;
  double t_ = 0;
  render::FrameGeometry geometry_;
  /// Request a frame of the state shown (with the view's geometry) in full or drag sampling.
  long requestFrame(int sampling);
  /// Handles, arrows, marks and the marker on the drawn state.
  void placeOverlays();
  bool editable_ = true;
  bool follow_ = false;
  bool liveDrag_ = false;
  int markedElement_ = -1;
  void placeMarker();
  VecX bodies_;  ///< the bodies' coordinates drawn (empty: no bodies)
  /// Fit the camera to the drawn shape and the bodies.
  void fitShown();
  int fullSampling_ = 9, dragSampling_ = 9, maxDragSampling_ = 9;
  static constexpr double kSlowDrag = 0.040, kFastDrag = 0.020;  ///< [s], see dragSampling()
  double dragLatency_ = 0;
  int dragFramesAtLevel_ = 0;
  // The drag in progress.
  HandleId drag_, hover_;
  QPointF dragFrom_;
  Vec3 dragAnchor_, dragVector0_;
  int axis_ = -1;  ///< X, Y or Z held: 0, 1, 2
  QString hoverText_;
  Stats stats_;
  QLabel* legend_ = nullptr;
  void updateLegend();
  std::optional<std::chrono::steady_clock::time_point> unpaintedFrameAt_;
  MouseHook* mouseHook_ = nullptr;
  std::unique_ptr<FrameSampler> sampler_;  ///< last: stopped first
};

}  // namespace ancf::ui
