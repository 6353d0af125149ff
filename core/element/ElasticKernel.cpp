// Mikkola & Shabana 2000, Eq. 14–17, batched over the quadrature points (the layout of libCEED's
// solids examples; Chrono's "continuous integration" force does the same over its Gauss points):
//   F_p = E G_p for every point p at once:  Fᵀ-stack (3n × 3) = G (3n × 16) Eᵀ,
//   ε = ½(FᵀF − I), S = λ tr ε I + 2 μ ε (SvkLaw, Material.hpp: the one home of the law),
//   P = F S pointwise on vectors over the points,
//   Q_k = Σ_p w_p P_p G_pᵀ in one product: Q (3 × 16) = Pᵀ-stack (3 × 3n) G.
// The tangent K = ∂Q_k/∂e, whose 3 × 3 block (k, l) is (ElasticByBlocks.cpp)
//   Σ_p w [λ h_k h_lᵀ + μ h_l h_kᵀ + μ (g_k·g_l) F Fᵀ + (g_kᵀ S g_l) I],  h_k = F g_k,
// comes from M = Σ_p w vec(H_p) vec(H_p)ᵀ (one symmetric rank-n update, 48 × 48; its first
// two terms are M and M with k and l swapped), A_cd = Σ_p w (F Fᵀ)_cd G_p G_pᵀ (one product
// with the precomputed G_p G_pᵀ) and Σ_p G_p (w S_p) G_pᵀ (one 16 × 16 product).
#include <cmath>
#include <stdexcept>

#include "AssumedStrain.hpp"
#include "Element.hpp"
#include "Errors.hpp"

namespace ancf {

namespace {

// The symmetric pairs (c, d) in the order of SW and BW (the Voigt order of Material.hpp).
constexpr int kPairC[6] = {0, 1, 2, 0, 0, 1};
constexpr int kPairD[6] = {0, 1, 2, 1, 2, 2};
constexpr int kPairOf[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};

/// Check det F at the points in order, as the point-by-point loop does: a non-finite F is
/// overflow (never an inversion); det F ≤ 0 throws or is counted.
void checkPoints(const PointBasis& b, const Eigen::VectorXd& det, int elementId, InversionCount* inversions) {
  for (int p = 0; p < b.n; ++p) {
    const double d = det(p);
    if (std::isfinite(d) && d > 0) continue;
    if (!std::isfinite(d))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the deformation gradient of element " + std::to_string(elementId) +
                               " is NaN or Inf: the coordinates are beyond what double precision can evaluate");
    const Vec3& at = b.at[p];
    if (!inversions) throw InvertedElementError(elementId, at.x(), at.y(), at.z(), d);
    inversions->add(elementId, at.x(), at.y(), at.z(), d);
  }
}

/// out (3n × 3) = G (3n × 16) Xᵀ, X 3 × 16: the gradient (F or dF) at every point, vectorized
/// over the rows (points) with X's entries broadcast.
void basisTimes(const PointBasis& b, const Mat3x16& X, Eigen::Matrix<double, Eigen::Dynamic, 3>& out) {
  const int rows = 3 * b.n;
  out.resize(rows, 3);
  for (int i = 0; i < 3; ++i) out.col(i).noalias() = b.G * X.row(i).transpose();  // three GEMVs
}

/// Q (3 × 16) = Pᵀ G with P 3n × 3: the force gathered from the points' weighted stresses.
void gatherForce(const PointBasis& b, const Eigen::Matrix<double, Eigen::Dynamic, 3>& PT, double* Q) {
  Eigen::Map<Eigen::Matrix<double, 16, 3, Eigen::RowMajor>> Qt(Q);                // Qᵀ over Q's storage
  for (int i = 0; i < 3; ++i) Qt.col(i).noalias() = b.G.transpose() * PT.col(i);  // three GEMVs
}

/// St. Venant–Kirchhoff (SvkLaw) at every point, on vectors over the points (F_p(i, c) at
/// FT(c n + p, i)): det F, the energy density × w, w P = w F S, and for the tangent w S and
/// w μ F Fᵀ.
template <bool tangent>
void pointwise(const PointBasis& b, const SvkLaw law, ElasticWorkspace& s) {
  const int n = b.n;
  const double* f = s.FT.data();
  const double* w = b.weight.data();
  double* P = s.PT.data();
  double* det = s.det.data();
  double* dens = s.density.data();
  double* SW = tangent ? s.SW.data() : nullptr;
  double* BW = tangent ? s.BW.data() : nullptr;
  const int ld = 3 * n;  // column stride of FT and PT
  // Pointwise St. Venant–Kirchhoff on vectors over the points (F_p(i, c) at f[i ld + c n + p]).
#pragma omp simd
  for (int p = 0; p < n; ++p) {
    PointMatrix Fp;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) Fp.m[i][c] = f[i * ld + c * n + p];
    const auto& F = Fp.m;
    det[p] = F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1]) - F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0]) +
             F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]);
    const SymmetricTensor e = greenStrain(Fp);
    const double wp = w[p];
    dens[p] = law.energy(e, wp);
    const PointMatrix Sp = law.stress(e).full();
    const auto& S = Sp.m;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        P[i * ld + c * n + p] = wp * (F[i][0] * S[0][c] + F[i][1] * S[1][c] + F[i][2] * S[2][c]);
    if constexpr (tangent) {
      for (int q = 0; q < 6; ++q) {
        const int c = kPairC[q], d = kPairD[q];
        SW[q * n + p] = wp * S[c][d];
        BW[q * n + p] = wp * law.mu * (F[c][0] * F[d][0] + F[c][1] * F[d][1] + F[c][2] * F[d][2]);
      }
    }
  }
}

