// The pull in the window: Ctrl+drag on the plate while a run is shown running or paused grabs
// the material point under the mouse (Pull.hpp's PullGesture, the spring by the model at the
// strength of the slider) and posts start, move and release to the solver's worker, which takes
// them between two steps; a rubber band from the grabbed point to the spring's target and the
// force in N (the spring's, at the frame shown; the newest snapshot's with the damper) are drawn
// in the view. MainWindow wires it: the view's mouse hook, the slider in the Analysis toolbar.
#pragma once
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <memory>
#include <optional>

#include "PlateView.hpp"
#include "Pull.hpp"

class QMouseEvent;
class QMainWindow;
class QSlider;
class QToolBar;
class QWidget;

namespace ancf::ui {

class SolverWorker;
class PullBand;

class PullTool : public QObject, public PlateView::MouseHook {
  Q_OBJECT
 public:
  PullTool(PlateView* view, SolverWorker& worker, QWidget* parent);
  /// Made for window's view and worker, its slider added to tools, its messages in the window's
  /// status bar.
  static PullTool* install(PlateView* view, SolverWorker& worker, QToolBar* tools, QMainWindow* window);
  ~PullTool() override;
  /// The strength slider (log scale, PullSpringRule::kMinStrength … kMaxStrength, 1 in the middle).
  QSlider* strengthSlider() const { return slider_; }
  /// The strength the slider says (1: the spring at 0.1 of the stable frequency bound).
  double strength() const;
  void setStrength(double s);
  /// The mouse, before the view's handles and camera: true where the pull took the event.
  /// phase: 0 press, 1 move, 2 release; pixels in the view's widget coordinates.
  bool mouse(int phase, double x, double y, bool ctrl, bool leftButton);
  bool viewMouse(int phase, QMouseEvent* e) override;
  bool active() const { return gesture_ && gesture_->active(); }
  const PullGesture* gesture() const { return gesture_.get(); }
  /// The force drawn beside the band [N] (the newest snapshot's while it has the pull).
  Vec3 shownForce() const { return force_; }

 signals:
  /// A sentence for the status line (grabbed what, with which spring).
  void message(const QString& text);

 private:
  void refresh();
  QPointer<PlateView> view_;  ///< null once the view is destroyed (it may go before this tool)
  SolverWorker& worker_;
  QSlider* slider_;
  QTimer timer_;  ///< redraws the band while a pull is held (30 per second)
  std::unique_ptr<PullGesture> gesture_;
  std::unique_ptr<PullBand> band_;
  Vec3 force_ = Vec3::Zero();
};

}  // namespace ancf::ui
