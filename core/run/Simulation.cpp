// The analysis driver (Simulation.hpp): kinematic, static, explicit and implicit runs with
// output stepping, the energy account, adaptive steps (local error control, Zienkiewicz & Xie
// 1991) and the numerical-trouble checks, one advance() at a time.
#include "Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ArcLength.hpp"
#include "Format.hpp"
#include "MultibodyAlpha.hpp"
#include "MultibodyStatics.hpp"

namespace ancf {

namespace {

using Clock = std::chrono::steady_clock;
using Status = RunStatus;
using Kind = AnalysisSettings::Kind;

}  // namespace

Simulation::Simulation(const Scene& scene, StopFlag stop) : sc_(scene), stop_(stop) {
  energy_.emplace(scene.model, scene.analysis.kind == Kind::Static, &scene.multibody);
  st_.solver = initialState(sc_.model);
  if (sc_.multibody.active()) sc_.multibody.initialize(st_.solver);
}

Simulation::~Simulation() = default;

NewtonSettings Simulation::newtonSettings() const {
  const AnalysisSettings& an = sc_.analysis;
  return {an.newtonTol,
          an.newtonMaxIter,
          an.jacobian == AnalysisSettings::Jacobian::Reuse,
          stop_,
          an.inversion == AnalysisSettings::Inversion::Warn,
          an.linearSolver,
          an.ordering};
}

bool Simulation::finished() const { return st_.record.ended(); }

bool Simulation::atEnd() const {
  const AnalysisSettings& an = sc_.analysis;
  switch (an.kind) {
    case Kind::Kinematic: return true;
    case Kind::Static: return st_.solver.t >= 1.0 - 1e-12;
    default: return st_.solver.t >= an.tEnd - 1e-12 * an.tEnd;
  }
}

void Simulation::chargeTime() {
  const auto now = Clock::now();
  st_.record.wallSeconds += std::chrono::duration<double>(now - since_).count();
  since_ = now;
}

void Simulation::accounted(const State& s, const AssemblyResult& f) {
  EnergyAccount::Memory& next = energyNext_;
  next = st_.energy;  // into the storage kept from earlier steps
  energy_->update(next, s, f);
  const EnergyRow& row = next.last;
  // Nothing non-finite is written: such a state ends the run before anything of it is kept.
  for (double v : {row.kinetic, row.strain, row.gravity, row.externalWork, row.constraintWork, row.dissipated, row.total})
    if (!std::isfinite(v))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the energy account became NaN or Inf at t = " + formatNumber(s.t, 4));
}

void Simulation::commit(const AssemblyResult& f) {
  std::swap(st_.energy, energyNext_);
  const InversionCount& c = f.inversions;
  InversionReport& r = st_.record.inversion;
  if (c.points > 0 && !r.happened()) r = {st_.solver.t, c.element, c.xi, c.eta, c.zeta, c.detF, 0};
  r.maxPoints = std::max(r.maxPoints, c.points);
  const Multibody& mb = sc_.multibody;
  if (mb.constraintCount() > 0) {
    const State& x = st_.solver;
    st_.record.maxConstraintViolation =
        std::max(st_.record.maxConstraintViolation, mb.values(x.e, x.bodies.q, x.t).lpNorm<Eigen::Infinity>());
  }
}

void Simulation::account(const AssemblyResult& f) {
  accounted(st_.solver, f);
  commit(f);
}

template <class F>
void Simulation::notify(F&& call) {
  // An observer's NumericalError (a VTK writer refusing a NaN surface) is an output failure,
  // not the analysis's: it must not end the run as a numerical one with half-done bookkeeping.
  for (RunObserver* o : observers_) {
    try {
      call(*o);
    } catch (const NumericalError& e) { throw std::runtime_error(e.what()); }
  }
}

void Simulation::writeRow() {
  RunRecord& p = st_.record;
  const EnergyRow& row = st_.energy.last;
  p.maxEnergyError = std::max(p.maxEnergyError, std::abs(row.error));
  p.finalEnergyError = row.error;
  ++p.rowsWritten;
  notify([&](RunObserver& o) { o.output(*this, st_.solver, row); });
}

void Simulation::end(Status status) {
  st_.record.status = status;
  chargeTime();
  const RunSummary sum = summary();
  notify([&](RunObserver& o) { o.finished(*this, sum); });
}

void Simulation::fail(const std::string& kind, const std::string& message) {
  st_.record.failureKind = kind;
  st_.record.message = message + " (last good state: t = " + formatNumber(st_.solver.t, 4) + ")";
  end(Status::Failed);
}

void Simulation::makeSolver() {
  const Model& m = model();
  const AnalysisSettings& an = sc_.analysis;
  switch (an.kind) {
    case Kind::Kinematic: break;
    case Kind::Static: {
      StaticSettings ss;
      ss.steps = an.steps;
      ss.maxCutbacks = an.maxCutbacks;
      ss.lineSearch = an.lineSearch;
      ss.newton = newtonSettings();
      ss.newton.reuseJacobian = false;
      ss.continuation = an.continuation;
      ss.maxSteps = an.maxSteps;
      ss.targetIterations = an.arcLengthIterations;
      ss.maxGrowth = an.arcLengthGrowth;
      if (sc_.multibody.active()) statics_ = std::make_unique<MultibodyStatics>(m, sc_.multibody, ss);
      else if (ss.continuation == StaticSettings::Continuation::ArcLength)
        statics_ = std::make_unique<ArcLengthSolver>(m, ss);
      else statics_ = std::make_unique<StaticSolver>(m, ss);
      break;
    }
    case Kind::Explicit:
      integrator_ = std::make_unique<ExplicitIntegrator>(m, an.inversion == AnalysisSettings::Inversion::Warn);
      break;
    case Kind::Implicit:
      if (sc_.multibody.active()) {
        const Multibody& mb = sc_.multibody;
        integrator_ = an.scheme == AnalysisSettings::Scheme::HHT
                          ? std::unique_ptr<Integrator>(MultibodyAlpha::hht(m, mb, an.alpha, newtonSettings()))
                          : std::unique_ptr<Integrator>(MultibodyAlpha::chungHulbert(m, mb, an.rhoInf, newtonSettings()));
        break;
      }
      integrator_ = an.scheme == AnalysisSettings::Scheme::HHT
                        ? GeneralizedAlpha::hht(m, an.alpha, newtonSettings())
                        : GeneralizedAlpha::chungHulbert(m, an.rhoInf, newtonSettings());
      break;
  }
}

void Simulation::checkStableStep() {
  const AnalysisSettings& an = sc_.analysis;
  RunRecord& p = st_.record;
  if (an.stability == AnalysisSettings::Stability::Off) return;
  // The element bound proves stability wherever dt stays below 80 % of its step; beyond, or
  // when asked, the global power iteration decides (StableStep.hpp).
  const double bound = elementFrequencyBound(model(), st_.solver.e, stop_);
  p.stableStep = bound > 0 ? 2.0 / std::sqrt(bound) : 0.0;
  if (an.stableStep == AnalysisSettings::StableStep::Power || (p.stableStep > 0 && an.dt > 0.8 * p.stableStep)) {
    const double w2 = maxEigenFrequencySquared(model(), st_.solver.e, 0.0, stop_);
    p.stableStep = w2 > 0 ? 2.0 / std::sqrt(w2) : 0.0;
  }
  if (p.stableStep > 0 && an.dt > p.stableStep) {
    const std::string msg = "the time step dt = " + formatNumber(an.dt, 4) +
                            " s exceeds the stable step 2/omega_max = " + formatNumber(p.stableStep, 4) +
                            " s estimated at t = 0; use dt <= " + formatNumber(0.8 * p.stableStep, 4) +
                            " s, or the implicit analysis";
    if (an.stability == AnalysisSettings::Stability::Refuse) throw NumericalError(NumericalError::Kind::Unstable, msg);
    p.warnings.push_back(msg);
  } else if (p.stableStep > 0 && an.dt > 0.8 * p.stableStep) {
    p.warnings.push_back("dt = " + formatNumber(an.dt, 4) + " s is above 80% of the stable step estimate " +
                         formatNumber(p.stableStep, 4) +
                         " s; large deformation stiffens the plate and may lower it further");
  }
}

void Simulation::start() {
  const AnalysisSettings& an = sc_.analysis;
  st_.record.status = Status::Running;
  st_.record.stepSize = an.dt;
  notify([&](RunObserver& o) { o.started(*this); });
  if (an.kind == Kind::Explicit) checkStableStep();
  const bool undamped = an.scheme == AnalysisSettings::Scheme::HHT ? an.alpha == 0 : an.rhoInf == 1;
  if (an.kind == Kind::Implicit && sc_.multibody.constraintCount() > 0 && undamped)
    st_.record.warnings.push_back(
        "no numerical damping (rho_inf = 1 or alpha = 0) with joints or attachments: the index-3 multipliers' "
        "oscillation is not damped and may grow; rho_inf <= 0.9 damps it");
  makeSolver();
  switch (an.kind) {
    case Kind::Kinematic: {
      // The given shape only: no material terms, no solve.
      AssemblyResult f;
      f.Qk = f.Qd = f.Qe = VecX::Zero(model().dofCount());
      account(f);
      writeRow();
      end(Status::Completed);
      return;
    }
    case Kind::Static: account(statics_->initialize(st_.solver)); break;
    default: integrator_->initialize(st_.solver); account(integrator_->forces());
  }
  writeRow();
}

void Simulation::stepStatics() {
  State trial = st_.solver;
  const StepReport rep = statics_->step(trial);
  accounted(trial, statics_->forces());
  st_.solver = std::move(trial);
  commit(statics_->forces());
  st_.record.countStep(rep);
  writeRow();
  notify([&](RunObserver& o) { o.stepped(*this); });
}

void Simulation::applyPulls() {
  PullRecord& p = st_.pulls;
  const long n = static_cast<long>(p.events.size());
  bool changed = false;
  while (p.applied < n && p.events[static_cast<size_t>(p.applied)].t <= st_.solver.t) {
    const PullEvent& ev = p.events[static_cast<size_t>(p.applied++)];
    if (ev.kind == PullEvent::Kind::Release) p.active.reset();
    else p.active = ev.pull;
    changed = true;
  }
  // A kept Newton matrix holds the old pull's tangent: assemble it anew (and so a restored
  // state rebuilds the same matrix, NewtonMatrixPoint).
  if (changed) st_.solver.newtonMatrix = {};
  integrator_->setPull(p.active ? &*p.active : nullptr);
}

void Simulation::addPullEvent(const PullEvent& ev) {
  if (!sc_.analysis.dynamic())
    throw std::invalid_argument("pulls act in explicit and implicit analyses only; this one is " +
                                std::string(AnalysisSettings::kindName(sc_.analysis.kind)));
  if (!std::isfinite(ev.t) || ev.t < 0) throw std::invalid_argument("pull event: t must be finite and >= 0");
  const std::vector<PullEvent>& evs = st_.pulls.events;
  if (!evs.empty() && ev.t < evs.back().t)
    throw std::invalid_argument("pull event at t = " + formatNumber(ev.t, 17) + " comes before the last one at t = " +
                                formatNumber(evs.back().t, 17) + ": events must be in time order");
  checkPull(model(), ev.pull);
  st_.pulls.events.push_back(ev);
}

void Simulation::pullNow(PullEvent::Kind kind, const PullLoad& p) {
  const std::vector<PullEvent>& evs = st_.pulls.events;
  addPullEvent({std::max(st_.solver.t, evs.empty() ? 0.0 : evs.back().t), kind, p});
}

void Simulation::applyEdits() {
  EditRecord& r = st_.edits;
  const long before = r.applied, n = static_cast<long>(r.events.size());
  bool model = false;
  for (; r.applied < n && r.events[static_cast<size_t>(r.applied)].t <= st_.solver.t; ++r.applied)
    model = model || changesModel(r.events[static_cast<size_t>(r.applied)]);
  if (r.applied == before || !model) return;  // a speed of play: recorded, nothing restarts
  useEditedModel();
  makeSolver();
  integrator_->setPull(st_.pulls.active ? &*st_.pulls.active : nullptr);
  // The restart: accelerations (and an implicit scheme's R_n) at the state reached, under the
  // new model, so that the next step is the new model's from its start.
  integrator_->initialize(st_.solver);
  st_.solver.newtonMatrix = {};
  st_.energy.last = energy_->rebase(st_.energy, st_.solver, integrator_->forces());
}

void Simulation::useEditedModel() {
  const EditRecord& r = st_.edits;
  if (!changesModel(r.events, r.applied)) edited_.reset();
  else edited_ = std::make_unique<const Model>(Model::compile(editedSpec(sc_.model.spec(), r.events, r.applied)));
  energy_.emplace(model(), sc_.analysis.kind == Kind::Static, &sc_.multibody);
}

void Simulation::addEdit(const LiveEdit& e) {
  if (!sc_.analysis.dynamic())
    throw std::invalid_argument("live edits act in explicit and implicit analyses only; this one is " +
                                std::string(AnalysisSettings::kindName(sc_.analysis.kind)));
  checkLiveEdit(e);
  const std::vector<LiveEdit>& evs = st_.edits.events;
  if (!evs.empty() && e.t < evs.back().t)
    throw std::invalid_argument("edit at t = " + formatNumber(e.t, 17) + " comes before the last one at t = " +
                                formatNumber(evs.back().t, 17) + ": edits must be in time order");
  try {  // the model the edit makes must compile (a load the scene's rules would refuse)
    std::vector<LiveEdit> all = evs;
    all.push_back(e);
    (void)Model::compile(editedSpec(sc_.model.spec(), all, static_cast<long>(all.size())));
  } catch (const std::exception& err) { throw std::invalid_argument(std::string("edit refused: ") + err.what()); }
  st_.edits.events.push_back(e);
}

void Simulation::editNow(LiveEdit e) {
  const std::vector<LiveEdit>& evs = st_.edits.events;
  e.t = std::max(st_.solver.t, evs.empty() ? 0.0 : evs.back().t);
  addEdit(e);
}

void Simulation::stepDynamics() {
  const AnalysisSettings& an = sc_.analysis;
  RunRecord& p = st_.record;
  State& last = st_.solver;
  const double tEnd = an.tEnd, interval = sc_.output.interval;
  const bool adaptive = an.kind == Kind::Implicit && an.adaptive;
  applyPulls();
  applyEdits();
  const Model& m = model();
  // Error scale per coordinate: positions relative to the mesh size, gradients absolute.
  const double L = m.mesh.lengthScale();
  for (;;) {  // until a step is accepted
    throwIfStopRequested(stop_);
    const double nextOut = std::min(tEnd, p.nextOutput * interval);
    // Fixed steps land on k dt exactly (no drift of t by rounding).
    // (k counted from t, not from the steps taken: a short last step to an earlier t_end, then
    // resumed further, goes back onto the grid.)
    const double target = adaptive ? std::min(last.t + p.stepSize, nextOut)
                                   : std::min(tEnd, (std::floor(last.t / an.dt + 1e-9) + 1) * an.dt);
    const double step = target - last.t;
    State& trial = trial_;
    trial = last;  // into the storage kept from earlier steps
    StepReport rep;
    try {
      rep = integrator_->step(trial, step);
    } catch (const NumericalError&) {
      if (!adaptive || step <= an.dtMin) throw;
      ++p.rejectedSteps;
      p.stepSize = std::max(an.dtMin, 0.25 * step);
      continue;
    }
    if (adaptive) {
      const VecX& est = integrator_->lastErrorEstimate();
      double err = 0;
      for (int i = 0; i < m.dofCount(); ++i) {
        const bool positionDof = isPosition(i);
        err = std::max(err, std::abs(est[i]) / (an.errorTol * (positionDof ? L : 1.0)));
      }
      const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -1.0 / 3.0), 0.2, 2.0);
      if (err > 1.0 && step > an.dtMin * (1 + 1e-9)) {
        ++p.rejectedSteps;
        p.stepSize = std::max(an.dtMin, step * factor);
        continue;
      }
      p.stepSize = std::clamp(step * factor, an.dtMin, an.dtMax);
    }
    if (!trial.e.allFinite())
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the coordinates became NaN or Inf at t = " + formatNumber(target, 4));
    trial.t = target;
    accounted(trial, integrator_->forces());
    std::swap(last, trial);
    commit(integrator_->forces());
    p.countStep(rep);
    if (last.t >= nextOut - 1e-9 * std::max(an.dt, 1e-300) || last.t >= tEnd - 1e-12 * tEnd) {
      while (p.nextOutput * interval <= last.t + 1e-9 * an.dt) ++p.nextOutput;  // before the row's observers
      writeRow();
      const EnergyRow& row = st_.energy.last;
      if (an.energyBound > 0 && st_.energy.scale > 0 && row.error > an.energyBound)
        throw NumericalError(NumericalError::Kind::EnergyGrowth,
                             "the total energy grew by " + formatNumber(100 * row.error, 3) +
                                 "% of the energy scale by t = " + formatNumber(last.t, 4) + " s (bound " +
                                 formatNumber(100 * an.energyBound, 3) + "%): the step is too long for this motion");
    }
    notify([&](RunObserver& o) { o.stepped(*this); });
    return;
  }
}

