// ancf.Simulation (PySimulation.hpp): the core Simulation stepped from Python.
#include "PySimulation.hpp"

#include <pybind11/stl.h>

#include <csignal>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "MidSurface.hpp"
#include "NodalCoordinates.hpp"
#include "PyJson.hpp"

namespace ancf::python {

namespace {

unsigned long mainThread = 0;  ///< Python's id of the main thread, the one SIGINT is handled on

/// The stop flag of the Simulation stepping on the main thread, and whether a SIGINT came.
std::atomic<std::atomic<bool>*> sigintStop{nullptr};
volatile std::sig_atomic_t sigintCame = 0;

extern "C" void stopOnSigint(int) {
  sigintCame = 1;
  if (std::atomic<bool>* stop = sigintStop.load()) stop->store(true);  // lock-free: signal-safe
}

/// While alive on the main thread, a SIGINT sets the stop flag at once, so that a long step (a
/// static load level, a big implicit step) ends "stopped" within one Newton iteration rather
/// than after the step, when Python's own handler would run; Python's handler is put back
/// after. Nests (an observer may step another Simulation).
class SigintStops {
 public:
  SigintStops(std::atomic<bool>& stop, bool wanted) {
    if (!wanted || PyThread_get_thread_ident() != mainThread) return;
    outerStop_ = sigintStop.exchange(&stop);
    outerCame_ = sigintCame;
    sigintCame = 0;
    struct sigaction mine {};
    mine.sa_handler = &stopOnSigint;
    sigemptyset(&mine.sa_mask);
    installed_ = sigaction(SIGINT, &mine, &previous_) == 0;
    if (installed_ && !(previous_.sa_flags & SA_SIGINFO) && previous_.sa_handler == SIG_IGN) {
      sigaction(SIGINT, &previous_, nullptr);  // SIGINT is ignored: leave it so
      installed_ = false;
    }
    if (!installed_) restoreOuter();
  }
  ~SigintStops() {
    if (!installed_) return;
    sigaction(SIGINT, &previous_, nullptr);
    restoreOuter();
  }
  SigintStops(const SigintStops&) = delete;
  SigintStops& operator=(const SigintStops&) = delete;
  /// Whether a SIGINT came since the constructor (read with or without the GIL).
  bool came() const { return installed_ && sigintCame != 0; }

 private:
  void restoreOuter() {
    sigintStop.store(outerStop_);
    sigintCame = outerCame_;
  }
  struct sigaction previous_ {};
  std::atomic<bool>* outerStop_ = nullptr;
  std::sig_atomic_t outerCame_ = 0;
  bool installed_ = false;
};

[[noreturn]] void raiseKeyboardInterrupt() {
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace

/// Marks the Simulation as stepped by this thread for the lifetime of a step call; a second
/// thread, or an observer stepping the Simulation it observes, gets a RuntimeError.
class PySimulation::Stepping {
 public:
  Stepping(PySimulation& sim, const char* what) : sim_(sim) {
    if (sim.stepper_ == std::this_thread::get_id())
      throw std::runtime_error(std::string("Simulation.") + what +
                               ": called by an observer of this Simulation while it steps; an observer may read "
                               "it or call stop(), not step or restore it");
    if (sim.stepper_)
      throw std::runtime_error(std::string("Simulation.") + what +
                               ": another thread is stepping this Simulation; one thread at a time may step it "
                               "(any may call stop())");
    sim.stepper_ = std::this_thread::get_id();
  }
  ~Stepping() { sim_.stepper_.reset(); }
  Stepping(const Stepping&) = delete;
  Stepping& operator=(const Stepping&) = delete;

 private:
  PySimulation& sim_;
};

void PySimulation::checkNotSteppedElsewhere(const char* what) const {
  if (stepper_ && *stepper_ != std::this_thread::get_id())
    throw std::runtime_error(std::string("Simulation.") + what +
                             ": another thread is stepping this Simulation; read e, v, a or t, or wait for it");
}

PySimulation::PySimulation(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)), sim_(*scene_, &stop_), mirror_(3, sim_.model().mesh.nodeCount() * kCoordinatesPerNode) {
  sim_.addObserver(*this);
  refresh(sim_.state().solver);
}

void PySimulation::refresh(const State& s) {
  if (s.e.size() == mirror_.cols()) mirror_.row(0) = s.e.transpose();
  if (s.v.size() == mirror_.cols()) mirror_.row(1) = s.v.transpose();
  if (s.a.size() == mirror_.cols()) mirror_.row(2) = s.a.transpose();
}

py::array PySimulation::view(int which) const {
  const py::ssize_t n = sim_.model().mesh.nodeCount();
  const py::ssize_t d = sizeof(double);
  py::array out(py::dtype::of<double>(), {n, py::ssize_t{kCoordinatesPerNode}}, {kCoordinatesPerNode * d, d},
                mirror_.row(which).data(), py::cast(this, py::return_value_policy::reference));
  out.attr("flags").attr("writeable") = false;
  return out;
}

bool PySimulation::advance() {
  const Stepping stepping(*this, "advance");
  bool more, interrupted;
  {
    // An explicit step is short: Python sees a SIGINT between two calls.
    const SigintStops sigint(stop_, scene_->analysis.kind != AnalysisSettings::Kind::Explicit);
    py::gil_scoped_release release;
    more = sim_.advance();
    interrupted = sigint.came();
    if (interrupted && more) more = sim_.advance();  // the step ended first: the run ends "stopped" now
  }
  refresh(sim_.state().solver);
  if (interrupted) raiseKeyboardInterrupt();
  return more;
}

template <class Done>
bool PySimulation::stepUntil(Done done) {
  std::optional<py::error_already_set> interrupt;
  bool more = true, sigint = false;
  {
    const SigintStops sigints(stop_, true);
    py::gil_scoped_release release;
    auto last = std::chrono::steady_clock::now();
    while (!done()) {
      more = sim_.advance();
      if ((sigint = sigints.came()) || !more) break;
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(20)) continue;
      last = now;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupt.emplace();  // takes the KeyboardInterrupt out of the interpreter
        break;
      }
    }
    if (interrupt || sigint) {
      stop_.store(true);
      if (more) more = sim_.advance();  // ends the run "stopped", its last state kept
    }
  }
  refresh(sim_.state().solver);
  if (interrupt) throw *interrupt;
  if (sigint) raiseKeyboardInterrupt();
  return more;
}

