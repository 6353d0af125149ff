// The live-edit controls of the Run panel (LiveControls.hpp).
#include "LiveControls.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>

namespace ancf::ui {

LiveValues liveValuesOf(const Scene& scene) {
  LiveValues v;
  for (const Load& l : scene.model.loads)
    if (l.kind == Load::Kind::Gravity) {
      v.gravityOn = true;
      v.gravity = l.vector;
      break;
    }
  v.damping = scene.model.damping;
  return v;
}

namespace {

QDoubleSpinBox* box(QWidget* parent, double lo, double hi, int decimals, double step, const QString& tip) {
  auto* b = new QDoubleSpinBox(parent);
  b->setRange(lo, hi);
  b->setDecimals(decimals);
  b->setSingleStep(step);
  b->setToolTip(tip);
  b->setKeyboardTracking(false);  // typed digits make one edit, on Enter or leaving the box
  return b;
}

}  // namespace

LiveControls::LiveControls(QWidget* parent) : QWidget(parent) {
  setToolTip(
      "Live edits of the running plate: each acts from the next step and is recorded with the run "
      "(File → Save run record; `ancf run --replay-edits`)");
  auto* form = new QFormLayout(this);
  form->setContentsMargins(6, 0, 6, 0);
  gravityOn_ = new QCheckBox("gravity", this);
  auto* row = new QWidget(this);
  auto* gl = new QHBoxLayout(row);
  gl->setContentsMargins(0, 0, 0, 0);
  const char* axes[] = {"g_x [m/s²]", "g_y [m/s²]", "g_z [m/s²]"};
  for (int i = 0; i < 3; ++i) {
    g_[i] = box(row, -1e3, 1e3, 3, 0.5,
                QString(axes[i]) +
                    ": the gravity vector; a scene's time function of gravity (loads[].scale, a ramp) "
                    "goes on multiplying it");
    gl->addWidget(g_[i]);
    connect(g_[i], &QDoubleSpinBox::valueChanged, this, [this] { emitGravity(); });
  }
  form->addRow(gravityOn_, row);
  connect(gravityOn_, &QCheckBox::toggled, this, [this] { emitGravity(); });
  loadScale_ = box(this, -1e3, 1e3, 3, 0.1, "Factor on every load but gravity (1: the scene's loads)");
  form->addRow("load scale", loadScale_);
  connect(loadScale_, &QDoubleSpinBox::valueChanged, this, [this](double s) {
    LiveEdit e;
    e.kind = LiveEdit::Kind::LoadScale;
    e.loadScale = s;
    emitEdit(e);
  });
  auto* drow = new QWidget(this);
  auto* dl = new QHBoxLayout(drow);
  dl->setContentsMargins(0, 0, 0, 0);
  alpha_ = box(drow, 0, 1e6, 4, 0.1, "Rayleigh damping α [1/s] of Q_d = α M ė + β K ė");
  beta_ = box(drow, 0, 1, 6, 1e-4, "Rayleigh damping β [s] of Q_d = α M ė + β K ė");
  dl->addWidget(alpha_);
  dl->addWidget(beta_);
  form->addRow("damping α, β", drow);
  for (QDoubleSpinBox* b : {alpha_, beta_}) connect(b, &QDoubleSpinBox::valueChanged, this, [this] { emitDamping(); });
}

void LiveControls::reset(const Scene& scene) {
  const LiveValues v = liveValuesOf(scene);
  quiet_ = true;
  gravityOn_->setChecked(v.gravityOn);
  for (int i = 0; i < 3; ++i) g_[i]->setValue(v.gravity[i]);
  loadScale_->setValue(v.loadScale);
  alpha_->setValue(v.damping.mass);
  beta_->setValue(v.damping.stiffness);
  quiet_ = false;
}

void LiveControls::setGravityOn(bool on) { gravityOn_->setChecked(on); }

void LiveControls::setGravity(const Vec3& g) {
  quiet_ = true;  // one edit for the vector, not one per component
  gravityOn_->setChecked(true);
  for (int i = 0; i < 3; ++i) g_[i]->setValue(g[i]);
  quiet_ = false;
  emitGravity();
}

void LiveControls::setLoadScale(double s) { loadScale_->setValue(s); }

void LiveControls::setDamping(double alpha, double beta) {
  quiet_ = true;
  alpha_->setValue(alpha);
  beta_->setValue(beta);
  quiet_ = false;
  emitDamping();
}

void LiveControls::emitGravity() {
  LiveEdit e;
  e.kind = LiveEdit::Kind::Gravity;
  if (gravityOn_->isChecked()) e.gravity = Vec3(g_[0]->value(), g_[1]->value(), g_[2]->value());
  emitEdit(e);
}

void LiveControls::emitDamping() {
  LiveEdit e;
  e.kind = LiveEdit::Kind::Damping;
  e.damping = {alpha_->value(), beta_->value()};
  emitEdit(e);
}

void LiveControls::emitEdit(const LiveEdit& e) {
  if (!quiet_ && onEdit) onEdit(e);
}

}  // namespace ancf::ui
