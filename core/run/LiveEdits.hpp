// Live edits of a running dynamic analysis (docs/gui.md, "Editing a running plate"): the gravity
// vector (zero: off), the scale of the other loads and the Rayleigh damping (and the GUI's speed
// of play, recorded and changing nothing), each given at a time of the run and acting from the
// first step that starts at or after it, as a pull does (solve/Pull.hpp). An edit sets a value;
// it does not add to one. The model of a run after its edits is the scene's spec with its
// gravity loads replaced by one of the last gravity edit's vector g, in the first gravity load's
// place and with its time function (a scene's ramp of gravity goes on multiplying the new g; a
// scene without gravity gets a constant g), every other load (forces, pressures, moments) times
// the last load-scale edit's factor, and the last damping edit's α, β (Simulation compiles that
// spec anew at an edit: a Model stays constant, core/model/Model.hpp). The record of the edits
// is part of a run's resumable state (RunState::edits) and of its outputs (edits.csv,
// run/PullsCsv.hpp).
#pragma once
#include <array>
#include <vector>

#include "EnumNames.hpp"
#include "Model.hpp"

namespace ancf {

struct LiveEdit {
  /// PlaySpeed is the GUI's speed of play: recorded with the run, so that its record shows it, and
  /// changing no number (the model, the integrator and the account go on as without it).
  enum class Kind { Gravity, LoadScale, Damping, PlaySpeed };
  double t = 0;  ///< the time it was given [s]; it acts from the first step that starts at or after t
  Kind kind = Kind::Gravity;
  Vec3 gravity = Vec3::Zero();  ///< Gravity: g [m/s²], world frame (zero: gravity off), times the scene's f(t)
  double loadScale = 1;         ///< LoadScale: factor on every load but gravity, against the scene's
  Damping damping;              ///< Damping: α [1/s] and β [s] of Q_d = α M ė + β K ė
  double playSpeed = 0;         ///< PlaySpeed: × real time the run was played at (0: as fast as it computes)
};

inline constexpr std::array<EnumName<LiveEdit::Kind>, 4> kLiveEditKinds{{{LiveEdit::Kind::Gravity, "gravity"},
                                                                         {LiveEdit::Kind::LoadScale, "load_scale"},
                                                                         {LiveEdit::Kind::Damping, "damping"},
                                                                         {LiveEdit::Kind::PlaySpeed, "play_speed"}}};

/// The edits of a run (part of its resumable state, core/run/Simulation.hpp RunState).
struct EditRecord {
  std::vector<LiveEdit> events;  ///< every edit, in time order
  long applied = 0;              ///< how many of them have taken effect
};

/// The edit's three numbers as edits.csv and checkpoints hold them: gravity (g_x, g_y, g_z),
/// load_scale (s, 0, 0), damping (α, β, 0), play_speed (speed, 0, 0).
std::array<double, 3> editValues(const LiveEdit& e);
/// The inverse of editValues.
LiveEdit editFromValues(double t, LiveEdit::Kind kind, const std::array<double, 3>& v);

/// Throws std::invalid_argument with a sentence for a value that is not finite, or a negative
/// damping coefficient or speed of play.
void checkLiveEdit(const LiveEdit& e);

/// Whether the edit changes the model (every kind but PlaySpeed).
inline bool changesModel(const LiveEdit& e) { return e.kind != LiveEdit::Kind::PlaySpeed; }
/// Whether any of the first `applied` edits does.
bool changesModel(const std::vector<LiveEdit>& events, long applied);

/// The scene's spec after the first `applied` edits (see the file comment).
ModelSpec editedSpec(ModelSpec spec, const std::vector<LiveEdit>& events, long applied);

}  // namespace ancf
