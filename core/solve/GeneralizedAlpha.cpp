// Generalized-α (Chung & Hulbert 1993) in the force-averaged form
//   (1−α_m) M a_{n+1} + α_m M a_n + (1−α_f) R_{n+1} + α_f R_n = 0,  R = Q_k + Q_d − Q_e,
//   e_{n+1} = e_n + h v_n + h² [(½ − β) a_n + β a_{n+1}],  v_{n+1} = v_n + h [(1−γ) a_n + γ a_{n+1}],
// with γ = ½ − α_m + α_f, β = ¼ (1 − α_m + α_f)². HHT-α is α_m = 0, α_f = −α.
// R_n is kept for every coordinate, gradients included: a stress-free plate in free fall stays
// rigid with numerical damping on. R_n travels in the State (State::residual), and so does the
// point where modified Newton's kept matrix was assembled (State::newtonMatrix).
#include <cmath>
#include <stdexcept>

#include "Errors.hpp"
#include "Format.hpp"
#include "Integrators.hpp"

namespace ancf {

GeneralizedAlpha::GeneralizedAlpha(const Model& m, double am, double af, NewtonSettings ns)
    : m_(m),
      am_(am),
      af_(af),
      ns_(ns),
      residualFloor_(1e-12 * m.elasticForceScale()),
      pattern_(m),
      solver_(!m.hasFollowerLoads(), ns.linearSolver) {
  configureSolver(solver_, ns, m);
  gamma_ = 0.5 - am + af;
  beta_ = 0.25 * (1 - am + af) * (1 - am + af);
}

std::unique_ptr<GeneralizedAlpha> GeneralizedAlpha::chungHulbert(const Model& m, double rho, NewtonSettings ns) {
  if (!(rho >= 0 && rho <= 1)) throw std::invalid_argument("rho_inf must lie in [0, 1]");
  return std::unique_ptr<GeneralizedAlpha>(new GeneralizedAlpha(m, (2 * rho - 1) / (rho + 1), rho / (rho + 1), ns));
}

std::unique_ptr<GeneralizedAlpha> GeneralizedAlpha::hht(const Model& m, double alpha, NewtonSettings ns) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0)) throw std::invalid_argument("HHT alpha must lie in [-1/3, 0]");
  return std::unique_ptr<GeneralizedAlpha>(new GeneralizedAlpha(m, 0.0, -alpha, ns));
}

void configureSolver(LinearSolver& s, const NewtonSettings& ns, const Model& m) {
  s.setOrdering(ns.ordering);
  s.setTolerance(ns.tolerance);
  if (ns.linearSolver != LinearSolverKind::Pcg) return;
  // Free indices follow the global order (Model::compile): a node's free coordinates are a run.
  std::vector<int> starts;
  int lastNode = -1;
  for (int dof = 0; dof < m.dofCount(); ++dof) {
    const int f = m.freeIndex[dof], node = dof / kCoordinatesPerNode;
    if (f < 0) continue;
    if (node != lastNode) starts.push_back(f);
    lastNode = node;
  }
  starts.push_back(m.freeCount());
  s.setBlocks(std::move(starts));
}

AssemblyRequest assembleAtStart(const Model& m, const SystemPattern& pattern, State& s, bool allowInversion,
                                const PullLoad* pull, AssemblyResult& out) {
  m.applyPrescribed(s.t, s.e, &s.v, &s.a);
  AssemblyRequest req;
  req.time = s.t;
  req.allowInversion = allowInversion;
  req.velocity = &s.v;
  req.wantMatrix = true;
  req.kK = 0;
  req.kM = 1;
  req.pull = pull;
  assemble(m, pattern, s.e, req, out);
  return req;
}

void GeneralizedAlpha::initialize(State& s) {
  assembleAtStart(m_, pattern_, s, ns_.allowInversion, pull_, forces_);
  s.residual = forces_.Qk + forces_.Qd - forces_.Qe;
  VecX ap = VecX::Zero(m_.dofCount());
  for (const PrescribedCoordinate& p : m_.prescribed) ap[p.dof] = s.a[p.dof];
  const VecX rhs = -s.residual - massTimes(m_, ap);
  VecX a = ap;
  factored_ = {};  // the solver is about to hold the mass matrix, not a Newton matrix
  if (m_.freeCount() > 0) {
    if (!solver_.factorize(forces_.A))
      throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
    m_.setFree(a, solver_.solve(m_.freePart(rhs)));
  }
  s.a = a;
  s.newtonMatrix = {};
  errorEstimate_.resize(0);
}

AssemblyRequest GeneralizedAlpha::matrixRequest(double t, double h) const {
  AssemblyRequest req;
  req.time = t;
  req.allowInversion = ns_.allowInversion;
  req.wantMatrix = true;
  req.kK = (1 - af_) * (beta_ * h * h + gamma_ * h * m_.damping.stiffness);
  req.kM = (1 - am_) + (1 - af_) * gamma_ * h * m_.damping.mass;
  req.pull = pull_;
  req.kE = (1 - af_) * beta_ * h * h;
  req.kV = (1 - af_) * gamma_ * h;
  return req;
}

