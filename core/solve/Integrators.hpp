// Time integration of M ë + Q_k + Q_d = Q_e on the free coordinates (constraints
// eliminated exactly, prescribed coordinates given by their time functions):
//  - ExplicitIntegrator: central difference (velocity Verlet), the constant mass matrix
//    factorized once (Mikkola & Shabana 2000, Eq. 23), with a stable-step estimate
//    2/ω_max from power iteration on M⁻¹K.
//  - GeneralizedAlpha: Chung & Hulbert (1993) generalized-α, and HHT-α (Hilber, Hughes &
//    Taylor 1977) as its α_m = 0 case, with Newton and the analytic tangent. The previous
//    step's forces act on every coordinate (positions and gradients alike). Optional variable
//    step with the local error estimate h²(β − 1/6)(a_{n+1} − a_n) (Zienkiewicz & Xie 1991).
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "Assembly.hpp"
#include "Errors.hpp"
#include "LinearSolver.hpp"

namespace ancf {

struct StepReport {
  int newtonIterations = 0;
  int tangentEvaluations = 0;  ///< assemblies and factorizations of the Newton matrix
  double residual = 0;  ///< final relative residual
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Sets s.a consistent with the equations at s.t.
  virtual void initialize(State& s) = 0;
  /// Advance s by h; on failure throws NumericalError and leaves s unchanged.
  virtual StepReport step(State& s, double h) = 0;
  /// Forces at the current (last accepted) state.
  const AssemblyResult& forces() const { return forces_; }

 protected:
  AssemblyResult forces_;
};

/// Largest eigenvalue ω² of M⁻¹K on the free coordinates at e (power iteration).
double maxEigenFrequencySquared(const Model& m, const VecX& e, double t);

class ExplicitIntegrator : public Integrator {
 public:
  explicit ExplicitIntegrator(const Model& m);
  void initialize(State& s) override;
  StepReport step(State& s, double h) override;

 private:
  VecX accelerations(const State& s, const VecX& vDamp);
  const Model& m_;
  SystemPattern pattern_;
  LinearSolver massSolver_{true};
};

struct NewtonSettings {
  double tolerance = 1e-8;  ///< relative residual
  int maxIterations = 20;
  /// Modified Newton: keep the factorized matrix across iterations and steps while it still
  /// divides the residual by 10 each iteration; refresh it where it does not or h changed.
  bool reuseJacobian = false;
};

class GeneralizedAlpha : public Integrator {
 public:
  /// rhoInf ∈ [0, 1]: spectral radius at infinite frequency (1: no numerical damping).
  static GeneralizedAlpha chungHulbert(const Model& m, double rhoInf, NewtonSettings ns);
  /// alpha ∈ [−1/3, 0] (HHT sign convention).
  static GeneralizedAlpha hht(const Model& m, double alpha, NewtonSettings ns);

  void initialize(State& s) override;
  StepReport step(State& s, double h) override;
  /// Local error estimate of the last step (free coordinates), before scaling.
  const VecX& lastErrorEstimate() const { return errEst_; }
  double beta() const { return beta_; }
  /// Forget the last accepted step (the caller goes back to the state before it).
  void undoLastStep() {
    Rn_ = prevRn_;
    forces_ = prevForces_;
  }

 private:
  GeneralizedAlpha(const Model& m, double am, double af, NewtonSettings ns);
  const Model& m_;
  double am_, af_, beta_, gamma_;
  NewtonSettings ns_;
  std::shared_ptr<SystemPattern> pattern_;
  std::shared_ptr<LinearSolver> solver_;
  bool haveFactor_ = false;
  double factorStep_ = 0;  ///< the h of the factorized matrix (its factors depend on h)
  VecX Rn_;  ///< R = Q_k + Q_d − Q_e at the last accepted state, all coordinates
  VecX prevRn_;
  AssemblyResult prevForces_;
  VecX errEst_;
};

struct StaticSettings {
  int steps = 10;            ///< load steps τ = k/steps
  int maxCutbacks = 8;       ///< halvings of a load step that does not converge
  NewtonSettings newton{1e-9, 30};
  bool lineSearch = true;
};

struct StaticStepReport {
  double tau = 0;
  int newtonIterations = 0;
  int tangentEvaluations = 0;
  double residual = 0;
};

/// Newton–Raphson with load stepping, the analytic tangent and a backtracking line search.
/// Calls onStep after each converged load level. Throws NumericalError(NewtonDiverged) with
/// the load level and residual history where a step does not converge after all cutbacks.
template <class F>
void solveStatic(const Model& m, State& s, const StaticSettings& st, F&& onStep);

/// Non-template core of solveStatic: converges one load level τ from s (s updated on success).
bool staticNewton(const Model& m, const SystemPattern& pattern, LinearSolver& solver, State& s,
                  double tau, const StaticSettings& st, StaticStepReport& rep,
                  AssemblyResult& forces, std::string* history);

template <class F>
void solveStatic(const Model& m, State& s, const StaticSettings& st, F&& onStep) {
  SystemPattern pattern(m);
  LinearSolver solver(!m.hasFollowerLoads());
  AssemblyResult forces;
  double tau = 0, dtau = 1.0 / st.steps;
  // Secant predictor: extrapolate the last converged increment to the next load level.
  VecX previous = s.e;
  double previousTau = 0;
  int cutbacks = 0;
  while (tau < 1.0 - 1e-12) {
    const double target = std::min(1.0, tau + dtau);
    State trial = s;
    if (tau > previousTau) trial.e += (target - tau) / (tau - previousTau) * (s.e - previous);
    StaticStepReport rep;
    std::string history;
    if (staticNewton(m, pattern, solver, trial, target, st, rep, forces, &history)) {
      previous = s.e;
      previousTau = tau;
      s = trial;
      tau = target;
      onStep(s, rep, forces);
      cutbacks = 0;
      dtau = std::min(1.0 / st.steps, 1.5 * dtau);  // recover after a cutback
    } else {
      if (++cutbacks > st.maxCutbacks)
        throw NumericalError(NumericalError::Kind::NewtonDiverged,
                             "static Newton did not converge from load level " +
                                 std::to_string(tau) + " to " + std::to_string(target) +
                                 " after " + std::to_string(st.maxCutbacks) +
                                 " step halvings; relative residuals of the last try: " + history);
      dtau *= 0.5;
    }
  }
}

}  // namespace ancf