/// The geometric part Σ_p G_p (w S_p) G_pᵀ (16 × 16, symmetrized) from s.SW:
/// Y(m n + p, k) = Σ_q w S_mq G_p(k, q), then one product Gᵀ Y.
Mat16 geometricPart(const PointBasis& b, ElasticWorkspace& s) {
  const int n = b.n, rows = 3 * n;
  const double* G = b.G.data();
  s.Y.resize(rows, 16);
  for (int m = 0; m < 3; ++m) {
    const double* s0 = s.SW.data() + kPairOf[m][0] * n;
    const double* s1 = s.SW.data() + kPairOf[m][1] * n;
    const double* s2 = s.SW.data() + kPairOf[m][2] * n;
    for (int k = 0; k < 16; ++k) {
      double* y = s.Y.data() + k * rows + m * n;
      const double* g = G + k * rows;
#pragma omp simd
      for (int p = 0; p < n; ++p) y[p] = s0[p] * g[p] + s1[p] * g[n + p] + s2[p] * g[2 * n + p];
    }
  }
  s.geo.noalias() = b.G.transpose() * s.Y;
  return 0.5 * (s.geo + s.geo.transpose());
}

/// F at point p from FT (F(i, c) = FT(c n + p, i)).
Mat3 gradientAtPoint(const Eigen::Matrix<double, Eigen::Dynamic, 3>& FT, int n, int p) {
  Mat3 F;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) F(i, c) = FT(c * n + p, i);
  return F;
}

