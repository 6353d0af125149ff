// The plate's material (docs/element.md#strain-and-forces). Two laws, both hyperelastic in the Green–Lagrange
// strain ε with a constant stiffness, S = C : ε, W = ½ ε : C : ε:
//  - "svk" (the paper's, the default): isotropic St. Venant–Kirchhoff, S = λ tr(ε) I + 2 μ ε.
//  - "svk-decoupled-thickness": the remedy for Poisson thickness locking. The element's
//    thickness strain ε_nn is constant through the thickness (r_z is linear in ζ at most), so
//    bending cannot have the transverse contraction −ν/(1−ν) ζ κ it needs and the 3-D law
//    stiffens bending by (1 − ν)²/(1 − 2ν) (1.225 at ν = 0.3). This law, in the frame
//    (t₁, t₂, n) of the reference mid-surface (n its normal), keeps the in-plane strains on the
//    plane-stress law, S_αβ = E/(1−ν²) [(1−ν) ε_αβ + ν δ_αβ ε_γγ], gives the normal strain its
//    own stiffness without Poisson coupling, S_nn = E ε_nn, and the transverse shears μ,
//    S_αn = 2 μ ε_αn. Bending stiffness is then Kirchhoff's D = E h³ / (12 (1 − ν²)), membranes
//    are plane stress, and at ν = 0 the law is "svk" exactly. It is transversely isotropic
//    about n, so only n is needed (at each quadrature point, from the reference J0).
#pragma once
#include "EnumNames.hpp"
#include "Types.hpp"

namespace ancf {

enum class MaterialLaw { Svk, SvkDecoupledThickness };

/// material.law.
inline constexpr std::array<EnumName<MaterialLaw>, 2> kMaterialLaws{
    {{MaterialLaw::Svk, "svk"}, {MaterialLaw::SvkDecoupledThickness, "svk-decoupled-thickness"}}};

/// Voigt order of strains and stresses: (11, 22, 33, 12, 13, 23); strains with engineering
/// shears (γ_12 = 2 ε_12), so that W = ½ vᵀ C v and S = C v.
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct Material {
  double E = 1e5;     ///< Young's modulus [Pa]
  double nu = 0.3;    ///< Poisson's ratio [-]
  double rho = 7810;  ///< mass density [kg/m³]
  MaterialLaw law = MaterialLaw::Svk;
  /// First Lamé parameter λ = E ν / ((1 + ν)(1 − 2ν)) [Pa].
  double lambda() const { return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)); }
  /// Shear modulus μ = E / (2 (1 + ν)) [Pa].
  double mu() const { return E / (2.0 * (1.0 + nu)); }
  /// Whether S = λ tr(ε) I + 2 μ ε (the law of the batched isotropic kernel).
  bool isotropic() const { return law == MaterialLaw::Svk; }
  /// The scene name of a law ("svk", "svk-decoupled-thickness").
  static const char* lawName(MaterialLaw law);
  /// The Voigt stiffness C [Pa] in the reference frame at a point whose reference mid-surface
  /// normal is `normal` (any length > 0; unused by "svk").
  Mat6 voigtStiffness(const Vec3& normal) const;
  /// Second Piola–Kirchhoff stress [Pa] of the Green–Lagrange strain ε [-] for "svk" (SvkLaw
  /// on the tensor). S is linear in ε, so the same function maps a strain increment dε to the
  /// stress increment dS.
  Mat3 secondPiolaKirchhoff(const Mat3& eps) const;
  /// S for any law at a point with reference normal `normal`.
  Mat3 secondPiolaKirchhoff(const Mat3& eps, const Vec3& normal) const;
};

/// ε as a Voigt vector (engineering shears) and a Voigt stress back as a tensor.
Vec6 voigtStrain(const Mat3& eps);
Mat3 stressTensor(const Vec6& s);

// ---- The laws at one point: the one home of each, shared by the force, the tangent and the
// tangent action (ElasticKernel.cpp, ElasticByBlocks.cpp) and by sampling (secondPiolaKirchhoff),
// as libCEED's examples/solids/qfunctions/finite-strain-*.h share one helper between residual
// and Jacobian. The tensors of one point are plain doubles in small structs, and the helpers are
// inlined, so that the batched kernel's `#pragma omp simd` loops over the points stay vectorized
// (GCC 12 gives up on a loop whose local array decays to a pointer argument, so none does).

#if defined(__GNUC__)
#define ANCF_POINTWISE inline __attribute__((always_inline))
#else
#define ANCF_POINTWISE inline
#endif

/// A 3 × 3 tensor at one point: m[i][c] (for F, ∂x_i/∂X_c).
struct PointMatrix {
  double m[3][3];
};

/// A symmetric 3 × 3 tensor at one point by its six components in the Voigt order (00, 11, 22,
/// 01, 02, 12), tensor components (not engineering shears).
struct SymmetricTensor {
  double xx, yy, zz, xy, xz, yz;
  /// Its upper triangle.
  static SymmetricTensor of(const Mat3& t) { return {t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(0, 2), t(1, 2)}; }
  ANCF_POINTWISE PointMatrix full() const { return PointMatrix{{{xx, xy, xz}, {xy, yy, yz}, {xz, yz, zz}}}; }
};

