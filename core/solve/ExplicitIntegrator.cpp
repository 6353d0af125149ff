// Central difference / velocity Verlet for M ë = Q_e − Q_k − Q_d (Mikkola & Shabana 2000,
// Eq. 21–23): the constant mass matrix is factorized once, as three scalar systems
// (MassSolver.hpp).
#include <cmath>
#include <utility>

#include "Errors.hpp"
#include "Integrators.hpp"

namespace ancf {

ExplicitIntegrator::ExplicitIntegrator(const Model& m, bool allowInversion)
    : m_(m), allowInversion_(allowInversion), pattern_(m, false), massSolver_(m) {}

void ExplicitIntegrator::accelerations(const State& s, const VecX& vDamp, VecX& a) {
  AssemblyRequest req;
  req.time = s.t;
  req.allowInversion = allowInversion_;
  req.velocity = &vDamp;
  req.pull = pull_;
  assemble(m_, pattern_, s.e, req, forces_);
  // Free rows: M_ff a_f = (Q_e − Q_k − Q_d)_f − (M a_p)_f with a_p prescribed.
  ap_.setZero(m_.dofCount());
  for (const PrescribedCoordinate& p : m_.prescribed) ap_[p.dof] = s.a[p.dof];
  // Fixed supports (a_p = 0): M a_p is +0 in every entry however it is summed (each sum ends
  // in an addition to +0), so the product is skipped with the same bits.
  if (ap_.isZero(0.0)) massAp_.setZero(m_.dofCount());
  else massTimes(m_, ap_, massAp_);
  rhs_ = forces_.Qe - forces_.Qk - forces_.Qd - massAp_;
  a = ap_;
  if (m_.freeCount() > 0) massSolver_.solveFree(rhs_, a);
}

void ExplicitIntegrator::initialize(State& s) {
  m_.applyPrescribed(s.t, s.e, &s.v, &s.a);
  accelerations(s, s.v, s.a);
}

StepReport ExplicitIntegrator::step(State& s, double h) {
  State& n = next_;  // built beside s, which a failure leaves as it was
  n = s;
  vHalf_ = s.v + 0.5 * h * s.a;
  n.t = s.t + h;
  n.e = s.e + h * vHalf_;
  n.v = vHalf_;
  m_.applyPrescribed(n.t, n.e, &n.v, &n.a);
  accelerations(n, n.v, n.a);  // damping from the half-step velocity
  n.v = vHalf_ + 0.5 * h * n.a;
  m_.applyPrescribed(n.t, n.e, &n.v, nullptr);
  if (!n.e.allFinite() || !n.v.allFinite() || !n.a.allFinite())
    throw NumericalError(NumericalError::Kind::NotFinite, "the explicit step produced NaN or Inf coordinates");
  std::swap(s, n);
  return {};
}

}  // namespace ancf
