// A warning on stderr (terminal or not) for runs that would take absurdly long: up front when
// t_end/dt asks for more than ten million steps (dt: the initial step of an adaptive run), and once, after a few
// seconds, when the pace so far projects the run past a quarter of an hour. Ctrl+C still stops a run cleanly.
#pragma once
#include <chrono>
#include <cmath>
#include <ostream>
#include <string>

#include "Format.hpp"
#include "Simulation.hpp"

namespace ancf::cli {

class PaceWarning : public RunObserver {
 public:
  /// Warn when the projection passes warnAfterSeconds, judged once the run has taken
  /// judgeAfterSeconds and five steps.
  explicit PaceWarning(std::ostream& err, double warnAfterSeconds = 900, double judgeAfterSeconds = 3)
      : err_(err), limit_(warnAfterSeconds), judgeAfter_(judgeAfterSeconds) {}

  void started(const Simulation& sim) override {
    start_ = std::chrono::steady_clock::now();
    t0_ = sim.state().solver.t;
    const AnalysisSettings& an = sim.scene().analysis;
    if (!an.dynamic() || !(an.dt > 0)) return;
    // From dt, the initial step of an adaptive run (not dt_min, which it seldom takes: issue 23,
    // item 20); the pace warning below judges an adaptive run by the steps it does take.
    const bool adaptive = an.kind == AnalysisSettings::Kind::Implicit && an.adaptive;
    const double steps = (an.tEnd - t0_) / an.dt;
    if (steps > 1e7)
      err_ << "warning: t_end/dt asks for " << formatNumber(steps, 3) << " steps (dt = " << formatNumber(an.dt, 3)
           << " s" << (adaptive ? ", the initial adaptive step" : "")
           << "); this may take very long (Ctrl+C stops it with its files complete)\n";
  }

  void stepped(const Simulation& sim) override {
    if (warned_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < judgeAfter_ || sim.state().record.steps < 5) return;
    const AnalysisSettings& an = sim.scene().analysis;
    const double end = an.kind == AnalysisSettings::Kind::Static ? 1.0 : an.tEnd;
    const double done = sim.state().solver.t - t0_, left = end - sim.state().solver.t;
    if (!(done > 0)) return;
    const double projected = elapsed * (done + left) / done;
    if (projected > limit_) {
      err_ << "warning: at its pace so far (t = " << formatNumber(sim.state().solver.t, 4) << " after "
           << formatNumber(elapsed, 2) << " s) this run needs about " << formatNumber(projected / 60, 2)
           << " minutes in all; Ctrl+C stops it with its files complete\n";
      warned_ = true;
    }
  }

 private:
  std::ostream& err_;
  double limit_, judgeAfter_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double t0_ = 0;
  bool warned_ = false;
};

}  // namespace ancf::cli
