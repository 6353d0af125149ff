// One Mikkola–Shabana plate element: constant mass matrix (Eq. 11–13), gravity force, and the
// elastic force Q_k = +∂U/∂e (Eq. 14–17) with its analytic tangent K = ∂Q_k/∂e, from the
// Green–Lagrange strain ε = ½(FᵀF − I), F = J J0⁻¹ (docs/element.md#strain-and-forces), and the material laws of
// Material.hpp (St. Venant–Kirchhoff S = λ tr(ε) I + 2 μ ε, SvkLaw, and its decoupled-thickness
// remedy), integrated over the reference volume by Gauss quadrature.
#pragma once
#include <memory>
#include <vector>

#include "Formulation.hpp"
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

/// ∂S/∂X at all elastic quadrature points of an element, laid out for batched products (the
/// structure of arrays of libCEED's solids examples): with n points, row c·n + p of G is
/// ∂S/∂X_c at point p, so that the deformation gradient at every point is one product
/// G Eᵀ and the elastic force one product Pᵀ G (see elasticTerms). Shared between elements
/// whose references differ by a translation only (every element of a flat grid).
struct PointBasis {
  int n = 0;                                    ///< quadrature points
  Eigen::Matrix<double, Eigen::Dynamic, 16> G;  ///< 3n × 16: G(c n + p, i) = ∂S_i/∂X_c at p [1/m]
  Eigen::VectorXd weight;                       ///< Gauss weight × det J0 × a b t: the reference volume of p [m³]
  Eigen::VectorXd sqrtWeight;                   ///< √weight
  Eigen::MatrixXd GG;        ///< 136 × n: packed upper triangle (k ≤ l, index l(l+1)/2 + k) of G_p G_pᵀ
  std::vector<Vec3> at;      ///< (ξ, η, ζ) of each point
  std::vector<Vec3> normal;  ///< r0_x × r0_y at each point: the reference mid-surface normal direction
  double volume = 0;         ///< Σ weight [m³]
  /// ∂S/∂X at point p as a 16 × 3 matrix (row i: ∇S_{i+1}).
  Mat16x3 gradientAt(int p) const {
    Mat16x3 g;
    for (int c = 0; c < 3; ++c) g.col(c) = G.row(c * n + p).transpose();
    return g;
  }
};

struct AnsBasis;  // AssumedStrain.hpp

/// Everything about one element that does not change during a run (its "model" part).
struct ElementReference {
  ElementSize size;
  Mat3x16 E0;                               ///< reference nodal vectors
  std::shared_ptr<const PointBasis> basis;  ///< elastic quadrature
  std::shared_ptr<const Mat16> scalarMass;  ///< M̄_ij = ∫ ρ S_i S_j dV0; M = M̄ ⊗ I₃ [kg, m]
  Vec16 massMoments;                        ///< m_i = ∫ ρ S_i dV0; gravity Q_g,i = m_i g [kg]
  /// For laws other than "svk": L_p with C_p = L_p L_pᵀ (Cholesky of the Voigt stiffness at
  /// each quadrature point, in the reference frame) [√Pa]; null for "svk".
  std::shared_ptr<const std::vector<Mat6>> stiffnessRoots;
  double volume = 0;  ///< reference volume [m³]
  /// How the strains are formed (element.formulation): "paper" uses basis (and stiffnessRoots);
  /// "ans" the assumed natural strains of `assumed` (AssumedStrain.hpp).
  ElementFormulation formulation = ElementFormulation::Paper;
  std::shared_ptr<const AnsBasis> assumed;  ///< the tying data of "ans"; null for "paper"
};

/// Elements already built while compiling a mesh, found again for elements whose reference
/// is the same up to a translation (compared to 1e-12 of the element's size) and whose density
/// is the same: they share the basis and the mass, and skip the integration and the checks.
/// Also the scalar mass of references with det J0 = 1 (flat or rigidly placed), shared per
/// (a, b, t, ρ) whatever their placement. One cache serves one compilation (Model::compile).
class ElementReferenceCache {
 public:
  const ElementReference* find(const std::vector<long long>& key, double rho) const;
  void insert(std::vector<long long> key, double rho, const ElementReference& ref);
  /// The mass of an earlier reference with det J0 = 1 of this size and density, or null.
  std::shared_ptr<const Mat16> unitMass(const ElementSize& size, double rho) const;
  void insertUnitMass(const ElementSize& size, double rho, std::shared_ptr<const Mat16> mass);

 private:
  struct Entry {
    std::vector<long long> key;
    double rho;
    ElementReference ref;
  };
  struct MassEntry {
    double a, b, t, rho;
    std::shared_ptr<const Mat16> mass;
  };
  std::vector<Entry> entries_;  // sorted by key
  std::vector<MassEntry> masses_;
};

/// Scalar mass matrix M̄ by Gauss quadrature (6×6×3 points: exact for flat and rigidly placed
/// references, whose det J0 = 1). With a cache, shared per (a, b, t, ρ) among such references.
std::shared_ptr<const Mat16> scalarMassMatrix(const ElementSize& size, const Mat3x16& E0, double rho,
                                              ElementReferenceCache* cache = nullptr);

