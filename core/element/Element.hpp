// One Mikkola–Shabana plate element: constant mass matrix (Eq. 11–13), gravity force, and the
// elastic force Q_k = +∂U/∂e (Eq. 14–17) with its analytic tangent K = ∂Q_k/∂e, from the
// Green–Lagrange strain ε = ½(FᵀF − I), F = J J0⁻¹ (NOTES.md), and St. Venant–Kirchhoff
// material, integrated over the reference volume by Gauss quadrature.
#pragma once
#include <memory>
#include <vector>

#include "Material.hpp"
#include "Types.hpp"

namespace ancf {

/// Gauss orders for the elastic terms: 2–10 per in-plane direction, 2–5 through the thickness.
/// These defaults serve code that builds a Model directly (tests, benchmarks); scenes take
/// theirs from the rule table (quadrature.*), and a test keeps the two equal.
struct QuadratureOrder {
  int inPlane = 5;
  int thickness = 3;
};

/// Reference data at one elastic quadrature point.
struct QuadraturePoint {
  Mat16x3 G;        ///< ∂S/∂X = ∂S/∂(x,y,z) J0⁻¹ [1/m]
  double weight;    ///< Gauss weight × det J0 × a b t: the reference volume it stands for [m³]
  double xi, eta, zeta;
};

/// Everything about one element that does not change during a run (its "model" part).
struct ElementReference {
  ElementSize size;
  Mat3x16 E0;                          ///< reference nodal vectors
  std::vector<QuadraturePoint> points; ///< elastic quadrature
  std::shared_ptr<const Mat16> scalarMass;  ///< M̄_ij = ∫ ρ S_i S_j dV0; M = M̄ ⊗ I₃ [kg, m]
  Vec16 massMoments;                   ///< m_i = ∫ ρ S_i dV0; gravity Q_g,i = m_i g [kg]
  double volume = 0;                   ///< reference volume [m³]
};

/// Scalar mass matrix M̄ by Gauss quadrature (6×6×3 points: exact for flat and rigidly placed
/// references, whose det J0 = 1). Cached per (a, b, t, ρ) for such references.
std::shared_ptr<const Mat16> scalarMassMatrix(const ElementSize& size, const Mat3x16& E0,
                                              double rho);

/// Build the constant data of an element; throws InvertedElementError (element −1) where the
/// reference itself has det J0 ≤ 0.
ElementReference makeElementReference(const ElementSize& size, const Mat3x16& E0,
                                      const Material& mat, const QuadratureOrder& q);

/// Full 48×48 mass matrix M = M̄ ⊗ I₃ in the local index layout.
Mat48 expandMass(const Mat16& Mbar);

/// Quadrature points where det F ≤ 0, for analyses that go on through an inversion
/// (analysis.inversion = "warn"): St. Venant–Kirchhoff stays defined there (its known weakness
/// under strong compression), so the terms are computed as everywhere else and only counted.
struct InversionCount {
  int points = 0;    ///< inverted quadrature points
  int element = -1;  ///< where the first one (lowest element, first point) is
  double xi = 0, eta = 0, zeta = 0, detF = 0;
  /// Count one more point; the first one is kept as the location.
  void add(int el, double x, double y, double z, double det) {
    if (points++ == 0) element = el, xi = x, eta = y, zeta = z, detF = det;
  }
  /// Add another count (the first location stays the earlier one).
  void merge(const InversionCount& o) {
    if (o.points == 0) return;
    if (points == 0) *this = o;
    else points += o.points;
  }
};

/// Elastic terms at nodal coordinates E (3×16). Any of U, Q, K may be null. K is
/// assembled from its material and geometric parts. Where det F ≤ 0 at a quadrature point:
/// with inversions null, throws InvertedElementError (element index elementId); otherwise
/// counts the point there and goes on.
void elasticTerms(const ElementReference& ref, const Material& mat, const Mat3x16& E,
                  double* U, Vec48* Q, Mat48* K, int elementId = -1, InversionCount* inversions = nullptr);

/// K(e) v without forming K: the directional derivative of Q_k along v (for damping).
Vec48 tangentTimes(const ElementReference& ref, const Material& mat, const Mat3x16& E,
                   const Mat3x16& V);

/// Reference Jacobian J0 = ∂X/∂(x,y,z) at any point of the element.
Mat3 referenceJacobian(const ElementReference& ref, double xi, double eta, double zeta);

}  // namespace ancf
