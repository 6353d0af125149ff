// Gauss–Legendre quadrature on [0, 1] (nodes and weights), 1 to 10 points.
// Used for the mass matrix (exact with ≥ 4×4×2 points, docs/element.md#mass-matrix) and the elastic terms
// (2–10 per in-plane direction, 2–5 through the thickness).
#pragma once
#include <vector>

namespace ancf {

struct GaussRule {
  std::vector<double> x;  ///< abscissae in [0, 1]
  std::vector<double> w;  ///< weights, summing to 1
};

/// Gauss–Legendre rule with n points on [0, 1]; throws std::invalid_argument outside 1..10.
const GaussRule& gaussRule01(int n);

}  // namespace ancf
