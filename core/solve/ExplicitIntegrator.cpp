// Central difference / velocity Verlet for M ë = Q_e − Q_k − Q_d (Mikkola & Shabana 2000,
// Eq. 21–23): the constant mass matrix is factorized once, as three scalar systems
// (MassSolver.hpp).
#include <cmath>

#include "Errors.hpp"
#include "Integrators.hpp"

namespace ancf {

ExplicitIntegrator::ExplicitIntegrator(const Model& m, bool allowInversion)
    : m_(m), allowInversion_(allowInversion), pattern_(m, false), massSolver_(m) {}

VecX ExplicitIntegrator::accelerations(const State& s, const VecX& vDamp) {
  AssemblyRequest req;
  req.time = s.t;
  req.allowInversion = allowInversion_;
  req.velocity = &vDamp;
  req.pull = pull_;
  assemble(m_, pattern_, s.e, req, forces_);
  // Free rows: M_ff a_f = (Q_e − Q_k − Q_d)_f − (M a_p)_f with a_p prescribed.
  VecX ap = VecX::Zero(m_.dofCount());
  for (const PrescribedCoordinate& p : m_.prescribed) ap[p.dof] = s.a[p.dof];
  const VecX rhs = forces_.Qe - forces_.Qk - forces_.Qd - massTimes(m_, ap);
  VecX a = ap;
  if (m_.freeCount() > 0) { m_.setFree(a, massSolver_.solve(m_.freePart(rhs))); }
  return a;
}

void ExplicitIntegrator::initialize(State& s) {
  m_.applyPrescribed(s.t, s.e, &s.v, &s.a);
  s.a = accelerations(s, s.v);
}

StepReport ExplicitIntegrator::step(State& s, double h) {
  State n = s;
  const VecX vHalf = s.v + 0.5 * h * s.a;
  n.t = s.t + h;
  n.e = s.e + h * vHalf;
  n.v = vHalf;
  m_.applyPrescribed(n.t, n.e, &n.v, &n.a);
  n.a = accelerations(n, n.v);  // damping from the half-step velocity
  n.v = vHalf + 0.5 * h * n.a;
  m_.applyPrescribed(n.t, n.e, &n.v, nullptr);
  if (!n.e.allFinite() || !n.v.allFinite() || !n.a.allFinite())
    throw NumericalError(NumericalError::Kind::NotFinite, "the explicit step produced NaN or Inf coordinates");
  s = std::move(n);
  return {};
}

}  // namespace ancf