bool PySimulation::advanceToNextOutput() {
  const Stepping stepping(*this, "advance_to_next_output");
  const long rows = sim_.state().record.rowsWritten;
  return stepUntil([&] { return sim_.state().record.rowsWritten != rows; });
}

py::object PySimulation::run() {
  const Stepping stepping(*this, "run");
  stepUntil([] { return false; });
  return summary();
}

py::object PySimulation::summary() const { return fromJson(sim_.summary().toJson()); }

py::dict PySimulation::points() const {
  checkNotSteppedElsewhere("points");
  py::dict out;
  for (const TrackedPoint& p : scene_->output.points) {
    const Vec3 r = materialPosition(sim_.model(), sim_.state().solver.e, p.element, p.xi, p.eta, p.zeta);
    py::array_t<double> a(3);
    for (int c = 0; c < 3; ++c) a.mutable_at(c) = r[c];
    out[py::str(p.name)] = a;
  }
  return out;
}

namespace {

py::array_t<double> numbers(std::initializer_list<double> values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  py::ssize_t i = 0;
  for (double v : values) a.mutable_at(i++) = v;
  return a;
}

}  // namespace

py::dict PySimulation::bodies() const {
  checkNotSteppedElsewhere("bodies");
  const Multibody& mb = scene_->multibody;
  const MultibodyState& s = sim_.state().solver.bodies;
  py::dict out;
  for (int k = 0; k < mb.bodyCount(); ++k) {
    const Vec3 r = mb.position(s.q, k), v = mb.position(s.v, k), w = mb.angularVelocity(s.q, s.v, k);
    const Eigen::Vector4d q = mb.quaternion(s.q, k);
    py::dict b;
    b["position"] = numbers({r.x(), r.y(), r.z()});
    b["orientation"] = numbers({q[0], q[1], q[2], q[3]});
    b["velocity"] = numbers({v.x(), v.y(), v.z()});
    b["angular_velocity"] = numbers({w.x(), w.y(), w.z()});
    out[py::str(mb.spec().bodies[static_cast<size_t>(k)].name)] = b;
  }
  return out;
}

VecX PySimulation::bodyCoordinates() const {
  if (scene_->multibody.bodyCount() == 0) return {};
  checkNotSteppedElsewhere("render_png");  // no mirror of q: reading it during a step would tear it
  return sim_.state().solver.bodies.q;
}

