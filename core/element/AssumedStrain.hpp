// Assumed natural strains ("ans", docs/element.md#formulations) for the Mikkola–Shabana plate:
// the transverse shear strains, and the thickness strain, of the element's own covariant
// (natural-frame) Green–Lagrange strain are replaced by interpolations from tying points, in the
// manner of MITC4 (Dvorkin & Bathe 1984, "A continuum mechanics based four-node shell element for
// general nonlinear analysis", Eng. Comput. 1) as carried over to finite-rotation shells by Betsch
// & Stein (1995, "An assumed strain approach avoiding artificial thickness straining for a
// non-linear 4-node shell element", Commun. Numer. Meth. Eng. 11) and to the ANCF shell by
// Yamashita, Valkeapää, Jayakumar & Sugiyama (2015, "Continuum mechanics based bilinear shear
// deformable shell element using absolute nodal coordinate formulation", J. Comput. Nonlinear
// Dynam. 10, 051012: transverse shear tied at the mid-edges, thickness strain at the corners).
//
// With x = a ξ, y = b η, z = t ζ the element coordinates (ξ, η ∈ [0, 1], ζ ∈ [−½, ½]) and
// J = ∂r/∂(x, y, z), J0 the same at the reference, the covariant strain is
//   Ē = ½ (Jᵀ J − J0ᵀ J0),   and the Cartesian strain ε = J0⁻ᵀ Ē J0⁻¹ (= ½(FᵀF − I), F = J J0⁻¹).
// Per thickness layer ζ of the quadrature, the assumed strain keeps Ē_xx, Ē_yy, Ē_xy and takes
//   Ē_xz(ξ, η, ζ) = Σ_i Σ_j L_i(ξ) M_j(η) Ē_xz(ξ_i, η_j, ζ), ξ_i the 3 Gauss points, η_j = 0, 1
//     (L_i quadratic, M_j linear Lagrange: along the edges along x, as MITC4's tying at ξ = ½,
//     η = 0, 1, with three points instead of one for this element's cubic deflection),
//   Ē_yz likewise with ξ and η exchanged,
//   Ē_zz(ξ, η, ζ) = Σ_corners N_c(ξ, η) Ē_zz(corner c, ζ), N_c bilinear,
// then ε = J0⁻ᵀ Ē J0⁻¹ at the point and the law's S(ε). Energy U = ∫ W(ε) dV0, force
// Q_k = ∂U/∂e = ∫ (∂Ē/∂e)ᵀ s dV0 with s the stress conjugate to Ē, tangent K = ∂Q_k/∂e exact:
// ∫ (∂Ē/∂e)ᵀ C̄ (∂Ē/∂e) dV0 + Σ s · ∂²Ē/∂e², the second derivatives of the tied components taken
// at their tying points. Rigid motions (J = R J0 everywhere) give Ē = 0 exactly, curved or not.
#pragma once
#include <array>
#include <vector>

#include "Material.hpp"
#include "Types.hpp"

namespace ancf {

/// Whether "ans" also ties the thickness strain Ē_zz at the corners (see docs/element.md#formulations
/// for the measurement behind the choice).
inline constexpr bool kAnsTiesThickness = true;

/// Where the shape functions' derivatives and the reference metric are known: a quadrature or a
/// tying point.
struct NaturalPoint {
  Mat16x3 g;     ///< ∂S_i/∂(x, y, z) at the point (row i) [1/m, except r-gradient rows]
  Mat3 metric0;  ///< J0ᵀ J0 at the point (the reference covariant metric)
};

/// The tied components, in this order: Ē_xz, Ē_yz, Ē_zz.
inline constexpr int kTiedComponents = 3;

/// The constant data of the assumed strains of one element.
struct AnsBasis {
  /// A quadrature point: its natural data, the stiffness C̄ = w Tᵀ C T on the covariant Voigt
  /// strain (tensor components 00, 11, 22, 01, 02, 12; T maps them to the Cartesian engineering
  /// Voigt strain), and the interpolation weights of its tied components.
  struct Point {
    NaturalPoint at;
    Mat6 C;                                                   ///< w Tᵀ C T [Pa m³]
    double detJ0 = 1;                                         ///< det J0 (det F = det J / det J0)
    Vec3 xez;                                                 ///< (ξ, η, ζ)
    int layer = 0;                                            ///< thickness layer of the quadrature
    std::array<std::vector<double>, kTiedComponents> weight;  ///< of each tying point of its layer
  };
  /// The tying points of one layer (at its ζ), for each tied component.
  struct Layer {
    std::array<std::vector<NaturalPoint>, kTiedComponents> tying;
  };
  std::vector<Point> points;  ///< in the order of PointBasis
  std::vector<Layer> layers;
  bool tieThickness = kAnsTiesThickness;
};

struct ElementReference;
struct QuadratureOrder;
struct InversionCount;

/// The assumed-strain data of an element of reference E0 with the law `mat` (its Voigt stiffness
/// at each point) and the quadrature of `q` (the points of ref's PointBasis, same order).
AnsBasis makeAnsBasis(const ElementSize& size, const Mat3x16& E0, const Material& mat, const QuadratureOrder& q,
                      bool tieThickness = kAnsTiesThickness);

/// U, Q_k, K of "ans" at nodal coordinates E (any may be null); det F ≤ 0 at a point throws
/// InvertedElementError (elementId) or, with inversions, is counted (as elasticTerms does).
void assumedStrainTerms(const AnsBasis& b, const Mat3x16& E, double* U, Vec48* Q, Mat48* K, int elementId,
                        InversionCount* inversions);

}  // namespace ancf
