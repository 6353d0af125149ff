// The spring and damper of a pull (Pull.hpp) chosen by the model, so that a pull neither tears
// the plate nor feels limp, and an explicit run stays stable:
//  - the grabbed mass is the effective mass of the material point, m_grab = 1 / (S M_ff⁻¹ Sᵀ)
//    (averaged over x, y, z: 3 / Σ_c (S M⁻¹ Sᵀ)_cc), the mass a point force at it accelerates;
//  - the spring's own frequency sqrt(k / m_grab) is a fixed fraction f = 0.1 of the model's
//    stable frequency bound ω_max (elementFrequencyBound, StableStep.hpp), times the square
//    root of a strength factor s (the GUI's slider): k = s f² ω_max² m_grab;
//  - the damper gives the spring–mass the damping ratio ζ (default 1, critical):
//    c = 2 ζ sqrt(k m_grab).
// Why f = 0.1: the spring adds k (S x)² to the Rayleigh quotient xᵀK x / xᵀM x, and
// (S x)² / xᵀM x ≤ S M⁻¹ Sᵀ = 1 / m_grab, so ω_max² grows by at most k / m_grab = s f² ω_max²:
// at s = 1 the stable step 2/ω_max shrinks by at most 1 − 1/sqrt(1.01) = 0.5 % (an explicit run
// at 0.8 of it stays stable up to s ≈ 50; kMaxStrength = 25 keeps a margin). The damper adds at
// most a damping ratio ζ f sqrt(s) to the highest mode, which lowers central difference's limit
// 2/ω by the factor sqrt(1 + ζ_max²) − ζ_max (0.90 at ζ_max = 0.1). And ω_max is far above the
// plate's slow modes (they are what a mouse moves), so the grabbed point follows the target
// closely: a 16 × 16 plate's ω_max is about 10³ times its first bending frequency.
#pragma once
#include <memory>

#include "MassSolver.hpp"
#include "Model.hpp"
#include "Pull.hpp"

namespace ancf {

struct PullSpring {
  double stiffness = 0;    ///< k [N/m]
  double damping = 0;      ///< c [N·s/m]
  double grabbedMass = 0;  ///< m_grab [kg]
  double frequency = 0;    ///< the spring's own frequency sqrt(k / m_grab) [rad/s]
};

class PullSpringRule {
 public:
  static constexpr double kFrequencyFraction = 0.1;  ///< f: sqrt(k / m_grab) = f ω_max at strength 1
  static constexpr double kMinStrength = 1e-4;
  static constexpr double kMaxStrength = 25;  ///< the spring at most f sqrt(25) = 0.5 ω_max

  /// The frequency bound ω_max [rad/s] of the model at coordinates e (elementFrequencyBound).
  PullSpringRule(const Model& m, const VecX& e);
  /// With a given frequency bound ω_max [rad/s] (> 0).
  PullSpringRule(const Model& m, double omegaMax);

  double omegaMax() const { return omegaMax_; }
  /// m_grab = 3 / Σ_c (S M_ff⁻¹ Sᵀ)_cc at (element, ξ, η) [kg]; where the point cannot move (all its
  /// coordinates fixed) the element's mass.
  double grabbedMass(int element, double xi, double eta) const;
  /// k and c for a pull at (element, ξ, η): strength s is clamped to [kMinStrength, kMaxStrength],
  /// dampingRatio ζ ≥ 0.
  PullSpring spring(int element, double xi, double eta, double strength = 1, double dampingRatio = 1) const;

 private:
  const Model& m_;
  double omegaMax_;
  std::shared_ptr<const MassSolver> mass_;  ///< M_ff factorized (shared: the rule is copied)
};

}  // namespace ancf