py::dict PySimulation::joints() const {
  checkNotSteppedElsewhere("joints");
  const Multibody& mb = scene_->multibody;
  const State& s = sim_.state().solver;
  py::dict out;
  for (int k = 0; k < static_cast<int>(mb.spec().joints.size()); ++k) {
    const auto [f, m] = s.bodies.lambda.size() == mb.constraintCount()
                            ? mb.jointReaction(s.e, s.bodies.q, s.t, s.bodies.lambda, k)
                            : std::pair<Vec3, Vec3>{Vec3::Zero(), Vec3::Zero()};
    py::dict j;
    j["force"] = numbers({f.x(), f.y(), f.z()});
    j["moment"] = numbers({m.x(), m.y(), m.z()});
    out[py::str(mb.spec().joints[static_cast<size_t>(k)].name)] = j;
  }
  return out;
}

RunState PySimulation::state() const {
  checkNotSteppedElsewhere("state");
  return sim_.state();
}

void PySimulation::restore(const RunState& s) {
  const Stepping stepping(*this, "restore");
  stop_.store(false);
  sim_.restore(s);
  refresh(sim_.state().solver);
}

py::dict PySimulation::sample(const std::vector<std::string>& fields, int perEdge, double zeta) const {
  checkNotSteppedElsewhere("sample");
  if (perEdge < 2) throw SceneError("sample: per_edge must be at least 2, got " + std::to_string(perEdge));
  const SampledSurface s = sampleMidSurface(sim_.model(), sim_.state().solver.e, perEdge, zeta);
  const py::ssize_t n = s.pointCount(), tri = static_cast<py::ssize_t>(s.triangles.size() / 3);
  py::dict out;
  out["points"] = py::array_t<double>({n, py::ssize_t{3}}, s.points.data());
  out["triangles"] = py::array_t<int>({tri, py::ssize_t{3}}, s.triangles.data());
  for (const std::string& f : fields) out[py::str(f)] = py::array_t<double>(n, s.field(f).data());
  return out;
}

void PySimulation::output(const Simulation&, const State& s, const EnergyRow& row) {
  if (onOutput_.empty()) return;
  py::gil_scoped_acquire gil;
  refresh(s);
  py::dict r;
  r["t"] = row.t;
  r["kinetic"] = row.kinetic;
  r["strain"] = row.strain;
  r["gravity"] = row.gravity;
  r["external_work"] = row.externalWork;
  r["constraint_work"] = row.constraintWork;
  r["dissipated"] = row.dissipated;
  r["total"] = row.total;
  r["error"] = row.error;
  r["inverted_points"] = row.invertedPoints;
  for (const py::function& f : onOutput_) f(py::cast(this, py::return_value_policy::reference), r);
}

void PySimulation::stepped(const Simulation&) {
  if (onStep_.empty()) return;
  py::gil_scoped_acquire gil;
  refresh(sim_.state().solver);
  for (const py::function& f : onStep_) f(py::cast(this, py::return_value_policy::reference));
}

void bindSimulation(py::module_& m) {
  mainThread = py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  py::class_<RunState>(m, "State", "A copy of a run's whole state (Simulation.state()); give it to restore().")
      .def_property_readonly("t", [](const RunState& s) { return s.solver.t; });
  py::class_<PySimulation>(m, "Simulation", "A run stepped from Python (docs/python.md).")
      .def(py::init([](std::shared_ptr<Scene> sc) { return std::make_unique<PySimulation>(std::move(sc)); }),
           py::arg("scene"))
      .def("advance", &PySimulation::advance, "One step; False once the run has ended.")
      .def("advance_to_next_output", &PySimulation::advanceToNextOutput)
      .def("run", &PySimulation::run, "Steps to the end; returns the summary (summary.json's keys).")
      .def("summary", &PySimulation::summary)
      .def_property_readonly("t", &PySimulation::t)
      .def_property_readonly("e", &PySimulation::e)
      .def_property_readonly("v", &PySimulation::v)
      .def_property_readonly("a", &PySimulation::a)
      .def("points", &PySimulation::points)
      .def("bodies", &PySimulation::bodies,
           "name -> {position, orientation [w, x, y, z], velocity, angular_velocity} of each rigid body now.")
      .def("joints", &PySimulation::joints, "name -> {force, moment} of each joint's reaction now (joints.csv).")
      .def("state", &PySimulation::state)
      .def("restore", &PySimulation::restore, py::arg("state"))
      .def("stop", &PySimulation::stop, "Ask the run to stop (any thread); it ends \"stopped\".")
      .def("on_output", &PySimulation::onOutput, py::arg("callback"))
      .def("on_step", &PySimulation::onStep, py::arg("callback"))
      .def("sample", &PySimulation::sample, py::arg("fields") = std::vector<std::string>{"E", "F", "G"},
           py::arg("per_edge") = 9, py::arg("zeta") = 0.0)
      .def_property_readonly("scene", [](const PySimulation& s) { return s.scene().name; });
}

}  // namespace ancf::python
