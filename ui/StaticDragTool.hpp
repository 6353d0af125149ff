// The static drag in the window (issue 19): where a static scene's equilibrium is shown, a left
// drag on a node's dot prescribes that node's position (in the view plane through it; X, Y or Z
// held: along that axis) and the
// equilibrium is re-solved live from the last one on StaticDragWorker's thread; the view shows
// the newest equilibrium (its fields follow), the reaction at the node as an arrow from it with
// its value in N (ForceArrow: 1.5 render::markScale() long for the largest reaction of the drag),
// and the status line the node's position and the reaction. The arrow goes at release or spring back.
// Release keeps the equilibrium (kept(): MainWindow makes it an undoable edit of the shape, and a
// later drag from it holds the nodes dragged before where they were left); Shift on release, or
// Esc during the drag, lets it spring back to the state before the drag. Other gestures (the
// pull's Ctrl+drag, arrow tips, the camera) go on to the view's previous mouse hook and the view.
#pragma once
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <functional>
#include <memory>
#include <vector>

#include "PlateView.hpp"
#include "StaticDragWorker.hpp"

class QMouseEvent;
class QMainWindow;

namespace ancf::ui {

class ForceArrow;

class StaticDragTool : public QObject, public PlateView::MouseHook {
  Q_OBJECT
 public:
  /// model: the scene's (outlives the tool); available: whether the state shown is the scene's
  /// equilibrium (a finished static run's last frame); an equilibrium kept by this tool is too.
  StaticDragTool(PlateView* view, const Model& model, std::function<bool()> available, QObject* parent);
  /// Made for window's view, after the view's other mouse hook (which gets what this one does
  /// not take); Esc in the window springs back; its messages in `say`.
  static StaticDragTool* install(PlateView* view, const Model& model, std::function<bool()> available,
                                 QMainWindow* window);
  ~StaticDragTool() override;
  bool viewMouse(int phase, QMouseEvent* e) override;
  /// phase 0 press, 1 move, 2 release (view pixels); shift: on release, spring back.
  bool mouse(int phase, double x, double y, bool leftButton, bool ctrl, bool shift);
  /// Spring back now (Esc): the state before the drag is shown again; nothing is kept.
  void cancel();
  bool dragging() const { return node_ >= 0; }
  /// A plain drag of a node solves the equilibrium now.
  bool available() const;
  StaticDragWorker& worker() { return worker_; }
  /// The newest equilibrium shown (null before the first of this drag) and its reaction [N].
  std::shared_ptr<const DragSolution> shown() const { return shown_; }
  /// Equilibria shown in the view since the tool was made.
  long equilibriaShown() const { return equilibriaShown_; }
  /// The reaction's arrow in the view while a drag shows an equilibrium (null otherwise).
  const ForceArrow* reactionArrow() const { return arrow_.get(); }
  /// The length of the arrow of the drag's largest reaction [m]: 1.5 render::markScale().
  double reactionArrowLength() const;
  /// The readout of a solution: where the node is, the reaction, the Newton iterations.
  static QString readout(const Model& m, const DragSolution& s);

 signals:
  void message(const QString& text);
  /// Release kept the equilibrium `after` of a drag that started from `before`.
  void kept(const VecX& before, const VecX& after, int node);

 private:
  void take();
  void finish();
  struct Kept {
    VecX e;
    std::vector<HeldNode> held;
  };
  QPointer<PlateView> view_;
  const Model& model_;
  std::function<bool()> available_;
  PlateView::MouseHook* next_ = nullptr;
  StaticDragWorker worker_;
  QTimer timer_;  ///< takes the newest equilibrium (60 per second) while a drag is on
  int node_ = -1;
  bool releasing_ = false;  ///< released: keep once the newest target is solved
  VecX before_;
  std::vector<HeldNode> held_;
  Vec3 anchor_ = Vec3::Zero();
  double fromX_ = 0, fromY_ = 0;
  std::shared_ptr<const DragSolution> shown_;
  long equilibriaShown_ = 0;
  std::vector<Kept> kept_;             ///< equilibria kept, with the nodes held in each
  std::unique_ptr<ForceArrow> arrow_;  ///< the reaction, while a drag shows an equilibrium
  double largestReaction_ = 0;         ///< the largest |R| of this drag [N]
  void showReaction(const DragSolution& s);
  void hideReaction();
};

}  // namespace ancf::ui
