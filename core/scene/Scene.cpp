// Scene → Model: mesh, material, quadrature, initial state, constraints, loads, damping,
// analysis and output settings, one reader each (sceneFromJson lists them). Every reader
// takes the scene with its defaults filled and adds its semantic problems (ids in range,
// empty selections) to one list, with the JSON path, like the format errors.
#include "Scene.hpp"

#include "CurvedMesh.hpp"
#include "Locate.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "BoundedRead.hpp"
#include "Format.hpp"
#include "MomentLoad.hpp"

namespace ancf {

namespace {

Vec3 vec3(const Json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

/// Index q of a nodal vector name: r 0, r_x 1, r_y 2, r_z 3.
int vectorIndex(const std::string& name) {
  const int q = nodalVectorIndex(name);
  if (q < 0) throw std::out_of_range("no nodal vector " + name);
  return q;
}

/// A filled time function: every key of its kind is there (defaults from the rules); the
/// parameters of the other kinds keep TimeFunction's values, which the kind never reads.
TimeFunction timeFunction(const Json& j) {
  TimeFunction f;
  f.kind = valueOf(kTimeFunctionKinds, j["kind"].get<std::string>());
  if (f.kind == TimeFunction::Kind::Constant || f.kind == TimeFunction::Kind::Linear) {
    f.value = j["value"];
    if (f.kind == TimeFunction::Kind::Linear) f.rate = j["rate"];
  } else if (f.kind == TimeFunction::Kind::Ramp) {
    f.to = j["to"];
    f.duration = j["duration"];
  } else if (f.kind == TimeFunction::Kind::Spinup) {
    f.rate = j["rate"];
    f.duration = j["duration"];
  } else {
    f.amplitude = j["amplitude"];
    f.frequency = j["frequency"];
    f.phase = j["phase"];
  }
  return f;
}

// ---- Derived defaults ------------------------------------------------------------------
// The rule table (SceneSpec.cpp) holds every constant default and fills it in before the
// scene is read. The defaults below depend on other values of the scene, so no rule can
// state them; they are stated here, once, and the rules' docs describe them.

/// mesh.elements[].thickness: default the mesh's thickness.
double elementThickness(const Json& element, const Json& mesh) {
  return element.contains("thickness") ? element["thickness"].get<double>() : mesh["thickness"].get<double>();
}

/// output.interval: default t_end/200 in dynamics (0 in statics, which do not use it); in
/// dynamics never shorter than the step dt.
double outputInterval(const Json& output, const AnalysisSettings& an) {
  double interval = output.contains("interval") ? output["interval"].get<double>() : (an.dynamic() ? an.tEnd / 200 : 0.0);
  if (an.dynamic()) interval = std::max(interval, an.dt);
  return interval;
}

/// analysis.dt_min (adaptive step): default dt/1e4.
double minStep(const Json& analysis, const AnalysisSettings& an) {
  return analysis.contains("dt_min") ? analysis["dt_min"].get<double>() : an.dt * 1e-4;
}

/// analysis.dt_max (adaptive step): default the output interval (at least dt).
double maxStep(const Json& analysis, const AnalysisSettings& an, double outputInterval) {
  return analysis.contains("dt_max") ? analysis["dt_max"].get<double>() : std::max(outputInterval, an.dt);
}

// ---- Readers: each takes the filled scene and the list of problems ----------------------

/// Memory a run of this many elements needs, roughly [bytes]: per element its reference data
/// (52 doubles per quadrature point), its place in the sparse pattern (48² ints), its tangent
/// during assembly (48² doubles), and the factor of the Newton matrix (about as much again).
double estimatedBytes(double elements, const Json& quadrature) {
  const double points = quadrature["in_plane"].get<double>() * quadrature["in_plane"].get<double>() *
                        quadrature["thickness"].get<double>();
  return elements * (points * 52 * 8 + 48 * 48 * 4 + 2 * 48 * 48 * 8);
}

/// Physical memory of this machine [bytes]; 0 where unknown.
double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}

/// The number of coordinates of a grid mesh, 12 per node.
double gridCoordinates(const Json& mesh) {
  return 12 * (mesh["nx"].get<double>() + 1) * (mesh["ny"].get<double>() + 1);
}

/// Refuses (HostMemoryError, with the figures) a grid this machine cannot hold, before it is
/// built: a property of the host, not of the scene, so no scene issue.
void checkHostMemory(const Json& j, const std::string& source) {
  const Json& m = j["mesh"];
  if ((m["kind"] != "grid" && !isCurvedMeshKind(m["kind"])) || gridCoordinates(m) > std::numeric_limits<int>::max())
    return;  // readMesh says why
  const double elements = m["nx"].get<double>() * m["ny"].get<double>();
  const double need = estimatedBytes(elements, j["quadrature"]);
  const double have = physicalMemoryBytes();
  if (have > 0 && need > 0.8 * have)
    throw HostMemoryError(source + ": a grid of " + formatNumber(elements, 3) + " elements needs about " +
                          formatNumber(need / 1e9, 3) + " GB to run; this machine has " + formatNumber(have / 1e9, 3) +
                          " GB");
}

std::string noNode(int node, int nodeCount) {
  return "node " + std::to_string(node) + " does not exist (there are " + std::to_string(nodeCount) + " nodes)";
}
std::string noElement(int element, int elementCount) {
  return "element " + std::to_string(element) + " does not exist (there are " + std::to_string(elementCount) +
         " elements)";
}

/// mesh: a grid, a curved kind (CurvedMesh.hpp), or explicit nodes and elements (element node
/// ids checked here).
Mesh readMesh(const Json& j, std::vector<SceneIssue>& issues) {
  const Json& m = j["mesh"];
  if (m["kind"] == "grid" || isCurvedMeshKind(m["kind"])) {
    // Coordinates are indexed by int: a grid with more cannot be numbered (on any machine).
    const double coordinates = gridCoordinates(m);
    if (coordinates > std::numeric_limits<int>::max()) {
      issues.push_back({"mesh", "a grid of " + formatNumber(m["nx"].get<double>() * m["ny"].get<double>(), 3) +
                                    " elements has " + formatNumber(coordinates, 3) + " coordinates, more than the " +
                                    std::to_string(std::numeric_limits<int>::max()) + " an index can count"});
      return Mesh{};
    }
    if (m["kind"] != "grid") return readCurvedMesh(m, issues);
    return gridMesh(m["nx"], m["ny"], m["Lx"], m["Ly"], m["thickness"], vec3(m["origin"]));
  }
  Mesh mesh;
  for (const Json& row : m["nodes"]) {
    NodalCoordinates n;
    for (int k = 0; k < kCoordinatesPerNode; ++k) n(k) = row[k].get<double>();
    mesh.nodes.push_back(n);
  }
  std::map<std::array<int, 4>, int> seen;  // sorted node ids → the first element that has them
  for (size_t i = 0; i < m["elements"].size(); ++i) {
    const Json& e = m["elements"][i];
    MeshElement el;
    for (int k = 0; k < 4; ++k) {
      el.nodes[k] = e["nodes"][k];
      if (el.nodes[k] >= mesh.nodeCount())
        issues.push_back({"mesh.elements[" + std::to_string(i) + "].nodes[" + std::to_string(k) + "]",
                          noNode(el.nodes[k], mesh.nodeCount())});
    }
    el.size = {e["a"], e["b"], elementThickness(e, m)};
    std::array<int, 4> sorted = el.nodes;
    std::sort(sorted.begin(), sorted.end());
    const auto [at, fresh] = seen.emplace(sorted, static_cast<int>(i));
    if (!fresh)
      issues.push_back(
          {"mesh.elements[" + std::to_string(i) + "].nodes",
           "element " + std::to_string(i) + " has the same four nodes as element " + std::to_string(at->second)});
    mesh.elements.push_back(el);
  }
  // A node in no element has no mass: the equations of motion would be singular there.
  std::vector<char> used(mesh.nodes.size(), 0);
  for (const MeshElement& el : mesh.elements)
    for (int n : el.nodes)
      if (n >= 0 && n < mesh.nodeCount()) used[n] = 1;
  for (size_t n = 0; n < used.size(); ++n)
    if (!used[n])
      issues.push_back({"mesh.nodes[" + std::to_string(n) + "]",
                        "node " + std::to_string(n) + " is in no element (it would have no mass); remove it or use it"});
  return mesh;
}

/// material: required unless the analysis is kinematic (then kinematicMaterial()).
Material readMaterial(const Json& j, std::vector<SceneIssue>& issues) {
  if (!j.contains("material") && j["analysis"]["kind"] != "kinematic") {
    issues.push_back({"material", "required key is missing (a " + j["analysis"]["kind"].get<std::string>() +
                                      " analysis needs E, nu and rho)"});
    return {};
  }
  const Json& mat = j.contains("material") ? j["material"] : kinematicMaterial();
  return {mat["E"], mat["nu"], mat["rho"], materialLaw(mat)};
}

/// quadrature: the Gauss orders of the elastic terms.
QuadratureOrder readQuadrature(const Json& j) { return {j["quadrature"]["in_plane"], j["quadrature"]["thickness"]}; }

/// initial: e and ė at t = 0, the reference at rest where the scene says nothing.
void readInitialState(const Json& j, ModelSpec& m, std::vector<SceneIssue>& issues) {
  const int nn = m.mesh.nodeCount();
  m.initialPositions = m.mesh.referenceVector();
  m.initialVelocities = VecX::Zero(m.mesh.dofCount());
  if (j["initial"].contains("velocity")) {
    const Vec3 v = vec3(j["initial"]["velocity"]);
    for (int n = 0; n < nn; ++n) m.initialVelocities.segment<3>(positionIndex(n)) = v;
  }
  std::vector<int> givenAt(nn, -1);
  for (size_t i = 0; i < j["initial"]["nodes"].size(); ++i) {
    const Json& in = j["initial"]["nodes"][i];
    const int node = in["node"];
    const std::string path = "initial.nodes[" + std::to_string(i) + "].node";
    if (node >= nn) {
      issues.push_back({path, noNode(node, nn)});
      continue;
    }
    if (givenAt[node] >= 0)
      issues.push_back({path, "node " + std::to_string(node) + " is given twice (also in initial.nodes[" +
                                  std::to_string(givenAt[node]) + "])"});
    givenAt[node] = static_cast<int>(i);
    for (int k = 0; k < kCoordinatesPerNode; ++k) {
      if (in.contains("e")) m.initialPositions[nodeStart(node) + k] = in["e"][k];
      if (in.contains("v")) m.initialVelocities[nodeStart(node) + k] = in["v"][k];
    }
  }
}

bool sameFunction(const TimeFunction& a, const TimeFunction& b) {
  return a.kind == b.kind && a.value == b.value && a.rate == b.rate && a.to == b.to && a.duration == b.duration &&
         a.amplitude == b.amplitude && a.frequency == b.frequency && a.phase == b.phase;
}

}  // namespace

TimeFunction timeFunctionOf(const Json& j) { return timeFunction(j); }

std::vector<int> constrainedNodes(const Json& c, const std::string& path, const Mesh& mesh,
                                  std::vector<SceneIssue>& issues) {
  const int nn = mesh.nodeCount();
  std::vector<int> nodes;
  bool badId = false;
  if (c.contains("nodes")) {
    for (size_t k = 0; k < c["nodes"].size(); ++k) {
      const int n = c["nodes"][k];
      if (n >= nn) badId = true;
      if (n >= nn) issues.push_back({path + ".nodes[" + std::to_string(k) + "]", noNode(n, nn)});
      else nodes.push_back(n);
    }
  }
  if (c.contains("where")) {
    const std::vector<int> matched = nodesWhere(c["where"], mesh);
    nodes.insert(nodes.end(), matched.begin(), matched.end());
    if (c["where"].empty()) issues.push_back({path + ".where", "give at least one of x, y, z"});
  }
  if (!c.contains("nodes") && !c.contains("where"))
    issues.push_back({path, "say which nodes: give \"nodes\" or \"where\""});
  else if (nodes.empty() && !badId) issues.push_back({path, "selects no node"});
  return nodes;
}

namespace {

/// constraints: the prescribed coordinates (fixed, or moving by `motion`), each dof once.
std::vector<PrescribedCoordinate> readConstraints(const Json& j, const Mesh& mesh, std::vector<SceneIssue>& issues) {
  std::vector<PrescribedCoordinate> prescribed;
  std::vector<int> source;  // the constraint each prescribed coordinate comes from
  for (size_t i = 0; i < j["constraints"].size(); ++i) {
    const Json& c = j["constraints"][i];
    const std::string path = "constraints[" + std::to_string(i) + "]";
    const std::vector<int> nodes = constrainedNodes(c, path, mesh, issues);
    std::vector<std::string> fix;
    if (c.contains("type")) {
      const std::string t = c["type"];
      fix = t == "spherical" ? std::vector<std::string>{"r"}
            : t == "clamp"   ? std::vector<std::string>{"r", "r_x", "r_y"}
                             : std::vector<std::string>{"r", "r_x", "r_y", "r_z"};
    }
    if (c.contains("fix"))
      for (const Json& f : c["fix"]) fix.push_back(f);
    if (fix.empty()) issues.push_back({path, "say what to fix: give \"type\" or \"fix\""});
    const TimeFunction offset = c.contains("motion") ? timeFunction(c["motion"]) : TimeFunction{};
    for (int n : nodes)
      for (const std::string& f : fix) {
        const size_t dot = f.find('.');
        const int q = vectorIndex(f.substr(0, dot));
        for (int comp = 0; comp < 3; ++comp) {
          if (dot != std::string::npos && f[dot + 1] - 'x' != comp) continue;
          const int dof = coordinateIndex(n, q, comp);
          bool dup = false;
          for (size_t k = 0; k < prescribed.size() && !dup; ++k) {
            if (prescribed[k].dof != dof) continue;
            dup = true;
            // The same coordinate twice is fine when both say the same; not when they disagree.
            if (!sameFunction(prescribed[k].offset, offset) && source[k] != static_cast<int>(i))
              issues.push_back({path, "coordinate " + coordinateName(q, comp) + " of node " + std::to_string(n) +
                                          " is also constrained by constraints[" + std::to_string(source[k]) +
                                          "], with another motion"});
          }
          if (!dup) {
            prescribed.push_back({dof, offset});
            source.push_back(static_cast<int>(i));
          }
        }
      }
  }
  return prescribed;
}

/// loads[i] of kind `point`: at a node (the corner of the first element that has it), at a
/// reference position of the mid-surface (`at`, found as output.points[].at is), or at
/// (element, xi, eta). False where the load cannot be placed.
bool readPointLoad(const Json& l, const std::string& path, const Mesh& mesh, Load& load, std::vector<SceneIssue>& issues) {
  const int ne = mesh.elementCount();
  load.kind = Load::Kind::Point;
  load.vector = vec3(l["force"]);
  if (l.contains("at")) {
    if (l.contains("node") || l.contains("element") || l.contains("xi") || l.contains("eta"))
      issues.push_back({path, "give either \"at\", \"node\" or \"element\", \"xi\" and \"eta\", not two of them"});
    const auto found = locateScenePosition(mesh, vec3(l["at"]));
    if (!found) {
      issues.push_back({path + ".at", "no element's reference mid-surface passes through " + l["at"].dump()});
      return false;
    }
    load.element = found->element;
    load.xi = found->xi;
    load.eta = found->eta;
    return true;
  }
  if (l.contains("node")) {
    if (l.contains("element") || l.contains("xi") || l.contains("eta"))
      issues.push_back({path, "give either \"node\" or \"element\", \"xi\" and \"eta\", not both"});
    const int node = l["node"];
    bool found = false;
    const double cornerXi[4] = {0, 1, 1, 0}, cornerEta[4] = {0, 0, 1, 1};
    for (int el = 0; el < ne && !found; ++el)
      for (int c = 0; c < 4 && !found; ++c)
        if (mesh.elements[el].nodes[c] == node) {
          load.element = el;
          load.xi = cornerXi[c];
          load.eta = cornerEta[c];
          found = true;
        }
    if (!found) issues.push_back({path + ".node", "node " + std::to_string(node) + " is in no element"});
    return true;
  }
  if (!l.contains("element")) {
    issues.push_back(
        {path + ".element", "required key is missing (give \"element\", \"xi\" and \"eta\", \"node\", or \"at\")"});
    return false;
  }
  load.element = l["element"];
  if (load.element >= ne) issues.push_back({path + ".element", noElement(load.element, ne)});
  if (!l.contains("xi") || !l.contains("eta")) {
    issues.push_back({path, "a point load in an element needs \"xi\" and \"eta\""});
    return false;
  }
  load.xi = l["xi"];
  load.eta = l["eta"];
  return true;
}

}  // namespace

std::vector<int> nodesWhere(const Json& where, const Mesh& mesh) {
  // Tolerance scale: the element sides, and also the largest |coordinate|, so that a mesh far
  // from the origin (or with tiny elements) still matches coordinates that carry the rounding
  // of their magnitude.
  double meshSize = mesh.lengthScale();
  for (const NodalCoordinates& n : mesh.nodes) meshSize = std::max(meshSize, n.head<3>().cwiseAbs().maxCoeff());
  std::vector<int> nodes;
  for (int n = 0; n < mesh.nodeCount(); ++n) {
    bool match = true;
    int comp = 0;
    for (const char* key : {"x", "y", "z"}) {
      if (where.contains(key) && std::abs(mesh.nodes[n](comp) - where[key].get<double>()) > 1e-9 * meshSize)
        match = false;
      ++comp;
    }
    if (match) nodes.push_back(n);
  }
  return nodes;
}

std::vector<std::pair<int, int>> edgesWhere(const Json& w, const Mesh& mesh) {
  std::vector<char> on(mesh.nodeCount(), 0);
  for (int n : nodesWhere(w, mesh)) on[n] = 1;
  auto matches = [&](int node) { return on[node] != 0; };
  std::vector<std::pair<int, int>> seen, out;
  for (int el = 0; el < mesh.elementCount(); ++el)
    for (int edge = 0; edge < 4; ++edge) {
      const int a = mesh.elements[el].nodes[edge], b = mesh.elements[el].nodes[nextNode(edge)];
      if (!matches(a) || !matches(b)) continue;
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      out.emplace_back(el, edge);
    }
  return out;
}

namespace {

/// loads[i] of kind `line` or `moment`: along an edge of an element, or along every edge that
/// `where` selects (each edge once: the first element that has it). Adds the loads placed.
void readLineLoad(const Json& l, const std::string& path, const Mesh& mesh, Load load, std::vector<Load>& loads,
                  std::vector<SceneIssue>& issues) {
  const int ne = mesh.elementCount();
  const bool moment = l["kind"] == "moment";
  load.kind = moment ? Load::Kind::Moment : Load::Kind::Line;
  load.vector = vec3(l[moment ? "moment" : "force"]);
  if (l.contains("where")) {
    if (l.contains("element") || l.contains("edge"))
      issues.push_back({path, "give either \"where\" or \"element\" and \"edge\", not both"});
    const Json& w = l["where"];
    if (w.empty()) {
      issues.push_back({path + ".where", "give at least one of x, y, z"});
      return;
    }
    const std::vector<std::pair<int, int>> edges = edgesWhere(w, mesh);
    for (auto [el, edge] : edges) {
      load.element = el;
      load.edge = edge;
      loads.push_back(load);
    }
    if (edges.empty()) issues.push_back({path + ".where", "selects no element edge (both end nodes must match)"});
    return;
  }
  if (!l.contains("element") || !l.contains("edge")) {
    issues.push_back({path, "say which edge: give \"element\" and \"edge\", or \"where\""});
    return;
  }
  load.element = l["element"];
  if (load.element >= ne) issues.push_back({path + ".element", noElement(load.element, ne)});
  load.edge = valueOf(kEdgeNames, l["edge"].get<std::string>());
  loads.push_back(load);
}

/// loads[i] of kind `pressure`: on the given elements, or on all.
void readPressureLoad(const Json& l, const std::string& path, const Mesh& mesh, Load& load,
                      std::vector<SceneIssue>& issues) {
  const int ne = mesh.elementCount();
  load.kind = Load::Kind::Pressure;
  load.pressure = l["pressure"];
  load.follower = l["follower"];
  if (l.contains("elements")) {
    for (size_t k = 0; k < l["elements"].size(); ++k) {
      const int e = l["elements"][k];
      if (e >= ne) issues.push_back({path + ".elements[" + std::to_string(k) + "]", noElement(e, ne)});
      else load.elements.push_back(e);
    }
  } else {
    for (int e = 0; e < ne; ++e) load.elements.push_back(e);
  }
}

/// loads: gravity, point, line, pressure and moment loads, each with its optional time scale.
/// origin: for each load placed, the index of its item in `loads`.
std::vector<Load> readLoads(const Json& j, const Mesh& mesh, std::vector<SceneIssue>& issues,
                            std::vector<size_t>& origin) {
  std::vector<Load> loads;
  for (size_t i = 0; i < j["loads"].size(); origin.resize(loads.size(), i), ++i) {
    const Json& l = j["loads"][i];
    const std::string path = "loads[" + std::to_string(i) + "]";
    const Load::Kind kind = valueOf(kLoadKinds, l["kind"].get<std::string>());
    Load load;
    if (l.contains("scale")) load.scale = timeFunction(l["scale"]);
    bool placed = true;
    if (kind == Load::Kind::Gravity) {
      load.kind = Load::Kind::Gravity;
      load.vector = vec3(l["g"]);
    } else if (kind == Load::Kind::Point) {
      placed = readPointLoad(l, path, mesh, load, issues);
    } else if (kind == Load::Kind::Line || kind == Load::Kind::Moment) {
      readLineLoad(l, path, mesh, load, loads, issues);
      placed = false;  // added there, one per edge
    } else {
      readPressureLoad(l, path, mesh, load, issues);
    }
    if (placed) loads.push_back(load);
  }
  return loads;
}

/// A moment load whose axis lies along the fibre r_z of its edge at t = 0 (a moment about the
/// plate's normal: MomentLoad.hpp's θ is undefined there) is a bad scene, said with its path
/// by validate and before a run, not an analysis that fails at its first step.
void refuseMomentsAboutTheFibre(const Model& model, const std::vector<size_t>& origin, const std::string& source) {
  std::vector<SceneIssue> issues;
  for (size_t k = 0; k < model.loads.size(); ++k) {
    const Load& l = model.loads[k];
    const std::string path = "loads[" + std::to_string(origin[k]) + "].moment";
    if (l.kind != Load::Kind::Moment || (!issues.empty() && issues.back().path == path)) continue;
    try {
      Vec48 q;
      momentLoad(model.elements[l.element], l.edge, l.vector, model.mesh.gather(l.element, model.initialPositions), q);
    } catch (const NumericalError&) {
      issues.push_back({path, "lies along the fibre r_z of element " + std::to_string(l.element) +
                                  "'s edge at t = 0 (a moment about the plate's normal), which a moment load cannot "
                                  "apply: it turns the fibre, so give an axis in the plane of the plate"});
    }
  }
  if (!issues.empty()) throw SceneLoadError(source, issues);
}

/// linear_solver "pcg" where follower loads (pressure with follower, moments) make the Newton
/// matrix unsymmetric: conjugate gradients cannot solve it, said before a run.
void refusePcgForFollowerLoads(const Model& model, const AnalysisSettings& an, const std::string& source) {
  if (an.linearSolver == LinearSolverKind::Pcg && model.hasFollowerLoads() &&
      (an.kind == AnalysisSettings::Kind::Static || an.kind == AnalysisSettings::Kind::Implicit))
    throw SceneLoadError(source, {{"analysis.linear_solver",
                                   "\"pcg\" needs a symmetric Newton matrix, and the follower loads (follower "
                                   "pressure, moments) make it unsymmetric: use \"cholmod\" (it falls back to LU)"}});
}

/// analysis.continuation = "arc-length" where it does not apply: rigid bodies (their static
/// solver steps the load only) and pcg (the tangent is indefinite past a limit point).
void refuseArcLengthWhereItCannot(const AnalysisSettings& an, bool bodies, std::vector<SceneIssue>& issues) {
  if (an.kind != AnalysisSettings::Kind::Static || an.continuation != StaticSettings::Continuation::ArcLength) return;
  if (bodies)
    issues.push_back({"analysis.continuation",
                      "\"arc-length\" follows plate-only scenes: the static solver of rigid bodies and joints steps "
                      "the load (use \"load\")"});
  if (an.linearSolver == LinearSolverKind::Pcg)
    issues.push_back({"analysis.linear_solver",
                      "\"pcg\" needs a positive definite Newton matrix, and an arc-length path past a limit point "
                      "has an indefinite one: use \"cholmod\" or \"eigen\""});
}

/// damping: the Rayleigh coefficients α, β.
Damping readDamping(const Json& j) { return {j["damping"]["mass"], j["damping"]["stiffness"]}; }

/// analysis: kind, steps and solver settings; the keys that do not apply to the kind stay zero.
AnalysisSettings readAnalysis(const Json& j, std::vector<SceneIssue>& issues) {
  const Json& a = j["analysis"];
  AnalysisSettings an;
  an.kind = valueOf(kAnalysisKinds, a["kind"].get<std::string>());
  // Every key that applies to this kind has its value here (defaults filled from the rules).
  auto number = [&](const char* key) { return a.contains(key) ? a[key].get<double>() : 0.0; };
  auto integer = [&](const char* key) { return a.contains(key) ? a[key].get<int>() : 0; };
  // A named setting: its table's value, or `absent` where the key does not apply to the kind.
  auto choice = [&](const char* key, const auto& table, auto absent) {
    return a.contains(key) ? valueOf(table, a[key].get<std::string>()) : absent;
  };
  an.tEnd = number("t_end");
  an.dt = number("dt");
  an.steps = integer("steps");
  an.maxCutbacks = integer("max_cutbacks");
  an.lineSearch = a.contains("line_search") && a["line_search"].get<bool>();
  an.scheme = choice("scheme", kSchemes, AnalysisSettings::Scheme::GeneralizedAlpha);
  an.rhoInf = number("rho_inf");
  an.alpha = number("alpha");
  an.newtonTol = number("newton_tol");
  an.newtonMaxIter = integer("newton_max_iter");
  an.adaptive = a.contains("adaptive") && a["adaptive"].get<bool>();
  an.errorTol = number("error_tol");
  an.jacobian = choice("jacobian", kJacobians, AnalysisSettings::Jacobian::Fresh);
  an.stability = choice("stability", kStabilities, AnalysisSettings::Stability::Refuse);
  an.stableStep = choice("stable_step", kStableSteps, AnalysisSettings::StableStep::Bound);
  an.linearSolver = choice("linear_solver", kLinearSolvers, LinearSolverKind::Cholmod);
  an.ordering = choice("ordering", kSparseOrderings, SparseOrdering::Cholmod);
  an.energyBound = number("energy_bound");
  an.inversion = choice("inversion", kInversions, AnalysisSettings::Inversion::Stop);
  an.continuation = choice("continuation", kContinuations, StaticSettings::Continuation::Load);
  an.maxSteps = integer("max_steps");
  an.arcLengthIterations = integer("arc_length_iterations");
  an.arcLengthGrowth = number("arc_length_growth");
  if (an.dt > 0 && an.tEnd > 0 && an.dt > an.tEnd)
    issues.push_back(
        {"analysis.dt", "the step " + Json(an.dt).dump() + " s is longer than t_end = " + Json(an.tEnd).dump() + " s"});
  an.dtMin = minStep(a, an);
  an.dtMax = maxStep(a, an, outputInterval(j["output"], an));
  return an;
}

/// output.profile: the line of the profile plots.
ProfileSettings readProfile(const Json& pf, int ne, std::vector<SceneIssue>& issues) {
  ProfileSettings profile;
  profile.enabled = true;
  profile.along = pf["along"];
  profile.at = pf["at"];
  if (pf.contains("time")) profile.time = pf["time"];
  if (pf.contains("element") == pf.contains("elements"))
    issues.push_back({"output.profile", "give one of \"element\" or \"elements\""});
  if (pf.contains("element")) profile.elements = {pf["element"].get<int>()};
  if (pf.contains("elements")) profile.elements = pf["elements"].get<std::vector<int>>();
  for (int el : profile.elements)
    if (el >= ne) issues.push_back({"output.profile", noElement(el, ne)});
  return profile;
}

/// output: interval, sampling, profile line and tracked points (names unique).
OutputSettings readOutput(const Json& j, const AnalysisSettings& an, const Mesh& mesh, std::vector<SceneIssue>& issues) {
  const Json& o = j["output"];
  const int ne = mesh.elementCount();
  OutputSettings out;
  out.interval = outputInterval(o, an);
  out.sampling = o["sampling"];
  out.zeta = o["zeta"];
  if (o.contains("profile")) out.profile = readProfile(o["profile"], ne, issues);
  for (size_t i = 0; i < o["points"].size(); ++i) {
    const Json& p = o["points"][i];
    const std::string path = "output.points[" + std::to_string(i) + "]";
    TrackedPoint tp{p["name"], 0, 0, 0, p["zeta"]};
    if (p.contains("at")) {
      if (p.contains("element") || p.contains("xi") || p.contains("eta"))
        issues.push_back({path, "give either \"at\" or \"element\", \"xi\" and \"eta\", not both"});
      const Vec3 X = vec3(p["at"]);
      const auto found = locateScenePosition(mesh, X);
      if (found) tp.element = found->element, tp.xi = found->xi, tp.eta = found->eta;
      else issues.push_back({path + ".at", "no element's reference mid-surface passes through " + p["at"].dump()});
    } else if (p.contains("element") && p.contains("xi") && p.contains("eta")) {
      tp.element = p["element"];
      tp.xi = p["xi"];
      tp.eta = p["eta"];
      if (tp.element >= ne) issues.push_back({path + ".element", noElement(tp.element, ne)});
    } else {
      issues.push_back({path, "say where: give \"element\", \"xi\" and \"eta\", or \"at\""});
    }
    const bool plain = !tp.name.empty() &&
                       tp.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") ==
                           std::string::npos;
    if (!plain)
      issues.push_back(
          {"output.points[" + std::to_string(i) + "].name",
           "the name starts the columns of points.csv: use letters, digits, _, - or ., not " + Json(tp.name).dump()});
    for (const TrackedPoint& q : out.points)
      if (q.name == tp.name)
        issues.push_back({"output.points[" + std::to_string(i) + "].name", "the name \"" + tp.name + "\" is used twice"});
    out.points.push_back(tp);
  }
  return out;
}

/// The scene with overrides applied, validated, its defaults filled; throws SceneLoadError.
Json filledScene(Json j, const std::string& source, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    try {
      applyOverride(j, o);
    } catch (const SceneError& e) { throw SceneLoadError(source, {{"", e.what()}}); }
  }
  const std::vector<SceneIssue> issues = validateScene(j);
  if (!issues.empty()) throw SceneLoadError(source, issues);
  return withDefaults(j);
}

/// The model compiled from the read spec (element reference data, free coordinates); throws
/// SceneLoadError.
Model compileModel(ModelSpec spec, const std::string& source, const AnalysisSettings& an, bool bodies) {
  try {
    Model m = Model::compile(std::move(spec));
    if (an.dynamic() && m.freeCount() == 0 && !bodies)
      throw SceneLoadError(source, {{"constraints", "every coordinate is constrained: nothing to solve"}});
    return m;
  } catch (const InvertedElementError& e) {
    throw SceneLoadError(source, {{"mesh", std::string("the reference mesh is invalid: ") + e.what()}});
  } catch (const ReferenceMeshError& e) {
    throw SceneLoadError(source, {{"mesh", std::string("the reference mesh is invalid: ") + e.what()}});
  } catch (const SceneLoadError&) { throw; } catch (const SceneError& e) {
    throw SceneLoadError(source, {{"", e.what()}});
  }
}

}  // namespace

