// Time integration of M ë + Q_k + Q_d = Q_e on the free coordinates (constraints
// eliminated exactly, prescribed coordinates given by their time functions):
//  - ExplicitIntegrator: central difference (velocity Verlet), the constant mass matrix
//    factorized once as three scalar systems (Mikkola & Shabana 2000, Eq. 23), with the
//    stable step 2/ω_max of StableStep.hpp.
//  - GeneralizedAlpha: Chung & Hulbert (1993) generalized-α, and HHT-α (Hilber, Hughes &
//    Taylor 1977) as its α_m = 0 case, with Newton and the analytic tangent. The previous
//    step's forces act on every coordinate (positions and gradients alike). Local error
//    estimate h²(β − 1/6)(a_{n+1} − a_n) for a variable step (Zienkiewicz & Xie 1991).
// An integrator keeps no memory of its own between steps: everything a step needs from the
// past is in the State (solve/State.hpp), so stepping any State, restored or not, gives the
// same result. Factorized matrices are caches that a step rebuilds when they do not belong to
// the State it is given.
#pragma once
#include <memory>

#include "Assembly.hpp"
#include "Errors.hpp"
#include "LinearSolver.hpp"
#include "MassSolver.hpp"
#include "RunRecord.hpp"
#include "StableStep.hpp"
#include "State.hpp"
#include "Stop.hpp"

namespace ancf {

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Sets s.a (and the integrator's part of s) consistent with the equations at s.t.
  virtual void initialize(State& s) = 0;
  /// Advance s by h; the report is what RunRecord::countStep folds in. On failure throws
  /// NumericalError (or StopRequested) and leaves s as it was.
  virtual StepReport step(State& s, double h) = 0;
  /// Forces at the state that the last initialize() or successful step() produced.
  const AssemblyResult& forces() const { return forces_; }
  /// Local error estimate of the last successful step, all coordinates (empty where the
  /// scheme has none).
  const VecX& lastErrorEstimate() const { return errorEstimate_; }
  /// The pull acting in the following steps (Pull.hpp; null: none). Not owned: it must stay
  /// alive while set.
  void setPull(const PullLoad* p) { pull_ = p; }
  /// Assemble on omp_get_max_threads() threads always, the ThreadGovernor off (the thread
  /// scaling of `ancf bench`; the bits do not depend on it).
  void fixThreadCount() {
    forces_.governor.fix();
    work_.governor.fix();
  }

 protected:
  AssemblyResult forces_;
  /// The iterates of an implicit step (kept between steps: its matrix storage, scratch and
  /// thread governor); swapResults(forces_, work_) where the step succeeds.
  AssemblyResult work_;
  VecX errorEstimate_;
  const PullLoad* pull_ = nullptr;
};

class ExplicitIntegrator : public Integrator {
 public:
  /// allowInversion: det F ≤ 0 is counted in forces().inversions instead of stopping the step.
  explicit ExplicitIntegrator(const Model& m, bool allowInversion = false);
  void initialize(State& s) override;
  StepReport step(State& s, double h) override;

 private:
  /// a = ë at s (damping from vDamp): the forces into forces_, then the mass solve. a may be s.a
  /// (only its prescribed entries are read, before it is written).
  void accelerations(const State& s, const VecX& vDamp, VecX& a);
  const Model& m_;
  bool allowInversion_;
  SystemPattern pattern_;
  MassSolver massSolver_;
  // Scratch kept between steps (a step allocates nothing): the prescribed accelerations, M
  // times them, the right-hand side, the half-step velocity, and the state being built.
  VecX ap_, massAp_, rhs_, vHalf_;
  State next_;
};

struct NewtonSettings {
  double tolerance = 1e-8;  ///< relative residual
  int maxIterations = 20;
  /// Modified Newton: keep the factorized matrix across iterations and steps while it still
  /// divides the residual by 10 each iteration; refresh it where it does not or h changed.
  bool reuseJacobian = false;
  StopFlag stop = nullptr;  ///< checked before every iteration
  /// analysis.inversion = "warn": det F ≤ 0 is counted (AssemblyResult::inversions), not an error.
  bool allowInversion = false;
  /// Factorization of the (symmetric) Newton matrix.
  LinearSolverKind linearSolver = LinearSolverKind::Cholmod;
  /// CHOLMOD's fill-reducing ordering.
  SparseOrdering ordering = SparseOrdering::Cholmod;
};

/// The Newton solvers' linear solver for m as ns asks: CHOLMOD's ordering, PCG's tolerance (the
/// Newton tolerance: an increment that leaves a linear residual of the tolerance's relative
/// size, so that PCG never limits the Newton iteration's accuracy) and its preconditioner's
/// blocks (each node's free coordinates).
void configureSolver(LinearSolver& s, const NewtonSettings& ns, const Model& m);

/// The start of an implicit run (GeneralizedAlpha, MultibodyAlpha): the prescribed coordinates
/// at s.t, then the forces at (t, e, ė) and the mass matrix (k_K = 0, k_M = 1) into out, for the
/// initial accelerations M ë = −R, with the acting pull (may be null) in Q_e. Returns the request
/// (velocity: &s.v), to assemble again.
AssemblyRequest assembleAtStart(const Model& m, const SystemPattern& pattern, State& s, bool allowInversion,
                                const PullLoad* pull, AssemblyResult& out);

class GeneralizedAlpha : public Integrator {
 public:
  /// rhoInf ∈ [0, 1]: spectral radius at infinite frequency (1: no numerical damping).
  static std::unique_ptr<GeneralizedAlpha> chungHulbert(const Model& m, double rhoInf, NewtonSettings ns);
  /// alpha ∈ [−1/3, 0] (HHT sign convention).
  static std::unique_ptr<GeneralizedAlpha> hht(const Model& m, double alpha, NewtonSettings ns);

  void initialize(State& s) override;
  StepReport step(State& s, double h) override;

 private:
  GeneralizedAlpha(const Model& m, double am, double af, NewtonSettings ns);
  AssemblyRequest matrixRequest(double t, double h) const;
  /// Make the solver hold the factors of the matrix at point p (rebuilt where it holds others).
  void useMatrixAt(const NewtonMatrixPoint& p);
  /// One step by Newton's method: modified (the kept matrix, refreshed where it stops
  /// contracting) where reuse, else full. Counts into *report where given (its tangents survive
  /// a failed attempt); s is changed only on success.
  StepReport newtonStep(State& s, double h, bool reuse, StepReport* report = nullptr);
  const Model& m_;
  double am_, af_, beta_, gamma_;
  NewtonSettings ns_;
  double residualFloor_;  ///< 1e-12 E t L: the smallest force scale of the residual (an unloaded model)
  SystemPattern pattern_;
  LinearSolver solver_;
  NewtonMatrixPoint factored_;  ///< the cache key: where the solver's factors were assembled
};

}  // namespace ancf
