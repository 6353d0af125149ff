// The live edits of a running dynamic analysis, in the Run panel (core/run/LiveEdits.hpp):
// gravity on/off and its vector g, the scale of the other loads, the Rayleigh damping α and β.
// Each change makes one edit and hands it to onEdit (the window posts it to the worker, which
// takes it between two steps: it acts from the next step and is recorded with the run). The
// controls start at the scene's values at every fresh run.
#pragma once
#include <QWidget>
#include <functional>

#include "LiveEdits.hpp"
#include "Scene.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace ancf::ui {

/// The scene's values the controls start from: the first gravity load's g (none: zero, off),
/// load scale 1, the model's damping.
struct LiveValues {
  bool gravityOn = false;
  Vec3 gravity = Vec3::Zero();
  double loadScale = 1;
  Damping damping;
};
LiveValues liveValuesOf(const Scene& scene);

class LiveControls : public QWidget {
 public:
  explicit LiveControls(QWidget* parent = nullptr);
  /// Show the scene's values (no edit is made).
  void reset(const Scene& scene);
  /// As the user would: set the control, making its edit.
  void setGravityOn(bool on);
  void setGravity(const Vec3& g);
  void setLoadScale(double s);
  void setDamping(double alpha, double beta);
  std::function<void(const LiveEdit&)> onEdit;

 private:
  void emitGravity();
  void emitDamping();
  void emitEdit(const LiveEdit& e);
  QCheckBox* gravityOn_;
  QDoubleSpinBox* g_[3];
  QDoubleSpinBox* loadScale_;
  QDoubleSpinBox* alpha_;
  QDoubleSpinBox* beta_;
  bool quiet_ = false;  ///< reset() in progress: no edits
};

}  // namespace ancf::ui
