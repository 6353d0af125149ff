// Crisfield's cylindrical arc length (Computers & Structures 13, 1981; ArcLength.hpp): predictor
// along the tangent, Newton corrector on (e, τ) with |Δu| = Δs, landing on τ = 1.
#include "ArcLength.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Format.hpp"

namespace ancf {

ArcLengthSolver::ArcLengthSolver(const Model& m, StaticSettings st)
    : m_(m), st_(st), pattern_(m), solver_(!m.hasFollowerLoads(), st.newton.linearSolver), residual_(m, pattern_) {
  if (st.keepPrescribed) throw std::invalid_argument("the arc-length method follows a load path, not a dragged node");
  configureSolver(solver_, st.newton, m);
}

AssemblyRequest ArcLengthSolver::request(double tau, bool matrix) const {
  AssemblyRequest req;
  req.time = tau;
  req.statics = true;
  req.allowInversion = st_.newton.allowInversion;
  req.wantMatrix = matrix;
  return req;
}

VecX ArcLengthSolver::loadDerivative(const VecX& e, double tau, const VecX& rf) {
  // Forward difference in τ with the free coordinates held: exact to roundoff (1e-9 of the
  // loads) for loads proportional to τ; the prescribed coordinates move with their motion.
  const double h = 1e-7 * std::max(1.0, std::abs(tau));
  VecX eh = e;
  m_.applyPrescribed(tau + h, eh, nullptr, nullptr);
  assemble(m_, pattern_, eh, request(tau + h, false), scratch_);
  VecX rh;
  residual_.free(scratch_, rh);
  return (rh - rf) / h;
}

double ArcLengthSolver::initialArcLength() {
  if (ds0_ > 0) return ds0_;
  // The first load step's linear increment: |K⁻¹ ∂R/∂τ| / steps at the initial state (τ = 0).
  State s0 = initialState(m_);
  AssemblyResult f;
  assemble(m_, pattern_, s0.e, request(0.0, true), f);
  VecX rf;
  residual_.free(f, rf);
  const VecX rt = loadDerivative(s0.e, 0.0, rf);
  const double n = solver_.factorize(f.A) ? solver_.solve(rt).norm() : 0.0;
  if (!(n > 0) || !std::isfinite(n))
    throw NumericalError(
        NumericalError::Kind::NewtonDiverged,
        "arc length: the loads and prescribed motions do not move the free coordinates at load factor 0 "
        "(|K^-1 dR/dtau| = " +
            formatNumber(n) + "), so there is no path to follow");
  ds0_ = n / st_.steps;
  return ds0_;
}

const AssemblyResult& ArcLengthSolver::initialize(State& s) {
  assemble(m_, pattern_, s.e, request(s.t, false), forces_);
  if (s.loadStepping.step == 0) s.loadStepping = {initialArcLength(), s.t, s.e};
  return forces_;
}

bool ArcLengthSolver::predictAndCorrect(const State& from, const VecX& previousIncrement, double ds, State& trial,
                                        StepReport& rep, std::ostringstream& hist) {
  VecX rf, du, uR, uT;
  try {
    // Predictor: the tangent at the converged point, along the previous step.
    ++rep.tangentEvaluations;
    assemble(m_, pattern_, from.e, request(from.t, true), forces_);
    residual_.free(forces_, rf);
    VecX rt = loadDerivative(from.e, from.t, rf);
    if (!solver_.factorize(forces_.A)) {
      hist << "(the tangent at the last point could not be factorized)";
      return false;
    }
    uT = solver_.solve(-rt);
    const double nT = uT.norm();
    if (!(nT > 0) || !std::isfinite(nT)) {
      hist << "(no tangent direction at the last point)";
      return false;
    }
    const double dtau = (previousIncrement.dot(uT) < 0 ? -1.0 : 1.0) * ds / nT;
    du = dtau * uT;
    trial.t = from.t + dtau;
    double previousResidual = 0;
    for (int it = 0;; ++it) {
      throwIfStopRequested(st_.newton.stop);
      trial.e = from.e;
      m_.addFree(trial.e, du);
      m_.applyPrescribed(trial.t, trial.e, nullptr, nullptr);
      assemble(m_, pattern_, trial.e, request(trial.t, false), forces_);
      const double rn = residual_.free(forces_, rf);
      const double rel = rn / residual_.scale(forces_);
      hist << (it ? ", " : "") << formatNumber(rel, 3);
      rep.newtonIterations = it;
      rep.residual = rel;
      if (!std::isfinite(rel)) return false;
      if (rel <= st_.newton.tolerance || (it > 0 && residualAtRoundoff(m_, rn, previousResidual))) return true;
      previousResidual = rn;
      if (it == st_.newton.maxIterations) return false;
      ++rep.tangentEvaluations;
      assemble(m_, pattern_, trial.e, request(trial.t, true), forces_);
      throwIfStopRequested(st_.newton.stop);
      rt = loadDerivative(trial.e, trial.t, rf);
      if (!solver_.factorize(forces_.A)) {
        hist << " (singular tangent)";
        return false;
      }
      throwIfStopRequested(st_.newton.stop);
      uR = solver_.solve(-rf);
      uT = solver_.solve(-rt);
      // |Δu + u_R + δτ u_T|² = Δs²: a δτ² + b δτ + c = 0, the root whose increment turns least
      // from the previous iterate's (Crisfield 1981).
      const VecX base = du + uR;
      const double a = uT.squaredNorm(), b = 2 * uT.dot(base), c = base.squaredNorm() - ds * ds;
      const double disc = b * b - 4 * a * c;
      if (!(a > 0) || !(disc >= 0)) {
        hist << " (the arc-length constraint has no real root)";
        return false;
      }
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      const double r1 = q / a, r2 = q != 0 ? c / q : -r1;
      const double d1 = (base + r1 * uT).dot(du), d2 = (base + r2 * uT).dot(du);
      const double dtauIt = d1 >= d2 ? r1 : r2;
      du = base + dtauIt * uT;
      trial.t += dtauIt;
    }
  } catch (const NumericalError& err) {
    hist << " (" << err.what() << ")";
    return false;
  }
}

bool ArcLengthSolver::land(const State& from, State& trial, StepReport& rep, std::ostringstream& hist) {
  // The path crossed τ = 1 in this step: Newton at τ = 1 from the step's linear interpolation.
  State landing = from;
  landing.e = from.e + (1.0 - from.t) / (trial.t - from.t) * (trial.e - from.e);
  StepReport r;
  std::string h;
  const bool ok = staticNewton(m_, pattern_, solver_, landing, 1.0, st_, r, forces_, &h, &residual_);
  rep.newtonIterations += r.newtonIterations;
  rep.tangentEvaluations += r.tangentEvaluations;
  rep.residual = r.residual;
  if (!ok) {
    hist << "; landing on the load factor 1: " << h;
    return false;
  }
  trial = std::move(landing);
  return true;
}

StepReport ArcLengthSolver::step(State& s) {
  if (steps_ >= st_.maxSteps)
    throw NumericalError(NumericalError::Kind::NewtonDiverged,
                         "the arc-length path did not reach the load factor 1 in analysis.max_steps = " +
                             std::to_string(st_.maxSteps) + " steps (it is at " + formatNumber(s.t, 6) + ")");
  const double ds0 = initialArcLength();
  double ds = s.loadStepping.step;
  const VecX previousIncrement = m_.freePart(s.e - s.loadStepping.previous);  // zero at the start
  for (int cutbacks = 0;; ++cutbacks) {
    State trial = s;
    StepReport rep;
    std::ostringstream hist;
    bool ok = predictAndCorrect(s, previousIncrement, ds, trial, rep, hist);
    if (ok && trial.t > 1.0) ok = land(s, trial, rep, hist);
    if (ok) {
      const double grow =
          std::clamp(std::sqrt(double(st_.targetIterations) / std::max(1, rep.newtonIterations)), 0.5, 2.0);
      double next = std::clamp(ds * grow, std::ldexp(ds0, -st_.maxCutbacks), st_.maxGrowth * ds0);
      // At most the load step 1/steps in τ (at this step's ratio Δτ/Δs): a stiff stretch of the
      // path is resolved as load control resolves it.
      const double dtau = std::abs(trial.t - s.t);
      if (dtau * st_.steps > 0) next = std::min(next, ds / (dtau * st_.steps));
      trial.loadStepping = {next, s.t, s.e};
      s = std::move(trial);
      ++steps_;
      return rep;
    }
    if (cutbacks >= st_.maxCutbacks)
      throw NumericalError(NumericalError::Kind::NewtonDiverged,
                           "the arc-length step from load factor " + formatNumber(s.t, 6) + " (arc length " +
                               formatNumber(ds, 3) + ") did not converge after " + std::to_string(st_.maxCutbacks) +
                               " halvings; relative residuals of the last try: " + hist.str());
    ds *= 0.5;
  }
}

}  // namespace ancf
