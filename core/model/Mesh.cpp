// Structured and explicit meshes (docs/element.md#grid-meshes).
#include "Mesh.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "Errors.hpp"

namespace ancf {

Mat3x16 Mesh::gather(int el, const VecX& q) const {
  Mat3x16 E;
  for (int j = 0; j < 4; ++j) {
    const int node = elements[el].nodes[j];
    for (int k = 0; k < 4; ++k) E.col(nodalColumn(j, k)) = q.segment<3>(coordinateIndex(node, k));
  }
  return E;
}

Mat3x16 Mesh::referenceOf(int el) const {
  Mat3x16 E;
  for (int j = 0; j < 4; ++j) {
    const NodalCoordinates& n = nodes[elements[el].nodes[j]];
    for (int k = 0; k < 4; ++k) E.col(nodalColumn(j, k)) = n.segment<3>(coordinateIndex(0, k));
  }
  return E;
}

VecX Mesh::referenceVector() const {
  VecX e(dofCount());
  for (int i = 0; i < nodeCount(); ++i) e.segment<kCoordinatesPerNode>(nodeStart(i)) = nodes[i];
  return e;
}

double Mesh::lengthScale() const {
  double L = 0;
  for (const MeshElement& el : elements) L = std::max({L, el.size.a, el.size.b});
  return L;
}

void Mesh::check() const {
  if (elements.empty()) throw SceneError("the mesh has no elements");
  for (int el = 0; el < elementCount(); ++el) {
    std::set<int> seen;
    for (int n : elements[el].nodes) {
      if (n < 0 || n >= nodeCount())
        throw SceneError("element " + std::to_string(el) + " refers to node " + std::to_string(n) + ", but there are " +
                         std::to_string(nodeCount()) + " nodes");
      if (!seen.insert(n).second)
        throw SceneError("element " + std::to_string(el) + " uses node " + std::to_string(n) + " twice");
    }
    const ElementSize& s = elements[el].size;
    if (!(s.a > 0 && s.b > 0 && s.t > 0))
      throw SceneError("element " + std::to_string(el) + " has a non-positive size a, b or t");
  }
}

Mesh gridMesh(int nx, int ny, double Lx, double Ly, double t, const Vec3& origin) {
  Mesh m;
  const double a = Lx / nx, b = Ly / ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      NodalCoordinates n;
      n << origin.x() + i * a, origin.y() + j * b, origin.z(), 1, 0, 0, 0, 1, 0, 0, 0, 1;
      m.nodes.push_back(n);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int A = i + (nx + 1) * j;
      m.elements.push_back({{A, A + 1, A + nx + 2, A + nx + 1}, {a, b, t}});
    }
  return m;
}

}  // namespace ancf
