// Generalized-α (Chung & Hulbert 1993) in the force-averaged form
//   (1−α_m) M a_{n+1} + α_m M a_n + (1−α_f) R_{n+1} + α_f R_n = 0,  R = Q_k + Q_d − Q_e,
//   e_{n+1} = e_n + h v_n + h² [(½ − β) a_n + β a_{n+1}],  v_{n+1} = v_n + h [(1−γ) a_n + γ a_{n+1}],
// with γ = ½ − α_m + α_f, β = ¼ (1 − α_m + α_f)². HHT-α is α_m = 0, α_f = −α.
// R_n is kept for every coordinate, gradients included: a stress-free plate in free fall stays
// rigid with numerical damping on.
#include <cmath>

#include "Errors.hpp"
#include "Integrators.hpp"

namespace ancf {

GeneralizedAlpha::GeneralizedAlpha(const Model& m, double am, double af, NewtonSettings ns)
    : m_(m), am_(am), af_(af), ns_(ns) {
  gamma_ = 0.5 - am + af;
  beta_ = 0.25 * (1 - am + af) * (1 - am + af);
  pattern_ = std::make_shared<SystemPattern>(m);
  solver_ = std::make_shared<LinearSolver>(!m.hasFollowerLoads());
}

GeneralizedAlpha GeneralizedAlpha::chungHulbert(const Model& m, double rho, NewtonSettings ns) {
  if (!(rho >= 0 && rho <= 1)) throw std::invalid_argument("rho_inf must lie in [0, 1]");
  return GeneralizedAlpha(m, (2 * rho - 1) / (rho + 1), rho / (rho + 1), ns);
}

GeneralizedAlpha GeneralizedAlpha::hht(const Model& m, double alpha, NewtonSettings ns) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0)) throw std::invalid_argument("HHT alpha must lie in [-1/3, 0]");
  return GeneralizedAlpha(m, 0.0, -alpha, ns);
}

void GeneralizedAlpha::initialize(State& s) {
  m_.applyPrescribed(s.t, s.e, &s.v, &s.a);
  AssemblyRequest req;
  req.time = s.t;
  req.velocity = &s.v;
  req.wantMatrix = true;
  req.kK = 0;
  req.kM = 1;
  assemble(m_, *pattern_, s.e, req, forces_);
  Rn_ = forces_.Qk + forces_.Qd - forces_.Qe;
  VecX ap = VecX::Zero(m_.dofCount());
  for (const PrescribedCoordinate& p : m_.prescribed) ap[p.dof] = s.a[p.dof];
  const VecX rhs = -Rn_ - massTimes(m_, ap);
  VecX a = ap;
  if (m_.freeCount() > 0) {
    if (!solver_->factorize(forces_.A))
      throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
    haveFactor_ = false;  // the solver now holds the mass matrix, not a Newton matrix
    m_.setFree(a, solver_->solve(m_.freePart(rhs)));
  }
  s.a = a;
}

StepReport GeneralizedAlpha::step(State& s, double h) {
  const Model& m = m_;
  State n = s;
  n.t = s.t + h;
  // Predictor: a_{n+1} = a_n.
  n.a = s.a;
  auto kinematics = [&](State& x) {
    x.e = s.e + h * s.v + h * h * ((0.5 - beta_) * s.a + beta_ * x.a);
    x.v = s.v + h * ((1 - gamma_) * s.a + gamma_ * x.a);
    m.applyPrescribed(x.t, x.e, &x.v, &x.a);
  };
  m.applyPrescribed(n.t, n.e, &n.v, &n.a);
  kinematics(n);
  AssemblyRequest req;
  req.time = n.t;
  req.wantMatrix = true;
  req.kK = (1 - af_) * (beta_ * h * h + gamma_ * h * m.damping.stiffness);
  req.kM = (1 - am_) + (1 - af_) * gamma_ * h * m.damping.mass;
  const VecX Ma_n = massTimes(m, s.a);
  StepReport rep;
  double r0 = -1, prevRel = -1;
  AssemblyResult out;
  bool fresh = !(ns_.reuseJacobian && haveFactor_ && factorStep_ == h);
  for (int it = 0; it <= ns_.maxIterations; ++it) {
    req.velocity = &n.v;
    req.wantMatrix = fresh;
    assemble(m, *pattern_, n.e, req, out);
    const VecX Rn1 = out.Qk + out.Qd - out.Qe;
    const VecX Ma = massTimes(m, n.a);
    const VecX res = (1 - am_) * Ma + am_ * Ma_n + (1 - af_) * Rn1 + af_ * Rn_;
    const VecX rf = m.freePart(res);
    // Scale: the size of the terms that balance.
    const double scale = std::max({Ma.norm(), out.Qk.norm(), out.Qe.norm(), Rn_.norm(), 1e-30});
    const double rel = rf.norm() / scale;
    if (!std::isfinite(rel))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the Newton residual became NaN or Inf at t = " + std::to_string(n.t));
    if (r0 < 0) r0 = rel;
    rep.residual = rel;
    rep.newtonIterations = it;
    auto accept = [&]() {
      prevRn_ = std::move(Rn_);
      prevForces_ = std::move(forces_);
      Rn_ = Rn1;
      forces_ = std::move(out);
      errEst_ = h * h * (beta_ - 1.0 / 6.0) * (n.a - s.a);
      s = std::move(n);
      return rep;
    };
    if (rel <= ns_.tolerance) return accept();
    if (it == ns_.maxIterations || (it > 3 && rel > 1e3 * std::max(r0, 1e-12))) break;
    if (!fresh && prevRel > 0 && rel > 0.1 * prevRel) {
      // The kept matrix no longer contracts the residual fast enough: refresh it here.
      fresh = true;
      req.wantMatrix = true;
      assemble(m, *pattern_, n.e, req, out);
    }
    if (fresh) {
      ++rep.tangentEvaluations;
      if (!solver_->factorize(out.A))
        throw NumericalError(NumericalError::Kind::NewtonDiverged,
                             "the Newton matrix is singular at t = " + std::to_string(n.t));
      haveFactor_ = true;
      factorStep_ = h;
      fresh = !ns_.reuseJacobian;
    }
    prevRel = rel;
    const VecX da = solver_->solve(-rf);
    // Converged also where the residual sits at its roundoff floor: the position increment
    // β h² Δa is then at the roundoff level of the coordinates.
    const double emax = std::max(1.0, m.freePart(n.e).lpNorm<Eigen::Infinity>());
    if (it > 0 && rel <= 1e-3 && beta_ * h * h * da.cwiseAbs().maxCoeff() <= 1e-13 * emax) return accept();
    m.addFree(n.a, da);
    kinematics(n);
  }
  throw NumericalError(NumericalError::Kind::NewtonDiverged,
                       "Newton did not converge in the step from t = " + std::to_string(s.t) +
                           " to " + std::to_string(n.t) + " (relative residual " +
                           std::to_string(r0) + " -> " + std::to_string(rep.residual) + " after " +
                           std::to_string(rep.newtonIterations) + " iterations)");
}

}  // namespace ancf
