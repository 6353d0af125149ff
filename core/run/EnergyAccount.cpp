#include "EnergyAccount.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ancf {

EnergyAccount::EnergyAccount(const Model& m, bool statics, const Multibody* mb)
    : m_(m), mb_(mb && mb->active() ? mb : nullptr), statics_(statics), floor_(1e-24 * m.elasticEnergyScale()) {
  for (const Load& l : m.loads)
    if (l.kind == Load::Kind::Gravity) {
      gravityLoads_.push_back(l);
      unitGravity_.push_back(gravityForce(m, l.vector));
      if (statics || (l.scale && l.scale->kind != TimeFunction::Kind::Constant)) gravityAsWork_ = true;
    }
  if (!gravityAsWork_) gravityConstant_ = gravityForceAt(0);  // the same at every t
}

VecX EnergyAccount::gravityForceAt(double t) const {
  VecX Q = VecX::Zero(m_.dofCount());
  for (size_t k = 0; k < gravityLoads_.size(); ++k) Q += loadScale(gravityLoads_[k], t, false) * unitGravity_[k];
  return Q;
}

std::pair<double, double> EnergyAccount::updateBodies(Memory& M, const State& s, bool accumulate) const {
  const Multibody& mb = *mb_;
  const VecX& q = s.bodies.q;
  const VecX Qg = mb.gravityForce(m_, s.t, statics_);
  VecX plate = VecX::Zero(m_.dofCount()), body = VecX::Zero(mb.coordinateCount());
  if (s.bodies.lambda.size() == mb.constraintCount()) mb.addForce(s.e, q, s.t, -s.bodies.lambda, plate, body);
  VecX link(plate.size() + body.size());
  link << plate, body;
  if (accumulate && M.qPrevious.size() == q.size()) {
    VecX dx(link.size());
    dx << s.e - M.ePrevious, q - M.qPrevious;
    M.constraintWork += 0.5 * (link + M.linkForcePrevious).dot(dx);
    if (gravityAsWork_) M.externalWork += 0.5 * (Qg + M.bodyGravityPrevious).dot(q - M.qPrevious);
  }
  M.qPrevious = q;
  M.bodyGravityPrevious = Qg;
  M.linkForcePrevious = link;
  return {mb.kineticEnergy(s.bodies.v), -Qg.dot(q)};
}

EnergyRow EnergyAccount::update(Memory& M, const State& s, const AssemblyResult& f) const {
  return record(M, s, f, true);
}

EnergyRow EnergyAccount::rebase(Memory& M, const State& s, const AssemblyResult& f) const {
  // The stored energies at the same coordinates under the new model, against the old total:
  // what they jumped by (ΔV_g for a new gravity) is the edit's work, into W_ext.
  const double before = M.last.total;
  EnergyRow r = record(M, s, f, false);
  M.externalWork += r.total - before;
  r.externalWork = M.externalWork;
  close(M, r);
  return r;
}

void EnergyAccount::close(Memory& M, EnergyRow& r) const {
  r.total = r.kinetic + r.strain + (gravityAsWork_ ? 0.0 : r.gravity) - r.externalWork - r.constraintWork + r.dissipated;
  if (!M.started) {
    M.total0 = r.total;
    M.gravity0 = r.gravity;
    M.started = true;
  }
  M.scale = std::max({M.scale, r.kinetic + r.strain + std::abs(r.gravity - M.gravity0) + std::abs(r.externalWork) +
                                   std::abs(r.constraintWork) + r.dissipated});
  const double scale = std::max(M.scale, floor_);
  r.error = scale > 0 ? (r.total - M.total0) / scale : 0.0;
  M.last = r;
}

EnergyRow EnergyAccount::record(Memory& M, const State& s, const AssemblyResult& f, bool accumulate) const {
  // The same arithmetic as the vector expressions Q_e − Q_g, (M ë + Q_k + Q_d − Q_e) at the
  // prescribed coordinates and ½ ėᵀ(M ė), into the scratch vectors.
  if (gravityAsWork_) work_ = f.Qe;
  else work_ = f.Qe - gravityConstant_;
  reaction_.resize(0);
  if (!m_.prescribed.empty()) {
    if (!statics_) massTimes(m_, s.a, massA_);
    reaction_.setZero(m_.dofCount());
    for (const PrescribedCoordinate& p : m_.prescribed) {
      const int d = p.dof;
      reaction_[d] = (statics_ ? 0.0 : massA_[d]) + f.Qk[d] + f.Qd[d] - f.Qe[d];
    }
  }
  const double pDamp = f.Qd.dot(s.v);
  if (M.started && accumulate) {
    de_ = s.e - M.ePrevious;
    M.externalWork += 0.5 * (work_ + M.workForcePrevious).dot(de_);
    if (reaction_.size()) M.constraintWork += 0.5 * (reaction_ + M.reactionPrevious).dot(de_);
    M.dissipated += 0.5 * (s.t - M.tPrevious) * (pDamp + M.dampingPowerPrevious);
  }
  const std::pair<double, double> bodies = mb_ ? updateBodies(M, s, accumulate) : std::pair<double, double>{0.0, 0.0};
  M.ePrevious = s.e;
  std::swap(M.workForcePrevious, work_);
  std::swap(M.reactionPrevious, reaction_);
  M.tPrevious = s.t;
  M.dampingPowerPrevious = pDamp;
  massTimes(m_, s.v, massV_);
  EnergyRow r;
  r.t = s.t;
  r.kinetic = 0.5 * s.v.dot(massV_);  // kineticEnergy(m_, s.v)
  r.strain = f.strainEnergy;
  r.gravity = f.gravityPotential;
  r.externalWork = M.externalWork;
  r.constraintWork = M.constraintWork;
  r.dissipated = M.dissipated;
  if (mb_) {
    r.kinetic += bodies.first;
    r.gravity += bodies.second;
  }
  r.invertedPoints = f.inversions.points;
  close(M, r);
  return r;
}

}  // namespace ancf
