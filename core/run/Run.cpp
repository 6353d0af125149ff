// The analysis driver: kinematic, static, explicit and implicit runs with output stepping,
// energy accounting (trapezoidal work integrals) and the numerical-trouble checks.
#include "Run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "Integrators.hpp"
#include "ProgressLine.hpp"

namespace ancf {

namespace fs = std::filesystem;

Json RunSummary::toJson() const {
  Json j;
  j["scene"] = scene;
  j["analysis"] = analysis;
  j["status"] = status;
  j["message"] = message;
  if (!failureKind.empty()) j["failure"] = failureKind;
  j["t_reached"] = tReached;
  j["steps"] = steps;
  j["rejected_steps"] = rejectedSteps;
  j["newton_iterations"] = newtonIterations;
  j["newton_iterations_per_step"] = steps > 0 ? double(newtonIterations) / double(steps) : 0.0;
  j["tangent_evaluations"] = tangentEvaluations;
  j["wall_seconds"] = wallSeconds;
  j["energy_error_max"] = maxEnergyError;
  j["energy_error_final"] = finalEnergyError;
  if (stableStep > 0) j["stable_step_estimate"] = stableStep;
  j["dofs"] = dofs;
  j["free_dofs"] = freeDofs;
  j["elements"] = elements;
  j["warnings"] = warnings;
  return j;
}

namespace {

using Clock = std::chrono::steady_clock;

struct StopRun {};  ///< thrown out of a static load step when RunOptions::stop is set

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

/// Writes points.csv and energy.csv row by row (each row flushed whole).
class OutputWriter {
 public:
  OutputWriter(const Scene& sc, const std::string& dir) : sc_(sc) {
    if (dir.empty()) return;
    fs::create_directories(dir);
    points_.open(dir + "/points.csv", std::ios::trunc);
    energy_.open(dir + "/energy.csv", std::ios::trunc);
    if (!points_ || !energy_) throw std::runtime_error("cannot write into " + dir);
    std::string h = "t";
    for (const TrackedPoint& p : sc.output.points) h += "," + p.name + "_x," + p.name + "_y," + p.name + "_z";
    points_ << h << "\n" << std::flush;
    energy_ << "t,kinetic,strain,gravity,external_work,constraint_work,dissipated,total,error\n" << std::flush;
  }
  void write(const State& s, const EnergyRow& er) {
    if (!points_.is_open()) return;
    std::string row = num(s.t);
    for (const TrackedPoint& p : sc_.output.points) {
      const Vec3 r = materialPosition(sc_.model, s.e, p.element, p.xi, p.eta, p.zeta);
      row += "," + num(r.x()) + "," + num(r.y()) + "," + num(r.z());
    }
    points_ << row << "\n" << std::flush;
    energy_ << num(er.t) << "," << num(er.kinetic) << "," << num(er.strain) << "," << num(er.gravity) << ","
            << num(er.externalWork) << "," << num(er.constraintWork) << "," << num(er.dissipated) << ","
            << num(er.total) << "," << num(er.error) << "\n"
            << std::flush;
  }

