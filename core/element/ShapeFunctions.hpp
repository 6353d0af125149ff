// Shape functions S1..S16 of the Mikkola–Shabana plate element (Mikkola & Shabana 2000,
// Eq. 5) and their derivatives with respect to the element coordinates x = a ξ, y = b η,
// z = t ζ, with ξ, η ∈ [0, 1] and ζ ∈ [−½, ½] (mid-surface at ζ = 0).
// S_{4 j + q + 1} multiplies nodal vector q (r, r_x, r_y, r_z) of node j (A, B, C, D).
#pragma once
#include "Types.hpp"

namespace ancf {

struct ShapeValues {
  Vec16 S;     ///< S_i(ξ, η, ζ)
  Mat16x3 dS;  ///< row i: (∂S_i/∂x, ∂S_i/∂y, ∂S_i/∂z) [1/m, except r-gradient rows: dimensionless]
};

/// S and its x, y, z derivatives at (ξ, η, ζ) of an element of size (a, b, t).
ShapeValues shapeFunctions(const ElementSize& size, double xi, double eta, double zeta);

/// Position r = S e at (ξ, η, ζ) [m].
Vec3 position(const ShapeValues& sv, const Mat3x16& E);
/// J = ∂r/∂(x, y, z): column k is r_x, r_y, r_z at the point (Eq. 16).
Mat3 gradient(const ShapeValues& sv, const Mat3x16& E);

}  // namespace ancf
