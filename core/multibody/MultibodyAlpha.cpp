// Index-3 generalized-α with Lagrange multipliers (MultibodyAlpha.hpp):
//   (1−α_m) M a_{n+1} + α_m M a_n + (1−α_f)(R + Φ_xᵀλ)_{n+1} + α_f (R + Φ_xᵀλ)_n = 0,
//   Φ(x_{n+1}, t_{n+1}) = 0,
// x_{n+1}, ẋ_{n+1} from a_{n+1} by Newmark's formulas, on the plate's free coordinates and the
// bodies' natural coordinates together; R_n with the constraint forces travels in the State.
#include "MultibodyAlpha.hpp"

#include <cmath>
#include <stdexcept>

#include "Format.hpp"
#include "SaddlePoint.hpp"

namespace ancf {

MultibodyAlpha::MultibodyAlpha(const Model& m, const Multibody& mb, double am, double af, NewtonSettings ns)
    : m_(m), mb_(mb), am_(am), af_(af), ns_(ns), residualFloor_(1e-12 * m.elasticForceScale()), pattern_(m), solver_(false) {
  gamma_ = 0.5 - am + af;
  beta_ = 0.25 * (1 - am + af) * (1 - am + af);
}

std::unique_ptr<MultibodyAlpha> MultibodyAlpha::chungHulbert(const Model& m, const Multibody& mb, double rho,
                                                             NewtonSettings ns) {
  if (!(rho >= 0 && rho <= 1)) throw std::invalid_argument("rho_inf must lie in [0, 1]");
  return std::unique_ptr<MultibodyAlpha>(new MultibodyAlpha(m, mb, (2 * rho - 1) / (rho + 1), rho / (rho + 1), ns));
}

std::unique_ptr<MultibodyAlpha> MultibodyAlpha::hht(const Model& m, const Multibody& mb, double alpha, NewtonSettings ns) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0)) throw std::invalid_argument("HHT alpha must lie in [-1/3, 0]");
  return std::unique_ptr<MultibodyAlpha>(new MultibodyAlpha(m, mb, 0.0, -alpha, ns));
}

VecX MultibodyAlpha::solveSaddle(const SparseMatrix& S, const VecX& top, const VecX& bottom, double t) {
  if (!solver_.factorize(S))
    throw NumericalError(NumericalError::Kind::NewtonDiverged,
                         "the constrained Newton matrix is singular at t = " + formatNumber(t) +
                             " (redundant joints or attachments, or a body with no inertia about an axis?)");
  VecX rhs(top.size() + bottom.size());
  rhs << top, bottom;
  return solver_.solve(rhs);
}

void MultibodyAlpha::initialize(State& s) {
  const Model& m = m_;
  const int nf = m.freeCount(), nq = mb_.coordinateCount(), nc = mb_.constraintCount();
  const AssemblyRequest req = assembleAtStart(m, pattern_, s, ns_.allowInversion, pull_, forces_);
  const SparseMatrix G = mb_.jacobian(m, s.e, s.bodies.q, s.t);
  const SparseMatrix S = saddleMatrix(m, mb_, forces_.A, G, s.t, 1.0, 0.0, VecX::Zero(nc));
  const SlotReader x = mb_.reader(s.e, s.bodies.q);
  // Velocity constraints Φ_x ẋ + Φ_t = 0: where the given velocities break them, the nearest
  // velocities in the kinetic-energy norm.
  VecX c = G * stacked(m, s.v, s.bodies.v);
  for (int k = 0; k < nc; ++k) c[k] += mb_.constraints()[static_cast<size_t>(k)].timeRate(x, s.t, mb_.drivers());
  if (c.lpNorm<Eigen::Infinity>() > 0) {
    const VecX dv = solveSaddle(S, VecX::Zero(nf + nq), -c, s.t);
    m.addFree(s.v, dv.head(nf));
    s.bodies.v += dv.segment(nf, nq);
    assemble(m, pattern_, s.e, req, forces_);  // the damping force at the new velocities
  }
  const SlotReader v = mb_.reader(s.v, s.bodies.v);
  VecX bias(nc);
  for (int k = 0; k < nc; ++k)
    bias[k] = mb_.constraints()[static_cast<size_t>(k)].accelerationBias(x, v, s.t, mb_.drivers());
  const VecX R = forces_.Qk + forces_.Qd - forces_.Qe;
  VecX ap = VecX::Zero(m.dofCount());
  for (const PrescribedCoordinate& p : m.prescribed) ap[p.dof] = s.a[p.dof];
  const VecX Rb = -mb_.gravityForce(m, s.t, false);
  const VecX sol = solveSaddle(S, stacked(m, -R - massTimes(m, ap), -Rb), -bias, s.t);
  VecX a = ap;
  m.setFree(a, sol.head(nf));
  s.a = a;
  s.bodies.a = sol.segment(nf, nq);
  s.bodies.lambda = sol.tail(nc);
  VecX Fp = VecX::Zero(m.dofCount()), Fb = VecX::Zero(nq);
  mb_.addForce(s.e, s.bodies.q, s.t, s.bodies.lambda, Fp, Fb);
  s.residual = R + Fp;
  s.bodies.residual = Rb + Fb;
  s.newtonMatrix = {};
  errorEstimate_.resize(0);
}

