// Checkpoints: DIR/checkpoint.json holds the scene (as run: overrides applied, defaults and
// derived values written out) and the whole RunState, every number printed so that it reads
// back as the same double, so that `ancf run --resume DIR` continues bit for bit. Written
// atomically (temp file, then rename), every T of simulated time and when the run ends for any
// reason (completed, numerical trouble, stop request or signal).
#pragma once
#include <string>

#include "Simulation.hpp"

namespace ancf {

/// The scene JSON a checkpoint keeps: sc.json with output.interval (and for implicit runs
/// analysis.dt_min, dt_max) written out, so that a changed t_end does not move them.
Json resolvedSceneJson(const Scene& sc);

Json runStateToJson(const RunState& s);
/// Throws SceneError naming the JSON path of a missing or malformed entry.
RunState runStateFromJson(const Json& j);

struct Checkpoint {
  std::string source;  ///< the scene file the run was started from
  Json scene;          ///< resolvedSceneJson
  double every = 0;    ///< the checkpoint interval of the run [s]
  std::string run;     ///< the run's id (OutputFolder::run(): its folder's manifest); empty in older ones
  RunState state;
};

/// Write a checkpoint of sim to path atomically; run: the run's id (OutputFolder::run()).
void writeCheckpoint(const std::string& path, const Simulation& sim, double every, const std::string& run = "");
/// Read one; throws SceneError with the file name and the JSON path of what is wrong.
Checkpoint readCheckpoint(const std::string& path);
/// The scene of a checkpoint, with overrides; only analysis.t_end may change (SceneError for
/// any other), and not to before the checkpoint's t (SceneError: the run would end before where
/// it already is, a failed one "completed").
Scene checkpointScene(const Checkpoint& c, const std::vector<std::string>& overrides);

/// The smallest checkpoint interval of a scene's run: its step (analysis.dt, analysis.dt_min
/// when adaptive) [s], the load step 1 / analysis.steps in statics; 0 where any will do.
double checkpointIntervalFloor(const Scene& sc);
/// Throws std::invalid_argument, naming the interval `name`, where every is below that floor (a
/// checkpoint at every step at most; 1e-300 would write one at each step and slow the run).
void checkCheckpointInterval(double every, const Scene& sc, const std::string& name);
/// Throws SceneError where the files in dir are not those of the checkpoint's run: points.csv's
/// columns not the scene's tracked points, or the row the checkpoint counts last (rows_written)
/// not at the last output before its t. (Fewer rows than that: CsvOutput refuses them.)
void checkCheckpointFiles(const Checkpoint& c, const Scene& sc, const std::string& dir);

/// Writes DIR/checkpoint.json every `every` of simulated time (load level in statics) and at
/// the end, naming the run `run`.
class CheckpointOutput : public RunObserver {
 public:
  CheckpointOutput(std::string dir, double every, std::string run = "")
      : path_(dir + "/checkpoint.json"), every_(every), run_(std::move(run)) {}
  void started(const Simulation& sim) override;
  void stepped(const Simulation& sim) override;
  void finished(const Simulation& sim, const RunSummary&) override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double every_;
  std::string run_;
  double lastSlot_ = -1;  ///< floor(t / every) of the last checkpoint
};

}  // namespace ancf