/// Build the constant data of an element; throws InvertedElementError (element −1) where the
/// reference itself has det J0 ≤ 0. With a cache, the basis and the mass are shared with an
/// earlier element of the same shape (and formulation).
ElementReference makeElementReference(const ElementSize& size, const Mat3x16& E0, const Material& mat,
                                      const QuadratureOrder& q, ElementReferenceCache* cache = nullptr,
                                      ElementFormulation formulation = ElementFormulation::Paper);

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

/// Work arrays of the batched kernel (ElasticKernel.cpp), sized on first use and kept by the
/// caller between evaluations so that an evaluation allocates nothing: one per thread (the
/// assembly keeps one per OpenMP thread in its AssemblyResult). Nothing in it carries over from
/// one evaluation to the next.
struct ElasticWorkspace {
  Eigen::Matrix<double, Eigen::Dynamic, 3> FT;  ///< 3n × 3: FT(c n + p, i) = F_p(i, c)
  Eigen::Matrix<double, Eigen::Dynamic, 3> PT;  ///< 3n × 3: w_p P_p(i, c), then for tangentTimes
  Eigen::Matrix<double, Eigen::Dynamic, 3> VT;  ///< 3n × 3: dF for tangentTimes
  Eigen::VectorXd det, density;
  Eigen::Matrix<double, Eigen::Dynamic, 6> SW;  ///< n × 6: w S (00, 11, 22, 01, 02, 12)
  Eigen::Matrix<double, Eigen::Dynamic, 6> BW;  ///< n × 6: w μ F Fᵀ (same order)
  Eigen::Matrix<double, Eigen::Dynamic, 48> H;  ///< n × 48: √w H_p(c, k) at column 16 c + k
  Eigen::Matrix<double, Eigen::Dynamic, 16> Y;  ///< 3n × 16: rows c n + p of G_p (w S_p)
  Eigen::Matrix<double, Eigen::Dynamic, 48> Z;  ///< 6n × 48: √w L_pᵀ B_p (laws other than "svk")
  Eigen::Matrix<double, 48, 48> M;
  Eigen::Matrix<double, 136, 6> A;
  Mat16 geo;
  // "ans" and "ans-eas" (AssumedStrain.cpp) use FT, PT (over the basis' rows), Y, M, geo and these:
  Eigen::Matrix<double, Eigen::Dynamic, 6> stress;                   ///< nq × 6: s = C̄ Ē (+ C̄ G α)
  Eigen::VectorXd tied, tiedStress;                                  ///< per tying point: Ē_t, Σ weight × s
  Eigen::Matrix<double, Eigen::Dynamic, 48, Eigen::RowMajor> Bt;     ///< per tying point: ∂Ē_t/∂e (i-major)
  Eigen::Matrix<double, Eigen::Dynamic, 48, Eigen::RowMajor> rowsZ;  ///< the stacked rows of the material tangent
  Eigen::Matrix<double, Eigen::Dynamic, 24> enhancedP;               ///< "ans-eas": J σ^α at the points (n_α = 8)
  Eigen::Matrix<double, 16, 24> enhancedKR;                          ///< "ans-eas": their share of K_eα R
};

/// Elastic terms at nodal coordinates E (3×16). Any of U, Q, K may be null. Where det F ≤ 0 at
/// a quadrature point: with inversions null, throws InvertedElementError (element index
/// elementId); otherwise counts the point there and goes on. Batched over the quadrature points
/// (F = G Eᵀ in one product, the law pointwise on vectors over the points (SvkLaw,
/// Material.hpp), Q = Pᵀ G in one product; the tangent from one symmetric rank-n update and two
/// 16 × 16 products, see ElasticKernel.cpp), in the caller's workspace. For the "ans"
/// formulation, assumedStrainTerms (AssumedStrain.hpp).
void elasticTerms(const ElementReference& ref, const Material& mat, const Mat3x16& E, ElasticWorkspace& work, double* U,
                  Vec48* Q, Mat48* K, int elementId = -1, InversionCount* inversions = nullptr);

/// The same in a workspace of its own (allocates: for one-off evaluations).
inline void elasticTerms(const ElementReference& ref, const Material& mat, const Mat3x16& E, double* U, Vec48* Q,
                         Mat48* K, int elementId = -1, InversionCount* inversions = nullptr) {
  ElasticWorkspace work;
  elasticTerms(ref, mat, E, work, U, Q, K, elementId, inversions);
}

/// The same terms point by point in 3 × 3 blocks (the straightforward loop): the reference the
/// tests hold the batched kernel to, and the baseline of the benchmark. "svk" and "paper" only
/// (throws std::logic_error for another law or formulation).
void elasticTermsByBlocks(const ElementReference& ref, const Material& mat, const Mat3x16& E, double* U, Vec48* Q,
                          Mat48* K, int elementId = -1, InversionCount* inversions = nullptr);

/// K(e) v without forming K: the directional derivative of Q_k along v (for damping), in the
/// caller's workspace ("ans": forms K, then the product).
Vec48 tangentTimes(const ElementReference& ref, const Material& mat, const Mat3x16& E, const Mat3x16& V,
                   ElasticWorkspace& work);

/// The same in a workspace of its own (allocates: for one-off evaluations).
inline Vec48 tangentTimes(const ElementReference& ref, const Material& mat, const Mat3x16& E, const Mat3x16& V) {
  ElasticWorkspace work;
  return tangentTimes(ref, mat, E, V, work);
}

}  // namespace ancf
