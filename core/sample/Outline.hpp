// The outline of a deformed plate as plain arrays, for drawing (render/) without knowing the
// element: element boundaries as polylines on the mid-surface or any layer ζ, and the side
// walls between the faces ζ = ±½ along the mesh boundary (edges that belong to one element).
// Positions from r = S(ξ, η, ζ) e (Mikkola & Shabana 2000, Eq. 4–5).
#pragma once
#include <vector>

#include "Model.hpp"

namespace ancf {

/// Polylines: 3 coordinates per point [m]; each line lists its point indices in order.
struct SampledLines {
  std::vector<double> points;
  std::vector<std::vector<int>> lines;
};

/// Quadrilaterals: 3 coordinates per point [m]; 4 point indices per quad, counter-clockwise.
struct SampledQuads {
  std::vector<double> points;
  std::vector<int> quads;
};

/// Point of element el at (ξ, η) on the layer ζ, its offset from the mid-surface multiplied by
/// faceScale (≤ 0: the mid-surface point itself; 1: the true layer; more: exaggerated).
Vec3 layerPoint(const ElementSize& size, const Mat3x16& E, double xi, double eta, double zeta, double faceScale);

/// The boundary of every element as one closed polyline of 4 (samples − 1) + 1 points; with
/// faceScale > 0 on the layer ζ.
SampledLines sampleElementEdges(const Model& m, const VecX& e, int samples, double zeta = 0, double faceScale = 0);

/// The side walls of the plate along the mesh boundary, between ζ = −½ and +½ (offsets ×
/// faceScale): samples − 1 quads per boundary edge.
SampledQuads sampleSideWalls(const Model& m, const VecX& e, int samples, double faceScale);

}  // namespace ancf
