// Isotropic St. Venant–Kirchhoff material (NOTES.md conventions): S = λ tr(ε) I + 2 μ ε.
#pragma once
#include "Types.hpp"

namespace ancf {

struct Material {
  double E = 1e5;     ///< Young's modulus [Pa]
  double nu = 0.3;    ///< Poisson's ratio [-]
  double rho = 7810;  ///< mass density [kg/m³]
  /// First Lamé parameter λ = E ν / ((1 + ν)(1 − 2ν)) [Pa].
  double lambda() const { return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)); }
  /// Shear modulus μ = E / (2 (1 + ν)) [Pa].
  double mu() const { return E / (2.0 * (1.0 + nu)); }
  /// Second Piola–Kirchhoff stress S = λ tr(ε) I + 2 μ ε [Pa] of the Green–Lagrange strain
  /// ε = ½(FᵀF − I) [-]. S is linear in ε, so the same function maps a strain increment dε
  /// to the stress increment dS (the directional derivative used by the tangent).
  Mat3 secondPiolaKirchhoff(const Mat3& greenStrain) const {
    return lambda() * greenStrain.trace() * Mat3::Identity() + 2 * mu() * greenStrain;
  }
};

}  // namespace ancf
