// ancf.Simulation (PySimulation.hpp): the core Simulation stepped from Python.
#include "PySimulation.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "MidSurface.hpp"
#include "NodalCoordinates.hpp"
#include "PyJson.hpp"

namespace ancf::python {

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
  bool more;
  {
    py::gil_scoped_release release;
    more = sim_.advance();
  }
  refresh(sim_.state().solver);
  return more;
}

template <class Done>
bool PySimulation::stepUntil(Done done) {
  std::optional<py::error_already_set> interrupt;
  bool more = true;
  {
    py::gil_scoped_release release;
    auto last = std::chrono::steady_clock::now();
    while (!done()) {
      if (!(more = sim_.advance())) break;
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(20)) continue;
      last = now;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupt.emplace();  // takes the KeyboardInterrupt out of the interpreter
        break;
      }
    }
    if (interrupt) {
      stop_.store(true);
      more = sim_.advance();  // ends the run "stopped", its last state kept
    }
  }
  refresh(sim_.state().solver);
  if (interrupt) throw *interrupt;
  return more;
}

bool PySimulation::advanceToNextOutput() {
  const long rows = sim_.state().record.rowsWritten;
  return stepUntil([&] { return sim_.state().record.rowsWritten != rows; });
}

py::object PySimulation::run() {
  stepUntil([] { return false; });
  return summary();
}

py::object PySimulation::summary() const { return fromJson(sim_.summary().toJson()); }

py::dict PySimulation::points() const {
  py::dict out;
  for (const TrackedPoint& p : scene_->output.points) {
    const Vec3 r = materialPosition(sim_.model(), sim_.state().solver.e, p.element, p.xi, p.eta, p.zeta);
    py::array_t<double> a(3);
    for (int c = 0; c < 3; ++c) a.mutable_at(c) = r[c];
    out[py::str(p.name)] = a;
  }
  return out;
}

void PySimulation::restore(const RunState& s) {
  stop_.store(false);
  sim_.restore(s);
  refresh(sim_.state().solver);
}

py::dict PySimulation::sample(const std::vector<std::string>& fields, int perEdge, double zeta) const {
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
