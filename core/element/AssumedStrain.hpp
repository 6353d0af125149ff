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
//
// "ans-eas" adds enhanced assumed membrane and thickness strains (Simo & Rifai 1990, "A class of mixed assumed
// strain methods and the method of incompatible modes", Int. J. Numer. Meth. Eng. 29; in Green–
// Lagrange form for shells Büchter, Ramm & Roehl 1994, "Three-dimensional extension of non-linear
// shell formulation based on the enhanced assumed strain concept", IJNME 37; Andelfinger & Ramm
// 1993 for the choice of membrane modes; EAS with ANS in an ANCF shell as in Yamashita et al.'s
// element and Chrono's ChElementShellANCF_3423): the Cartesian strain at a point is
//   ε = T Ē_ans + ε̃,   ε̃ = (det J0(c) / det J0) T_c M(ξ̄, η̄) α,
// T the covariant-to-Cartesian map of the point, T_c the same at the element centre c (ξ = η = ½,
// ζ = 0), ξ̄ = 2ξ − 1, η̄ = 2η − 1 the centred coordinates, and M (6 × n_α) the modes of
// kEnhancedModes: covariant components at the centre times Legendre polynomials P_m(ξ̄) P_n(η̄).
// Referring ε̃ to the centre and scaling by det J0(c)/det J0 makes Σ_p w_p ε̃_p = det J0(c) a b t
// T_c Σ w_ξη M α = 0 for any α (every mode has zero mean under the in-plane Gauss rule), so a
// constant stress does no work on ε̃ and the patch tests of "ans" are kept (Simo & Rifai's
// orthogonality condition, in the form of Andelfinger & Ramm).
// The modes. Membrane: this element's membrane strains are not those of a bilinear element. Its
// position field is an incomplete bicubic, so Ē_xx already contains 1, x, y, x², xy, y², x²y,
// y³: the usual EAS-4/5 modes (ξ̄, η̄ in Ē_xx, Ē_yy, Ē_xy) would release the genuine strains of
// u = x², y², xy (zero-energy modes). What a curved element cannot balance in inextensional
// bending is the normal deflection's cubic part, w/R with w ∋ x³, x³y (Ē_xx) and y³, xy³ (Ē_yy),
// which no u_x,x (u_y,y) of the element matches: P3(ξ̄), P3(ξ̄) η̄ in Ē_xx and their transposes in
// Ē_yy. Thickness: Ē_zz of this element is constant through the thickness (r_z does not depend
// on ζ), so the plain 3-D law has the Poisson thickness locking of docs/element.md#locking; the
// 7-parameter shell's remedy (Büchter, Ramm & Roehl 1994) is an enhanced Ē_zz linear in ζ, here
// times the in-plane variation of this element's curvatures (bilinear: w_xx, w_yy ∋ 1, x, y, xy):
// P1(ζ̄) {1, ξ̄, η̄, ξ̄ η̄} in Ē_zz. None of the eight is a strain of a displacement of the flat
// element (so no zero-energy mode opens: six zero eigenvalues, tests), and all have zero mean.
// Measured on the hemisphere (docs/element.md#formulations): the thickness modes pay, the
// membrane ones change its displacements by less than 1e-4.
//
// Where α lives: every law of Material.hpp has a constant Voigt stiffness, so the element energy
// U(e, α) = Σ ½ (Ē + G α)ᵀ C̄ (Ē + G α) (G_p = T_p⁻¹ ε̃_p/α, C̄ as above) is quadratic in α with a
// constant Hessian H = Σ Gᵀ C̄ G, and the element's local equation ∂U/∂α = r + H α = 0,
// r = Σ (C̄ G)ᵀ Ē, is solved exactly by α = −H⁻¹ r(e) (one Newton step from α = 0 is converged) in
// every evaluation. The element force is a pure function of e: nothing is cached between calls,
// the State stays complete (bit-identical resume and checkpoints, results independent of the
// thread count) and the Model stays const. Then
//   U = U_ans + ½ αᵀ r,   Q = Σ B̄ᵀ C̄ Ē + K_eα α  (∂U/∂α = 0),
//   K = K_ee − K_eα H⁻¹ K_αe,  K_eα = Σ B̄ᵀ C̄ G, K_ee = Σ B̄ᵀ C̄ B̄ + geometric part with the point's
// full stress s = C̄ (Ē + G α): the consistent condensed tangent (exact derivative of Q(e)).
// A law with a stress nonlinear in ε would need a local Newton loop here instead.
#pragma once
#include <array>
#include <vector>

