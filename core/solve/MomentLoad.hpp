// A distributed bending moment along an element edge (per unit reference length of the edge)
// as a generalized force on the transverse gradient r_z, from its virtual work
// (docs/verification.md, "The moment load"). The moment m = M m̂ [N·m/m] has a fixed axis m̂
// in space and does the work M dθ, where θ is the angle of the section's transverse fibre
// d = r_z (at the mid-surface, ζ = 0) about m̂, measured in the plane normal to m̂:
//   δW = ∫_edge (m × d) · δd / |d_⊥|² ds0,  d_⊥ = d − (m̂·d) m̂,
// so Q = ∫ (∂S/∂z)ᵀ (m × d) / |d_⊥|² ds0. It is conservative (Q = ∂(∫ M θ ds0)/∂e, θ taken
// continuously), its load stiffness ∂Q/∂e is the Hessian of that potential and symmetric,
// and for bending about m̂ (d ⟂ m̂) the couple it applies on the section is exactly m.
#pragma once
#include "Element.hpp"
#include "Types.hpp"

namespace ancf {

/// Point and direction of an edge at parameter u ∈ [0, 1]: edge 0 = AB (η = 0), 1 = BC (ξ = 1),
/// 2 = CD (η = 1), 3 = DA (ξ = 0), run counter-clockwise; dir is 0 along ξ, 1 along η.
struct EdgePoint {
  double xi, eta;
  int dir;
};
EdgePoint edgePoint(int edge, double u);

/// Generalized force Q (48, local layout) of a moment m per unit reference length [N·m/m] on
/// edge `edge` of an element at nodal coordinates E, and its Jacobian ∂Q/∂e when dQde is not
/// null. Gauss quadrature with 6 points along the edge. Throws NumericalError(NotFinite) where
/// the fibre r_z is parallel to the moment axis (θ undefined) at a quadrature point.
void momentLoad(const ElementReference& ref, int edge, const Vec3& m, const Mat3x16& E, Vec48& Q, Mat48* dQde = nullptr);

}  // namespace ancf
