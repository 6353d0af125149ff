// Scenes written back (see SceneWrite.hpp).
#include "SceneWrite.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "Locate.hpp"
#include "Names.hpp"

namespace ancf {

namespace {

Json nodal(const VecX& e, int n) {
  Json a = Json::array();
  for (int k = 0; k < kCoordinatesPerNode; ++k) a.push_back(e[nodeStart(n) + k]);
  return a;
}

}  // namespace

Json sceneWithShape(const Scene& sc, const VecX& e, ShapeAs as) {
  const Mesh& mesh = sc.model.mesh;
  if (e.size() != mesh.dofCount())
    throw std::invalid_argument("the shape has " + std::to_string(e.size()) + " coordinates; the mesh has " +
                                std::to_string(mesh.dofCount()));
  if (!e.allFinite()) throw std::invalid_argument("the shape holds a NaN or Inf coordinate");
  Json j = sc.json;
  // Initial velocities by node (kept either way).
  Json velocities = Json::object();
  if (j.contains("initial") && j["initial"].contains("nodes"))
    for (const Json& entry : j["initial"]["nodes"])
      if (entry.contains("v")) velocities[std::to_string(entry["node"].get<int>())] = entry["v"];
  if (!j.contains("initial")) j["initial"] = Json::object();
  Json nodes = Json::array();
  if (as == ShapeAs::Initial) {
    for (int n = 0; n < mesh.nodeCount(); ++n) {
      const bool moved = (e.segment<kCoordinatesPerNode>(nodeStart(n)) - mesh.nodes[n]).cwiseAbs().maxCoeff() > 0;
      const std::string key = std::to_string(n);
      if (!moved && !velocities.contains(key)) continue;
      Json entry = {{"node", n}};
      if (moved) entry["e"] = nodal(e, n);
      if (velocities.contains(key)) entry["v"] = velocities[key];
      nodes.push_back(entry);
    }
  } else {
    // Nodes selected by position (constraints, attachments) are the old reference's: by id.
    for (const char* list : {"constraints", "attachments"}) {
      if (!j.contains(list)) continue;
      for (Json& c : j[list]) {
        if (!c.contains("where")) continue;
        const std::vector<int> matched = nodesWhere(c["where"], mesh);
        std::set<int> ids(matched.begin(), matched.end());
        if (c.contains("nodes"))
          for (const Json& n : c["nodes"]) ids.insert(n.get<int>());
        c.erase("where");
        c["nodes"] = Json(std::vector<int>(ids.begin(), ids.end()));
      }
    }
    // Loads and tracked points placed by position are placed on the old reference: by element.
    Json loads = Json::array();
    for (const Json& l : j["loads"]) {
      if (l.contains("at")) {  // a point load: the material point it acts at on the old reference
        Json placed = l;
        const Vec3 X(l["at"][0].get<double>(), l["at"][1].get<double>(), l["at"][2].get<double>());
        if (const auto found = locateScenePosition(mesh, X)) {
          placed.erase("at");
          placed["element"] = found->element;
          placed["xi"] = found->xi;
          placed["eta"] = found->eta;
        }
        loads.push_back(placed);
        continue;
      }
      if (!l.contains("where")) {
        loads.push_back(l);
        continue;
      }
      for (auto [el, edge] : edgesWhere(l["where"], mesh)) {
        Json placed = l;
        placed.erase("where");
        placed["element"] = el;
        placed["edge"] = nameOf(kEdgeNames, edge);
        loads.push_back(placed);
      }
    }
    if (j.contains("loads")) j["loads"] = loads;
    if (j.contains("output") && j["output"].contains("points"))
      for (size_t i = 0; i < j["output"]["points"].size() && i < sc.output.points.size(); ++i) {
        Json& p = j["output"]["points"][i];
        if (!p.contains("at")) continue;
        p.erase("at");
        p["element"] = sc.output.points[i].element;
        p["xi"] = sc.output.points[i].xi;
        p["eta"] = sc.output.points[i].eta;
      }
    Json m = {{"kind", "nodes"}, {"thickness", j["mesh"]["thickness"]}};
    m["nodes"] = Json::array();
    for (int n = 0; n < mesh.nodeCount(); ++n) m["nodes"].push_back(nodal(e, n));
    m["elements"] = Json::array();
    for (const MeshElement& el : mesh.elements)
      m["elements"].push_back({{"nodes", el.nodes}, {"a", el.size.a}, {"b", el.size.b}, {"thickness", el.size.t}});
    j["mesh"] = m;
    for (auto& [key, v] : velocities.items()) nodes.push_back({{"node", std::stoi(key)}, {"v", v}});
  }
  j["initial"]["nodes"] = nodes;
  return j;
}

Json flatPlateScene(int nx, int ny, double Lx, double Ly, double thickness) {
  return {{"version", 1},
          {"name", "plate-" + std::to_string(nx) + "x" + std::to_string(ny)},
          {"description", "A flat " + std::to_string(nx) + " x " + std::to_string(ny) +
                              " plate (File > New in ancf-gui): shape it by its nodal coordinates."},
          {"mesh", {{"kind", "grid"}, {"nx", nx}, {"ny", ny}, {"Lx", Lx}, {"Ly", Ly}, {"thickness", thickness}}},
          {"analysis", {{"kind", "kinematic"}}}};
}

}  // namespace ancf
