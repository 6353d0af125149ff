// Isotropic St. Venant–Kirchhoff material (NOTES.md conventions): S = λ tr(ε) I + 2 μ ε.
#pragma once

namespace ancf {

struct Material {
  double E = 1e5;     ///< Young's modulus [Pa]
  double nu = 0.3;    ///< Poisson's ratio [-]
  double rho = 7810;  ///< mass density [kg/m³]
  double lambda() const { return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)); }
  double mu() const { return E / (2.0 * (1.0 + nu)); }
};

}  // namespace ancf
