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
#include "Types.hpp"

namespace ancf {

enum class MaterialLaw { Svk, SvkDecoupledThickness };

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
  /// Second Piola–Kirchhoff stress [Pa] of the Green–Lagrange strain ε [-] for "svk". S is
  /// linear in ε, so the same function maps a strain increment dε to the stress increment dS.
  Mat3 secondPiolaKirchhoff(const Mat3& greenStrain) const {
    return lambda() * greenStrain.trace() * Mat3::Identity() + 2 * mu() * greenStrain;
  }
  /// S for any law at a point with reference normal `normal`.
  Mat3 secondPiolaKirchhoff(const Mat3& greenStrain, const Vec3& normal) const;
};

/// ε as a Voigt vector (engineering shears) and a Voigt stress back as a tensor.
Vec6 voigtStrain(const Mat3& eps);
Mat3 stressTensor(const Vec6& s);

}  // namespace ancf
