// A static equilibrium with a node's position prescribed (StaticDrag.hpp): the node's r
// eliminated as a fixed coordinate, Newton of Statics.hpp at the full loads from the last
// equilibrium, continuation in the prescribed displacement, reaction R = Q_k − Q_e on r.
#include "StaticDrag.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "Format.hpp"

namespace ancf {

namespace {

/// The scene's spec with the free components of node's r (and of each held node's) prescribed.
ModelSpec withHeldNodes(const Model& m, int node, const std::vector<HeldNode>& held, std::array<bool, 3>& free) {
  if (node < 0 || node >= m.mesh.nodeCount())
    throw std::invalid_argument("static drag: node " + std::to_string(node) + " does not exist (the model has " +
                                std::to_string(m.mesh.nodeCount()) + " nodes)");
  ModelSpec spec = m.spec();
  auto hold = [&](int n, std::array<bool, 3>* freeOut) {
    for (int c = 0; c < 3; ++c) {
      const bool f = m.freeIndex[positionIndex(n, c)] >= 0;
      if (freeOut) (*freeOut)[c] = f;
      if (f) spec.prescribed.push_back({positionIndex(n, c), TimeFunction{}});
    }
  };
  hold(node, &free);
  if (!(free[0] || free[1] || free[2]))
    throw std::invalid_argument("static drag: the position of node " + std::to_string(node) +
                                " is fixed by a constraint");
  for (const HeldNode& h : held)
    if (h.node != node && h.node >= 0 && h.node < m.mesh.nodeCount()) hold(h.node, nullptr);
  return spec;
}

}  // namespace

StaticDrag::StaticDrag(const Model& m, const VecX& equilibrium, int node, const std::vector<HeldNode>& held,
                       StaticSettings st)
    : node_(node), st_(st), maxStep_(0.5 * m.mesh.lengthScale()) {
  model_ = std::make_unique<const Model>(Model::compile(withHeldNodes(m, node, held, free_)));
  // The prescribed coordinates of the state hold their values (the target, the held positions,
  // the scene's constraints at τ = 1): Newton must not overwrite them from the model's offsets.
  st_.keepPrescribed = true;
  state_.t = 1.0;
  state_.e = equilibrium;
  for (const HeldNode& h : held)
    if (h.node != node && h.node >= 0 && h.node < m.mesh.nodeCount())
      for (int c = 0; c < 3; ++c)
        if (m.freeIndex[positionIndex(h.node, c)] >= 0) state_.e[positionIndex(h.node, c)] = h.position[c];
  pattern_ = std::make_unique<SystemPattern>(*model_);
  solver_ = std::make_unique<LinearSolver>(!model_->hasFollowerLoads(), st_.newton.linearSolver);
  residual_ = std::make_unique<StaticResidual>(*model_, *pattern_);
  configureSolver(*solver_, st_.newton, *model_);
  AssemblyRequest req = equilibriumRequest();
  assemble(*model_, *pattern_, state_.e, req, forces_);
}

StaticDrag::~StaticDrag() = default;

Vec3 StaticDrag::position() const { return state_.e.segment<3>(positionIndex(node_)); }

Vec3 StaticDrag::reaction() const {
  return forces_.Qk.segment<3>(positionIndex(node_)) - forces_.Qe.segment<3>(positionIndex(node_));
}

AssemblyRequest StaticDrag::equilibriumRequest() const {
  AssemblyRequest req;
  req.time = 1.0;
  req.statics = true;
  req.allowInversion = st_.newton.allowInversion;
  return req;
}

bool StaticDrag::factorizeAt(const VecX& e, Report& rep) {
  AssemblyRequest req = equilibriumRequest();
  req.wantMatrix = true;
  factorized_ = false;
  assemble(*model_, *pattern_, e, req, tangent_);
  ++rep.tangents;
  throwIfStopRequested(st_.newton.stop);
  factorized_ = solver_->factorize(tangent_.A);
  throwIfStopRequested(st_.newton.stop);
  return factorized_;
}

bool StaticDrag::modifiedNewton(State& trial, AssemblyResult& forces, Report& rep, double tol) {
  AssemblyRequest req = equilibriumRequest();
  // At the scene's tolerance, on to kMargin of it while the iterations still contract.
  const double goal = tol > st_.newton.tolerance ? tol : kMargin * tol;
  VecX rf;
  double previous = 0;
  bool freshStep = false;  // the last step was taken with a tangent of this solve's previous iterate
  try {
    assemble(*model_, *pattern_, trial.e, req, forces);
    ++rep.assemblies;
    for (int it = 0; it <= st_.newton.maxIterations; ++it) {
      throwIfStopRequested(st_.newton.stop);
      const double rn = residual_->free(forces, rf), rel = rn / residual_->scale(forces);
      if (!std::isfinite(rel)) return false;
      const double ratio = it == 0 ? 0.0 : rn / previous;
      // Converged: at the goal, or under the tolerance where the iterations stall (the roundoff
      // floor); as in staticNewton, a residual at the roundoff of the elastic forces that no
      // longer falls (a tiny load).
      if (rel <= goal || (ratio > kContraction && rel <= tol) || (it > 0 && residualAtRoundoff(*model_, rn, previous))) {
        rep.residual = rel;
        return true;
      }
      if (it == st_.newton.maxIterations) return false;
      if (ratio > kContraction && freshStep) return false;  // Newton itself struggles: its line search
      // A fresh tangent where there is none, where the kept one no longer contracts, or where
      // at its rate the goal is more than kRefreshBeyond iterations away.
      freshStep = !factorized_ || ratio > kContraction ||
                  (it > 1 && std::log(goal / rel) / std::log(std::max(ratio, 1e-300)) > kRefreshBeyond);
      if (freshStep && !factorizeAt(trial.e, rep)) return false;
      previous = rn;
      const VecX dx = solver_->solve(-rf);
      if (!dx.allFinite()) return false;
      model_->addFree(trial.e, dx);
      ++rep.newtonIterations;
      assemble(*model_, *pattern_, trial.e, req, forces);
      ++rep.assemblies;
    }
  } catch (const NumericalError&) {}  // inverted or not finite: the step was too long
  return false;
}

State StaticDrag::predict(const Vec3& p, Report& rep) {
  State start = state_;
  auto placeNode = [&](VecX& e, const Vec3& at) {
    for (int c = 0; c < 3; ++c)
      if (free_[c]) e[positionIndex(node_, c)] = at[c];
  };
  placeNode(start.e, p);
  const Vec3 dp = p - position();
  if (predictor_ == Predictor::Node || dp.norm() == 0 || !modified_) return start;
  // The linear response of the free coordinates to the move dp of the node:
  //   r(e + Δe, p + dp) ≈ r + K Δe + (∂r/∂p) dp = 0,  Δe = −K⁻¹ (r + (∂r/∂p) dp),
  // with (∂r/∂p) dp by a forward difference over a move of 1e-4 of maxStep (the residual is
  // smooth there: its roundoff, relative 1e-16, is far below), K the kept tangent.
  try {
    if (!factorized_ && !factorizeAt(state_.e, rep)) return start;
    const double h = std::min(1.0, 1e-4 * maxStep_ / dp.norm());
    VecX probe = state_.e, r0, r1;
    placeNode(probe, position() + h * dp);
    assemble(*model_, *pattern_, probe, equilibriumRequest(), iterate_);
    ++rep.assemblies;
    residual_->free(forces_, r0);
    residual_->free(iterate_, r1);
    const VecX dx = solver_->solve(-(r0 + (r1 - r0) / h));
    if (dx.allFinite()) model_->addFree(start.e, dx);
  } catch (const NumericalError&) {}  // the probe inverted an element: no prediction
  return start;
}

bool StaticDrag::solveAt(const Vec3& p, Report& rep, double tol) {
  State start = predict(p, rep);
  State trial = start;
  AssemblyResult& forces = iterate_;  // kept: its kernels' scratch and its thread governor
  bool ok = modified_ && modifiedNewton(trial, forces, rep, tol);
  if (!ok) {  // full Newton with its line search, from the start again
    trial = std::move(start);
    StaticSettings st = st_;
    st.newton.tolerance = tol;
    StepReport step;
    ok = staticNewton(*model_, *pattern_, *solver_, trial, 1.0, st, step, forces, nullptr, residual_.get());
    rep.newtonIterations += step.newtonIterations;
    rep.tangents += step.tangentEvaluations;
    rep.residual = step.residual;
    factorized_ = step.tangentEvaluations > 0 || factorized_;  // the solver holds its last tangent
  }
  if (!ok) return false;
  state_ = std::move(trial);
  std::swap(forces_, iterate_);
  ++rep.substeps;
  return true;
}

StaticDrag::Report& StaticDrag::Report::operator+=(const Report& o) {
  substeps += o.substeps;
  newtonIterations += o.newtonIterations;
  tangents += o.tangents;
  halvings += o.halvings;
  assemblies += o.assemblies;
  residual = o.residual;
  return *this;
}

StaticDrag::Report StaticDrag::moveTo(const Vec3& target, StopFlag stop, double tolerance, StopFlag redirect) {
  st_.newton.stop = stop;
  const double tol = tolerance > 0 ? std::max(tolerance, st_.newton.tolerance) : st_.newton.tolerance;
  Report rep;
  struct AddToTotals {  // also where a stop or a failure leaves by an exception
    Report& rep;
    Report& totals;
    ~AddToTotals() { totals += rep; }
  } addToTotals{rep, totals_};
  Vec3 to = position();
  for (int c = 0; c < 3; ++c)
    if (free_[c]) to[c] = target[c];
  // Substeps of at most maxStep_; a substep that fails is halved (at most maxCutbacks times in
  // a row), and the next grows back by 1.5 up to maxStep_.
  double step = maxStep_;
  int halvingsInARow = 0;
  for (;;) {
    const Vec3 from = position();
    const double left = (to - from).norm();
    if (left <= 1e-15 * std::max(1.0, to.norm()) && rep.substeps > 0) return rep;
    const Vec3 p = left <= step ? to : Vec3(from + (step / left) * (to - from));
    if (solveAt(p, rep, tol)) {
      if (p == to) return rep;
      throwIfStopRequested(redirect);
      halvingsInARow = 0;
      step = std::min(maxStep_, 1.5 * step);
      continue;
    }
    if (++halvingsInARow > st_.maxCutbacks)
      throw NumericalError(NumericalError::Kind::NewtonDiverged, "static drag: Newton did not converge moving node " +
                                                                     std::to_string(node_) + " by " +
                                                                     formatNumber((p - from).norm()) + " m after " +
                                                                     std::to_string(st_.maxCutbacks) + " halvings");
    ++rep.halvings;
    step = 0.5 * std::min(step, left);
  }
}

}  // namespace ancf