const char* AnalysisSettings::kindName(Kind k) { return nameOf(kAnalysisKinds, k); }

Json parseJsonText(const std::string& text, const std::string& source) {
  auto lineOf = [&](size_t at) {
    size_t line = 1;
    for (size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
    return line;
  };
  const size_t nul = text.find('\0');
  if (nul != std::string::npos)
    throw SceneLoadError(
        source, {{"", "invalid JSON at line " + std::to_string(lineOf(nul)) + ": a NUL byte (is this a text file?)"}});
  // A key given twice in one object: nlohmann keeps the last one silently; refuse it.
  std::vector<std::vector<std::string>> keys;
  std::vector<std::string> duplicates;
  auto callback = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    else if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    else if (event == Json::parse_event_t::key && !keys.empty()) {
      const std::string k = parsed.get<std::string>();
      if (std::find(keys.back().begin(), keys.back().end(), k) != keys.back().end())
        duplicates.push_back("\"" + k + "\" (depth " + std::to_string(depth) + ")");
      keys.back().push_back(k);
    }
    return true;
  };
  try {
    Json j = Json::parse(text, callback);
    if (!duplicates.empty()) {
      std::vector<SceneIssue> list;
      for (const std::string& d : duplicates) list.push_back({"", "the key " + d + " is given twice in one object"});
      throw SceneLoadError(source, list);
    }
    return j;
  } catch (const Json::parse_error& e) {
    // Line and column of the byte where parsing stopped.
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    const size_t p = what.find("parse error");
    throw SceneLoadError(source, {{"", "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                                           ": " + (p == std::string::npos ? what : what.substr(p))}});
  } catch (const Json::out_of_range& e) {
    // nlohmann says "number overflow parsing '1e400'" without a place: find the number's line.
    std::string what = e.what();
    const size_t q = what.find('\'');
    const std::string number =
        q == std::string::npos ? std::string() : what.substr(q + 1, what.find('\'', q + 1) - q - 1);
    size_t line = 1;
    const size_t at = number.empty() ? std::string::npos : text.find(number);
    for (size_t i = 0; at != std::string::npos && i < at; ++i) line += text[i] == '\n';
    throw SceneLoadError(
        source, {{"", "invalid JSON" + (at == std::string::npos ? std::string() : " at line " + std::to_string(line)) +
                          ": the number " + number + " is too large for a double"}});
  }
}

Scene loadSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneLoadError(path, {{"", "is a folder, not a scene file"}});
  const FileText f = readFileUpTo(path, kSceneFileLimit);  // never waits on a FIFO without a writer
  if (f.status == FileText::Status::CannotOpen) throw SceneLoadError(path, {{"", "cannot open the file"}});
  if (f.status == FileText::Status::FifoWithoutWriter) throw SceneLoadError(path, {{"", fifoWithoutWriterSentence()}});
  if (f.status == FileText::Status::TooLarge)
    throw SceneLoadError(path, {{"", tooLargeSentence(kSceneFileLimit, "a scene")}});
  return sceneFromJson(parseJsonText(f.text, path), path, overrides);
}

Scene sceneFromJson(Json j, const std::string& source, const std::vector<std::string>& overrides) {
  j = filledScene(std::move(j), source, overrides);
  // The readers add every problem they find; the scene is refused with all of them at once.
  std::vector<SceneIssue> issues;
  ModelSpec m;
  checkHostMemory(j, source);
  m.mesh = readMesh(j, issues);
  if (m.mesh.elementCount() == 0 && !issues.empty()) throw SceneLoadError(source, issues);  // nothing to go on with
  m.material = readMaterial(j, issues);
  m.quadrature = readQuadrature(j);
  m.formulation = j.contains("element") ? elementFormulation(j["element"]) : ElementFormulation::Paper;
  readInitialState(j, m, issues);
  m.prescribed = readConstraints(j, m.mesh, issues);
  std::vector<size_t> loadOrigin;
  m.loads = readLoads(j, m.mesh, issues, loadOrigin);
  m.damping = readDamping(j);
  AnalysisSettings analysis = readAnalysis(j, issues);
  OutputSettings output = readOutput(j, analysis, m.mesh, issues);
  const MultibodySpec bodies = readMultibody(j, m.mesh, m.prescribed, issues);
  refuseArcLengthWhereItCannot(analysis, !bodies.bodies.empty(), issues);
  if (!issues.empty()) throw SceneLoadError(source, issues);
  Model model = compileModel(std::move(m), source, analysis, !bodies.bodies.empty());
  refuseMomentsAboutTheFibre(model, loadOrigin, source);
  refusePcgForFollowerLoads(model, analysis, source);
  Multibody multibody = Multibody::compile(bodies, model);
  return Scene{source, j["name"], j["description"], j, std::move(model), analysis, output, std::move(multibody)};
}

Scene withModel(const Scene& sc, ModelSpec spec) {
  const MultibodySpec& bodies = sc.multibody.spec();
  Model model = compileModel(std::move(spec), sc.source, sc.analysis, !bodies.bodies.empty());
  Multibody multibody = Multibody::compile(bodies, model);
  return Scene{sc.source,        sc.name,     sc.description, sc.json,
               std::move(model), sc.analysis, sc.output,      std::move(multibody)};
}

}  // namespace ancf
