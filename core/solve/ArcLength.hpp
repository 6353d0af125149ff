// Path following of static equilibrium R(e, τ) = Q_k(e) − Q_e(e, τ) = 0 with the load factor τ
// an unknown: Crisfield's cylindrical arc length (M. A. Crisfield, "A fast incremental/iterative
// solution procedure that handles snap-through", Computers & Structures 13 (1981) 55–62;
// Non-linear Finite Element Analysis of Solids and Structures, vol. 1, §9.3, Wiley 1991):
// each step advances a fixed length Δs of the free coordinates' increment, |Δu| = Δs (ψ = 0),
// so the path is traced through limit points where load control (Statics.hpp) jumps.
#pragma once
#include <sstream>

#include "Statics.hpp"

namespace ancf {

/// Steps a static State along its equilibrium path by arc length (analysis.continuation =
/// "arc-length"). s.t is the load factor τ of each converged point; the run stops at the
/// path's first crossing of τ = 1, landed on exactly (a load-controlled Newton at τ = 1 from
/// the interpolation of the step that crosses it).
///
/// Predictor: the tangent increment u_T = −K⁻¹ ∂R/∂τ, scaled to length Δs, its sign that of
/// the previous step's increment Δu·u_T (Feng, Perić & Owen 1996: it turns at a limit point,
/// where det K changes sign, so that τ falls after a maximum), the first step loading.
/// Corrector: Newton on (e, τ) with the constraint |Δu|² = Δs² met at every iterate (the
/// quadratic in δτ, the root nearest the previous increment's direction). ∂R/∂τ is a forward
/// difference in τ (the loads' scale functions and the prescribed motions at τ + h), so dead,
/// follower and time-function loads and prescribed motions are all followed.
/// Δs: the first load step's linear increment |u_T| / steps at the initial state, adapted after
/// each step by √(target iterations / iterations) within [½, 2], at most maxGrowth times the
/// initial one, and short enough that |Δτ| stays near 1/steps at the last step's ratio Δτ/Δs
/// (a stiff stretch resolved as load control resolves it); halved where a step fails (at most
/// maxCutbacks times).
/// State::loadStepping holds Δs (step) and the previous converged point (previousLevel,
/// previous) for the predictor's sign.
class ArcLengthSolver : public StaticStepper {
 public:
  /// Throws std::invalid_argument for st.keepPrescribed (a dragged node is not on a load path).
  ArcLengthSolver(const Model& m, StaticSettings st);
  /// Forces at τ = s.t; readies s.loadStepping with the initial Δs.
  const AssemblyResult& initialize(State& s) override;
  /// Converge the next point of the path (s.t is then its τ). Throws NumericalError
  /// (NewtonDiverged) with the residuals where a step fails after all halvings or the path
  /// does not reach τ = 1 in st.maxSteps steps, StopRequested on a stop; s is unchanged then.
  StepReport step(State& s) override;
  /// Forces at the last converged point.
  const AssemblyResult& forces() const override { return forces_; }
  /// The initial arc length Δs₀ (units of the free coordinates: positions [m], gradients [1]).
  double initialArcLength();

 private:
  AssemblyRequest request(double tau, bool matrix) const;
  /// ∂R/∂τ on the free coordinates at (e, τ), rf the free residual there.
  VecX loadDerivative(const VecX& e, double tau, const VecX& rf);
  /// Predictor and corrector of one step of length ds from `from` into trial.
  bool predictAndCorrect(const State& from, const VecX& previousIncrement, double ds, State& trial, StepReport& rep,
                         std::ostringstream& hist);
  /// Replace trial (past τ = 1) by the equilibrium at τ = 1 exactly.
  bool land(const State& from, State& trial, StepReport& rep, std::ostringstream& hist);

  const Model& m_;
  StaticSettings st_;
  SystemPattern pattern_;
  LinearSolver solver_;
  StaticResidual residual_;
  AssemblyResult forces_, scratch_;
  double ds0_ = 0;
  int steps_ = 0;  ///< steps taken by this solver (since the run started or resumed)
};

}  // namespace ancf