/// Laws with a Voigt stiffness per point, C_p = L_p L_pᵀ (FactoredVoigtLaw, Material.hpp):
/// W = ½ w |L_pᵀ v|², S = L_p L_pᵀ v with v the Voigt strain, and the material tangent
/// Σ_p w B_pᵀ C_p B_p as one
/// symmetric rank-6n update of the stacked Z_p = √w L_pᵀ B_p, where B_p (6 × 48) maps de to
/// the Voigt strain increment: row (c c) = G(k, c) F(:, c)ᵀ, row (c d) = G(k, d) F(:, c)ᵀ +
/// G(k, c) F(:, d)ᵀ at columns 3k … 3k + 2. About 2 × the force and 4 × the tangent of "svk".
void linearLawTerms(const ElementReference& ref, const Mat3x16& E, ElasticWorkspace& s, double* U, Vec48* Q, Mat48* K,
                    int elementId, InversionCount* inversions) {
  const PointBasis& b = *ref.basis;
  const std::vector<Mat6>& roots = *ref.stiffnessRoots;
  const int n = b.n, rows = 3 * n;
  basisTimes(b, E, s.FT);
  s.PT.resize(rows, 3);
  s.det.resize(n);
  s.density.resize(n);
  if (K) {
    s.SW.resize(n, 6);
    s.Z.resize(6 * n, 48);
  }
  for (int p = 0; p < n; ++p) {
    const Mat3 F = gradientAtPoint(s.FT, n, p);
    s.det(p) = F.determinant();
    const FactoredVoigtLaw law{roots[p]};
    const Vec6 y = law.root(greenStrain(F));
    const double w = b.weight(p);
    s.density(p) = law.energy(y, w);
    const Vec6 Sv = law.stress(y);
    const Mat3 P = w * F * stressTensor(Sv);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) s.PT(c * n + p, i) = P(i, c);
    if (!K) continue;
    for (int q = 0; q < 6; ++q) s.SW(p, q) = w * Sv(q);
    Eigen::Matrix<double, 6, 48> B;
    for (int k = 0; k < 16; ++k) {
      const double g0 = b.G(p, k), g1 = b.G(n + p, k), g2 = b.G(2 * n + p, k);
      for (int i = 0; i < 3; ++i) {
        B(0, 3 * k + i) = g0 * F(i, 0);
        B(1, 3 * k + i) = g1 * F(i, 1);
        B(2, 3 * k + i) = g2 * F(i, 2);
        B(3, 3 * k + i) = g1 * F(i, 0) + g0 * F(i, 1);
        B(4, 3 * k + i) = g2 * F(i, 0) + g0 * F(i, 2);
        B(5, 3 * k + i) = g2 * F(i, 1) + g1 * F(i, 2);
      }
    }
    s.Z.middleRows<6>(6 * p).noalias() = b.sqrtWeight(p) * (law.L.transpose() * B);
  }
  checkPoints(b, s.det, elementId, inversions);
  if (U) *U = s.density.sum();
  if (Q) gatherForce(b, s.PT, Q->data());
  if (!K) return;
  s.M.setZero();
  s.M.selfadjointView<Eigen::Lower>().rankUpdate(s.Z.transpose());
  s.M.triangularView<Eigen::StrictlyUpper>() = s.M.transpose();
  const Mat16 geo = geometricPart(b, s);
  *K = s.M;
  for (int l = 0; l < 16; ++l)
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 3; ++c) (*K)(3 * k + c, 3 * l + c) += geo(k, l);
}

}  // namespace

void elasticTerms(const ElementReference& ref, const Material& mat, const Mat3x16& E, ElasticWorkspace& s, double* U,
                  Vec48* Q, Mat48* K, int elementId, InversionCount* inversions) {
  if (ref.formulation != ElementFormulation::Paper)
    return assumedStrainTerms(*ref.assumed, E, s, U, Q, K, elementId, inversions);
  if (!mat.isotropic()) {
    if (!ref.stiffnessRoots) throw std::logic_error("element reference built for another material law");
    return linearLawTerms(ref, E, s, U, Q, K, elementId, inversions);
  }
  const PointBasis& b = *ref.basis;
  const int n = b.n;
  const SvkLaw law(mat);
  const double lam = law.lambda, mu = law.mu;  // the material tangent C = λ I ⊗ I + 2 μ 𝕀
  basisTimes(b, E, s.FT);
  s.PT.resize(3 * n, 3);
  s.det.resize(n);
  s.density.resize(n);
  const bool tangent = K != nullptr;
  if (tangent) {
    s.SW.resize(n, 6);
    s.BW.resize(n, 6);
  }
  if (tangent) pointwise<true>(b, law, s);
  else pointwise<false>(b, law, s);
  checkPoints(b, s.det, elementId, inversions);
  if (U) *U = s.density.sum();
  if (Q) gatherForce(b, s.PT, Q->data());
  if (!tangent) return;
  // H_p(c, k) = Σ_m F_p(c, m) G_p(k, m), scaled by √w_p, at H(p, 16 c + k).
  const int rows = 3 * n;
  const double* G = b.G.data();
  const double* F = s.FT.data();
  const double* sw = b.sqrtWeight.data();
  s.H.resize(n, 48);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 16; ++k) {
      double* h = s.H.data() + (16 * c + k) * n;
      const double* g = G + k * rows;
      const double* f = F + c * rows;
#pragma omp simd
      for (int p = 0; p < n; ++p) h[p] = sw[p] * (f[p] * g[p] + f[n + p] * g[n + p] + f[2 * n + p] * g[2 * n + p]);
    }
  s.M.setZero();
  s.M.selfadjointView<Eigen::Lower>().rankUpdate(s.H.transpose());
  s.M.triangularView<Eigen::StrictlyUpper>() = s.M.transpose();
  s.A.noalias() = b.GG * s.BW;
  const Mat16 geo = geometricPart(b, s);
  // K(3k + c, 3l + d) = λ M(16c + k, 16d + l) + μ M(16d + k, 16c + l) + A_cd(k, l) + δ_cd geo(k, l)
  // (M symmetric, so both reads run down a column as k grows).
  Mat48& Kout = *K;
  for (int l = 0; l < 16; ++l)
    for (int d = 0; d < 3; ++d) {
      double* col = Kout.data() + 48 * (3 * l + d);
      const double* m1[3];
      const double* m2[3];
      const double* a[3];
      for (int c = 0; c < 3; ++c) {
        m1[c] = s.M.data() + 48 * (16 * d + l) + 16 * c;
        m2[c] = s.M.data() + 48 * (16 * c + l) + 16 * d;
        a[c] = s.A.data() + 136 * kPairOf[c][d];
      }
      for (int k = 0; k < 16; ++k) {
        const int kl = k <= l ? l * (l + 1) / 2 + k : k * (k + 1) / 2 + l;
        for (int c = 0; c < 3; ++c) col[3 * k + c] = lam * m1[c][k] + mu * m2[c][k] + a[c][kl];
        col[3 * k + d] += geo(k, l);
      }
    }
}