#include "Material.hpp"
#include "Types.hpp"

namespace ancf {

/// Whether "ans" also ties the thickness strain Ē_zz at the corners (see docs/element.md#formulations
/// for the measurement behind the choice).
inline constexpr bool kAnsTiesThickness = true;

/// An enhanced membrane strain mode of "ans-eas": the covariant tensor component `row` (Voigt
/// order 00, 11, 22, 01, 02, 12) at the element centre times P_m(ξ̄) P_n(η̄) P_k(ζ̄) (Legendre;
/// ζ̄ = 2ζ).
struct EnhancedMode {
  int row, m, n, k = 0;
};
/// The modes of "ans-eas" (see the header comment): P3(ξ̄), P3(ξ̄) η̄ in Ē_xx; P3(η̄), ξ̄ P3(η̄) in
/// Ē_yy; ζ̄, ξ̄ ζ̄, η̄ ζ̄, ξ̄ η̄ ζ̄ in Ē_zz.
inline constexpr std::array<EnhancedMode, 8> kEnhancedModes{
    {{0, 3, 0, 0}, {0, 3, 1, 0}, {1, 0, 3, 0}, {1, 1, 3, 0}, {2, 0, 0, 1}, {2, 1, 0, 1}, {2, 0, 1, 1}, {2, 1, 1, 1}}};
inline constexpr int kMaxEnhanced = static_cast<int>(kEnhancedModes.size());
/// C̄ G of a point (6 × n_α), and H⁻¹ (n_α × n_α).
using EnhancedColumns = Eigen::Matrix<double, 6, kMaxEnhanced>;
using EnhancedSquare = Eigen::Matrix<double, kMaxEnhanced, kMaxEnhanced>;

/// The tied components, in this order: Ē_xz, Ē_yz, Ē_zz.
inline constexpr int kTiedComponents = 3;

/// The tying points of each tied component in a layer (the 3 × 2 grids of Ē_xz, Ē_yz and the
/// four corners of Ē_zz).
inline constexpr int kTyingPoints[kTiedComponents] = {6, 6, 4};
inline constexpr int kMaxTyingPoints = 6;

/// The constant data of the assumed strains of one element, laid out for the batched kernel
/// (AssumedStrain.cpp). The kernel needs the natural gradient J(:, c) = E ∂S/∂c (c = x, y, z) at
/// the quadrature points (all three) and at the tying points (the two, or one for Ē_zz, that
/// their tied component reads): each such gradient is a row j of G, its ∂S/∂c, so that all of
/// them are the one product G Eᵀ. Gradients with the same ∂S/∂c (J_z, which does not depend on
/// ζ, on every layer) share one row. The first `active` rows are those that carry stress (all
/// but the quadrature points' J_z where Ē_zz is tied, which only the det J check reads).
struct AnsBasis {
  /// A quadrature point: the stiffness C̄ = w Tᵀ C T on the covariant Voigt strain (tensor
  /// components 00, 11, 22, 01, 02, 12; T maps them to the Cartesian engineering Voigt strain) and
  /// its Cholesky root, the reference metric, and the interpolation weights of its tied components.
  struct Point {
    Mat6 C;  ///< w Tᵀ C T [Pa m³]
    /// Lᵀ with C̄' = L Lᵀ, C̄' = C̄ with its rows and columns in `order` (the untied ones first):
    /// Z_p = (top rows of Lᵀ) B̄'_p [√(Pa m³)]
    Mat6 LT;
    Mat16x3 g;                                    ///< ∂S_i/∂(x, y, z) at the point (row i)
    std::array<int, 3> row{};                     ///< the rows of G of J_x, J_y, J_z
    std::array<bool, kTiedComponents> couples{};  ///< whether the untied rows of Lᵀ reach the tied component
    Vec6 metric0;                                 ///< J0ᵀ J0 in the covariant Voigt order
    double detJ0 = 1;                             ///< det J0 (det F = det J / det J0)
    Vec3 xez;                                     ///< (ξ, η, ζ)
    int layer = 0;                                ///< thickness layer of the quadrature
    std::array<int, kTiedComponents> firstTie{};  ///< index in `ties` of the component's first tying point
    std::array<std::array<double, kMaxTyingPoints>, kTiedComponents> weight{};  ///< of each tying point
    EnhancedColumns CG = EnhancedColumns::Zero();  ///< "ans-eas": C̄ G, the stress of each enhanced parameter [Pa m³]
    EnhancedColumns CGR = EnhancedColumns::Zero();  ///< "ans-eas": C̄ G R (R Rᵀ = H⁻¹) [√(Pa m³)]
  };
  /// A tying point of one component: Ē_cd = ½ (J_c · J_d − J0_c · J0_d) from rows a and b of G
  /// (a = b for Ē_zz).
  struct Tie {
    int a = 0, b = 0;
    double metric0 = 0;  ///< J0_c · J0_d
    Vec16 ga, gb;        ///< rows a and b of G
  };
  int nq = 0;                  ///< quadrature points
  int untied = 3;              ///< rows of Ē taken at the point
  std::array<int, 6> order{};  ///< Voigt rows: the untied ones, then kRow's
  int tiesPerLayer = 0;        ///< consecutive in `ties`, layer by layer
  /// Per layer Λᵀ with Λ Λᵀ = Σ_p W_pᵀ S_p W_p (W_p the tied rows' weights on the layer's tying
  /// points, S_p = L_tt L_ttᵀ the Schur complement of the untied rows in C̄'_p): the tied rows'
  /// share of the material tangent is Σ_l (Λᵀ B̄_t)ᵀ (Λᵀ B̄_t), a rank update of one row per
  /// tying point instead of one per quadrature point and tied component.
  std::vector<Eigen::MatrixXd> tiedRoot;
  Eigen::Matrix<double, Eigen::Dynamic, 16> G;  ///< gradients × 16: row j = ∂S/∂c of gradient j
  int active = 0;                               ///< rows of G that carry stress (the first)
  std::vector<Point> points;                    ///< in the order of PointBasis
  std::vector<Tie> ties;                        ///< layer by layer, component by component
  bool tieThickness = kAnsTiesThickness;
  int enhanced = 0;                              ///< n_α: 0 for "ans", kMaxEnhanced for "ans-eas"
  EnhancedSquare Hinv = EnhancedSquare::Zero();  ///< H⁻¹ = (Σ Gᵀ C̄ G)⁻¹ [1/(Pa m³)]
  /// "ans-eas", with R Rᵀ = H⁻¹: K_eα R = Σ_p B̄_pᵀ (C̄ G)_p R is the force of the eight constant
  /// stresses s^α = (C̄ G R)_α (Point::CGR): at the quadrature points Σ_p Σ_c g_c (J σ^α)_cᵀ
  /// (σ^α of s^α's untied rows, c over the untied rows' reach), one product gqᵀ Ξ; at the tying
  /// points B̄_tᵀ Xt, row t of Xt the tied stress Σ_p weight × s^α of tying point t. Then
  /// K_eα H⁻¹ K_αe = (K_eα R)(K_eα R)ᵀ.
  Eigen::Matrix<double, Eigen::Dynamic, kMaxEnhanced> Xt;
  Eigen::Matrix<double, Eigen::Dynamic, 16> gq;  ///< "ans-eas": row reach p + c = ∂S/∂c at point p
};

struct ElementReference;
struct QuadratureOrder;
struct InversionCount;
struct ElasticWorkspace;

/// The assumed-strain data of an element of reference E0 with the law `mat` (its Voigt stiffness
/// at each point) and the quadrature of `q` (the points of ref's PointBasis, same order).
/// With `enhanced`, the modes of kEnhancedModes too ("ans-eas"; throws SceneError for fewer than 4
/// in-plane Gauss points, at which P3 vanishes).
AnsBasis makeAnsBasis(const ElementSize& size, const Mat3x16& E0, const Material& mat, const QuadratureOrder& q,
                      bool tieThickness = kAnsTiesThickness, bool enhanced = false);

/// U, Q_k, K of "ans" (or "ans-eas", α condensed) at nodal coordinates E (any may be null); det F ≤ 0 at a point throws
/// InvertedElementError (elementId) or, with inversions, is counted (as elasticTerms does).
/// Batched over the points in the caller's workspace (allocates nothing once it is sized).
void assumedStrainTerms(const AnsBasis& b, const Mat3x16& E, ElasticWorkspace& work, double* U, Vec48* Q, Mat48* K,
                        int elementId, InversionCount* inversions);

// ---- The strain of "ans" and "ans-eas" where it is shown (sampling, stressAt in
// core/sample/MidSurface.hpp): the same assumed strain as the force's, at any point. On the layer
// ζ, Ē_xz, Ē_yz (and Ē_zz) are interpolated from the tying points on that layer (at a layer of
// the quadrature: the force's own tying points), and "ans-eas" adds ε̃ = (det J0(c) / det J0) T_c
// M(ξ̄, η̄, ζ̄) α with α = −H⁻¹ r(e), the element's condensed parameters at its state.

using EnhancedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxEnhanced, 1>;

/// What the assumed strain at any (ξ, η) of one layer ζ of one element needs besides the point's
/// own gradient: the tied components at the layer's tying points, and α.
struct AssumedLayerStrains {
  double zeta = 0;                                        ///< ζ ∈ [−½, ½]
  std::array<std::vector<double>, kTiedComponents> tied;  ///< Ē_xz, Ē_yz, Ē_zz at their tying points on ζ
  EnhancedVector alpha;                                   ///< "ans-eas": α = −H⁻¹ r(e); empty for "ans"
  Mat6 Tc = Mat6::Identity();                             ///< T at the element centre
  double detJ0c = 1;                                      ///< det J0 at the element centre
};

/// α = −H⁻¹ r(E) of "ans-eas" of element `ref` at nodal coordinates E (the enhanced parameters
/// assumedStrainTerms condenses); empty for "ans".
EnhancedVector enhancedParameters(const ElementReference& ref, const Mat3x16& E);

/// The layer data of element `ref` (formulation "ans" or "ans-eas": ref.assumed set) at nodal
/// coordinates E on the layer ζ.
AssumedLayerStrains assumedLayerStrains(const ElementReference& ref, const Mat3x16& E, double zeta);

/// The Cartesian Green–Lagrange strain ε (tensor, reference frame) of "ans"/"ans-eas" at (ξ, η) of
/// the layer of `layer`, where the compatible gradients are J = ∂r/∂(x, y, z) (current) and J0
/// (reference): ε = J0⁻ᵀ Ē_ans J0⁻¹ + ε̃. At a quadrature point it is the strain of the force.
Mat3 assumedGreenStrain(const AssumedLayerStrains& layer, double xi, double eta, const Mat3& J, const Mat3& J0);

}  // namespace ancf
