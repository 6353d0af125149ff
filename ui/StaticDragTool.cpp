// The static drag in the window (StaticDragTool.hpp).
#include "StaticDragTool.hpp"

#include <QMainWindow>
#include <QMouseEvent>
#include <QShortcut>

#include "ForceArrow.hpp"
#include "Manipulation.hpp"
#include "ModelMarks.hpp"

namespace ancf::ui {

namespace {

QString vec(const Vec3& v, int digits) {
  return QString("(%1, %2, %3)").arg(v.x(), 0, 'g', digits).arg(v.y(), 0, 'g', digits).arg(v.z(), 0, 'g', digits);
}

}  // namespace

StaticDragTool::StaticDragTool(PlateView* view, const Model& model, std::function<bool()> available, QObject* parent)
    : QObject(parent), view_(view), model_(model), available_(std::move(available)), next_(view->mouseHook()) {
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, [this] {
    take();
    if (releasing_ && worker_.idle()) finish();
  });
  view->setMouseHook(this);
}

StaticDragTool* StaticDragTool::install(PlateView* view, const Model& model, std::function<bool()> available,
                                        QMainWindow* window) {
  auto* tool = new StaticDragTool(view, model, std::move(available), window);
  auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), window);
  connect(esc, &QShortcut::activated, tool, [tool] {
    if (tool->dragging()) tool->cancel();
  });
  return tool;
}

StaticDragTool::~StaticDragTool() {
  worker_.end();
  arrow_.reset();  // before the view (its renderer is kept alive by the arrow)
  if (PlateView* v = view_.data(); v && v->mouseHook() == this) v->setMouseHook(next_);
}

bool StaticDragTool::available() const {
  if (available_ && available_()) return true;
  const PlateView* v = view_.data();
  if (!v) return false;
  for (const Kept& k : kept_)
    if (k.e == v->state()) return true;
  return false;
}

bool StaticDragTool::viewMouse(int phase, QMouseEvent* e) {
  const QPointF p = e->position();
  if (mouse(phase, p.x(), p.y(), e->button() == Qt::LeftButton, e->modifiers() & Qt::ControlModifier,
            e->modifiers() & Qt::ShiftModifier))
    return true;
  return next_ && next_->viewMouse(phase, e);
}

bool StaticDragTool::mouse(int phase, double x, double y, bool leftButton, bool ctrl, bool shift) {
  PlateView* const v = view_.data();
  if (!v) return false;
  if (phase == 0) {
    if (dragging() || !leftButton || ctrl || v->deformationScale() != 1 || !available()) return false;
    const VecX& e = v->state();
    if (e.size() != model_.dofCount()) return false;
    const ViewProjection vp = v->viewProjection();
    const int i = pickNearest(vp, handlePositions(e, model_.mesh.nodeCount(), v->pipeline().arrowScale()), x, y,
                              PlateView::kPickRadius);
    if (i < 0) return false;
    const HandleId h = HandleId::at(i);
    const auto free = freeComponents(model_, h.node, 0);
    if (h.vector != 0 || !(free[0] || free[1] || free[2])) return false;  // the view says why not
    before_ = e;
    held_.clear();
    for (const Kept& k : kept_)
      if (k.e == e) held_ = k.held;
    node_ = h.node;
    releasing_ = false;
    anchor_ = e.segment<3>(positionIndex(node_));
    fromX_ = x, fromY_ = y;
    shown_ = nullptr;
    largestReaction_ = 0;
    worker_.begin(model_, e, node_, held_);
    v->setLiveDrag(true);  // the equilibria drawn at the drag's sampling, in full at the end
    timer_.start();
    emit message(QString("dragging %1: the equilibrium follows (Shift on release or Esc: spring back)")
                     .arg(QString::fromStdString(nodeName(model_, node_))));
    return true;
  }
  if (!dragging()) return false;
  if (phase == 1) {
    if (!releasing_) {
      const ViewProjection vp = v->viewProjection();
      const int axis = v->heldAxis();
      const Vec3 p = axis >= 0 ? dragAlongAxis(vp, anchor_, axis, fromX_, fromY_, x, y)
                               : dragInViewPlane(vp, anchor_, fromX_, fromY_, x, y);
      worker_.moveTo(keepFixed(freeComponents(model_, node_, 0), anchor_, p));
    }
    return true;
  }
  if (!leftButton) return true;
  if (shift) {
    cancel();
    return true;
  }
  releasing_ = true;
  if (worker_.idle()) finish();  // else once the newest target is solved (take)
  return true;
}

void StaticDragTool::take() {
  const std::shared_ptr<const DragSolution> s = worker_.newest();
  if (s && s != shown_) {
    shown_ = s;
    ++equilibriaShown_;
    if (PlateView* v = view_.data()) v->showState(s->e, 1.0);
    if (dragging()) showReaction(*s);
    emit message(readout(model_, *s));
  }
}

double StaticDragTool::reactionArrowLength() const { return 1.5 * render::markScale(model_); }

void StaticDragTool::showReaction(const DragSolution& s) {
  PlateView* const v = view_.data();
  if (!v) return;
  if (!arrow_) arrow_ = std::make_unique<ForceArrow>(v->pipeline().renderer(), Vec3(0.55, 0.15, 0.8));
  largestReaction_ = std::max(largestReaction_, s.reaction.norm());
  arrow_->place(forceArrowGeometry(s.position, s.reaction, largestReaction_, reactionArrowLength(), "R"));
  v->requestRender();
}

void StaticDragTool::hideReaction() {
  if (!arrow_) return;
  arrow_.reset();
  if (PlateView* v = view_.data()) v->requestRender();
}

void StaticDragTool::finish() {
  releasing_ = false;
  take();  // the newest (the worker is idle: it is the last)
  timer_.stop();
  worker_.end();
  if (PlateView* v = view_.data()) v->setLiveDrag(false);
  hideReaction();
  const int node = node_;
  node_ = -1;
  releasing_ = false;
  if (!shown_) {  // nothing solved (the first solve failed): nothing to keep
    if (PlateView* v = view_.data()) v->showState(before_, 1.0);
    return;
  }
  Kept k{shown_->e, held_};
  k.held.push_back({node, shown_->position});
  kept_.push_back(std::move(k));
  emit kept(before_, shown_->e, node);
}

void StaticDragTool::cancel() {
  if (!dragging()) return;
  timer_.stop();
  worker_.end();
  if (PlateView* v = view_.data()) v->setLiveDrag(false);
  hideReaction();
  node_ = -1;
  releasing_ = false;
  shown_ = nullptr;
  if (PlateView* v = view_.data()) v->showState(before_, 1.0);
  emit message("sprang back: the drag is not kept");
}

QString StaticDragTool::readout(const Model& m, const DragSolution& s) {
  QString text = QString("%1 at %2 m: reaction %3 N, |R| = %4 N")
                     .arg(QString::fromStdString(nodeName(m, s.node)), vec(s.position, 6), vec(s.reaction, 4))
                     .arg(s.reaction.norm(), 0, 'g', 4);
  if (!s.error.empty()) return text + "; " + QString::fromStdString(s.error);
  if (!s.reached) return text + " (on the way)";
  return text + QString(" (%1 Newton iterations, %2 substeps)").arg(s.report.newtonIterations).arg(s.report.substeps);
}

}  // namespace ancf::ui
