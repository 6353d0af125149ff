#include "SurfacePolyData.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <map>

#include "ShapeFunctions.hpp"

namespace ancf::render {

vtkSmartPointer<vtkPolyData> toPolyData(const SampledSurface& s) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(s.pointCount());
  for (int i = 0; i < s.pointCount(); ++i) pts->SetPoint(i, &s.points[3 * i]);
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  tris->AllocateExact(s.triangles.size() / 3, s.triangles.size());
  for (size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
    const vtkIdType ids[3] = {s.triangles[t], s.triangles[t + 1], s.triangles[t + 2]};
    tris->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  for (size_t f = 0; f < s.fieldNames.size(); ++f) {
    auto arr = vtkSmartPointer<vtkDoubleArray>::New();
    arr->SetName(s.fieldNames[f].c_str());
    arr->SetNumberOfTuples(s.pointCount());
    for (int i = 0; i < s.pointCount(); ++i) arr->SetValue(i, s.fields[f][i]);
    pd->GetPointData()->AddArray(arr);
  }
  return pd;
}

namespace {

/// Point of element el at (ξ, η) on the layer ζ, its offset from the mid-surface × faceScale.
Vec3 layerPoint(const ElementSize& size, const Mat3x16& E, double xi, double eta, double zeta, double faceScale) {
  const Vec3 mid = position(shapeFunctions(size, xi, eta, 0), E);
  if (faceScale <= 0) return mid;
  return mid + faceScale * (position(shapeFunctions(size, xi, eta, zeta), E) - mid);
}

}  // namespace

vtkSmartPointer<vtkPolyData> elementEdges(const Model& m, const VecX& e, int samples, double zeta, double faceScale) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const Mat3x16 E = m.mesh.gather(el, e);
    const ElementSize& size = m.mesh.elements[el].size;
    const double corners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    lines->InsertNextCell(4 * (samples - 1) + 1);
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < samples - 1 + (c == 3 ? 1 : 0); ++k) {
        const double u = double(k) / (samples - 1);
        const double xi = corners[c][0] + u * (corners[c + 1][0] - corners[c][0]);
        const double eta = corners[c][1] + u * (corners[c + 1][1] - corners[c][1]);
        const Vec3 r = layerPoint(size, E, xi, eta, zeta, faceScale);
        lines->InsertCellPoint(pts->InsertNextPoint(r.data()));
      }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

vtkSmartPointer<vtkPolyData> sideWalls(const Model& m, const VecX& e, int samples, double faceScale) {
  // Boundary edges: node pairs used by one element only. Edge c of an element runs from corner
  // c to corner c + 1 (AB, BC, CD, DA).
  std::map<std::pair<int, int>, int> uses;
  for (const MeshElement& el : m.mesh.elements)
    for (int c = 0; c < 4; ++c) {
      const int a = el.nodes[c], b = el.nodes[(c + 1) % 4];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  const double corners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const MeshElement& me = m.mesh.elements[el];
    const Mat3x16 E = m.mesh.gather(el, e);
    for (int c = 0; c < 4; ++c) {
      const int a = me.nodes[c], b = me.nodes[(c + 1) % 4];
      if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      vtkIdType prevTop = -1, prevBottom = -1;
      for (int k = 0; k < samples; ++k) {
        const double u = double(k) / (samples - 1);
        const double xi = corners[c][0] + u * (corners[c + 1][0] - corners[c][0]);
        const double eta = corners[c][1] + u * (corners[c + 1][1] - corners[c][1]);
        const vtkIdType top = pts->InsertNextPoint(layerPoint(me.size, E, xi, eta, 0.5, faceScale).data());
        const vtkIdType bottom = pts->InsertNextPoint(layerPoint(me.size, E, xi, eta, -0.5, faceScale).data());
        if (k > 0) {
          const vtkIdType q[4] = {prevBottom, bottom, top, prevTop};
          quads->InsertNextCell(4, q);
        }
        prevTop = top;
        prevBottom = bottom;
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  return pd;
}

vtkSmartPointer<vtkPolyData> nodalPoints(const Model& m, const VecX& e) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  const char* names[3] = {"r_x", "r_y", "r_z"};
  vtkSmartPointer<vtkDoubleArray> arr[3];
  for (int q = 0; q < 3; ++q) {
    arr[q] = vtkSmartPointer<vtkDoubleArray>::New();
    arr[q]->SetName(names[q]);
    arr[q]->SetNumberOfComponents(3);
  }
  for (int n = 0; n < m.mesh.nodeCount(); ++n) {
    const vtkIdType id = pts->InsertNextPoint(e.segment<3>(12 * n).data());
    verts->InsertNextCell(1, &id);
    for (int q = 0; q < 3; ++q) arr[q]->InsertNextTuple(e.segment<3>(12 * n + 3 * (q + 1)).data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  for (int q = 0; q < 3; ++q) pd->GetPointData()->AddArray(arr[q]);
  return pd;
}

}  // namespace ancf::render
