// The compiled half of the `ancf` Python package (docs/python.md): scenes, the element request
// of `ancf eval`, vibration modes, ancf.Simulation (PySimulation.hpp) and render_png
// (PyRender.hpp). Bindings only: each function calls the core's (Scene.hpp, Eval.hpp,
// SceneModes.hpp) or the renderer's and converts its arguments.
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "AtomicFile.hpp"
#include "Eval.hpp"
#include "SceneModes.hpp"
#include "NodalCoordinates.hpp"
#include "PyJson.hpp"
#include "PyRender.hpp"
#include "PySimulation.hpp"
#include "Scene.hpp"

namespace ancf::python {
namespace {

/// ancf.SceneError (a ValueError): the CLI's text, and .problems as (json_path, message) pairs.
PyObject* sceneErrorType = nullptr;

void raiseSceneError(const SceneError& e, const std::vector<SceneIssue>& issues) {
  py::list problems;
  for (const SceneIssue& i : issues) problems.append(py::make_tuple(i.path, i.message));
  py::object error = py::reinterpret_borrow<py::object>(sceneErrorType)(e.what());
  error.attr("problems") = problems;
  PyErr_SetObject(sceneErrorType, error.ptr());
}

void translateSceneErrors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const SceneLoadError& e) { raiseSceneError(e, e.issues); } catch (const SceneError& e) {
    raiseSceneError(e, {});
  }
}

std::shared_ptr<Scene> loadScene(const py::object& source, const py::object& overrides) {
  const std::vector<std::string> sets = overrideAssignments(overrides);
  if (py::isinstance<py::dict>(source)) {
    Json j = toJson(source);
    py::gil_scoped_release release;
    return std::make_shared<Scene>(sceneFromJson(std::move(j), "<dict>", sets));
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  py::gil_scoped_release release;
  return std::make_shared<Scene>(loadSceneFile(path, sets));
}

void saveScene(const Scene& sc, const std::string& path) {
  std::vector<SceneIssue> issues = validateScene(sc.json);
  if (!issues.empty()) throw SceneLoadError(path, std::move(issues));
  writeFileAtomically(path, sc.json.dump(2) + "\n");
}

/// {"frequencies_hz": (count,), "shapes": (count, n_nodes, 12), "warnings": [str]}, about the
/// reference or the scene's static equilibrium (core/run/SceneModes.hpp, as `ancf modes --about`).
/// An unstable mode (ω² < 0, past buckling) has the negative frequency −|ω|/2π and a warning
/// sentence, as the command line gives (core/solve/Modes.hpp, signedFrequencyHz, modeWarnings).
py::dict modes(const std::shared_ptr<Scene>& sc, int count, const std::string& about) {
  const std::optional<ModesAbout> aboutKind = findValue(kModesAbout, about);
  if (!aboutKind) throw SceneError("modes: about takes \"reference\" or \"static\", not \"" + about + "\"");
  VibrationModes vm;
  {
    py::gil_scoped_release release;
    vm = sceneModes(*sc, count, *aboutKind).modes;
  }
  const py::ssize_t k = static_cast<py::ssize_t>(vm.omega2.size()), n = sc->model.mesh.nodeCount();
  py::array_t<double> hz(k), shapes({k, n, py::ssize_t{kCoordinatesPerNode}});
  for (py::ssize_t i = 0; i < k; ++i) {
    hz.mutable_at(i) = signedFrequencyHz(vm.omega2[static_cast<size_t>(i)], vm.zeroBelow);
    std::copy_n(vm.shapes[static_cast<size_t>(i)].data(), n * kCoordinatesPerNode, shapes.mutable_data(i));
  }
  py::dict out;
  out["frequencies_hz"] = hz;
  out["shapes"] = shapes;
  py::list warnings;
  for (const std::string& w : modeWarnings(vm)) warnings.append(w);
  out["warnings"] = warnings;
  return out;
}

}  // namespace
}  // namespace ancf::python

PYBIND11_MODULE(_ancf, m) {
  using namespace ancf;
  using namespace ancf::python;
  m.doc() = "The Mikkola-Shabana ANCF plate element: scenes, runs, element evaluation (docs/python.md).";
  sceneErrorType = PyErr_NewException("ancf.SceneError", PyExc_ValueError, nullptr);
  m.add_object("SceneError", py::handle(sceneErrorType));
  py::register_exception_translator(translateSceneErrors);

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene", "A validated scene with its model compiled.")
      .def_property_readonly("name", [](const Scene& s) { return s.name; })
      .def_property_readonly("source", [](const Scene& s) { return s.source; })
      .def_property_readonly("n_nodes", [](const Scene& s) { return s.model.mesh.nodeCount(); })
      .def_property_readonly("n_elements", [](const Scene& s) { return s.model.mesh.elementCount(); })
      .def(
          "to_dict", [](const Scene& s) { return fromJson(s.json); }, "The scene as loaded, defaults filled.")
      .def("save", &saveScene, py::arg("path"), "Write the scene as JSON (validated first).");
  m.def("load_scene", &loadScene, py::arg("source"), py::arg("overrides") = py::none(),
        "A scene from a file path or a dict; overrides: {json_path: value}, as the CLI's --set.");
  m.def(
      "_eval", [](const py::object& request) { return fromJson(evaluateElementRequest(toJson(request))); },
      py::arg("request"));
  m.def("modes", &modes, py::arg("scene"), py::arg("count") = 6, py::arg("about") = "reference");
  bindSimulation(m);
  bindRender(m);
}