 private:
  const Scene& sc_;
  std::ofstream points_, energy_;
};

/// Energy balance T + U + V_g − W_ext − W_c + D. Work integrals are trapezoidal over the
/// coordinate increments (W = ∫ Q · de), so statics and dynamics are accounted alike; gravity
/// counts as a potential where its scale is constant in time (dynamics), as work otherwise.
class EnergyAccount {
 public:
  EnergyAccount(const Model& m, bool statics) : m_(m), statics_(statics) {
    for (const Load& l : m.loads)
      if (l.kind == Load::Kind::Gravity) {
        gravityLoads_.push_back(l);
        unitGravity_.push_back(ancf::gravityForce(m, l.vector));
        if (statics || (l.scale && l.scale->kind != TimeFunction::Kind::Constant)) gravityAsWork_ = true;
      }
  }
  EnergyRow update(const State& s, const AssemblyResult& f) {
    const VecX Qwork = gravityAsWork_ ? f.Qe : VecX(f.Qe - gravityForce(s.t));
    VecX reaction;
    if (!m_.prescribed.empty()) {
      const VecX r = (statics_ ? VecX::Zero(m_.dofCount()) : massTimes(m_, s.a)) + f.Qk + f.Qd - f.Qe;
      reaction = VecX::Zero(m_.dofCount());
      for (const PrescribedCoordinate& p : m_.prescribed) reaction[p.dof] = r[p.dof];
    }
    const double pDamp = f.Qd.dot(s.v);
    if (haveStart_) {
      const VecX de = s.e - ePrev_;
      wExt_ += 0.5 * (Qwork + QworkPrev_).dot(de);
      if (reaction.size()) wCon_ += 0.5 * (reaction + reactionPrev_).dot(de);
      dis_ += 0.5 * (s.t - tPrev_) * (pDamp + pDampPrev_);
    }
    ePrev_ = s.e;
    QworkPrev_ = Qwork;
    reactionPrev_ = reaction;
    tPrev_ = s.t;
    pDampPrev_ = pDamp;
    EnergyRow r;
    r.t = s.t;
    r.kinetic = kineticEnergy(m_, s.v);
    r.strain = f.strainEnergy;
    r.gravity = f.gravityPotential;
    r.externalWork = wExt_;
    r.constraintWork = wCon_;
    r.dissipated = dis_;
    r.total = r.kinetic + r.strain + (gravityAsWork_ ? 0.0 : r.gravity) - r.externalWork - r.constraintWork + r.dissipated;
    if (!haveStart_) {
      total0_ = r.total;
      gravity0_ = r.gravity;
      haveStart_ = true;
    }
    scale_ = std::max({scale_, r.kinetic + r.strain + std::abs(r.gravity - gravity0_) +
                                   std::abs(r.externalWork) + std::abs(r.constraintWork) + r.dissipated});
    r.error = scale_ > 0 ? (r.total - total0_) / scale_ : 0.0;
    last_ = r;
    return r;
  }
  double scale() const { return scale_; }
  const EnergyRow& last() const { return last_; }