StepReport MultibodyAlpha::step(State& s, double h) {
  const Model& m = m_;
  const int nf = m.freeCount(), nq = mb_.coordinateCount(), nc = mb_.constraintCount();
  if (s.residual.size() != m.dofCount() || s.bodies.residual.size() != nq)
    throw std::logic_error("MultibodyAlpha::step on a state that initialize() has not prepared");
  State n = s;
  n.t = s.t + h;
  const double bh2 = beta_ * h * h;
  auto kinematics = [&](State& x) {
    x.e = s.e + h * s.v + h * h * ((0.5 - beta_) * s.a + beta_ * x.a);
    x.v = s.v + h * ((1 - gamma_) * s.a + gamma_ * x.a);
    m.applyPrescribed(x.t, x.e, &x.v, &x.a);
    x.bodies.q = s.bodies.q + h * s.bodies.v + h * h * ((0.5 - beta_) * s.bodies.a + beta_ * x.bodies.a);
    x.bodies.v = s.bodies.v + h * ((1 - gamma_) * s.bodies.a + gamma_ * x.bodies.a);
  };
  m.applyPrescribed(n.t, n.e, &n.v, &n.a);
  kinematics(n);
  AssemblyRequest req;
  req.time = n.t;
  req.allowInversion = ns_.allowInversion;
  req.kK = (1 - af_) * (bh2 + gamma_ * h * m.damping.stiffness);
  req.kM = (1 - am_) + (1 - af_) * gamma_ * h * m.damping.mass;
  req.pull = pull_;
  req.kE = (1 - af_) * bh2;
  req.kV = (1 - af_) * gamma_ * h;
  const VecX Ma_n = massTimes(m, s.a), Mba_n = mb_.massTimes(s.bodies.a);
  const VecX Rb1 = -mb_.gravityForce(m, n.t, false);
  const double ctol = ns_.tolerance * std::max(1.0, m.mesh.lengthScale());
  StepReport rep;
  double r0 = -1, lastIncrement = 1e300, coordinateSize = 1;
  AssemblyResult& out = work_;
  for (int it = 0; it <= ns_.maxIterations; ++it) {
    throwIfStopRequested(ns_.stop);
    req.velocity = &n.v;
    req.wantMatrix = false;
    assemble(m, pattern_, n.e, req, out);
    const VecX Rn1 = out.Qk + out.Qd - out.Qe;
    VecX Fp = VecX::Zero(m.dofCount()), Fb = VecX::Zero(nq);
    mb_.addForce(n.e, n.bodies.q, n.t, n.bodies.lambda, Fp, Fb);
    const VecX Ma = massTimes(m, n.a), Mba = mb_.massTimes(n.bodies.a);
    const VecX resP = (1 - am_) * Ma + am_ * Ma_n + (1 - af_) * (Rn1 + Fp) + af_ * s.residual;
    const VecX resB = (1 - am_) * Mba + am_ * Mba_n + (1 - af_) * (Rb1 + Fb) + af_ * s.bodies.residual;
    const VecX res = stacked(m, resP, resB);
    const VecX phi = mb_.values(n.e, n.bodies.q, n.t);
    const double scale = std::max({Ma.norm(), out.Qk.norm(), out.Qe.norm(), s.residual.norm(), Mba.norm(), Rb1.norm(),
                                   s.bodies.residual.norm(), Fp.norm(), Fb.norm(), residualFloor_, 1e-30});
    const double rel = res.norm() / scale;
    const double viol = nc ? phi.lpNorm<Eigen::Infinity>() : 0.0;
    if (!std::isfinite(rel) || !std::isfinite(viol))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the Newton residual became NaN or Inf at t = " + formatNumber(n.t));
    if (r0 < 0) r0 = rel;
    rep.residual = rel;
    rep.newtonIterations = it;
    // Converged also where the residual sits at its roundoff floor and the last increment was
    // at the roundoff of the coordinates (the plate integrator's criterion, GeneralizedAlpha.cpp).
    if ((rel <= ns_.tolerance || (it > 0 && rel <= 1e-3 && lastIncrement <= 1e-13 * coordinateSize)) && viol <= ctol) {
      n.residual = Rn1 + Fp;
      n.bodies.residual = Rb1 + Fb;
      n.newtonMatrix = {};
      swapResults(forces_, out);
      errorEstimate_ = h * h * (beta_ - 1.0 / 6.0) * (n.a - s.a);
      s = std::move(n);
      return rep;
    }
    if (it == ns_.maxIterations || (it > 3 && rel > 1e3 * std::max(r0, 1e-12))) break;
    req.wantMatrix = true;
    assemble(m, pattern_, n.e, req, out);
    ++rep.tangentEvaluations;
    const SparseMatrix G = mb_.jacobian(m, n.e, n.bodies.q, n.t);
    const double lam = 1 - af_;
    const SparseMatrix S = saddleMatrix(m, mb_, out.A, G, n.t, 1 - am_, lam * bh2, n.bodies.lambda);
    // Unknowns Δa and λ̃ = (1 − α_f) λ_{n+1}; the constraint rows divided by β h².
    const VecX sol = solveSaddle(S, -(res - lam * stacked(m, Fp, Fb)), -phi / bh2, n.t);
    lastIncrement = bh2 * sol.head(nf + nq).cwiseAbs().maxCoeff();
    coordinateSize =
        std::max({1.0, m.freePart(n.e).lpNorm<Eigen::Infinity>(), nq ? n.bodies.q.lpNorm<Eigen::Infinity>() : 0.0});
    m.addFree(n.a, sol.head(nf));
    n.bodies.a += sol.segment(nf, nq);
    n.bodies.lambda = sol.tail(nc) / lam;
    kinematics(n);
  }
  throw NumericalError(NumericalError::Kind::NewtonDiverged,
                       "Newton did not converge in the step from t = " + formatNumber(s.t) + " to " + formatNumber(n.t) +
                           " (relative residual " + formatNumber(r0, 3) + " -> " + formatNumber(rep.residual, 3) +
                           " after " + std::to_string(rep.newtonIterations) + " iterations)");
}

}  // namespace ancf
