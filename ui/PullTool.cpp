// The pull in the window (PullTool.hpp): the gesture, the mailbox, the rubber band.
#include "PullTool.hpp"

#include <QMainWindow>
#include <QMouseEvent>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <cmath>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkLineSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "ForceArrow.hpp"
#include "Format.hpp"
#include "PlateView.hpp"
#include "SolverWorker.hpp"
#include "StableStep.hpp"

namespace ancf::ui {

/// The rubber band (an orange line from the grabbed point to the target) and its force label.
class PullBand {
 public:
  explicit PullBand(vtkRenderer* renderer) : renderer_(renderer) {  // kept alive by the band
    line_->SetResolution(1);
    mapper_->SetInputConnection(line_->GetOutputPort());
    actor_->SetMapper(mapper_);
    actor_->GetProperty()->SetColor(1.0, 0.45, 0.0);
    actor_->GetProperty()->SetLineWidth(3);
    styleForceLabel(label_, 0.6, 0.2, 0.0);
    show(false);
    renderer_->AddActor(actor_);
    renderer_->AddActor2D(label_);
  }
  ~PullBand() {
    renderer_->RemoveActor(actor_);
    renderer_->RemoveActor2D(label_);
  }
  void place(const Vec3& from, const Vec3& to, const std::string& text) {
    line_->SetPoint1(from.x(), from.y(), from.z());
    line_->SetPoint2(to.x(), to.y(), to.z());
    label_->GetPositionCoordinate()->SetValue(to.x(), to.y(), to.z());
    label_->SetInput(text.c_str());
    show(true);
  }
  void show(bool on) {
    actor_->SetVisibility(on);
    label_->SetVisibility(on);
  }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkNew<vtkLineSource> line_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkTextActor> label_;
};

namespace {

constexpr int kSliderSteps = 100;  ///< slider positions from kMinStrength to kMaxStrength, log scale

double strengthAt(int position) {
  const double lo = std::log(PullSpringRule::kMinStrength), hi = std::log(PullSpringRule::kMaxStrength);
  return std::exp(lo + (hi - lo) * position / kSliderSteps);
}

int positionOf(double s) {
  const double lo = std::log(PullSpringRule::kMinStrength), hi = std::log(PullSpringRule::kMaxStrength);
  return static_cast<int>(std::lround((std::log(s) - lo) / (hi - lo) * kSliderSteps));
}

}  // namespace

PullTool::PullTool(PlateView* view, SolverWorker& worker, QWidget* parent)
    : QObject(parent), view_(view), worker_(worker), slider_(new QSlider(Qt::Horizontal, parent)) {
  slider_->setRange(0, kSliderSteps);
  slider_->setValue(positionOf(1.0));
  slider_->setMaximumWidth(120);
  slider_->setToolTip(
      "Pull strength (Ctrl+drag on the plate during a run): the spring's own frequency is 0.1 x sqrt(strength) of "
      "the model's stable frequency bound, critically damped");
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, [this] { refresh(); });
  view->setMouseHook(this);
}

bool PullTool::viewMouse(int phase, QMouseEvent* e) {
  const QPointF p = e->position();
  return mouse(phase, p.x(), p.y(), e->modifiers() & Qt::ControlModifier, e->button() == Qt::LeftButton);
}

PullTool* PullTool::install(PlateView* view, SolverWorker& worker, QToolBar* tools, QMainWindow* window) {
  auto* tool = new PullTool(view, worker, window);
  tools->addWidget(tool->strengthSlider());
  connect(tool, &PullTool::message, window, [window](const QString& m) { window->statusBar()->showMessage(m, 8000); });
  return tool;
}

PullTool::~PullTool() {
  if (PlateView* v = view_.data()) v->setMouseHook(nullptr);  // null where the view went first (MainWindow's children)
}

double PullTool::strength() const { return strengthAt(slider_->value()); }

void PullTool::setStrength(double s) { slider_->setValue(positionOf(s)); }

bool PullTool::mouse(int phase, double x, double y, bool ctrl, bool leftButton) {
  PlateView* const v = view_.data();
  if (!v) return false;
  if (phase == 0) {
    if (!(ctrl && leftButton) || !worker_.running() || !worker_.scene() || !worker_.scene()->analysis.dynamic())
      return false;
    const Scene& sc = *worker_.scene();
    const VecX& e = v->state();
    if (e.size() != sc.model.dofCount()) return false;
    // The spring scales with the model at rest: its stable frequency bound (for a grid of one
    // element shape, one 48 × 48 eigenproblem) and the grabbed point's effective mass.
    gesture_ = std::make_unique<PullGesture>(
        sc.model, std::sqrt(std::max(elementFrequencyBound(sc.model, initialState(sc.model).e), 1e-300)));
    const std::optional<PullRequest> r = gesture_->grab(e, v->viewProjection(), x, y, strength());
    if (!r) return false;  // not on the plate: the camera's
    worker_.postPull(*r);
    const PullSpring& k = gesture_->spring();
    emit message(QString("pulling element %1 at (xi, eta) = (%2, %3): k = %4 N/m, c = %5 N s/m, grabbed mass %6 kg")
                     .arg(r->pull.element)
                     .arg(r->pull.xi, 0, 'g', 3)
                     .arg(r->pull.eta, 0, 'g', 3)
                     .arg(k.stiffness, 0, 'g', 4)
                     .arg(k.damping, 0, 'g', 4)
                     .arg(k.grabbedMass, 0, 'g', 4));
    if (!band_) band_ = std::make_unique<PullBand>(v->pipeline().renderer());
    v->setLiveDrag(true);  // the run's frames at the drag's sampling while pulling
    timer_.start();
    refresh();
    return true;
  }
  if (!active()) return false;
  if (phase == 1) {
    if (const std::optional<PullRequest> r = gesture_->move(v->viewProjection(), x, y)) worker_.postPull(*r);
    refresh();
    return true;
  }
  if (const std::optional<PullRequest> r = gesture_->release()) worker_.postPull(*r);
  timer_.stop();
  if (band_) band_->show(false);
  v->setLiveDrag(false);
  emit message("pull released");
  v->requestRender();
  return true;
}

void PullTool::refresh() {
  PlateView* const v = view_.data();
  if (!active() || !band_ || !v) return;
  const PullLoad& p = gesture_->pull();
  const VecX& e = v->state();
  const Scene* sc = worker_.scene();
  if (!sc || e.size() != sc->model.dofCount()) return;
  const Vec3 r = pullPoint(sc->model, p, e);
  force_ = gesture_->springForce(e);
  const std::shared_ptr<const Snapshot> s = worker_.newest();
  if (s && s->pull && s->pull->element == p.element && s->pull->xi == p.xi && s->pull->eta == p.eta)
    force_ = s->pullForce;
  band_->place(r, p.target, formatNumber(force_.norm(), 3) + " N");
  v->requestRender();
}

}  // namespace ancf::ui