 private:
  VecX gravityForce(double t) const {
    VecX Q = VecX::Zero(m_.dofCount());
    for (size_t k = 0; k < gravityLoads_.size(); ++k) Q += loadScale(gravityLoads_[k], t, false) * unitGravity_[k];
    return Q;
  }
  const Model& m_;
  bool statics_;
  std::vector<Load> gravityLoads_;
  std::vector<VecX> unitGravity_;  ///< Q_g of each gravity load at scale 1
  bool gravityAsWork_ = false, haveStart_ = false;
  VecX ePrev_, QworkPrev_, reactionPrev_;
  double tPrev_ = 0, pDampPrev_ = 0;
  double wExt_ = 0, wCon_ = 0, dis_ = 0, total0_ = 0, gravity0_ = 0, scale_ = 0;
  EnergyRow last_;
};

std::string fmt(double v, int prec = 4) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

}  // namespace

RunSummary runScene(const Scene& sc, const RunOptions& opt) {
  const Model& m = sc.model;
  const AnalysisSettings& an = sc.analysis;
  RunSummary sum;
  sum.scene = sc.name.empty() ? sc.source : sc.name;
  sum.analysis = AnalysisSettings::kindName(an.kind);
  sum.dofs = m.dofCount();
  sum.freeDofs = m.freeCount();
  sum.elements = m.mesh.elementCount();
  const auto start = Clock::now();
  OutputWriter writer(sc, opt.outDir);
  EnergyAccount energy(m, an.kind == AnalysisSettings::Kind::Static);
  ProgressLine progress(opt.progress);
  State last = initialState(m);
  // Account every accepted step; write rows at output times.
  auto account = [&](const State& s, const AssemblyResult& f) { return energy.update(s, f); };
  auto write = [&](const State& s) {
    const EnergyRow& row = energy.last();
    sum.maxEnergyError = std::max(sum.maxEnergyError, std::abs(row.error));
    sum.finalEnergyError = row.error;
    writer.write(s, row);
    if (opt.onOutput) opt.onOutput(s, row);
    return row;
  };
  auto emit = [&](const State& s, const AssemblyResult& f) {
    account(s, f);
    return write(s);
  };
  auto finish = [&]() {
    sum.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    progress.done();
    if (!opt.outDir.empty()) writeFileAtomically(opt.outDir + "/summary.json", sum.toJson().dump(2) + "\n");
    return sum;
  };
  try {
    switch (an.kind) {
      case AnalysisSettings::Kind::Kinematic: {
        // The given shape only: no material terms, no solve.
        AssemblyResult f;
        f.Qk = f.Qd = f.Qe = VecX::Zero(m.dofCount());
        emit(last, f);
        break;
      }
      case AnalysisSettings::Kind::Static: {
        StaticSettings st;
        st.steps = an.steps;
        st.maxCutbacks = an.maxCutbacks;
        st.lineSearch = an.lineSearch;
        st.newton = {an.newtonTol, an.newtonMaxIter};
        {
          SystemPattern pattern(m);
          AssemblyResult f;
          AssemblyRequest req;
          req.statics = true;
          assemble(m, pattern, last.e, req, f);
          emit(last, f);
        }
        solveStatic(m, last, st, [&](const State& s, const StaticStepReport& rep, const AssemblyResult& f) {
          if (opt.stop && opt.stop->load()) throw StopRun{};
          ++sum.steps;
          sum.newtonIterations += rep.newtonIterations;
          sum.tangentEvaluations += rep.tangentEvaluations;
          sum.tReached = s.t;
          emit(s, f);
          progress.show("static: load " + fmt(s.t) + " of 1, " + std::to_string(rep.newtonIterations) + " Newton iterations");
        });
        break;
      }
      case AnalysisSettings::Kind::Explicit:
      case AnalysisSettings::Kind::Implicit: {
        std::unique_ptr<Integrator> integ;
        GeneralizedAlpha* ga = nullptr;
        const NewtonSettings ns{an.newtonTol, an.newtonMaxIter, an.jacobian == AnalysisSettings::Jacobian::Reuse};
        if (an.kind == AnalysisSettings::Kind::Explicit) {
          if (an.stability != AnalysisSettings::Stability::Off) {
            const double w2 = maxEigenFrequencySquared(m, last.e, 0.0);
            sum.stableStep = w2 > 0 ? 2.0 / std::sqrt(w2) : 0.0;
            if (sum.stableStep > 0 && an.dt > sum.stableStep) {
              const std::string msg = "the time step dt = " + fmt(an.dt) + " s exceeds the stable step 2/omega_max = " +
                                      fmt(sum.stableStep) + " s estimated at t = 0; use dt <= " + fmt(0.8 * sum.stableStep) +
                                      " s, or the implicit analysis";
              if (an.stability == AnalysisSettings::Stability::Refuse) throw NumericalError(NumericalError::Kind::Unstable, msg);
              sum.warnings.push_back(msg);
            } else if (sum.stableStep > 0 && an.dt > 0.8 * sum.stableStep) {
              sum.warnings.push_back("dt = " + fmt(an.dt) + " s is above 80% of the stable step estimate " + fmt(sum.stableStep) +
                                     " s; large deformation stiffens the plate and may lower it further");
            }
          }
          integ = std::make_unique<ExplicitIntegrator>(m);
        } else {
          auto g = std::make_unique<GeneralizedAlpha>(an.scheme == AnalysisSettings::Scheme::HHT ? GeneralizedAlpha::hht(m, an.alpha, ns)
                                                                         : GeneralizedAlpha::chungHulbert(m, an.rhoInf, ns));
          ga = g.get();
          integ = std::move(g);
        }
        integ->initialize(last);
        emit(last, integ->forces());
        const double tEnd = an.tEnd, interval = sc.output.interval;
        const bool adaptive = ga && an.adaptive;
        long outIndex = 1;
        double h = an.dt;
        // Error scale per coordinate: positions relative to the mesh size, gradients absolute.
        double L = 0;
        for (const MeshElement& el : m.mesh.elements) L = std::max({L, el.size.a, el.size.b});
        while (last.t < tEnd - 1e-12 * tEnd) {
          if (opt.stop && opt.stop->load()) {
            sum.status = "stopped";
            break;
          }
          const double nextOut = std::min(tEnd, outIndex * interval);
          // Fixed steps land on k dt exactly (no drift of t by rounding).
          const double target = adaptive ? std::min(last.t + h, nextOut) : std::min(tEnd, (sum.steps + 1) * an.dt);
          const double step = target - last.t;
          State trial = last;
          StepReport rep;
          try {
            rep = integ->step(trial, step);
          } catch (const NumericalError& err) {
            if (!adaptive || step <= an.dtMin) throw;
            ++sum.rejectedSteps;
            h = std::max(an.dtMin, 0.25 * step);
            continue;
          }
          if (adaptive) {
            const VecX& est = ga->lastErrorEstimate();
            double err = 0;
            for (int i = 0; i < m.dofCount(); ++i) {
              const bool positionDof = (i % 12) < 3;
              err = std::max(err, std::abs(est[i]) / (an.errorTol * (positionDof ? L : 1.0)));
            }
            const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -1.0 / 3.0), 0.2, 2.0);
            if (err > 1.0 && step > an.dtMin * (1 + 1e-9)) {
              ++sum.rejectedSteps;
              h = std::max(an.dtMin, step * factor);
              ga->undoLastStep();
              continue;
            }
            h = std::clamp(step * factor, an.dtMin, an.dtMax);
          }
          last = std::move(trial);
          last.t = target;
          ++sum.steps;
          sum.newtonIterations += rep.newtonIterations;
          sum.tangentEvaluations += rep.tangentEvaluations;
          sum.tReached = last.t;
          if (!last.e.allFinite())
            throw NumericalError(NumericalError::Kind::NotFinite, "the coordinates became NaN or Inf at t = " + fmt(last.t));
          account(last, integ->forces());
          if (last.t >= nextOut - 1e-9 * std::max(an.dt, 1e-300) || last.t >= tEnd - 1e-12 * tEnd) {
            const EnergyRow row = write(last);
            while (outIndex * interval <= last.t + 1e-9 * an.dt) ++outIndex;
            if (an.energyBound > 0 && energy.scale() > 0 && row.error > an.energyBound)
              throw NumericalError(NumericalError::Kind::EnergyGrowth,
                                   "the total energy grew by " + fmt(100 * row.error, 3) + "% of the energy scale by t = " +
                                       fmt(last.t) + " s (bound " + fmt(100 * an.energyBound, 3) +
                                       "%): the step is too long for this motion");
          }
          progress.show(std::string(sum.analysis) + ": t = " + fmt(last.t) + " of " + fmt(tEnd) + " s, step " +
                        std::to_string(sum.steps) + (ga ? ", Newton " + fmt(double(sum.newtonIterations) / sum.steps, 3) + "/step" : ""));
        }
        break;
      }
    }
  } catch (const StopRun&) {
    sum.status = "stopped";
  } catch (const NumericalError& err) {
    sum.status = "failed";
    sum.failureKind = NumericalError::kindName(err.kind());
    sum.message = std::string(err.what()) + " (last good state: t = " + fmt(last.t) + ")";
  }
  return finish();
}

}  // namespace ancf
