// Central difference / velocity Verlet for M ë = Q_e − Q_k − Q_d (Mikkola & Shabana 2000,
// Eq. 21–23): the constant mass matrix is factorized once (sparse LDLᵀ).
#include <cmath>

#include "Errors.hpp"
#include "Integrators.hpp"

namespace ancf {

namespace {

SparseMatrix freeMass(const Model& m, const SystemPattern& p) {
  SparseMatrix M = p.matrix;
  for (int el = 0; el < m.mesh.elementCount(); ++el) p.scatter(el, expandMass(*m.elements[el].scalarMass), M);
  return M;
}

}  // namespace

double maxEigenFrequencySquared(const Model& m, const VecX& e, double t, StopFlag stop) {
  if (m.freeCount() == 0) return 0;
  SystemPattern p(m);
  const SparseMatrix Mf = freeMass(m, p);
  LinearSolver ms(true);
  if (!ms.factorize(Mf))
    throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
  AssemblyResult r;
  AssemblyRequest req;
  req.time = t;
  req.wantMatrix = true;
  assemble(m, p, e, req, r);
  VecX x(m.freeCount());
  for (int i = 0; i < x.size(); ++i) x[i] = 1.0 + 0.37 * std::sin(1.3 * i + 0.2);
  double lambda = 0;
  for (int it = 0; it < 1000; ++it) {
    throwIfStopRequested(stop);
    const VecX Kx = r.A * x;
    const double next = x.dot(Kx) / x.dot(Mf * x);  // Rayleigh quotient
    const VecX y = ms.solve(Kx);
    const double nrm = y.norm();
    if (!(nrm > 0)) return std::max(next, 0.0);
    x = y / nrm;
    if (it > 10 && std::abs(next - lambda) <= 1e-7 * std::abs(next)) return std::max(next, 0.0);
    lambda = next;
  }
  return std::max(lambda, 0.0);
}

ExplicitIntegrator::ExplicitIntegrator(const Model& m, bool allowInversion)
    : m_(m), allowInversion_(allowInversion), pattern_(m) {
  if (m.freeCount() > 0 && !massSolver_.factorize(freeMass(m, pattern_)))
    throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
}

VecX ExplicitIntegrator::accelerations(const State& s, const VecX& vDamp) {
  AssemblyRequest req;
  req.time = s.t;
  req.allowInversion = allowInversion_;
  req.velocity = &vDamp;
  assemble(m_, pattern_, s.e, req, forces_);
  // Free rows: M_ff a_f = (Q_e − Q_k − Q_d)_f − (M a_p)_f with a_p prescribed.
  VecX ap = VecX::Zero(m_.dofCount());
  for (const PrescribedCoordinate& p : m_.prescribed) ap[p.dof] = s.a[p.dof];
  const VecX rhs = forces_.Qe - forces_.Qk - forces_.Qd - massTimes(m_, ap);
  VecX a = ap;
  if (m_.freeCount() > 0) {
    m_.setFree(a, massSolver_.solve(m_.freePart(rhs)));
  }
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
    throw NumericalError(NumericalError::Kind::NotFinite,
                         "the explicit step produced NaN or Inf coordinates");
  s = std::move(n);
  return {};
}

}  // namespace ancf
