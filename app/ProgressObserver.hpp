// The progress line of a run on stderr (shown only when stderr is a terminal): the analysis,
// how far it has come, and Newton iterations per step.
#pragma once
#include <string>

#include "Format.hpp"
#include "ProgressLine.hpp"
#include "Simulation.hpp"

namespace ancf::cli {

class ProgressObserver : public RunObserver {
 public:
  explicit ProgressObserver(bool on = true) : line_(on) {}
  void stepped(const Simulation& sim) override {
    const AnalysisSettings& an = sim.scene().analysis;
    const RunRecord& p = sim.state().record;
    const double t = sim.state().solver.t;
    if (an.kind == AnalysisSettings::Kind::Static) {
      line_.show("static: load " + formatNumber(t, 4) + " of 1, " + std::to_string(p.lastStep.newtonIterations) +
                 " Newton iterations");
      return;
    }
    std::string s = std::string(AnalysisSettings::kindName(an.kind)) + ": t = " + formatNumber(t, 4) + " of " +
                    formatNumber(an.tEnd, 4) + " s, step " + std::to_string(p.steps);
    if (an.kind == AnalysisSettings::Kind::Implicit)
      s += ", Newton " + formatNumber(double(p.newtonIterations) / double(p.steps), 3) + "/step";
    line_.show(s);
  }
  void finished(const Simulation&, const RunSummary&) override { line_.done(); }

 private:
  ProgressLine line_;
};

}  // namespace ancf::cli
