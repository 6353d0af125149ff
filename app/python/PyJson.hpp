// Python objects to and from the scene's JSON (nlohmann::json) through Python's json module, so
// that numbers keep every bit (both sides print the shortest text that reads back the same double).
#pragma once
#include <pybind11/pybind11.h>

#include <string>

#include "SceneSpec.hpp"

namespace ancf::python {

namespace py = pybind11;

/// A dict, list, number, string, bool or None as JSON; a value JSON cannot hold (NaN, an
/// object) raises ValueError or TypeError from json.dumps.
inline Json toJson(const py::handle& o) {
  const std::string text = py::module_::import("json").attr("dumps")(o, py::arg("allow_nan") = false).cast<std::string>();
  return Json::parse(text);
}

/// JSON as Python dicts, lists, floats, ints, strings, bools and None.
inline py::object fromJson(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// `--set` assignments ("path=value", the value as JSON text) from a dict of JSON paths to values.
inline std::vector<std::string> overrideAssignments(const py::object& overrides) {
  std::vector<std::string> sets;
  if (overrides.is_none()) return sets;
  for (const auto& [key, value] : overrides.cast<py::dict>())
    sets.push_back(key.cast<std::string>() + "=" + toJson(value).dump());
  return sets;
}

}  // namespace ancf::python
