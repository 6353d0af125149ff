// Runs a scene's analysis and writes its results: points.csv (t and the tracked points),
// energy.csv (kinetic, strain, gravity, work of loads and constraints, dissipated, total,
// balance error) and summary.json (steps, Newton iterations, wall time, energy error, how
// the run ended). Numerical trouble stops the run with a sentence, keeps the last good state,
// and leaves the files already written complete.
#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "AtomicFile.hpp"
#include "Scene.hpp"

namespace ancf {

/// One energy account at an output time [J].
struct EnergyRow {
  double t = 0;
  double kinetic = 0, strain = 0, gravity = 0;
  double externalWork = 0;    ///< work of the non-gravity loads since t = 0
  double constraintWork = 0;  ///< work of the reactions of prescribed coordinates
  double dissipated = 0;      ///< work of the damping forces
  double total = 0;           ///< T + U + V_g − W_ext − W_c + D
  double error = 0;           ///< (total − total at t = 0) / energy scale
};

struct RunSummary {
  std::string scene, analysis;
  std::string status = "completed";  ///< "completed", "failed", or "stopped" (RunOptions::stop)
  std::string message;               ///< why it failed (a sentence), or empty
  std::string failureKind;
  double tReached = 0;
  long steps = 0, rejectedSteps = 0, newtonIterations = 0, tangentEvaluations = 0;
  double wallSeconds = 0;
  double maxEnergyError = 0, finalEnergyError = 0;
  double stableStep = 0;  ///< explicit: estimated 2/ω_max at t = 0 [s]
  int dofs = 0, freeDofs = 0, elements = 0;
  std::vector<std::string> warnings;
  bool ok() const { return status == "completed"; }
  Json toJson() const;
};

struct RunOptions {
  std::string outDir;     ///< where to write the files; empty: write nothing
  bool progress = false;  ///< a progress line on stderr
  /// Called at each output time with the state (after its row is written).
  std::function<void(const State&, const EnergyRow&)> onOutput;
  /// Checked before every step: when it reads true the run ends as "stopped" (files complete).
  const std::atomic<bool>* stop = nullptr;
};

/// Run the scene's analysis. Never throws for numerical trouble: the summary says so.
RunSummary runScene(const Scene& scene, const RunOptions& options);

}  // namespace ancf
