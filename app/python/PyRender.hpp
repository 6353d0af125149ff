// ancf.render_png: a scene or a Simulation drawn headless (OSMesa) as PNG bytes (PyRender.cpp).
#pragma once
#include <pybind11/pybind11.h>

namespace ancf::python {

namespace py = pybind11;

/// Adds _render_png(source, field="E", size=(1280, 720), **options) to the module.
void bindRender(py::module_& m);

}  // namespace ancf::python
