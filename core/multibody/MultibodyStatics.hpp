// Static equilibrium of a plate with rigid bodies, joints and attachments:
//   Q_k(e) − Q_e(e, τ) + Φ_eᵀ λ = 0,  −Q_g,b(τ) + Φ_qᵀ λ = 0,  Φ(e, q, τ) = 0,
// by Newton on the saddle-point system [K + Σ λ_k Φ_k,xx, Φ_xᵀ; Φ_x, 0] (SaddlePoint.hpp, k_M = 0)
// with load levels τ = k/steps and halvings where a level does not converge (as the plate's
// StaticSolver, without its line search). A mechanism with a motion that nothing resists (no
// stiffness and no load-carrying constraint force along it) has a singular matrix: that level
// fails with a sentence saying so.
#pragma once
#include <string>

#include "Multibody.hpp"
#include "Statics.hpp"

namespace ancf {

class MultibodyStatics : public StaticStepper {
 public:
  MultibodyStatics(const Model& m, const Multibody& mb, StaticSettings st);
  const AssemblyResult& initialize(State& s) override;
  StepReport step(State& s) override;
  const AssemblyResult& forces() const override { return forces_; }

 private:
  /// Converge the level τ from s (updated on success); false where Newton fails.
  bool newton(State& s, double tau, StepReport& rep, std::string& history);
  const Model& m_;
  const Multibody& mb_;
  StaticSettings st_;
  SystemPattern pattern_;
  LinearSolver solver_;
  AssemblyResult forces_;
};

}  // namespace ancf
