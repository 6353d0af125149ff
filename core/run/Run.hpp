// Running a scene to its end with its files: a loop over Simulation::advance() with the
// observers attached (points.csv, energy.csv, summary.json, checkpoint.json, and whatever the
// caller adds). Numerical trouble stops the run with a sentence, keeps the last good state,
// and leaves the files already written complete.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "Checkpoint.hpp"
#include "OutputFolder.hpp"
#include "Outputs.hpp"
#include "PullsCsv.hpp"
#include "RunSummary.hpp"
#include "Simulation.hpp"

namespace ancf {

struct RunOptions {
  std::string outDir;  ///< where to write points.csv, energy.csv, summary.json; empty: nothing
  /// Called at each output time with the state (after its row is written).
  std::function<void(const State&, const EnergyRow&)> onOutput;
  /// Polled before every step and inside every Newton iteration: when it reads true the run
  /// ends as "stopped" (files complete, a last checkpoint written).
  StopFlag stop = nullptr;
  /// > 0: outDir/checkpoint.json every this much simulated time (load level in statics) and at
  /// the end.
  double checkpointEvery = 0;
  std::vector<RunObserver*> observers;  ///< more observers, called after the files
  /// outDir already claimed by the caller (to write more files there under the same lock and
  /// manifest); null: the run claims outDir itself (OutputFolder: the scene is its input).
  OutputFolder* folder = nullptr;
  /// Pull events given to a fresh run before its first step (a replay of pulls.csv,
  /// PullsCsv.hpp); a resumed run carries its own in its checkpoint (SceneError if given here).
  std::vector<PullEvent> pulls;
  /// Live edits given to a fresh run before its first step (a replay of edits.csv), as pulls.
  std::vector<LiveEdit> edits;
};

/// Run the scene's analysis from its initial state. Never throws for numerical trouble: the
/// summary says so. Throws std::runtime_error where a file cannot be written.
RunSummary runScene(const Scene& scene, const RunOptions& options);

/// Continue a run from a checkpoint to the scene's t_end: the files in options.outDir, which
/// must be the checkpoint's run's (SceneError otherwise), are cut back to the rows its state had
/// written and appended to.
RunSummary resumeScene(const Scene& scene, const Checkpoint& from, const RunOptions& options);

}  // namespace ancf