Vec48 tangentTimes(const ElementReference& ref, const Material& mat, const Mat3x16& E, const Mat3x16& V,
                   ElasticWorkspace& s) {
  // dQ = Σ_p w (dF S + F dS) G_pᵀ with dF = V G_p, dε = sym(Fᵀ dF) and dS the law's stress of dε
  // (both laws are linear in ε).
  if (ref.formulation != ElementFormulation::Paper) {
    Mat48 K;
    InversionCount ignored;  // as below, the product is taken wherever det F stands
    assumedStrainTerms(*ref.assumed, E, s, nullptr, nullptr, &K, -1, &ignored);
    return K * asVector(V);
  }
  const PointBasis& b = *ref.basis;
  const int n = b.n;
  basisTimes(b, E, s.FT);
  basisTimes(b, V, s.VT);
  s.PT.resize(3 * n, 3);
  if (!mat.isotropic()) {  // S = C v, dS = C dv with C = L Lᵀ per point
    if (!ref.stiffnessRoots) throw std::logic_error("element reference built for another material law");
    for (int p = 0; p < n; ++p) {
      const Mat3 F = gradientAtPoint(s.FT, n, p), D = gradientAtPoint(s.VT, n, p);
      const FactoredVoigtLaw law{(*ref.stiffnessRoots)[p]};
      const Mat3 S = stressTensor(law.stress(law.root(greenStrain(F))));
      const Mat3 dS = stressTensor(law.stress(law.root(greenStrainIncrement(F, D))));
      const Mat3 R = b.weight(p) * (D * S + F * dS);
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) s.PT(c * n + p, i) = R(i, c);
    }
    Vec48 out;
    gatherForce(b, s.PT, out.data());
    return out;
  }
  const SvkLaw law(mat);
  const double* f = s.FT.data();
  const double* v = s.VT.data();
  const double* w = b.weight.data();
  double* R = s.PT.data();
  const int ld = 3 * n;
#pragma omp simd
  for (int p = 0; p < n; ++p) {
    PointMatrix Fp, Dp;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) Fp.m[i][c] = f[i * ld + c * n + p], Dp.m[i][c] = v[i * ld + c * n + p];
    const PointMatrix Sp = law.stress(greenStrain(Fp)).full();
    const PointMatrix dSp = law.stress(greenStrainIncrement(Fp, Dp)).full();
    const auto &F = Fp.m, &D = Dp.m, &S = Sp.m, &dS = dSp.m;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) {
        double r = 0;
        for (int d = 0; d < 3; ++d) r += D[i][d] * S[d][c] + F[i][d] * dS[d][c];
        R[i * ld + c * n + p] = w[p] * r;
      }
  }
  Vec48 out;
  gatherForce(b, s.PT, out.data());
  return out;
}

}  // namespace ancf
