// The first implementation of element.formulation "ans" and "ans-eas" (docs/element.md#formulations),
// kept as the tests' reference of the batched kernel of core/element/AssumedStrain.cpp (as
// elasticTermsByBlocks is the reference of the paper's batched kernel): a clear point loop that
// forms, at every tying and quadrature point, all six covariant strain rows and their 6 × 48
// derivative, ties the transverse rows, and accumulates Σ B̄ᵀ C̄ B̄ point by point. Same method and
// sources as core/element/AssumedStrain.hpp (Dvorkin & Bathe 1984; Betsch & Stein 1995; Yamashita
// et al. 2015; Simo & Rifai 1990; Büchter, Ramm & Roehl 1994). What it checks is the batched
// kernel's arithmetic (the precomputed per-point data, the stacked rank update, the Schur
// complement of the tied rows, the condensation of the enhanced strains); the definitions both
// build on (the tying grids and their interpolation, the covariant Voigt order and its
// Cartesian map, the Legendre modes) are shared, from core/element/TyingGrid.hpp.
#pragma once
#include <array>
#include <vector>

#include "AssumedStrain.hpp"
#include "Material.hpp"
#include "Types.hpp"

namespace ancf {
struct ElementReference;
struct QuadratureOrder;
struct InversionCount;

/// The straightforward "ans" / "ans-eas" evaluation (see the file comment).
namespace ansref {

/// Where the shape functions' derivatives and the reference metric are known: a quadrature or a
/// tying point.
struct NaturalPoint {
  Mat16x3 g;     ///< ∂S_i/∂(x, y, z) at the point (row i) [1/m, except r-gradient rows]
  Mat3 metric0;  ///< J0ᵀ J0 at the point (the reference covariant metric)
};

/// C̄ G of a point (6 × n_α).
using EnhancedColumns = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxEnhanced>;
using EnhancedSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxEnhanced, kMaxEnhanced>;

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
    EnhancedColumns CG;  ///< "ans-eas": C̄ G, the stress of each enhanced parameter [Pa m³]
  };
  /// The tying points of one layer (at its ζ), for each tied component.
  struct Layer {
    std::array<std::vector<NaturalPoint>, kTiedComponents> tying;
  };
  std::vector<Point> points;  ///< in the order of PointBasis
  std::vector<Layer> layers;
  bool tieThickness = kAnsTiesThickness;
  int enhanced = 0;     ///< n_α: 0 for "ans"
  EnhancedSquare Hinv;  ///< H⁻¹ = (Σ Gᵀ C̄ G)⁻¹ [1/(Pa m³)]
};

/// The assumed-strain data of an element of reference E0 with the law `mat` (its Voigt stiffness
/// at each point) and the quadrature of `q` (the points of ref's PointBasis, same order).
/// With `enhanced`, the modes of kEnhancedModes too ("ans-eas"; throws SceneError for fewer than 4
/// in-plane Gauss points, at which P3 vanishes).
AnsBasis makeAnsBasis(const ElementSize& size, const Mat3x16& E0, const Material& mat, const QuadratureOrder& q,
                      bool tieThickness = kAnsTiesThickness, bool enhanced = false);

/// U, Q_k, K of "ans" (or "ans-eas", α condensed) at nodal coordinates E (any may be null); det F ≤ 0 at a point throws
/// InvertedElementError (elementId) or, with inversions, is counted (as elasticTerms does).
void assumedStrainTerms(const AnsBasis& b, const Mat3x16& E, double* U, Vec48* Q, Mat48* K, int elementId,
                        InversionCount* inversions);

}  // namespace ansref
}  // namespace ancf
