// ancf.Simulation: a core Simulation (core/run/Simulation.hpp) that Python steps, with the
// state's e, ė, ë as live read-only NumPy views, observers that call Python, a stop flag that
// another thread or Ctrl+C sets, and the GIL released while the C++ computes. One thread at a
// time steps it: a second one gets a RuntimeError instead of a data race.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "Simulation.hpp"

namespace ancf::python {

namespace py = pybind11;

class PySimulation : public RunObserver {
 public:
  explicit PySimulation(std::shared_ptr<const Scene> scene);
  bool advance();
  bool advanceToNextOutput();
  py::object run();
  py::object summary() const;
  double t() const { return sim_.state().solver.t; }
  /// The views: (n_nodes, 12) rows of a buffer owned here that never moves. The core's vectors
  /// are moved (reallocated) by a step, so the buffer is refreshed from them after each step,
  /// restore, and before each observer call.
  py::array e() const { return view(0); }
  py::array v() const { return view(1); }
  py::array a() const { return view(2); }
  py::dict points() const;
  /// name → {"position", "orientation" [w, x, y, z], "velocity", "angular_velocity"} of each
  /// rigid body now (world frame; bodies.csv's columns and the centre's velocity).
  py::dict bodies() const;
  /// The rigid bodies' coordinates q now (12 per body; empty without bodies), for render_png.
  VecX bodyCoordinates() const;
  /// name → {"force", "moment"} of each joint now: what body1 exerts on body2, the moment about
  /// the joint's point, world frame (joints.csv's columns); zero before the run has started.
  py::dict joints() const;
  RunState state() const;
  void restore(const RunState& s);
  void stop() { stop_.store(true); }
  void onOutput(py::function f) { onOutput_.push_back(std::move(f)); }
  void onStep(py::function f) { onStep_.push_back(std::move(f)); }
  py::dict sample(const std::vector<std::string>& fields, int perEdge, double zeta) const;
  const Scene& scene() const { return *scene_; }

  void output(const Simulation&, const State& s, const EnergyRow& row) override;
  void stepped(const Simulation&) override;

 private:
  py::array view(int which) const;
  void refresh(const State& s);
  /// Steps with the GIL released until done() or the end of the run; Ctrl+C (a SIGINT on the
  /// main thread: at once, within one Newton iteration; otherwise checked about every 20 ms)
  /// stops the run cleanly and raises KeyboardInterrupt.
  template <class Done>
  bool stepUntil(Done done);

  std::shared_ptr<const Scene> scene_;
  std::atomic<bool> stop_{false};
  Simulation sim_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> mirror_;  ///< rows e, v, a
  std::vector<py::function> onOutput_, onStep_;
  bool outputSeen_ = false;
  /// The thread stepping this Simulation, if any (set and cleared with the GIL held).
  std::optional<std::thread::id> stepper_;
  class Stepping;
  /// Throws RuntimeError where another thread is stepping: what reads the core's state.
  void checkNotSteppedElsewhere(const char* what) const;
};

/// Adds Simulation and its State to the module.
void bindSimulation(py::module_& m);

}  // namespace ancf::python
