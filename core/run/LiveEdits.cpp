// Live edits (LiveEdits.hpp): their numbers, their checks, and the spec they make.
#include "LiveEdits.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace ancf {

std::array<double, 3> editValues(const LiveEdit& e) {
  switch (e.kind) {
    case LiveEdit::Kind::Gravity: return {e.gravity.x(), e.gravity.y(), e.gravity.z()};
    case LiveEdit::Kind::LoadScale: return {e.loadScale, 0, 0};
    case LiveEdit::Kind::Damping: return {e.damping.mass, e.damping.stiffness, 0};
    case LiveEdit::Kind::PlaySpeed: return {e.playSpeed, 0, 0};
  }
  return {0, 0, 0};
}

LiveEdit editFromValues(double t, LiveEdit::Kind kind, const std::array<double, 3>& v) {
  LiveEdit e;
  e.t = t;
  e.kind = kind;
  switch (kind) {
    case LiveEdit::Kind::Gravity: e.gravity = Vec3(v[0], v[1], v[2]); break;
    case LiveEdit::Kind::LoadScale: e.loadScale = v[0]; break;
    case LiveEdit::Kind::Damping: e.damping = {v[0], v[1]}; break;
    case LiveEdit::Kind::PlaySpeed: e.playSpeed = v[0]; break;
  }
  return e;
}

void checkLiveEdit(const LiveEdit& e) {
  const std::string what = std::string(nameOf(kLiveEditKinds, e.kind)) + " edit";
  if (!std::isfinite(e.t) || e.t < 0) throw std::invalid_argument(what + ": t must be finite and >= 0");
  for (double v : editValues(e))
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": its values must be finite");
  if (e.kind == LiveEdit::Kind::Damping && (e.damping.mass < 0 || e.damping.stiffness < 0))
    throw std::invalid_argument(what + ": alpha and beta must be >= 0");
  if (e.kind == LiveEdit::Kind::PlaySpeed && e.playSpeed < 0)
    throw std::invalid_argument(what + ": the speed must be >= 0 (0: as fast as the run computes)");
}

bool changesModel(const std::vector<LiveEdit>& events, long applied) {
  for (long i = 0; i < applied && i < static_cast<long>(events.size()); ++i)
    if (changesModel(events[static_cast<size_t>(i)])) return true;
  return false;
}

ModelSpec editedSpec(ModelSpec spec, const std::vector<LiveEdit>& events, long applied) {
  std::optional<Vec3> g;
  std::optional<double> scale;
  std::optional<Damping> damping;
  for (long i = 0; i < applied && i < static_cast<long>(events.size()); ++i) {
    const LiveEdit& e = events[static_cast<size_t>(i)];
    switch (e.kind) {
      case LiveEdit::Kind::Gravity: g = e.gravity; break;
      case LiveEdit::Kind::LoadScale: scale = e.loadScale; break;
      case LiveEdit::Kind::Damping: damping = e.damping; break;
      case LiveEdit::Kind::PlaySpeed: break;  // changes no number
    }
  }
  std::vector<Load> loads;
  bool gravityPlaced = false;
  for (Load l : spec.loads) {
    if (l.kind == Load::Kind::Gravity) {
      if (!g) loads.push_back(l);
      else if (!gravityPlaced) {  // the first gravity load's place and time function, the new vector
        l.vector = *g;
        loads.push_back(l);
        gravityPlaced = true;
      }
      continue;
    }
    if (scale) {
      l.vector *= *scale;
      l.pressure *= *scale;
    }
    loads.push_back(l);
  }
  if (g && !gravityPlaced) {
    Load l;
    l.kind = Load::Kind::Gravity;
    l.vector = *g;
    loads.push_back(l);
  }
  spec.loads = std::move(loads);
  if (damping) spec.damping = *damping;
  return spec;
}

}  // namespace ancf
