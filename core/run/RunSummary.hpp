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
  int invertedPoints = 0;     ///< quadrature points with det F ≤ 0 (analysis.inversion = "warn")
};

/// The first quadrature point where det F ≤ 0, in a run that went on (analysis.inversion = "warn").
struct InversionReport {
  double t = -1;  ///< < 0: none
  int element = -1;
  double xi = 0, eta = 0, zeta = 0, detF = 0;
  int maxPoints = 0;  ///< most points inverted at once in an accepted state
  bool happened() const { return t >= 0; }
  std::string sentence() const;
  /// {"t" or "first_t", "element", "xi", "eta", "zeta", "det_F", "max_points"}.
  Json toJson(const char* timeKey) const;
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
  InversionReport inversion;
  std::vector<std::string> warnings;
  bool ok() const { return status == "completed"; }
  Json toJson() const;
};

}  // namespace ancf