bool Simulation::advance() {
  if (finished()) return false;
  since_ = Clock::now();
  try {
    if (st_.record.status == Status::NotStarted) {
      start();  // the row at t = 0 is this call's output
    } else {
      if (announce_) {
        announce_ = false;
        notify([&](RunObserver& o) { o.started(*this); });
      }
      if (atEnd()) {
        end(Status::Completed);
      } else if (stopRequested(stop_)) {
        end(Status::Stopped);
      } else {
        if (sc_.analysis.kind == Kind::Static) stepStatics();
        else stepDynamics();
        if (!finished() && atEnd()) end(Status::Completed);
      }
    }
  } catch (const StopRequested&) { end(Status::Stopped); } catch (const NumericalError& err) {
    fail(NumericalError::kindName(err.kind()), err.what());
  }
  if (!finished()) chargeTime();
  return !finished();
}

bool Simulation::advanceToNextOutput() {
  const long rows = st_.record.rowsWritten;
  while (st_.record.rowsWritten == rows)
    if (!advance()) return false;
  return true;
}

RunSummary Simulation::run() {
  while (advance()) {}
  return summary();
}

void Simulation::restore(const RunState& s) {
  const Model& m = sc_.model;
  const int n = m.dofCount();
  const State& x = s.solver;
  if (x.e.size() != n || x.v.size() != n || x.a.size() != n)
    throw SceneError("the state has " + std::to_string(x.e.size()) + " coordinates; the model has " + std::to_string(n));
  if (x.residual.size() != 0 && x.residual.size() != n) throw SceneError("the state's residual has the wrong length");
  if (x.newtonMatrix.valid && x.newtonMatrix.e.size() != n)
    throw SceneError("the state's Newton matrix point has the wrong length");
  if (x.loadStepping.step > 0 && x.loadStepping.previous.size() != n)
    throw SceneError("the state's load stepping has the wrong length");
  const Multibody& mb = sc_.multibody;
  const MultibodyState& b = x.bodies;
  const long nq = mb.coordinateCount(), nc = mb.constraintCount();
  if (mb.active() && (b.q.size() != nq || b.v.size() != nq || b.a.size() != nq || b.lambda.size() != nc ||
                      (b.residual.size() != 0 && b.residual.size() != nq)))
    throw SceneError("the state's bodies and multipliers do not fit the scene's " + std::to_string(mb.bodyCount()) +
                     " bodies and " + std::to_string(nc) + " constraints");
  if (s.pulls.applied < 0 || s.pulls.applied > static_cast<long>(s.pulls.events.size()))
    throw SceneError("the state's pulls say more events applied than it holds");
  for (const PullEvent& ev : s.pulls.events) try {
      checkPull(m, ev.pull);
    } catch (const std::invalid_argument& err) { throw SceneError(std::string("the state's ") + err.what()); }
  if (s.edits.applied < 0 || s.edits.applied > static_cast<long>(s.edits.events.size()))
    throw SceneError("the state's edits say more applied than it holds");
  for (const LiveEdit& e : s.edits.events) try {
      checkLiveEdit(e);
    } catch (const std::invalid_argument& err) { throw SceneError(std::string("the state's ") + err.what()); }
  if (!mb.active() && (b.q.size() != 0 || b.lambda.size() != 0))
    throw SceneError("the state has rigid bodies or multipliers; the scene has none");
  const EnergyAccount::Memory& en = s.energy;
  if (en.started && (en.ePrevious.size() != n || en.workForcePrevious.size() != n ||
                     en.reactionPrevious.size() != (m.prescribed.empty() ? 0 : n)))
    throw SceneError("the state's energy account has the wrong length");
  const RunRecord& g = s.record;
  if (g.steps < 0 || g.rejectedSteps < 0 || g.rowsWritten < 0 || g.nextOutput < 1 || !std::isfinite(x.t) || x.t < 0 ||
      !(g.stepSize >= 0) || !std::isfinite(g.stepSize))
    throw SceneError("the state's counters are out of range (steps, rows, next output, step size or t)");
  if (g.status != Status::NotStarted && g.rowsWritten == 0) {
    // Stopped or failed inside the start (the stable-step estimate, the initial accelerations):
    // nothing was accepted, so the resumed run starts over, with its checks.
    st_ = RunState{};
    st_.solver = initialState(m);
    if (sc_.multibody.active()) sc_.multibody.initialize(st_.solver);
    st_.record.resumes = g.resumes;
    useEditedModel();
    return;
  }
  const AnalysisSettings& an = sc_.analysis;
  if (g.status != Status::NotStarted) {
    if (an.kind == Kind::Implicit && x.residual.size() != n)
      throw SceneError("the state was not made by an implicit analysis (no residual R_n)");
    if (an.kind == Kind::Static && x.loadStepping.step <= 0)
      throw SceneError("the state was not made by a static analysis (no load stepping)");
  }
  st_ = s;
  st_.record.lastStep = {};
  useEditedModel();  // the model of the edits the state has applied; the solver is made on it
  if (st_.record.status == Status::NotStarted) return;
  announce_ = true;
  // The solver is a cache: made here, without initialize() (the state has it all).
  st_.record.status = Status::Running;
  st_.record.message.clear();
  st_.record.failureKind.clear();
  makeSolver();
}

RunSummary Simulation::summary() const {
  const Model& m = sc_.model;
  RunSummary sum;
  static_cast<RunRecord&>(sum) = st_.record;
  sum.scene = sc_.name.empty() ? sc_.source : sc_.name;
  sum.analysis = AnalysisSettings::kindName(sc_.analysis.kind);
  sum.tReached = st_.solver.t;
  sum.dofs = m.dofCount();
  sum.freeDofs = m.freeCount();
  sum.elements = m.mesh.elementCount();
  if (sum.inversion.happened()) sum.warnings.push_back(sum.inversion.sentence());
  return sum;
}

}  // namespace ancf
