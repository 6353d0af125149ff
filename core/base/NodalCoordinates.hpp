// The layout of the nodal coordinates of the Mikkola–Shabana plate element (Mikkola & Shabana
// 2000, Eq. 2–3): e = [e_A, e_B, e_C, e_D], e_j = [r, r_x, r_y, r_z], each vector (x, y, z).
// Component c of nodal vector q at node n has index 12 n + 3 q + c (zero-based), in an element's
// 48-vector (n = the local node A..D) and in the model's vector of all coordinates (n = the mesh
// node) alike. In the 3×16 matrix of nodal vectors, and in the shape-function numbering
// S_{4 j + q + 1}, nodal vector q of node j is column 4 j + q.
// This header is the one home of that layout and of its names; write no `12 * n + 3 * q` elsewhere.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace ancf {

/// The four nodes of an element, counter-clockwise: A (0,0), B (a,0), C (a,b), D (0,b).
enum class ElementNode : int { A = 0, B = 1, C = 2, D = 3 };
/// The four nodal vectors: the position r and the gradients r_x, r_y, r_z.
enum class NodalVector : int { r = 0, r_x = 1, r_y = 2, r_z = 3 };

inline constexpr int kComponents = 3;                                                  ///< x, y, z of each nodal vector
inline constexpr int kVectorsPerNode = 4;                                              ///< r, r_x, r_y, r_z
inline constexpr int kNodesPerElement = 4;                                             ///< A, B, C, D
inline constexpr int kCoordinatesPerNode = kVectorsPerNode * kComponents;              ///< 12
inline constexpr int kCoordinatesPerElement = kNodesPerElement * kCoordinatesPerNode;  ///< 48
inline constexpr int kShapeFunctions = kNodesPerElement * kVectorsPerNode;             ///< 16

/// The names used in scenes, files and the GUI, indexed by the enum's value.
inline constexpr std::array<const char*, kVectorsPerNode> kNodalVectorNames = {"r", "r_x", "r_y", "r_z"};
inline constexpr std::array<const char*, kNodesPerElement> kElementNodeNames = {"A", "B", "C", "D"};
inline constexpr std::array<const char*, kComponents> kComponentNames = {"x", "y", "z"};

constexpr int toInt(NodalVector q) { return static_cast<int>(q); }
constexpr int toInt(ElementNode j) { return static_cast<int>(j); }
constexpr const char* nodalVectorName(NodalVector q) { return kNodalVectorNames[toInt(q)]; }
constexpr const char* elementNodeName(ElementNode j) { return kElementNodeNames[toInt(j)]; }
/// The node after node j going counter-clockwise round the element (A → B → C → D → A): the
/// element's edge j runs from node j to nextNode(j).
constexpr int nextNode(int j) { return (j + 1) % kNodesPerElement; }

/// Index of component `component` of nodal vector `vector` at node `node`: 12 node + 3 vector + component.
constexpr int coordinateIndex(int node, int vector, int component = 0) {
  return kCoordinatesPerNode * node + kComponents * vector + component;
}
constexpr int coordinateIndex(int node, NodalVector vector, int component = 0) {
  return coordinateIndex(node, toInt(vector), component);
}
constexpr int coordinateIndex(ElementNode node, NodalVector vector, int component = 0) {
  return coordinateIndex(toInt(node), toInt(vector), component);
}
/// The first coordinate of a node (r.x): its 12 coordinates are [nodeStart, nodeStart + 12).
constexpr int nodeStart(int node) { return coordinateIndex(node, 0, 0); }
/// Index of component `component` of the position r of node `node`: r is [positionIndex, +3).
constexpr int positionIndex(int node, int component = 0) { return coordinateIndex(node, NodalVector::r, component); }

/// The node, nodal vector and component of a coordinate index.
constexpr int nodeOf(int index) { return index / kCoordinatesPerNode; }
constexpr int vectorOf(int index) { return index % kCoordinatesPerNode / kComponents; }
constexpr int componentOf(int index) { return index % kComponents; }
/// Index within its node, 3 vector + component (0..11).
constexpr int withinNode(int index) { return index % kCoordinatesPerNode; }
/// Whether the coordinate is a component of the position r (not of a gradient).
constexpr bool isPosition(int index) { return withinNode(index) < kComponents; }

/// Column of nodal vector `vector` of node `node` in the 3×16 matrix of nodal vectors; also the
/// zero-based number of its shape function, S_{4 node + vector + 1}.
constexpr int nodalColumn(int node, int vector) { return kVectorsPerNode * node + vector; }
constexpr int nodalColumn(ElementNode node, NodalVector vector) { return nodalColumn(toInt(node), toInt(vector)); }
constexpr int nodeOfColumn(int column) { return column / kVectorsPerNode; }
constexpr int vectorOfColumn(int column) { return column % kVectorsPerNode; }
/// Index in the element's 48-vector of component `component` of column `column` (the 48-vector
/// is the 3×16 matrix column by column): coordinateIndex(nodeOfColumn, vectorOfColumn, component).
constexpr int columnCoordinate(int column, int component = 0) { return kComponents * column + component; }
static_assert(columnCoordinate(nodalColumn(3, 2), 1) == coordinateIndex(3, 2, 1));

/// The nodal vector named `name` ("r", "r_x", "r_y", "r_z"); −1 for any other string.
constexpr int nodalVectorIndex(std::string_view name) {
  for (int q = 0; q < kVectorsPerNode; ++q)
    if (name == kNodalVectorNames[q]) return q;
  return -1;
}

/// "r_x.y": the name of one coordinate within its node.
inline std::string coordinateName(int vector, int component) {
  return std::string(kNodalVectorNames[vector]) + "." + kComponentNames[component];
}

/// The names a scene may give for coordinates of a node: the whole vectors ("r" … "r_z"), then
/// each component ("r.x" … "r_z.z"), in index order.
inline std::vector<std::string> coordinateFieldNames() {
  std::vector<std::string> names(kNodalVectorNames.begin(), kNodalVectorNames.end());
  for (int q = 0; q < kVectorsPerNode; ++q)
    for (int c = 0; c < kComponents; ++c) names.push_back(coordinateName(q, c));
  return names;
}

}  // namespace ancf
