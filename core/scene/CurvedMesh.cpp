// Scene keys → curved meshes (docs/scene-format.md, mesh.kind; docs/element.md#curved-meshes).
#include "CurvedMesh.hpp"

#include "Format.hpp"
#include "ParametricMesh.hpp"

namespace ancf {

namespace {

std::array<double, 2> range(const Json& j) { return {j[0].get<double>(), j[1].get<double>()}; }

/// "mesh.KEY": [from, to] must increase (and span at most `most` degrees).
bool increasing(const Json& m, const std::string& key, double most, std::vector<SceneIssue>& issues) {
  const std::array<double, 2> r = range(m[key]);
  if (!(r[0] < r[1])) {
    issues.push_back({"mesh." + key, "expected [from, to] with from < to, got [" + formatNumber(r[0]) + ", " +
                                         formatNumber(r[1]) + "]"});
    return false;
  }
  if (r[1] - r[0] > most) {
    issues.push_back({"mesh." + key, "spans " + formatNumber(r[1] - r[0]) + "°, more than " + formatNumber(most) +
                                         "° (nodes would overlap)"});
    return false;
  }
  return true;
}

}  // namespace

bool isCurvedMeshKind(const std::string& kind) { return kind == "cylinder" || kind == "sphere" || kind == "annulus"; }

Mesh readCurvedMesh(const Json& m, std::vector<SceneIssue>& issues) {
  const std::string kind = m["kind"];
  const int nx = m["nx"], ny = m["ny"];
  const double t = m["thickness"];
  if (kind == "cylinder") return cylinderMesh(m["radius"], m["length"], m["angle"], nx, ny, t);
  if (kind == "sphere") {
    const bool lon = increasing(m, "longitude", 360, issues), lat = increasing(m, "latitude", 180, issues);
    if (!lon || !lat) return Mesh{};
    return sphereMesh(m["radius"], range(m["longitude"]), range(m["latitude"]), nx, ny, t);
  }
  const double inner = m["inner_radius"], outer = m["outer_radius"];
  if (!(inner < outer)) {
    issues.push_back({"mesh.outer_radius",
                      "expected more than inner_radius = " + formatNumber(inner) + ", got " + formatNumber(outer)});
    return Mesh{};
  }
  return annulusMesh(inner, outer, m["angle"], nx, ny, t);
}

}  // namespace ancf
