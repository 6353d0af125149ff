#include "SurfacePolyData.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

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

vtkSmartPointer<vtkPolyData> toPolyData(const SampledLines& l) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(l.points.size() / 3));
  for (size_t i = 0; i < l.points.size() / 3; ++i) pts->SetPoint(static_cast<vtkIdType>(i), &l.points[3 * i]);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const std::vector<int>& line : l.lines) {
    lines->InsertNextCell(static_cast<int>(line.size()));
    for (int id : line) lines->InsertCellPoint(id);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

vtkSmartPointer<vtkPolyData> toPolyData(const SampledQuads& q) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(q.points.size() / 3));
  for (size_t i = 0; i < q.points.size() / 3; ++i) pts->SetPoint(static_cast<vtkIdType>(i), &q.points[3 * i]);
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  for (size_t k = 0; k + 3 < q.quads.size(); k += 4) {
    const vtkIdType ids[4] = {q.quads[k], q.quads[k + 1], q.quads[k + 2], q.quads[k + 3]};
    quads->InsertNextCell(4, ids);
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
  vtkSmartPointer<vtkDoubleArray> arr[3];  // the gradients r_x, r_y, r_z
  for (int q = 0; q < 3; ++q) {
    arr[q] = vtkSmartPointer<vtkDoubleArray>::New();
    arr[q]->SetName(kNodalVectorNames[q + 1]);
    arr[q]->SetNumberOfComponents(3);
  }
  for (int n = 0; n < m.mesh.nodeCount(); ++n) {
    const vtkIdType id = pts->InsertNextPoint(e.segment<3>(positionIndex(n)).data());
    verts->InsertNextCell(1, &id);
    for (int q = 0; q < 3; ++q) arr[q]->InsertNextTuple(e.segment<3>(coordinateIndex(n, q + 1)).data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  for (int q = 0; q < 3; ++q) pd->GetPointData()->AddArray(arr[q]);
  return pd;
}

}  // namespace ancf::render
