// Core's sampled mid-surface (plain arrays) as VTK data: one welded triangle mesh with every
// sampled field as a point array (E, F, G, norm_rx, …, von_mises, displacement). Internal to
// render/: VTK types appear only here and in the .cpp files.
#pragma once
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "MidSurface.hpp"

namespace ancf::render {

vtkSmartPointer<vtkPolyData> toPolyData(const SampledSurface& s);

/// Element boundaries of the deformed mid-surface as polylines (`samples` points per edge);
/// with faceScale > 0 on the layer ζ (see sampleMidSurface).
vtkSmartPointer<vtkPolyData> elementEdges(const Model& m, const VecX& e, int samples, double zeta = 0, double faceScale = 0);

/// The side walls of the plate between the faces ζ = −½ and +½ (offsets × faceScale) along the
/// mesh boundary (element edges that belong to one element only).
vtkSmartPointer<vtkPolyData> sideWalls(const Model& m, const VecX& e, int samples, double faceScale);

/// Nodes as points with their gradients r_x, r_y, r_z as vector arrays.
vtkSmartPointer<vtkPolyData> nodalPoints(const Model& m, const VecX& e);

}  // namespace ancf::render
