// The run record: how far a run has come and how it ended, in one struct, each field with its
// unit and its writer (in the manner of MuJoCo's mjData, include/mujoco/mjdata.h).
//  - Simulation (core/run) holds one in its RunState and is its only writer during a run;
//    checkpoint.json stores it (core/run/Checkpoint.cpp) so a resumed run goes on from it.
//  - RunSummary (core/run/RunSummary.hpp, summary.json) is this record plus what was run.
//  - The GUI's Snapshot (ui/SolverWorker.hpp) embeds a copy at every output row; the progress
//    line (app/ProgressObserver.hpp) reads it.
//  - The integrators and the static solver (core/solve) report each accepted step as a
//    StepReport; RunRecord::countStep folds it in (the one place the counters grow).
// The status is an enum up to the files, which write its name from the one table below.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "EnumNames.hpp"
#include "Format.hpp"

namespace ancf {

/// How a run stands.
enum class RunStatus { NotStarted, Running, Completed, Failed, Stopped };

/// The names of RunStatus in summary.json, checkpoint.json and the study's files.
inline constexpr std::array<EnumName<RunStatus>, 5> kRunStatusNames{{
    {RunStatus::NotStarted, "not_started"},
    {RunStatus::Running, "running"},
    {RunStatus::Completed, "completed"},
    {RunStatus::Failed, "failed"},
    {RunStatus::Stopped, "stopped"},
}};

inline const char* runStatusName(RunStatus s) { return nameOf(kRunStatusNames, s); }

/// The status of a name of kRunStatusNames; none for any other word.
inline std::optional<RunStatus> runStatusFromName(std::string_view name) { return findValue(kRunStatusNames, name); }

/// What one accepted step took: a time step (Integrator::step) or a load level
/// (StaticSolver::step), written by the solver that took it.
struct StepReport {
  int newtonIterations = 0;    ///< Newton iterations of the step (0: explicit, or converged at the predictor)
  int tangentEvaluations = 0;  ///< assemblies and factorizations of the Newton matrix
  double residual = 0;         ///< final relative residual [1]
};

/// The first quadrature point where det F ≤ 0, in a run that went on (analysis.inversion =
/// "warn"). Written by Simulation::commit for each accepted state.
struct InversionReport {
  double t = -1;     ///< time of the first accepted state with det F ≤ 0 [s] (τ for statics); < 0: none
  int element = -1;  ///< its element (0-based)
  double xi = 0, eta = 0, zeta = 0;  ///< its point in the element's reference cube [1]
  double detF = 0;                   ///< det F there [1]
  int maxPoints = 0;                 ///< most points inverted at once in an accepted state
  bool happened() const { return t >= 0; }
  std::string sentence() const {
    return "det F <= 0 first at t = " + formatNumber(t, 6) + " s in element " + std::to_string(element) +
           " at (xi, eta, zeta) = (" + formatNumber(xi) + ", " + formatNumber(eta) + ", " + formatNumber(zeta) +
           "), det F = " + formatNumber(detF, 3) + "; the run went on (analysis.inversion = \"warn\"), with at most " +
           std::to_string(maxPoints) + " quadrature points inverted at once";
  }
};

/// How far a run has come and how it ended. "Simulation" below is core/run/Simulation.cpp.
struct RunRecord {
  // How the run stands.
  RunStatus status = RunStatus::NotStarted;  ///< Simulation::start, end; Run.cpp: Failed where an output fails
  std::string message;      ///< why it failed, a sentence ending with the last good t (Simulation::fail); or empty
  std::string failureKind;  ///< NumericalError::kindName of the trouble, or "output" (Run.cpp); or empty
  std::vector<std::string> warnings;  ///< sentences about the run that went on (Simulation::checkStableStep)
  InversionReport inversion;          ///< analysis.inversion = "warn": the first det F ≤ 0 (Simulation::commit)

  // Counters of accepted and rejected steps (time steps or load levels).
  long steps = 0;               ///< accepted steps (countStep)
  long rejectedSteps = 0;       ///< adaptive steps refused by the error control or by Newton (Simulation)
  long newtonIterations = 0;    ///< Newton iterations of the accepted steps (countStep)
  long tangentEvaluations = 0;  ///< assemblies and factorizations of the Newton matrix (countStep)
  StepReport lastStep;          ///< the last accepted step (countStep); not in checkpoint.json, empty after a restore

  // Output and step stepping (what a resumed run needs to land on the same times).
  long rowsWritten = 0;  ///< output rows so far, t = 0 included (Simulation::writeRow)
  long nextOutput = 1;   ///< k of the next output time k · output.interval (Simulation::stepDynamics)
  double stepSize = 0;   ///< the next step [s]: analysis.dt, or what the adaptive error control proposes (Simulation)

  // Measures of the run.
  double maxEnergyError = 0;    ///< largest |energy error| of the output rows [1] (Simulation::writeRow)
  double finalEnergyError = 0;  ///< energy error of the last output row [1] (Simulation::writeRow)
  double stableStep = 0;        ///< explicit: 2/ω_max estimated at t = 0 [s]; 0: not estimated (checkStableStep)
  double wallSeconds = 0;  ///< computing time, summed over the run and its resumptions [s] (Simulation::chargeTime)
  int resumes = 0;         ///< times the run was resumed from a checkpoint (the `run --resume` command)
  /// Multibody scenes: the largest position-level constraint violation max_k |Φ_k| over the
  /// accepted states [m, or 1 for the rigidity conditions] (Simulation::commit); < 0: no
  /// multibody constraints.
  double maxConstraintViolation = -1;

  /// Fold in one accepted step: the one place the step counters grow.
  void countStep(const StepReport& r) {
    ++steps;
    newtonIterations += r.newtonIterations;
    tangentEvaluations += r.tangentEvaluations;
    lastStep = r;
  }
  bool ok() const { return status == RunStatus::Completed; }
  /// Completed, failed or stopped: nothing more to step.
  bool ended() const {
    return status == RunStatus::Completed || status == RunStatus::Failed || status == RunStatus::Stopped;
  }
};

}  // namespace ancf
