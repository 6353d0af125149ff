// The solver on a worker thread (the MuJoCo `simulate` pattern, without its long lock): the
// worker never holds a lock while computing; at each output step it publishes a finished,
// immutable snapshot (one store of the newest in a SharedSlot, and a pointer appended to the list of
// those the UI has not taken yet, under a lock held only for that append).
// Playback: a run can be paused between steps and resumed where it paused (the same Simulation,
// its RunState untouched in between), stepped one output at a time, or stopped.
#pragma once
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "Pull.hpp"
#include "SharedSlot.hpp"

#include "Scene.hpp"
#include "Simulation.hpp"

namespace ancf::ui {

/// A live edit as the GUI gives it (core/run/LiveEdits.hpp); the worker stamps its time
/// (Simulation::editNow). An edit of a kind replaces one of the same kind not yet taken.
struct EditRequest {
  LiveEdit edit;
};
inline bool replaces(const EditRequest& newer, const EditRequest& older) { return newer.edit.kind == older.edit.kind; }

/// One output row of the run, as the worker published it.
struct Snapshot {
  long serial = 0;      ///< 1, 2, … in publication order
  double t = 0;         ///< time [s], or the load factor τ of a static analysis
  VecX e;               ///< the coordinates at t
  VecX bodies;          ///< the rigid bodies' coordinates at t (State::bodies.q; empty without bodies)
  EnergyRow energy;     ///< the energy account at t
  double progress = 0;  ///< t / t_end (τ for statics), in [0, 1]
  RunRecord record;     ///< the run record at t (steps, the last step's Newton iterations, step size, inversion)
  std::optional<PullLoad> pull;   ///< the pull acting at t (Pull.hpp), if any
  Vec3 pullForce = Vec3::Zero();  ///< its force k (p − r) − c ṙ on the grabbed point at t [N]
};

/// A failed run's sentence as the GUI shows it: "(last good state: t = …)", a solver state
/// between output steps that the GUI never stored, becomes "(the last stored frame: t = …)".
std::string failureAsShown(const std::string& message, bool anyFrame, double lastFrame);

class SolverWorker {
 public:
  SolverWorker() = default;
  ~SolverWorker();
  SolverWorker(const SolverWorker&) = delete;
  SolverWorker& operator=(const SolverWorker&) = delete;

  /// Start the scene's analysis from its initial state (a copy of the scene is kept); paused:
  /// the run waits for resume() or step(). Stops a run in progress first.
  void start(const Scene& scene, bool paused = false);
  /// Hold the run after the step in progress; resume() goes on from there.
  void pause();
  void resume();
  /// Run to the next output row, then hold (resume() or step() again).
  void step();
  /// End the run (within one Newton iteration) and wait for it. The snapshots stay.
  void stop();
  /// Stop, and forget every snapshot, the status and the inverted element (nothing of this run
  /// is shown again).
  void clear();
  /// The run's thread is alive (running or paused).
  bool running() const { return running_.load(); }
  bool paused() const { return paused_.load(); }
  /// The worker is waiting (paused, or between runs).
  bool holding() const { return holding_.load(); }
  /// The newest snapshot, or null before the first.
  std::shared_ptr<const Snapshot> newest() const { return latest_.load(); }
  /// Every snapshot published since the last call, in order.
  std::vector<std::shared_ptr<const Snapshot>> takeNew();
  /// How the last finished run ended ("stopped" when stop() ended it).
  std::string lastStatus() const;
  /// The element a finished run found inverted (first det F <= 0; −1: none).
  int lastInvertedElement() const { return invertedElement_.load(); }
  /// Pull events for the run (Pull.hpp): the worker takes them between two steps, each acting
  /// from the next step (Simulation::pullNow); dropped where the analysis is not dynamic.
  void postPull(const PullRequest& r) { pulls_.post(r); }
  /// The pull events of this run so far, as recorded (pulls.csv: writePullsCsv).
  std::vector<PullEvent> recordedPulls() const;
  /// A live edit (gravity, load scale, damping) for the run, through the same kind of mailbox
  /// as the pulls: taken between two steps, acting from the next one (Simulation::editNow);
  /// dropped where the analysis is not dynamic.
  void postEdit(const LiveEdit& e) { edits_.post({e}); }
  /// The live edits of this run so far, as recorded (edits.csv: writeEditsCsv).
  std::vector<LiveEdit> recordedEdits() const;
  /// The scene of the run in progress or last run (null before the first).
  const Scene* scene() const { return scene_.get(); }

 private:
  std::unique_ptr<Scene> scene_;
  std::thread thread_;
  std::atomic<bool> stopRequested_{false}, running_{false}, paused_{false}, holding_{false};
  bool stepRequested_ = false;  ///< guarded by mutex_
  std::mutex mutex_;            ///< the hold/step handshake and the untaken list; never held while computing
  std::condition_variable wake_;
  std::vector<std::shared_ptr<const Snapshot>> untaken_;
  SharedSlot<const Snapshot> latest_;
  SharedSlot<const std::string> status_;
  std::atomic<int> invertedElement_{-1};
  PullMailbox pulls_;
  SharedSlot<const std::vector<PullEvent>> pullRecord_;
  Mailbox<EditRequest> edits_;
  SharedSlot<const std::vector<LiveEdit>> editRecord_;
  /// Give the mailbox's pull events to sim (worker thread, between steps).
  void takePulls(Simulation& sim);
  /// Give the mailbox's edits to sim (worker thread, between steps).
  void takeEdits(Simulation& sim);
};

}  // namespace ancf::ui
