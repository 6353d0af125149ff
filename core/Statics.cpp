// Static equilibrium Q_k(e) = τ Q_e by Newton–Raphson with the analytic tangent
// K − ∂Q_e/∂e and a backtracking line search on the residual norm.
#include <cmath>
#include <sstream>

#include "Integrators.hpp"

namespace ancf {

namespace {

double freeResidual(const Model& m, const AssemblyResult& r, VecX& rf) {
  rf.resize(m.freeCount());
  for (int i = 0; i < m.freeCount(); ++i) {
    const int d = m.freeDofs[i];
    rf[i] = r.Qk[d] - r.Qe[d];
  }
  return rf.norm();
}

}  // namespace

bool staticNewton(const Model& m, const SystemPattern& pattern, LinearSolver& solver, State& s,
                  double tau, const StaticSettings& st, StaticStepReport& rep,
                  AssemblyResult& forces, std::string* history) {
  std::ostringstream hist;
  s.t = tau;
  m.applyPrescribed(tau, s.e, nullptr, nullptr);
  AssemblyRequest req;
  req.time = tau;
  req.statics = true;
  req.wantMatrix = true;
  AssemblyRequest forcesOnly = req;
  forcesOnly.wantMatrix = false;
  VecX rf;
  rep.tau = tau;
  try {
    assemble(m, pattern, s.e, req, forces);
    for (int it = 0; it <= st.newton.maxIterations; ++it) {
      const double rn = freeResidual(m, forces, rf);
      const double scale = std::max({forces.Qe.norm(), forces.Qk.norm(), 1e-30});
      const double rel = rn / scale;
      hist << (it ? ", " : "") << rel;
      rep.newtonIterations = it;
      rep.residual = rel;
      if (!std::isfinite(rel)) break;
      if (rel <= st.newton.tolerance) {
        if (history) *history = hist.str();
        return true;
      }
      if (it == st.newton.maxIterations) break;
      if (!solver.factorize(forces.A)) break;
      const VecX dx = solver.solve(-rf);
      // Backtracking line search: accept the first step length that reduces ‖R‖.
      double alpha = 1.0;
      State trial = s;
      AssemblyResult trialForces;
      bool accepted = false;
      for (int ls = 0; ls < (st.lineSearch ? 8 : 1); ++ls) {
        trial.e = s.e;
        for (int i = 0; i < m.freeCount(); ++i) trial.e[m.freeDofs[i]] += alpha * dx[i];
        try {
          assemble(m, pattern, trial.e, forcesOnly, trialForces);
          VecX tr;
          if (!st.lineSearch || freeResidual(m, trialForces, tr) < (1 - 1e-4 * alpha) * rn) {
            accepted = true;
            break;
          }
        } catch (const NumericalError&) {
          // inverted or non-finite trial: shorten the step
        }
        alpha *= 0.5;
      }
      if (!accepted) {
        // No decrease along the Newton direction: take the full step anyway unless it fails.
        trial.e = s.e;
        for (int i = 0; i < m.freeCount(); ++i) trial.e[m.freeDofs[i]] += dx[i];
      }
      s.e = trial.e;
      assemble(m, pattern, s.e, req, forces);
    }
  } catch (const NumericalError& err) {
    hist << " (" << err.what() << ")";
  }
  if (history) *history = hist.str();
  return false;
}

}  // namespace ancf
