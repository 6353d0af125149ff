// A pull: a spring–damper point load from a material point of the mid-surface (element, ξ, η,
// ζ = 0) to a target point fixed in the world frame, the way an interactive simulator lets the
// mouse grab a body (MuJoCo's perturbation). Its force on the material point is
//   F = k (p − r(ξ, η)) − c ṙ(ξ, η),  r = S e,  ṙ = S ė   [N, world frame],
// distributed to the element's 48 coordinates as Q = Sᵀ F (the point load of Mikkola & Shabana
// 2000, Eq. 20), with ∂Q/∂e = −k SᵀS and ∂Q/∂ė = −c SᵀS (S: the 3 × 48 matrix [S_1 I … S_16 I]).
// A run holds a time-ordered list of pull events (start, move, release); the active pull is
// constant between events and acts from the step after its event (core/run/Simulation.hpp).
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "EnumNames.hpp"
#include "Model.hpp"

namespace ancf {

struct PullLoad {
  int element = 0;             ///< element of the material point
  double xi = 0, eta = 0;      ///< its location in the element, each in [0, 1] (ζ = 0: the mid-surface)
  Vec3 target = Vec3::Zero();  ///< where the spring's other end is [m], world frame
  double stiffness = 0;        ///< k [N/m]
  double damping = 0;          ///< c [N·s/m], on the material point's velocity
};

/// Position r(ξ, η, 0) of the pull's material point at coordinates e [m].
Vec3 pullPoint(const Model& m, const PullLoad& p, const VecX& e);

/// The force F = k (p − r) − c ṙ on the material point [N] (v null: no damper force).
Vec3 pullForceVector(const Model& m, const PullLoad& p, const VecX& e, const VecX* v);

/// Adds the pull's generalized force Sᵀ F into Q (all coordinates).
void addPullForce(const Model& m, const PullLoad& p, const VecX& e, const VecX* v, VecX& Q);

/// SᵀS of the pull's material point (48 × 48, the element's coordinates): −∂Q/∂e = k SᵀS,
/// −∂Q/∂ė = c SᵀS.
Mat48 pullShapeProduct(const Model& m, const PullLoad& p);

struct PullEvent {
  enum class Kind { Start, Move, Release };
  double t = 0;  ///< the time it was given [s]; it acts from the first step that starts at or after t
  Kind kind = Kind::Start;
  PullLoad pull;  ///< Release: the pull that ends (kept for the record)
};

inline constexpr std::array<EnumName<PullEvent::Kind>, 3> kPullEventKinds{
    {{PullEvent::Kind::Start, "start"}, {PullEvent::Kind::Move, "move"}, {PullEvent::Kind::Release, "release"}}};

/// The pulls of a run (part of its resumable state, core/run/Simulation.hpp RunState).
struct PullRecord {
  std::vector<PullEvent> events;   ///< every event, in time order
  long applied = 0;                ///< how many of them have taken effect
  std::optional<PullLoad> active;  ///< the pull acting now
};

/// Throws std::invalid_argument with a sentence where p does not fit the model (element out of
/// range, ξ or η outside [0, 1], a non-finite target, k or c negative or not finite).
void checkPull(const Model& m, const PullLoad& p);

}  // namespace ancf
