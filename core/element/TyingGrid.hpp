// The definitions that the assumed-strain formulations (AssumedStrain.hpp) are built on, in one
// place for the batched kernel and for the tests' point-by-point reference (tests/AnsReference):
// the covariant Voigt order, the covariant-to-Cartesian strain map ε = Aᵀ Ē A (A = J0⁻¹), the
// tying grids of the tied components with their tensor Lagrange interpolation (Dvorkin & Bathe
// 1984; Bucalem & Bathe 1993 for grids of more than two points; docs/element.md#formulations),
// and the Legendre polynomials of the enhanced modes (Simo & Rifai 1990).
#pragma once
#include <cmath>
#include <utility>
#include <vector>

#include "Material.hpp"
#include "Types.hpp"

namespace ancf::assumed {

// The covariant Voigt order: (00, 11, 22, 01, 02, 12), tensor components.
constexpr int kC[6] = {0, 1, 2, 0, 0, 1};
constexpr int kD[6] = {0, 1, 2, 1, 2, 2};
constexpr int kZZ = 2, kXZ = 4, kYZ = 5;

/// T (6 × 6): the Cartesian engineering Voigt strain of the covariant tensor Voigt strain,
/// ε = Aᵀ Ē A with A = J0⁻¹.
inline Mat6 covariantToCartesian(const Mat3& A) {
  Mat6 T;
  for (int q = 0; q < 6; ++q) {
    const int a = kC[q], b = kD[q];
    for (int r = 0; r < 6; ++r) {
      const int c = kC[r], d = kD[r];
      double v = A(c, a) * A(d, b);
      if (c != d) v += A(d, a) * A(c, b);
      T(q, r) = (a != b ? 2.0 : 1.0) * v;
    }
  }
  return T;
}

/// Lagrange basis function i of `nodes` at x.
inline double lagrange(const std::vector<double>& nodes, size_t i, double x) {
  double v = 1;
  for (size_t j = 0; j < nodes.size(); ++j)
    if (j != i) v *= (x - nodes[j]) / (nodes[i] - nodes[j]);
  return v;
}

/// A tying grid: points (u_i, v_j) with the tensor Lagrange interpolation of its nodes; for
/// Ē_xz, u = ξ and v = η; for Ē_yz the same grid transposed (u = η, v = ξ).
struct TyingGrid {
  std::vector<double> u, v;
};

/// The tying grid of Ē_xz: ξ at the three Gauss points, η at the two edges (Ē_yz transposed):
/// six points per component and layer. MITC4's two (ξ = ½, η = 0, 1) leave this element's cubic
/// deflection unconstrained (spurious zero-energy modes), and so does the MITC9-like 2 × 3 grid;
/// this one leaves exactly the six rigid modes (tests/test_formulation.cpp).
inline TyingGrid shearGrid() {
  const double g3 = 0.5 - 0.5 * std::sqrt(0.6);
  return {{g3, 0.5, 1 - g3}, {0, 1}};
}

/// The tying grid of tied component comp (0: Ē_xz, 1: Ē_yz, 2: Ē_zz at the four corners), with
/// u along η for Ē_yz.
inline TyingGrid tyingGridOf(int comp) { return comp == 2 ? TyingGrid{{0, 1}, {0, 1}} : shearGrid(); }

/// The interpolation weights of comp's tying points at (ξ, η) (v-major: the grid's points in the
/// order j over v, then i over u), and with positions the tying points' own (ξ, η) in that order.
inline std::vector<double> tyingWeights(int comp, double xi, double eta,
                                        std::vector<std::pair<double, double>>* positions = nullptr) {
  const TyingGrid g = tyingGridOf(comp);
  const double u = comp == 1 ? eta : xi, v = comp == 1 ? xi : eta;
  std::vector<double> w;
  for (size_t j = 0; j < g.v.size(); ++j)
    for (size_t i = 0; i < g.u.size(); ++i) {
      w.push_back(lagrange(g.u, i, u) * lagrange(g.v, j, v));
      if (positions) positions->push_back(comp == 1 ? std::make_pair(g.v[j], g.u[i]) : std::make_pair(g.u[i], g.v[j]));
    }
  return w;
}

/// Legendre P_m(s), m ≤ 4.
inline double legendre(int m, double s) {
  switch (m) {
    case 0: return 1;
    case 1: return s;
    case 2: return 0.5 * (3 * s * s - 1);
    case 3: return 0.5 * (5 * s * s - 3) * s;
    default: return (35 * s * s * s * s - 30 * s * s + 3) / 8;
  }
}

}  // namespace ancf::assumed
