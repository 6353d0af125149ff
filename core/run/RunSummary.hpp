// What a run reports: one energy account per output row, and the summary of the whole run
// (summary.json): the run record (steps, Newton iterations, wall time, energy error, how the
// run ended) and what was run.
#pragma once
#include <string>
#include <vector>

#include "RunRecord.hpp"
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

/// {"t" or "first_t", "element", "xi", "eta", "zeta", "det_F", "max_points"} (summary.json uses
/// "first_t", checkpoint.json "t").
Json inversionToJson(const InversionReport& r, const char* timeKey);

/// summary.json: the run record (RunRecord, core/base/RunRecord.hpp) and what was run, made by
/// Simulation::summary; its warnings end with the inversion's sentence where one happened.
struct RunSummary : RunRecord {
  std::string scene;     ///< the scene's name, or its file where it has none
  std::string analysis;  ///< AnalysisSettings::kindName of the analysis
  double tReached = 0;   ///< t of the last accepted state [s] (τ for statics)
  int dofs = 0;          ///< coordinates of the model
  int freeDofs = 0;      ///< coordinates left free by the constraints
  int elements = 0;      ///< elements of the mesh
  Json toJson() const;
};

}  // namespace ancf
