// Live edits of a running dynamic analysis (docs/gui.md, "Editing a running plate"): the gravity
// vector (zero: off), the scale of the other loads and the Rayleigh damping, each given at a
// time of the run and acting from the first step that starts at or after it, as a pull does
// (solve/Pull.hpp). An edit sets a value; it does not add to one. The model of a run after its
// edits is the scene's spec with every gravity load replaced by one of the last gravity edit's
// constant g, every other load (forces, pressures, moments) times the last load-scale edit's
// factor, and the last damping edit's α, β (Simulation compiles that spec anew at an edit: a
// Model stays constant, core/model/Model.hpp). The record of the edits is part of a run's
// resumable state (RunState::edits) and of its outputs (edits.csv, run/PullsCsv.hpp).
#pragma once
#include <array>
#include <vector>

#include "EnumNames.hpp"
#include "Model.hpp"

namespace ancf {

struct LiveEdit {
  enum class Kind { Gravity, LoadScale, Damping };
  double t = 0;  ///< the time it was given [s]; it acts from the first step that starts at or after t
  Kind kind = Kind::Gravity;
  Vec3 gravity = Vec3::Zero();  ///< Gravity: g [m/s²], world frame (zero: gravity off)
  double loadScale = 1;         ///< LoadScale: factor on every load but gravity, against the scene's
  Damping damping;              ///< Damping: α [1/s] and β [s] of Q_d = α M ė + β K ė
};

inline constexpr std::array<EnumName<LiveEdit::Kind>, 3> kLiveEditKinds{{{LiveEdit::Kind::Gravity, "gravity"},
                                                                         {LiveEdit::Kind::LoadScale, "load_scale"},
                                                                         {LiveEdit::Kind::Damping, "damping"}}};

/// The edits of a run (part of its resumable state, core/run/Simulation.hpp RunState).
struct EditRecord {
  std::vector<LiveEdit> events;  ///< every edit, in time order
  long applied = 0;              ///< how many of them have taken effect
};

/// The edit's three numbers as edits.csv and checkpoints hold them: gravity (g_x, g_y, g_z),
/// load_scale (s, 0, 0), damping (α, β, 0).
std::array<double, 3> editValues(const LiveEdit& e);
/// The inverse of editValues.
LiveEdit editFromValues(double t, LiveEdit::Kind kind, const std::array<double, 3>& v);

/// Throws std::invalid_argument with a sentence for a value that is not finite, or a negative
/// damping coefficient.
void checkLiveEdit(const LiveEdit& e);

/// The scene's spec after the first `applied` edits (see the file comment).
ModelSpec editedSpec(ModelSpec spec, const std::vector<LiveEdit>& events, long applied);

}  // namespace ancf
