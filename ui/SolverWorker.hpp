// The solver on a worker thread (the MuJoCo `simulate` pattern, without its long lock): the
// worker never holds a lock while computing; at each output step it publishes a finished,
// immutable snapshot with one atomic store, and the UI takes the newest whenever it paints.
#pragma once
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "Scene.hpp"
#include "Simulation.hpp"

namespace ancf::ui {

struct Snapshot {
  long serial = 0;  ///< 1, 2, … in publication order
  double t = 0;
  VecX e;
  EnergyRow energy;
};

class SolverWorker {
 public:
  SolverWorker() = default;
  ~SolverWorker();
  SolverWorker(const SolverWorker&) = delete;
  SolverWorker& operator=(const SolverWorker&) = delete;

  /// Start the scene's analysis from its initial state (a copy of the scene is kept).
  /// Stops a run in progress first.
  void start(const Scene& scene);
  /// Ask the run to stop (within one Newton iteration) and wait for it.
  void stop();
  bool running() const { return running_.load(); }
  /// The newest snapshot, or null before the first.
  std::shared_ptr<const Snapshot> newest() const { return latest_.load(); }
  /// How the last finished run ended ("stopped" when stop() ended it).
  std::string lastStatus() const;

 private:
  std::unique_ptr<Scene> scene_;
  std::thread thread_;
  std::atomic<bool> stopRequested_{false}, running_{false};
  std::atomic<std::shared_ptr<const Snapshot>> latest_;
  std::atomic<std::shared_ptr<const std::string>> status_;
};

}  // namespace ancf::ui
