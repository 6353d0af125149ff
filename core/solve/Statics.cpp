// Static equilibrium Q_k(e) = τ Q_e by Newton–Raphson with the analytic tangent
// K − ∂Q_e/∂e, load stepping with a secant predictor and halvings, and a line search on the
// energy slope Δ·R(e + αΔ) (Crisfield; Illinois secant on the bracket [0, 1]).
#include "Statics.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "Format.hpp"

namespace ancf {

namespace {

/// The step length α of a line search on the energy slope s(α) = Δ·R(e + αΔ) (Crisfield),
/// from s0 = s(0) < 0: the full step when |s(1)| ≤ ½|s(0)| or the energy still decreases
/// there, else the Illinois secant on the bracket [0, 1], at most 6 trials, never shorter than
/// 1/20. slopeAt(α, s) sets s = s(α), or returns false where the state at α is invalid
/// (inverted or non-finite: the step is too long).
template <class SlopeAt>
double lineSearch(double s0, SlopeAt&& slopeAt) {
  double s1 = 0;
  double aLo = 0, sLo = s0, aHi = 1.0, sHi = 0;
  bool ok = slopeAt(1.0, s1);
  while (!ok && aHi > 0.05) {  // shorten until the trial state is valid
    aHi *= 0.5;
    ok = slopeAt(aHi, s1);
  }
  sHi = s1;
  double alpha = aHi;
  if (ok && sHi > 0 && std::abs(sHi) > 0.5 * std::abs(s0)) {
    int side = 0;
    for (int ls = 0; ls < 6; ++ls) {
      alpha = std::max(0.05, aLo - sLo * (aHi - aLo) / (sHi - sLo));
      double sa = 0;
      if (!slopeAt(alpha, sa)) break;
      if (std::abs(sa) <= 0.5 * std::abs(s0)) break;
      if (sa > 0) {
        aHi = alpha, sHi = sa;
        if (side == -1) sLo *= 0.5;
        side = -1;
      } else {
        aLo = alpha, sLo = sa;
        if (side == 1) sHi *= 0.5;
        side = 1;
      }
    }
  }
  return alpha;
}

}  // namespace

StaticResidual::StaticResidual(const Model& m, const SystemPattern& pattern) : m_(m) {
  // The elastic forces the reference itself computes: pure roundoff (it is stress free by
  // construction), about 1e-16 E t L, and as large as a tiny load on a stiff plate (steel,
  // 1 cm, 7e-3 Pa: 0.8 of the load). Taken out of the residual as the known bias it is, so
  // that such a load is resolved instead of drowning in it; negligible anywhere else.
  AssemblyRequest req;
  req.statics = true;
  AssemblyResult atReference;
  assemble(m, pattern, m.mesh.referenceVector(), req, atReference);
  referenceRoundoff_ = m.freePart(atReference.Qk);
}

double StaticResidual::free(const AssemblyResult& r, VecX& rf) const {
  rf = m_.freePart(r.Qk - r.Qe) - referenceRoundoff_;
  return rf.norm();
}

double StaticResidual::scale(const AssemblyResult& r) const {
  // The applied loads, or the reactions where loads are zero (prescribed displacements).
  double reaction = 0;
  for (const PrescribedCoordinate& p : m_.prescribed) reaction += std::pow(r.Qk[p.dof] - r.Qe[p.dof], 2);
  return std::max({r.Qe.norm(), std::sqrt(reaction), 1e-30});
}

bool staticNewton(const Model& m, const SystemPattern& pattern, LinearSolver& solver, State& s, double tau,
                  const StaticSettings& st, StepReport& rep, AssemblyResult& forces, std::string* history,
                  const StaticResidual* residual) {
  std::ostringstream hist;
  s.t = tau;
  if (!st.keepPrescribed) m.applyPrescribed(tau, s.e, nullptr, nullptr);
  AssemblyRequest req;
  req.time = tau;
  req.statics = true;
  req.allowInversion = st.newton.allowInversion;
  req.wantMatrix = true;
  AssemblyRequest forcesOnly = req;
  forcesOnly.wantMatrix = false;
  VecX rf;
  try {
    std::optional<StaticResidual> own;
    if (!residual) residual = &own.emplace(m, pattern);
    auto freeResidual = [&](const AssemblyResult& r, VecX& out) { return residual->free(r, out); };
    // Forces first at every iterate; the tangent only where a Newton step follows (not at the
    // iterate that turns out converged).
    assemble(m, pattern, s.e, forcesOnly, forces);
    AssemblyResult trialForces;  // the line search's, kept across iterations (scratch and governor)
    double previousResidual = 0;
    for (int it = 0; it <= st.newton.maxIterations; ++it) {
      throwIfStopRequested(st.newton.stop);
      const double rn = freeResidual(forces, rf);
      const double scale = residual->scale(forces);
      const double rel = rn / scale;
      hist << (it ? ", " : "") << formatNumber(rel, 3);
      rep.newtonIterations = it;
      rep.residual = rel;
      if (!std::isfinite(rel)) break;
      if (rel <= st.newton.tolerance) {
        if (history) *history = hist.str();
        return true;
      }
      // A residual that Newton no longer reduces (less than 10× a step) and that lies at the
      // roundoff of the elastic forces (1e-14 E t L) is converged: a tiny load (or none, with the
      // reference's own roundoff as the residual) cannot be met to a relative tolerance, but its
      // response is resolved. Never at the start, and never while Newton still gains: a small
      // load on a slender plate (bending forces scale as E t³/L², below that floor at a/t = 1e4)
      // must still be solved (a start accepted as the equilibrium returned zero deflection for
      // the strip at a/t = 3000; one step accepted left it 2 % short at a/t = 1e4).
      if (it > 0 && residualAtRoundoff(m, rn, previousResidual)) {
        if (history) *history = hist.str() + " (residual at the roundoff of the elastic forces)";
        return true;
      }
      previousResidual = rn;
      if (it == st.newton.maxIterations) break;
      ++rep.tangentEvaluations;
      assemble(m, pattern, s.e, req, forces);
      throwIfStopRequested(st.newton.stop);
      if (!solver.factorize(forces.A)) break;
      throwIfStopRequested(st.newton.stop);
      const VecX dx = solver.solve(-rf);
      // Converged also where the residual sits at its roundoff floor (stiff membranes far from
      // the origin): the Newton increment is then at the roundoff level of the coordinates.
      const double emax = std::max(1.0, m.freePart(s.e).lpNorm<Eigen::Infinity>());
      if (it > 0 && rel <= 1e-3 && dx.cwiseAbs().maxCoeff() <= 1e-13 * emax) {
        if (history) *history = hist.str() + " (increment at roundoff)";
        return true;
      }
      // Line search on the energy slope s(α) = Δ·R(e + αΔ) (lineSearch above).
      State trial = s;
      auto slopeAt = [&](double alpha, double& slope) {
        throwIfStopRequested(st.newton.stop);
        trial.e = s.e;
        m.addFree(trial.e, dx, alpha);
        try {
          assemble(m, pattern, trial.e, forcesOnly, trialForces);
        } catch (const NumericalError&) {
          return false;  // inverted or non-finite: too long
        }
        VecX tr;
        freeResidual(trialForces, tr);
        slope = dx.dot(tr);
        return true;
      };
      const double s0 = dx.dot(rf);
      const double alpha = st.lineSearch && s0 < 0 ? lineSearch(s0, slopeAt) : 1.0;
      trial.e = s.e;
      m.addFree(trial.e, dx, alpha);
      s.e = trial.e;
      assemble(m, pattern, s.e, forcesOnly, forces);
    }
  } catch (const NumericalError& err) { hist << " (" << err.what() << ")"; }
  if (history) *history = hist.str();
  return false;
}

StaticSolver::StaticSolver(const Model& m, StaticSettings st)
    : m_(m), st_(st), pattern_(m), solver_(!m.hasFollowerLoads(), st.newton.linearSolver) {
  configureSolver(solver_, st.newton, m);
}

const AssemblyResult& StaticSolver::initialize(State& s) {
  AssemblyRequest req;
  req.time = s.t;
  req.statics = true;
  req.allowInversion = st_.newton.allowInversion;
  assemble(m_, pattern_, s.e, req, forces_);
  if (s.loadStepping.step == 0) s.loadStepping = {1.0 / st_.steps, s.t, s.e};
  return forces_;
}

StepReport stepLoadLevel(State& s, const StaticSettings& st, const LevelNewton& newton) {
  const double tau = s.t;
  double dtau = s.loadStepping.step;
  for (int cutbacks = 0;; ++cutbacks) {
    const double target = std::min(1.0, tau + dtau);
    State trial = s;
    StepReport rep;
    std::string history;
    if (newton(trial, target, rep, history)) {
      // Grow back towards the nominal increment after a halving.
      trial.loadStepping = {std::min(1.0 / st.steps, 1.5 * dtau), tau, s.e};
      s = std::move(trial);
      return rep;
    }
    if (cutbacks >= st.maxCutbacks)
      throw NumericalError(NumericalError::Kind::NewtonDiverged,
                           "static Newton did not converge from load level " + formatNumber(tau) + " to " +
                               formatNumber(target) + " after " + std::to_string(st.maxCutbacks) +
                               " step halvings; relative residuals of the last try: " + history);
    dtau *= 0.5;
  }
}

StepReport StaticSolver::step(State& s) {
  const LoadStepping& ls = s.loadStepping;
  const double tau = s.t;
  return stepLoadLevel(s, st_, [&](State& trial, double target, StepReport& rep, std::string& history) {
    // Secant predictor: extrapolate the last converged increment to the next load level.
    if (tau > ls.previousLevel) trial.e += (target - tau) / (tau - ls.previousLevel) * (s.e - ls.previous);
    return staticNewton(m_, pattern_, solver_, trial, target, st_, rep, forces_, &history);
  });
}

}  // namespace ancf
