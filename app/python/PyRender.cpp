// ancf.render_png (docs/python.md): a scene's initial state or a Simulation's current one drawn
// headless by the renderer of `ancf render --png` (render/Offscreen.hpp, OSMesa), returned as
// the bytes of a PNG file. The keyword arguments are the CLI's render options.
#include "PyRender.hpp"

#include <pybind11/stl.h>

#include <array>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "CameraPresets.hpp"
#include "ColorMap.hpp"
#include "Offscreen.hpp"
#include "PySimulation.hpp"

namespace ancf::python {
namespace {

/// What to draw: the model, the coordinates e, the rigid bodies' coordinates q (empty without
/// bodies) and the time t of the annotation.
struct Drawn {
  const Scene* scene = nullptr;
  VecX e, q;
  double t = 0;
};

/// A Scene gives its initial state (t = 0), a Simulation its current one (its e view, which is
/// never torn by a step another thread takes).
Drawn drawnState(const py::object& source) {
  Drawn d;
  if (py::isinstance<PySimulation>(source)) {
    const PySimulation& sim = source.cast<const PySimulation&>();
    d.scene = &sim.scene();
    const py::array e = sim.e();
    d.e = Eigen::Map<const VecX>(static_cast<const double*>(e.data()), e.size());
    d.q = sim.bodyCoordinates();
    d.t = sim.t();
  } else if (py::isinstance<Scene>(source)) {
    d.scene = &source.cast<const Scene&>();
    d.e = d.scene->model.initialPositions;
    State s;
    d.scene->multibody.initialize(s);
    d.q = s.bodies.q;
  } else {
    throw py::type_error("render_png: give an ancf.Scene or an ancf.Simulation, not " +
                         std::string(py::str(py::type::of(source).attr("__name__"))));
  }
  return d;
}

void check(bool ok, const std::string& sentence) {
  if (!ok) throw py::value_error("render_png: " + sentence);
}

/// The keyword arguments checked as `ancf render` checks its options.
render::RenderOptions renderOptions(const Scene& sc, const py::kwargs& kw, const std::string& field,
                                    const std::array<int, 2>& size) {
  render::RenderOptions ro;
  ro.field = field;
  ro.width = size[0];
  ro.height = size[1];
  // The limits of `ancf render --size` (render::kImageSideMin, kImageSideMax), before the run.
  check(ro.width >= render::kImageSideMin && ro.width <= render::kImageSideMax && ro.height >= render::kImageSideMin &&
            ro.height <= render::kImageSideMax,
        "size expects (width, height) in pixels, each " + std::to_string(render::kImageSideMin) + " to " +
            std::to_string(render::kImageSideMax));
  ro.sampling = sc.output.sampling;
  ro.zeta = sc.output.zeta;
  ro.title = sc.name.empty() ? std::filesystem::path(sc.source).stem().string() : sc.name;
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "colormap") ro.colorMap = value.cast<std::string>();
    else if (k == "camera") ro.camera = value.cast<std::string>();
    else if (k == "edges") ro.edges = value.cast<bool>();
    else if (k == "gradients") ro.gradients = value.cast<bool>();
    else if (k == "labels") ro.nodeLabels = value.cast<bool>();
    else if (k == "constraints") ro.constraints = value.cast<bool>();
    else if (k == "loads") ro.loads = value.cast<bool>();
    else if (k == "title") ro.title = value.cast<std::string>();
    else if (k == "sampling") ro.sampling = value.cast<int>();
    else if (k == "zeta") ro.zeta = value.cast<double>();
    else if (k == "thickness") ro.thickness = value.cast<double>();
    else if (k == "deformation_scale") ro.deformationScale = value.cast<double>();
    else if (k != "range" && k != "view")
      throw py::type_error("render_png: no option \"" + k +
                           "\" (it takes field, size, range, view, colormap, camera, sampling, zeta, edges, gradients, "
                           "thickness, deformation_scale, labels, constraints, loads, title)");
  }
  check(ro.sampling >= 2 && ro.sampling <= 64, "sampling expects 2 to 64 samples per element edge");
  check(ro.zeta >= -0.5 && ro.zeta <= 0.5, "zeta expects a number in [-0.5, 0.5]");
  check(ro.thickness >= 0 && ro.thickness <= 1000, "thickness expects a factor in (0, 1000]");
  check(ro.deformationScale > 0 && ro.deformationScale <= 1e6, "deformation_scale expects a factor in (0, 1e6]");
  check(render::findCameraPreset(ro.camera) != nullptr,
        "camera is " + render::cameraPresetList(" or ") + ", not \"" + ro.camera + "\"");
  try {
    render::checkColorMap(ro.colorMap);
  } catch (const std::invalid_argument& x) { check(false, std::string("colormap: ") + x.what()); }
  if (kw.contains("range")) {
    ro.range = kw["range"].cast<std::array<double, 2>>();
    check(ro.range[1] > ro.range[0], "range expects (lo, hi) with lo < hi");
    ro.autoRange = false;
  }
  return ro;
}

py::bytes renderPng(const py::object& source, const std::string& field, const std::array<int, 2>& size,
                    const py::kwargs& kw) {
  const Drawn d = drawnState(source);
  const render::RenderOptions ro = renderOptions(*d.scene, kw, field, size);
  std::optional<std::array<double, 6>> view;
  if (kw.contains("view")) {
    view = kw["view"].cast<std::array<double, 6>>();
    const auto& b = *view;
    check(b[1] >= b[0] && b[3] >= b[2] && b[5] >= b[4],
          "view expects (x0, x1, y0, y1, z0, z1) with x0 <= x1, y0 <= y1, z0 <= z1 [m]");
  }
  std::string png;
  {
    py::gil_scoped_release release;
    static std::mutex oneAtATime;  // OSMesa and VTK's GL state: one renderer at a time
    std::lock_guard<std::mutex> lock(oneAtATime);
    render::OffscreenRenderer r(d.scene->model, ro);
    r.setBodies(render::BodySet(*d.scene));
    if (view) r.fitCamera(*view);
    else r.fitCamera(std::vector<VecX>{d.e}, std::vector<VecX>{d.q});
    if (ro.autoRange) {
      const auto range = r.fieldRange({d.e});
      r.setRange(range[0], range[1]);
    } else {
      r.setRange(ro.range[0], ro.range[1]);
    }
    png = render::encodePng(r.render(d.e, d.t, d.q));
  }
  return py::bytes(png);
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("_render_png", &renderPng, py::arg("source"), py::arg("field") = "E",
        py::arg("size") = std::array<int, 2>{1280, 720});
}

}  // namespace ancf::python