/// Σ_i A(i, c) B(i, d): entry (c, d) of Aᵀ B.
ANCF_POINTWISE double columnDot(const PointMatrix& A, int c, const PointMatrix& B, int d) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += A.m[i][c] * B.m[i][d];
  return s;
}

/// Green–Lagrange strain ε = ½(FᵀF − I) [-] of the deformation gradient F.
ANCF_POINTWISE SymmetricTensor greenStrain(const PointMatrix& F) {
  return {0.5 * (columnDot(F, 0, F, 0) - 1), 0.5 * (columnDot(F, 1, F, 1) - 1), 0.5 * (columnDot(F, 2, F, 2) - 1),
          0.5 * columnDot(F, 0, F, 1),       0.5 * columnDot(F, 0, F, 2),       0.5 * columnDot(F, 1, F, 2)};
}

/// Its increment along dF = D: dε = sym(Fᵀ D) = ½(Fᵀ D + Dᵀ F) [-], entry by entry and whole.
ANCF_POINTWISE double symmetricDot(const PointMatrix& F, const PointMatrix& D, int c, int d) {
  return 0.5 * (columnDot(F, c, D, d) + columnDot(D, c, F, d));
}
ANCF_POINTWISE SymmetricTensor greenStrainIncrement(const PointMatrix& F, const PointMatrix& D) {
  return {symmetricDot(F, D, 0, 0), symmetricDot(F, D, 1, 1), symmetricDot(F, D, 2, 2),
          symmetricDot(F, D, 0, 1), symmetricDot(F, D, 0, 2), symmetricDot(F, D, 1, 2)};
}

/// The same ε and dε as Eigen tensors, for the point loops on 3 × 3 matrices (Eigen sums the
/// products in its own order: these differ from the forms above in the last bit).
inline Mat3 greenStrain(const Mat3& F) { return 0.5 * (F.transpose() * F - Mat3::Identity()); }
inline Mat3 greenStrainIncrement(const Mat3& F, const Mat3& D) { return 0.5 * (F.transpose() * D + D.transpose() * F); }

/// St. Venant–Kirchhoff ("svk"), S = λ tr(ε) I + 2 μ ε, W = ½ λ tr(ε)² + μ ε : ε. S is linear
/// in ε: stress() of a strain increment dε is the tangent action dS = C : dε, and (λ, μ) are the
/// material tangent C = λ I ⊗ I + 2 μ 𝕀 from which the batched kernels build K.
struct SvkLaw {
  double lambda;  ///< λ [Pa]
  double mu;      ///< μ [Pa]
  explicit SvkLaw(const Material& m) : lambda(m.lambda()), mu(m.mu()) {}
  /// The law itself, component by component: S_cc = λ tr(ε) + 2 μ ε_cc [Pa] on the diagonal
  /// (tr = tr(ε) as the caller sums it: Eigen's trace adds the terms in another order than the
  /// batched loops, and each path keeps its rounding), S_cd = 2 μ ε_cd off it.
  ANCF_POINTWISE double normalStress(double tr, double ecc) const { return lambda * tr + 2 * mu * ecc; }
  ANCF_POINTWISE double shearStress(double ecd) const { return 2 * mu * ecd; }
  /// S [Pa] of ε [-].
  ANCF_POINTWISE SymmetricTensor stress(const SymmetricTensor& e) const {
    const double tr = e.xx + e.yy + e.zz;
    return {normalStress(tr, e.xx), normalStress(tr, e.yy), normalStress(tr, e.zz),
            shearStress(e.xy),      shearStress(e.xz),      shearStress(e.yz)};
  }
  /// w W(ε) [J]: the energy of a point of reference volume w [m³] at the strain ε.
  ANCF_POINTWISE double energy(const SymmetricTensor& e, double w) const {
    const double tr = e.xx + e.yy + e.zz;
    return w * (0.5 * lambda * tr * tr +
                mu * (e.xx * e.xx + e.yy * e.yy + e.zz * e.zz + 2 * (e.xy * e.xy + e.xz * e.xz + e.yz * e.yz)));
  }
};

/// A law given at the point by its Voigt stiffness factored, C = L Lᵀ (Material::voigtStiffness,
/// Cholesky at each quadrature point in ElementReference::stiffnessRoots; "svk-decoupled-thickness"):
/// y = Lᵀ v with v the Voigt strain, W = ½ |y|², S = L y. Linear in ε: root() and stress() of a
/// strain increment dε give dS, and Lᵀ (applied to the strain's derivative B) is the factor of the
/// material tangent Bᵀ C B that the kernel assembles.
struct FactoredVoigtLaw {
  const Mat6& L;  ///< lower Cholesky factor of C [√Pa]
  /// y = Lᵀ v(ε) [√Pa] of the strain tensor ε [-].
  Vec6 root(const Mat3& eps) const { return L.transpose() * voigtStrain(eps); }
  /// S = L y [Pa] (Voigt order).
  Vec6 stress(const Vec6& y) const { return L * y; }
  /// w W = ½ w |y|² [J]: the energy of a point of reference volume w [m³].
  static double energy(const Vec6& y, double w) { return 0.5 * w * y.squaredNorm(); }
};

}  // namespace ancf
