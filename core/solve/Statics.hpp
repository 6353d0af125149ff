// Static equilibrium Q_k(e) = τ Q_e(e) by Newton–Raphson with the analytic tangent
// K − ∂Q_e/∂e, load levels τ ∈ (0, 1] with a secant predictor and step halvings where a level
// does not converge, and a line search on the energy slope Δ·R(e + αΔ) (Crisfield).
#pragma once
#include <functional>
#include <string>

#include "Integrators.hpp"

namespace ancf {

struct StaticSettings {
  int steps = 10;       ///< load levels τ = k/steps (before halvings)
  int maxCutbacks = 8;  ///< halvings of a load step that does not converge
  NewtonSettings newton{1e-9, 30};
  bool lineSearch = true;
  /// The prescribed coordinates of the state already hold their values (a prescribed node of
  /// StaticDrag.hpp): staticNewton leaves them as they are instead of setting them at τ.
  bool keepPrescribed = false;
  /// Path following (analysis.continuation, ArcLength.hpp): load control (τ prescribed) or
  /// Crisfield's cylindrical arc length (τ an unknown).
  enum class Continuation { Load, ArcLength };
  Continuation continuation = Continuation::Load;
  int maxSteps = 500;        ///< arc length: steps before the run gives up short of τ = 1
  int targetIterations = 5;  ///< arc length: Newton iterations per step that Δs is adapted to
  double maxGrowth = 4.0;    ///< arc length: the largest Δs, a multiple of the initial one
};

/// What steps a static analysis from one load level to the next (the plate's StaticSolver, or
/// the multibody one of core/multibody/).
class StaticStepper {
 public:
  virtual ~StaticStepper() = default;
  /// Forces at τ = s.t (for the first output row); also readies s.loadStepping.
  virtual const AssemblyResult& initialize(State& s) = 0;
  /// Converge the next load level; s unchanged where it throws.
  virtual StepReport step(State& s) = 0;
  /// Forces at the last converged level.
  virtual const AssemblyResult& forces() const = 0;
};

/// Steps a static State from one converged load level to the next. Its memory (the next
/// increment and the secant predictor's previous level) is in State::loadStepping.
class StaticSolver : public StaticStepper {
 public:
  StaticSolver(const Model& m, StaticSettings st);
  /// Forces at τ = s.t (for the first output row); also readies s.loadStepping.
  const AssemblyResult& initialize(State& s) override;
  /// Converge the next load level (s.t is then its τ). Throws NumericalError(NewtonDiverged) with the residual
  /// history where a level does not converge after all halvings, StopRequested on a stop;
  /// s is unchanged then.
  StepReport step(State& s) override;
  bool finished(const State& s) const { return s.t >= 1.0 - 1e-12; }
  /// Forces at the last converged level.
  const AssemblyResult& forces() const override { return forces_; }

 private:
  const Model& m_;
  StaticSettings st_;
  SystemPattern pattern_;
  LinearSolver solver_;
  AssemblyResult forces_;
};

/// The residual of the equilibrium Q_k(e) = τ Q_e(e) on the free coordinates as staticNewton
/// measures it: the free part of Q_k − Q_e less the elastic forces the reference computes (its
/// roundoff: it is stress free), relative to the force scale (the applied loads, or the
/// reactions of the prescribed coordinates where there are none).
class StaticResidual {
 public:
  /// Assembles the forces at the reference once (the roundoff taken out of every residual).
  StaticResidual(const Model& m, const SystemPattern& pattern);
  /// rf = the free residual at forces r; returns its norm |rf| [N].
  double free(const AssemblyResult& r, VecX& rf) const;
  /// The force scale of r [N] (never below 1e-30).
  double scale(const AssemblyResult& r) const;

 private:
  const Model& m_;
  VecX referenceRoundoff_;
};

/// A Newton residual rn [N] that no longer falls (at least 0.1 of the previous iterate's) and
/// lies at the roundoff of the elastic forces (1e-14 E t L): converged (staticNewton says why).
inline bool residualAtRoundoff(const Model& m, double rn, double previous) {
  return rn <= 1e-14 * m.elasticForceScale() && rn >= 0.1 * previous;
}

/// Converges one load level τ from s (s updated on success). False where Newton fails;
/// history gets the relative residuals. Throws StopRequested where st.newton.stop is set: it is
/// checked before every iteration, between the tangent's assembly and its factorization, after
/// the factorization and before each line-search trial (a 128 × 128 plate spends seconds in
/// each, issue 23); s is then part-way (callers pass a copy).
/// residual: the model's StaticResidual where the caller keeps one (null: made here, one assembly).
bool staticNewton(const Model& m, const SystemPattern& pattern, LinearSolver& solver, State& s, double tau,
                  const StaticSettings& st, StepReport& rep, AssemblyResult& forces, std::string* history,
                  const StaticResidual* residual = nullptr);

/// Converges `trial` (a copy of the last converged state, at its t) at load level `level`;
/// false where Newton fails, `history` then holding its relative residuals.
using LevelNewton = std::function<bool(State& trial, double level, StepReport& rep, std::string& history)>;

/// The load stepping of every static solver: the next level min(1, τ + Δτ) by `newton`, Δτ
/// halved where it fails (at most st.maxCutbacks times) and grown back by 1.5 towards 1/steps
/// after a halving; s.loadStepping keeps Δτ and the previous level for the next call. Throws
/// NumericalError(NewtonDiverged) with the last try's residuals; s is unchanged then.
StepReport stepLoadLevel(State& s, const StaticSettings& st, const LevelNewton& newton);

}  // namespace ancf
