// Meshes of Mikkola–Shabana plate elements with shared nodes (shared gradients make the
// mid-surface smooth at the nodes). Grid numbering (docs/element.md#grid-meshes): node id = i + (nx+1) j,
// element (i, j) has A = i + (nx+1) j, B = A + 1, C = A + nx + 2, D = A + nx + 1.
#pragma once
#include <array>
#include <vector>

#include "Types.hpp"

namespace ancf {

/// 12 nodal coordinates of one node: [r, r_x, r_y, r_z], each (x, y, z).
using NodalCoordinates = Eigen::Matrix<double, kCoordinatesPerNode, 1>;

struct MeshElement {
  std::array<int, 4> nodes;  ///< A, B, C, D
  ElementSize size;          ///< a, b, t [m]
};

struct Mesh {
  std::vector<NodalCoordinates> nodes;  ///< reference configuration e0, node by node
  std::vector<MeshElement> elements;

  int nodeCount() const { return static_cast<int>(nodes.size()); }
  int elementCount() const { return static_cast<int>(elements.size()); }
  int dofCount() const { return kCoordinatesPerNode * nodeCount(); }
  /// Global index of local coordinate l (0..47) of element el.
  int globalDof(int el, int l) const { return nodeStart(elements[el].nodes[nodeOf(l)]) + withinNode(l); }
  /// Element nodal vectors (3×16) gathered from a global coordinate vector.
  Mat3x16 gather(int el, const VecX& q) const;
  /// Reference nodal vectors of element el.
  Mat3x16 referenceOf(int el) const;
  /// Global reference coordinate vector e0.
  VecX referenceVector() const;
  /// Largest element side, max of a and b over the elements [m] (0 for an empty mesh): the
  /// length scale of tolerances, welding quanta and glyph sizes.
  double lengthScale() const;
  /// Throws SceneError where node ids are out of range or an element repeats a node.
  void check() const;
};

/// Flat nx × ny grid over [0, Lx] × [0, Ly] of thickness t, at origin, in the x–y plane,
/// gradients r_x = (1,0,0), r_y = (0,1,0), r_z = (0,0,1) at every node.
Mesh gridMesh(int nx, int ny, double Lx, double Ly, double t, const Vec3& origin = Vec3::Zero());

}  // namespace ancf
