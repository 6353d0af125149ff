// The static drag's solver on a thread of its own (Qt-free, so that tests reach it): the GUI
// gives the newest target of the dragged node, the thread re-solves the equilibrium with the node
// there (core/solve/StaticDrag.hpp, warm-started from the last one), and publishes each
// equilibrium it reaches as an immutable snapshot; the UI takes the newest. A newer target
// redirects a continuation between its substeps (StaticDrag::moveTo's redirect flag): the
// substep reached is published and the thread goes on from there towards the newer target, so
// that no converged work is lost; a solve of one substep finishes first, then the newest target
// is solved. While targets come, each is solved to a relative residual of kMovingTolerance (the
// view cannot tell it from the exact equilibrium); where no newer target has come when it is
// reached, the solve goes on to the scene's tolerance (stopped at once by a newer target), so
// that the equilibrium kept on release is at the scene's tolerance. end() stops a solve within
// a Newton iteration. No lock is held while computing.
#pragma once
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "SharedSlot.hpp"
#include "StaticDrag.hpp"

namespace ancf::ui {

/// One equilibrium of the drag, as the worker published it.
struct DragSolution {
  long serial = 0;               ///< 1, 2, … in publication order
  VecX e;                        ///< the equilibrium (all coordinates)
  int node = -1;                 ///< the dragged node
  Vec3 target = Vec3::Zero();    ///< the target being solved for when it was published
  Vec3 position = Vec3::Zero();  ///< where the node is in e (target, or on the way there)
  Vec3 reaction = Vec3::Zero();  ///< R = Q_k − Q_e on the node's r [N] (StaticDrag::reaction)
  bool reached = false;          ///< e is the equilibrium at target (not a substep on the way)
  StaticDrag::Report report;     ///< of the solve that reached it
  double cpuSeconds = 0;         ///< the solver thread's CPU time for that solve [s]
  std::string error;             ///< where the solve failed: why (e is then the last equilibrium)
};

class StaticDragWorker {
 public:
  /// The relative residual each target is first solved to.
  static constexpr double kMovingTolerance = 1e-6;
  /// OpenMP threads of the solver's element loops.
  static constexpr int kSolverThreads = 1;
  StaticDragWorker() = default;
  ~StaticDragWorker();
  StaticDragWorker(const StaticDragWorker&) = delete;
  StaticDragWorker& operator=(const StaticDragWorker&) = delete;

  /// Begin a drag of node from equilibrium (the model must outlive the drag), the held nodes held
  /// where they are; the first solve holds the node where it is. Ends a drag in progress first.
  void begin(const Model& m, const VecX& equilibrium, int node, std::vector<HeldNode> held = {}, StaticSettings st = {});
  /// The newest target of the node [m] (supersedes the one being solved for).
  void moveTo(const Vec3& target);
  /// Stop the solve in progress and end the thread (the snapshots stay).
  void end();
  bool active() const { return thread_.joinable(); }
  /// The newest equilibrium, or null before the first.
  std::shared_ptr<const DragSolution> newest() const { return latest_.load(); }
  /// Equilibria reached at a target so far (not counting substeps or superseded solves).
  long reached() const { return reached_.load(); }
  /// Solves stopped by a newer target.
  long superseded() const { return superseded_.load(); }
  /// The work of this drag's solves so far, stopped ones too (bench_gui reads it).
  struct Stats {
    long solves = 0;          ///< solves begun (a target each, and the polish of one)
    double cpuSeconds = 0;    ///< the solver thread's CPU time in them [s]
    StaticDrag::Report work;  ///< their Newton iterations, tangents, substeps, force assemblies
  };
  Stats stats() const;
  /// True once the newest target's equilibrium is published (or its solve failed).
  bool idle() const;
  /// Wait until idle() (true) or timeoutSeconds passed (false).
  bool waitIdle(double timeoutSeconds) const;

 private:
  void loop(const Model& m, VecX equilibrium, int node, std::vector<HeldNode> held, StaticSettings st);
  void publish(const StaticDrag& d, const Vec3& target, bool reached, const StaticDrag::Report& rep,
               const std::string& error, double cpuSeconds);
  std::thread thread_;
  mutable std::mutex mutex_;  ///< the target handshake only; never held while computing
  mutable std::condition_variable wake_, done_;
  Vec3 target_ = Vec3::Zero();          ///< guarded by mutex_
  long targetSerial_ = 0;               ///< guarded by mutex_: targets given
  long solvedSerial_ = 0;               ///< guarded by mutex_: the newest target answered
  bool quit_ = false;                   ///< guarded by mutex_
  std::atomic<bool> supersede_{false};  ///< the running solve's stop flag
  std::atomic<bool> ending_{false};     ///< end(): stops the running solve within a Newton iteration
  std::atomic<long> reached_{0}, superseded_{0};
  long serial_ = 0;  ///< worker thread only
  Stats stats_;      ///< guarded by mutex_
  SharedSlot<const DragSolution> latest_;
};

}  // namespace ancf::ui
