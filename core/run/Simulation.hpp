// A run as a steppable value (the MuJoCo mjModel / mjData / mj_step split, in our words): a
// Simulation holds a const Scene (its Model compiled once), one RunState that holds all a run
// needs to resume bit for bit, and the integrator the analysis chose. advance() takes one step
// (a time step, a load level, or the kinematic evaluation); state() / restore() copy the
// whole run out and back; observers see every output (CSV files, energy plots, VTK series,
// progress line, checkpoints, the GUI's snapshots, the movie streamer).
// Numerical trouble ends the run as "failed" with a sentence and keeps the last good state; a
// stop request ends it as "stopped" within one Newton iteration.
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "EnergyAccount.hpp"
#include "Integrators.hpp"
#include "LiveEdits.hpp"
#include "Scene.hpp"
#include "Statics.hpp"
#include "Stop.hpp"

namespace ancf {

class Simulation;

/// Everything needed to continue a run bit for bit.
struct RunState {
  State solver;                  ///< t, e, ė, ë and the integrator's memory
  EnergyAccount::Memory energy;  ///< the work integrals
  RunRecord record;              ///< how far the run has come (core/base/RunRecord.hpp)
  PullRecord pulls;              ///< the pulls given so far and the one acting (solve/Pull.hpp)
  EditRecord edits;              ///< the live edits given so far (run/LiveEdits.hpp)
};

/// Sees a run's outputs. Every method has an empty default.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Before the first output of a fresh run, or before the first step of a restored one.
  virtual void started(const Simulation&) {}
  /// A row at an output time (t = 0, every output interval, t_end; every load level).
  virtual void output(const Simulation&, const State&, const EnergyRow&) {}
  /// After every accepted step, its output (if any) already given.
  virtual void stepped(const Simulation&) {}
  /// The run ended (completed, failed or stopped); summary says how.
  virtual void finished(const Simulation&, const RunSummary&) {}
};

class Simulation {
 public:
  /// The scene must outlive the Simulation. stop (may be null) is polled before every step and
  /// inside Newton, power and load-step loops.
  explicit Simulation(const Scene& scene, StopFlag stop = nullptr);
  /// A temporary scene would die before the Simulation that refers to it: refused at compile time.
  explicit Simulation(Scene&& scene, StopFlag stop = nullptr) = delete;
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Observers are called in the order they were added; the Simulation does not own them.
  void addObserver(RunObserver& o) { observers_.push_back(&o); }

  /// One step: the first call starts the run (initial accelerations, stable-step check, the
  /// row at t = 0); each later call one accepted time step or load level. False once the run
  /// has ended (completed, failed or stopped), true while it can go on.
  bool advance();
  /// Steps until the next output row has been given to the observers, or the run ends.
  bool advanceToNextOutput();
  /// Steps to the end; returns the summary.
  RunSummary run();

  bool finished() const;
  const Scene& scene() const { return sc_; }
  /// The model the run steps now: the scene's, or the one its live edits made (LiveEdits.hpp).
  const Model& model() const { return edited_ ? *edited_ : sc_.model; }
  /// The whole run state: copy it to resume later (restore()).
  const RunState& state() const { return st_; }
  /// Continue from a state taken from a Simulation of the same scene (t_end may differ). A
  /// state that ended "completed" before the scene's t_end goes on running; "stopped" or
  /// "failed" ones too (the trouble may come back). Throws SceneError where the state does
  /// not fit the model.
  void restore(const RunState& s);
  /// The run record with what was run (summary.json).
  RunSummary summary() const;

  /// Give a pull event (solve/Pull.hpp) of a dynamic run: it acts from the first step that
  /// starts at or after ev.t (piecewise constant until the next event); its force enters the
  /// energy account as external work. Events must come in time order. Throws
  /// std::invalid_argument with a sentence for a static or kinematic analysis, an event
  /// earlier than the last one, or a pull that does not fit the model (checkPull).
  void addPullEvent(const PullEvent& ev);
  /// An event now: at the time the run has reached (not before the last event).
  void pullNow(PullEvent::Kind kind, const PullLoad& p);
  const PullRecord& pulls() const { return st_.pulls; }

  /// Give a live edit (run/LiveEdits.hpp) of a dynamic run: from the first step that starts at
  /// or after e.t the run steps the edited model. The integrator restarts there (its
  /// accelerations and memory computed anew at the state reached, under the new model, as at
  /// t = 0), and the energy account carries on (EnergyAccount::rebase: a jump of the gravity
  /// potential is the edit's work). Edits must come in time order. Throws std::invalid_argument
  /// with a sentence for a static or kinematic analysis, an edit earlier than the last one, a
  /// value checkLiveEdit refuses, or one the scene's model cannot take.
  void addEdit(const LiveEdit& e);
  /// An edit now: at the time the run has reached (not before the last edit).
  void editNow(LiveEdit e);
  const EditRecord& edits() const { return st_.edits; }

 private:
  void start();
  /// The integrator or static solver of the analysis (no initialize()).
  void makeSolver();
  /// Explicit runs: the stable-step estimate 2/ω_max and what the scene says to do past it.
  void checkStableStep();
  void stepDynamics();
  /// The events due at the current t take effect; the integrator is given the acting pull.
  void applyPulls();
  /// The edits due at the current t take effect (a new model, the integrator restarted on it).
  void applyEdits();
  /// edited_ and energy_ for the edits applied in st_ (the scene's model where none).
  void useEditedModel();
  void stepStatics();
  void account(const AssemblyResult& f);
  /// The energy account with state s accepted, into energyNext_ (st_ unchanged); NumericalError
  /// if non-finite.
  void accounted(const State& s, const AssemblyResult& f);
  /// Keep the accounted memory (energyNext_) and the inversion report of the state now in st_.solver.
  void commit(const AssemblyResult& f);
  /// Call every observer; an observer's NumericalError becomes std::runtime_error.
  template <class F>
  void notify(F&& call);
  void writeRow();
  void end(RunStatus status);
  void fail(const std::string& kind, const std::string& message);
  NewtonSettings newtonSettings() const;
  bool atEnd() const;
  void chargeTime();

  const Scene& sc_;
  StopFlag stop_;
  RunState st_;
  std::unique_ptr<const Model> edited_;     ///< the model after the applied live edits; null: the scene's
  std::optional<EnergyAccount> energy_;     ///< on model()
  std::unique_ptr<Integrator> integrator_;  ///< explicit or implicit analyses
  std::unique_ptr<StaticStepper> statics_;  ///< static analyses
  bool announce_ = false;                   ///< a restored run: tell the observers before its next step
  std::vector<RunObserver*> observers_;
  std::chrono::steady_clock::time_point since_;  ///< start of the time not yet charged
  // Kept between steps so that a step allocates nothing: the state a step is tried on, and the
  // energy account with it accepted (swapped with st_'s when the step is).
  State trial_;
  EnergyAccount::Memory energyNext_;
};

/// An observer made of functions (any may be empty).
struct FunctionObserver : RunObserver {
  std::function<void(const Simulation&, const State&, const EnergyRow&)> onOutput;
  std::function<void(const Simulation&)> onStep;
  std::function<void(const Simulation&, const RunSummary&)> onFinish;
  void output(const Simulation& s, const State& st, const EnergyRow& r) override {
    if (onOutput) onOutput(s, st, r);
  }
  void stepped(const Simulation& s) override {
    if (onStep) onStep(s);
  }
  void finished(const Simulation& s, const RunSummary& r) override {
    if (onFinish) onFinish(s, r);
  }
};

}  // namespace ancf
