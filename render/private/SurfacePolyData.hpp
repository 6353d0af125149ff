// Core's sampled mid-surface (plain arrays) as VTK data: one welded triangle mesh with every
// sampled field as a point array (E, F, G, norm_rx, …, von_mises, displacement). Internal to
// render/: VTK types appear only here and in the .cpp files.
#pragma once
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "MidSurface.hpp"
#include "Outline.hpp"

namespace ancf::render {

vtkSmartPointer<vtkPolyData> toPolyData(const SampledSurface& s);

/// Polylines (element edges, sampleElementEdges) and quads (side walls, sampleSideWalls).
vtkSmartPointer<vtkPolyData> toPolyData(const SampledLines& lines);
vtkSmartPointer<vtkPolyData> toPolyData(const SampledQuads& quads);
/// Nodes as points with their gradients r_x, r_y, r_z as vector arrays.
vtkSmartPointer<vtkPolyData> nodalPoints(const Model& m, const VecX& e);

}  // namespace ancf::render
