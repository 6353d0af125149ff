// What a run reports: one energy account per output row, and the summary of the whole run
// (summary.json): steps, Newton iterations, wall time, energy error, how the run ended.
#pragma once
#include <string>
#include <vector>

#include "SceneSpec.hpp"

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
  std::string status = "completed";  ///< "completed", "failed", or "stopped" (a stop request)
  std::string message;               ///< why it failed (a sentence), or empty
  std::string failureKind;
  double tReached = 0;
  long steps = 0, rejectedSteps = 0, newtonIterations = 0, tangentEvaluations = 0;
  double wallSeconds = 0;  ///< computing time, summed over a run and its resumptions
  double maxEnergyError = 0, finalEnergyError = 0;
  double stableStep = 0;  ///< explicit: estimated 2/ω_max at t = 0 [s]
  int dofs = 0, freeDofs = 0, elements = 0;
  int resumes = 0;        ///< how many times the run was resumed from a checkpoint
  std::vector<std::string> warnings;
  bool ok() const { return status == "completed"; }
  Json toJson() const;
};

}  // namespace ancf