void GeneralizedAlpha::useMatrixAt(const NewtonMatrixPoint& p) {
  if (factored_.valid && factored_.t == p.t && factored_.h == p.h && factored_.e.size() == p.e.size() &&
      factored_.e == p.e)
    return;
  // A restored State: rebuild the kept matrix where it was assembled (the same bits, since A
  // depends on (e, t, h) only). Not counted as a tangent evaluation: it repeats one.
  factored_ = {};  // whatever happens below, the solver no longer holds the old factors
  assemble(m_, pattern_, p.e, matrixRequest(p.t, p.h), work_);
  if (!solver_.factorize(work_.A))
    throw NumericalError(NumericalError::Kind::NewtonDiverged,
                         "the kept Newton matrix is singular at t = " + formatNumber(p.t));
  factored_ = p;
}

StepReport GeneralizedAlpha::step(State& s, double h) {
  if (!ns_.reuseJacobian) return newtonStep(s, h, false);
  StepReport modified;
  try {
    return newtonStep(s, h, true, &modified);
  } catch (const NumericalError&) {
    // Modified Newton failed (it stalled, diverged, or wandered into an inverted or non-finite
    // state): the same step again with full Newton from the same state s (left as it was), so
    // that the kept matrix never makes a step fail that full Newton takes.
  }
  StepReport full;
  full.tangentEvaluations = modified.tangentEvaluations;
  full = newtonStep(s, h, false, &full);
  full.newtonIterations += modified.newtonIterations + 1;
  return full;
}

StepReport GeneralizedAlpha::newtonStep(State& s, double h, bool reuse, StepReport* report) {
  const Model& m = m_;
  if (s.residual.size() != m.dofCount())
    throw std::logic_error("GeneralizedAlpha::step on a state that initialize() has not prepared");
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
  AssemblyRequest req = matrixRequest(n.t, h);
  const VecX Ma_n = massTimes(m, s.a);
  const VecX& Rn = s.residual;
  StepReport local;
  StepReport& rep = report ? *report : local;
  double r0 = -1, prevRel = -1;
  AssemblyResult& out = work_;
  bool fresh = !(reuse && s.newtonMatrix.valid && s.newtonMatrix.h == h);
  if (!fresh) useMatrixAt(s.newtonMatrix);
  NewtonMatrixPoint kept = fresh ? NewtonMatrixPoint{} : s.newtonMatrix;  // the solver's matrix
  for (int it = 0; it <= ns_.maxIterations; ++it) {
    throwIfStopRequested(ns_.stop);
    req.velocity = &n.v;
    req.wantMatrix = false;  // the tangent only where a Newton step follows (below)
    assemble(m, pattern_, n.e, req, out);
    const VecX Rn1 = out.Qk + out.Qd - out.Qe;
    const VecX Ma = massTimes(m, n.a);
    const VecX res = (1 - am_) * Ma + am_ * Ma_n + (1 - af_) * Rn1 + af_ * Rn;
    const VecX rf = m.freePart(res);
    // Scale: the size of the terms that balance.
    const double scale = std::max({Ma.norm(), out.Qk.norm(), out.Qe.norm(), Rn.norm(), residualFloor_, 1e-30});
    const double rel = rf.norm() / scale;
    if (!std::isfinite(rel))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the Newton residual became NaN or Inf at t = " + formatNumber(n.t));
    if (r0 < 0) r0 = rel;
    rep.residual = rel;
    rep.newtonIterations = it;
    auto accept = [&]() {
      n.residual = Rn1;
      n.newtonMatrix = reuse ? std::move(kept) : NewtonMatrixPoint{};
      swapResults(forces_, out);
      errorEstimate_ = h * h * (beta_ - 1.0 / 6.0) * (n.a - s.a);
      s = std::move(n);
      return rep;
    };
    if (rel <= ns_.tolerance) return accept();
    if (it == ns_.maxIterations || (it > 3 && rel > 1e3 * std::max(r0, 1e-12))) break;
    // The kept matrix no longer contracts the residual fast enough: refresh it here.
    if (!fresh && prevRel > 0 && rel > 0.1 * prevRel) fresh = true;
    if (fresh) {
      req.wantMatrix = true;
      assemble(m, pattern_, n.e, req, out);  // the same forces, now with the matrix
      ++rep.tangentEvaluations;
      factored_ = {};
      if (!solver_.factorize(out.A))
        throw NumericalError(NumericalError::Kind::NewtonDiverged,
                             "the Newton matrix is singular at t = " + formatNumber(n.t));
      if (reuse) {
        kept = {true, n.t, h, n.e};
        factored_ = kept;
      }
      fresh = !reuse;
    }
    prevRel = rel;
    const VecX da = solver_.solve(-rf);
    // Converged also where the residual sits at its roundoff floor: the position increment
    // β h² Δa is then at the roundoff level of the coordinates.
    const double emax = std::max(1.0, m.freePart(n.e).lpNorm<Eigen::Infinity>());
    if (it > 0 && rel <= 1e-3 && beta_ * h * h * da.cwiseAbs().maxCoeff() <= 1e-13 * emax) return accept();
    m.addFree(n.a, da);
    kinematics(n);
  }
  throw NumericalError(NumericalError::Kind::NewtonDiverged,
                       "Newton did not converge in the step from t = " + formatNumber(s.t) + " to " + formatNumber(n.t) +
                           " (relative residual " + formatNumber(r0, 3) + " -> " + formatNumber(rep.residual, 3) +
                           " after " + std::to_string(rep.newtonIterations) + " iterations)");
}

}  // namespace ancf
