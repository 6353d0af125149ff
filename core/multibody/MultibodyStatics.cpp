// Newton with load stepping for the static equilibrium of MultibodyStatics.hpp.
#include "MultibodyStatics.hpp"

#include <cmath>

#include "Format.hpp"
#include "SaddlePoint.hpp"

namespace ancf {

MultibodyStatics::MultibodyStatics(const Model& m, const Multibody& mb, StaticSettings st)
    : m_(m), mb_(mb), st_(st), pattern_(m), solver_(false) {}

const AssemblyResult& MultibodyStatics::initialize(State& s) {
  AssemblyRequest req;
  req.time = s.t;
  req.statics = true;
  req.allowInversion = st_.newton.allowInversion;
  assemble(m_, pattern_, s.e, req, forces_);
  if (s.bodies.lambda.size() != mb_.constraintCount()) s.bodies.lambda = VecX::Zero(mb_.constraintCount());
  if (s.loadStepping.step == 0) s.loadStepping = {1.0 / st_.steps, s.t, s.e};
  return forces_;
}

bool MultibodyStatics::newton(State& s, double tau, StepReport& rep, std::string& history) {
  const Model& m = m_;
  const int nf = m.freeCount(), nq = mb_.coordinateCount(), nc = mb_.constraintCount();
  s.t = tau;
  m.applyPrescribed(tau, s.e, nullptr, nullptr);
  AssemblyRequest req;
  req.time = tau;
  req.statics = true;
  req.allowInversion = st_.newton.allowInversion;
  const double floor = 1e-12 * m.elasticForceScale();
  const double ctol = st_.newton.tolerance * std::max(1.0, m.mesh.lengthScale());
  try {
    // The elastic forces of the reference itself are roundoff: taken out of the residual as
    // the known bias they are, as the plate's staticNewton does (Statics.cpp).
    AssemblyRequest forcesOnly = req;
    AssemblyResult atReference;
    assemble(m, pattern_, m.mesh.referenceVector(), forcesOnly, atReference);
    VecX roundoff = VecX::Zero(nf + nq);
    roundoff.head(nf) = m.freePart(atReference.Qk);
    double previous = 0;
    for (int it = 0; it <= st_.newton.maxIterations; ++it) {
      throwIfStopRequested(st_.newton.stop);
      req.wantMatrix = false;
      assemble(m, pattern_, s.e, req, forces_);
      const VecX Qg = mb_.gravityForce(m, tau, true);
      VecX Fp = VecX::Zero(m.dofCount()), Fb = VecX::Zero(nq);
      mb_.addForce(s.e, s.bodies.q, tau, s.bodies.lambda, Fp, Fb);
      const VecX res = stacked(m, forces_.Qk - forces_.Qe + Fp, Fb - Qg) - roundoff;
      const VecX phi = mb_.values(s.e, s.bodies.q, tau);
      const double scale = std::max({forces_.Qe.norm(), Qg.norm(), Fp.norm(), Fb.norm(), floor, 1e-30});
      const double rel = res.norm() / scale, viol = nc ? phi.lpNorm<Eigen::Infinity>() : 0.0;
      history += (it ? ", " : "") + formatNumber(rel, 3);
      rep.newtonIterations = it;
      rep.residual = rel;
      if (!std::isfinite(rel) || !std::isfinite(viol)) return false;
      if (rel <= st_.newton.tolerance && viol <= ctol) return true;
      // A residual that Newton no longer reduces, at the roundoff of the elastic forces
      // (1e-14 E t L), is converged (the plate's criterion, Statics.cpp).
      const double rn = res.norm();
      if (it > 0 && viol <= ctol && residualAtRoundoff(m, rn, previous)) return true;
      previous = rn;
      if (it == st_.newton.maxIterations) return false;
      req.wantMatrix = true;
      req.kK = 1;
      req.kM = 0;
      assemble(m, pattern_, s.e, req, forces_);
      ++rep.tangentEvaluations;
      const SparseMatrix G = mb_.jacobian(m, s.e, s.bodies.q, tau);
      const SparseMatrix S = saddleMatrix(m, mb_, forces_.A, G, tau, 0.0, 1.0, s.bodies.lambda);
      if (!solver_.factorize(S)) {
        history += " (singular: a motion that nothing resists, or redundant constraints)";
        return false;
      }
      VecX rhs(nf + nq + nc);
      rhs << -(res - stacked(m, Fp, Fb)), -phi;
      const VecX sol = solver_.solve(rhs);
      m.addFree(s.e, sol.head(nf));
      s.bodies.q += sol.segment(nf, nq);
      s.bodies.lambda = sol.tail(nc);
    }
  } catch (const NumericalError& err) { history += std::string(" (") + err.what() + ")"; }
  return false;
}

StepReport MultibodyStatics::step(State& s) {
  return stepLoadLevel(s, st_, [this](State& trial, double target, StepReport& rep, std::string& history) {
    return newton(trial, target, rep, history);
  });
}

}  // namespace ancf
