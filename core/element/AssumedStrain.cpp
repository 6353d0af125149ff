// Assumed natural strains for the Mikkola–Shabana plate (see AssumedStrain.hpp for the method and
// its sources: Dvorkin & Bathe 1984; Betsch & Stein 1995; Yamashita et al. 2015; Simo & Rifai
// 1990; Büchter, Ramm & Roehl 1994), batched over the points like the paper's kernel
// (ElasticKernel.cpp). Every natural gradient the strains read, J_c = E ∂S/∂c at the quadrature
// points and at the tying points, is one row of the product G Eᵀ (rows with the same ∂S/∂c shared:
// J_z does not depend on ζ, 120 rows instead of 152 at 4 × 4 × 2); the covariant strain
// Ē = ½(JᵀJ − J0ᵀJ0) is formed only in the components that are used (the tying points' own), and
//   U = Σ ½ Ēᵀ C̄ Ē (+ ½ αᵀ r),   Q = Σ B̄ᵀ s = Σ_rows P_j g_jᵀ,  P = J σ (one product Gᵀ P),
// σ the symmetric 3 × 3 of s on the untied rows (off-diagonal halved) at a quadrature point and the
// interpolated Σ weight × s of the tied row at a tying point, s = C̄ Ē + C̄ G α; the rows that carry
// no stress (the quadrature points' J_z, where Ē_zz is tied) are left out of the products. The
// tangent
//   K = Σ B̄ᵀ C̄ B̄ − K_eα H⁻¹ K_αe + (Σ g σ gᵀ) ⊗ I₃
// is one symmetric rank update of stacked rows Z: per quadrature point the untied rows of
// L_pᵀ B̄'_p (C̄'_p = L_p L_pᵀ, C̄_p with the untied rows first, precomputed), and per layer Λᵀ B̄_t,
// B̄_t the tying points' rows and Λ Λᵀ = Σ_p W_pᵀ S_p W_p (W_p the interpolation weights, S_p the
// Schur complement of the untied rows: precomputed), since the tied rows of B̄_p are W_p B̄_t;
// at 4 × 4 × 2 points that is 128 rows instead of 192. Z_p's untied rows are formed as
// Σ_c a_c g_c per coordinate block plus Lᵀ's tied columns times the tied rows, only for the tied
// components Lᵀ couples (Ē_zz alone on a flat element). Then a rank-n_α downdate with
// K_eα R = Σ_p B̄_pᵀ (C̄ G R)_p, the force of eight constant stresses (R Rᵀ = H⁻¹; one product
// gᵀ Ξ at the points, B̄_tᵀ Xt at the tying points, AssumedStrain.hpp), and the geometric part as
// the lower triangle of one 16 × 16 product Gᵀ Y (Y_j = Σ σ g). B̄_p's tied rows are the
// weighted sums of the tying points' rows (∂²Ē_cd/∂e_ki∂e_lj = ½ δ_ij (g_kc g_ld + g_kd g_lc)).
// Inside, the 48 coordinates run i-major (16 i + k: coordinate i of nodal vector k).
// tests/AnsReference.cpp keeps the first, point-by-point implementation as the tests' reference;
// the definitions both build on (tying grids, Voigt order, Legendre modes) are TyingGrid.hpp's.
#include "AssumedStrain.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "Element.hpp"
#include "Errors.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"
#include "TyingGrid.hpp"

namespace ancf {

using namespace assumed;  // the formulations' definitions (TyingGrid.hpp)

namespace {

constexpr int kRow[kTiedComponents] = {kXZ, kYZ, kZZ};  // the Voigt row of each tied component
// AnsBasis::order: the untied rows first, with Ē_zz tied and untied.
constexpr std::array<int, 6> kOrderTied{0, 1, 3, kXZ, kYZ, kZZ}, kOrderUntied{0, 1, 2, 3, kXZ, kYZ};

/// ∂S/∂(x, y, z) and J0 at a point of the reference.
struct ReferencePoint {
  Mat16x3 g;
  Mat3 J0;
};

ReferencePoint referencePoint(const ElementSize& size, const Mat3x16& E0, double xi, double eta, double zeta) {
  const ShapeValues sv = shapeFunctions(size, xi, eta, zeta);
  return {sv.dS, gradient(sv, E0)};
}

/// det F = d ≤ 0 or not finite at point p: throw, or count it.
void badPoint(const AnsBasis::Point& p, double d, int elementId, InversionCount* inversions) {
  if (!std::isfinite(d))
    throw NumericalError(NumericalError::Kind::NotFinite,
                         "the deformation gradient of element " + std::to_string(elementId) +
                             " is NaN or Inf: the coordinates are beyond what double precision can evaluate");
  if (!inversions) throw InvertedElementError(elementId, p.xez.x(), p.xez.y(), p.xez.z(), d);
  inversions->add(elementId, p.xez.x(), p.xez.y(), p.xez.z(), d);
}

inline void checkPoint(const AnsBasis::Point& p, const Mat3& J, int elementId, InversionCount* inversions) {
  const double d = J.determinant() / p.detJ0;
  if (!(std::isfinite(d) && d > 0)) badPoint(p, d, elementId, inversions);
}

}  // namespace

namespace {

/// W (tied × tiesPerLayer): the weights of point p's tied rows on its layer's tying points.
Eigen::MatrixXd tyingWeights(const AnsBasis& b, const AnsBasis::Point& pt) {
  const int tied = 6 - b.untied, first = pt.layer * b.tiesPerLayer;
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(tied, b.tiesPerLayer);
  for (int comp = 0; comp < tied; ++comp)
    for (int t = 0; t < kTyingPoints[comp]; ++t) W(comp, pt.firstTie[comp] - first + t) = pt.weight[comp][t];
  return W;
}

/// b.tiedRoot: per layer Λᵀ, Λ Λᵀ = Σ_p W_pᵀ S_p W_p (positive semidefinite: Λ from its
/// eigenvectors, so that a rule with too few points to determine every tying point is fine).
void addTiedRoots(AnsBasis& b, int layers) {
  const int tied = 6 - b.untied;
  std::vector<Eigen::MatrixXd> D(layers, Eigen::MatrixXd::Zero(b.tiesPerLayer, b.tiesPerLayer));
  for (const AnsBasis::Point& pt : b.points) {
    const Eigen::MatrixXd Ltt = pt.LT.transpose().bottomRightCorner(tied, tied);
    const Eigen::MatrixXd W = tyingWeights(b, pt);
    D[pt.layer] += W.transpose() * (Ltt * Ltt.transpose()) * W;
  }
  for (int l = 0; l < layers; ++l) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (D[l] + D[l].transpose()));
    const Eigen::VectorXd root = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    b.tiedRoot.push_back((es.eigenvectors() * root.asDiagonal()).transpose());
  }
}

/// The enhanced strains of "ans-eas" at every point of b (see AssumedStrain.hpp): C̄ G per point,
/// H⁻¹ and the stacked V. `gauss` is the in-plane × thickness Gauss weight of each point, `C` its
/// Voigt stiffness and `T` its covariant-to-Cartesian map.
void addEnhancedStrains(const ElementSize& size, const Mat3x16& E0, const std::vector<double>& gauss,
                        const std::vector<Mat6>& C, const std::vector<Mat6>& T, AnsBasis& b) {
  const auto& modes = kEnhancedModes;
  const Mat3 J0c = referencePoint(size, E0, 0.5, 0.5, 0.0).J0;
  const double detc = J0c.determinant();
  const Mat6 Tc = covariantToCartesian(J0c.inverse());
  const double abt = size.a * size.b * size.t;
  EnhancedSquare H = EnhancedSquare::Zero();
  b.enhanced = kMaxEnhanced;
  for (size_t p = 0; p < b.points.size(); ++p) {
    AnsBasis::Point& pt = b.points[p];
    const double xb = 2 * pt.xez.x() - 1, yb = 2 * pt.xez.y() - 1, zb = 2 * pt.xez.z();
    EnhancedColumns M = EnhancedColumns::Zero();
    for (int a = 0; a < kMaxEnhanced; ++a)
      M(modes[a].row, a) = legendre(modes[a].m, xb) * legendre(modes[a].n, yb) * legendre(modes[a].k, zb);
    // ε̃ per unit α (Cartesian): (det J0(c)/det J0) T_c M; the point's volume w = gauss a b t det J0.
    const EnhancedColumns eps = (detc / pt.detJ0) * (Tc * M);
    const double w = gauss[p] * abt * pt.detJ0;
    pt.CG = w * (T[p].transpose() * C[p] * eps);
    H.noalias() += w * (eps.transpose() * C[p] * eps);
  }
  H = 0.5 * (H + H.transpose());
  const Eigen::LLT<EnhancedSquare> llt(H);
  if (llt.info() != Eigen::Success) throw std::logic_error("ans-eas: the enhanced modes are not independent");
  b.Hinv = llt.solve(EnhancedSquare::Identity());
  b.Hinv = 0.5 * (b.Hinv + b.Hinv.transpose());
  const Eigen::LLT<EnhancedSquare> root(b.Hinv);
  if (root.info() != Eigen::Success) throw std::logic_error("ans-eas: H⁻¹ is not positive definite");
  const EnhancedSquare R = root.matrixL();
  const int tied = 6 - b.untied, reach = b.tieThickness ? 2 : 3, n = static_cast<int>(b.points.size());
  b.Xt.setZero(static_cast<int>(b.ties.size()), kMaxEnhanced);
  b.gq.resize(reach * n, 16);
  for (int p = 0; p < n; ++p) {
    AnsBasis::Point& pt = b.points[p];
    pt.CGR = pt.CG * R;
    for (int comp = 0; comp < tied; ++comp)
      for (int t = 0; t < kTyingPoints[comp]; ++t)
        b.Xt.row(pt.firstTie[comp] + t) += pt.weight[comp][t] * pt.CGR.row(kRow[comp]);
    for (int c = 0; c < reach; ++c) b.gq.row(reach * p + c) = pt.g.col(c).transpose();
  }
}

/// b.G from the gradients' rows (the quadrature points' c n + p, then the tying points' as their
/// Tie says): one row per distinct ∂S/∂c, those that carry stress first; the points' and the
/// ties' indices renumbered to G's rows.
void shareRows(const std::vector<Vec16>& rows, int n, AnsBasis& b) {
  std::vector<char> carries(rows.size(), 1);
  if (b.tieThickness)
    for (int p = 0; p < n; ++p) carries[2 * n + p] = 0;  // J_z at the points: only for det J
  std::map<std::array<double, 16>, int> seen;
  std::vector<int> rowOf(rows.size());
  std::vector<int> unique;
  for (const char pass : {1, 0}) {
    for (size_t j = 0; j < rows.size(); ++j) {
      if (carries[j] != pass) continue;
      std::array<double, 16> key;
      for (int k = 0; k < 16; ++k) key[k] = rows[j](k);
      const auto [it, fresh] = seen.emplace(key, static_cast<int>(unique.size()));
      if (fresh) unique.push_back(static_cast<int>(j));
      rowOf[j] = it->second;
    }
    if (pass) b.active = static_cast<int>(unique.size());
  }
  b.G.resize(static_cast<int>(unique.size()), 16);
  for (size_t r = 0; r < unique.size(); ++r) b.G.row(static_cast<int>(r)) = rows[unique[r]].transpose();
  for (int p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) b.points[p].row[c] = rowOf[c * n + p];
  for (AnsBasis::Tie& t : b.ties) t.a = rowOf[t.a], t.b = rowOf[t.b];
}

}  // namespace

AnsBasis makeAnsBasis(const ElementSize& size, const Mat3x16& E0, const Material& mat, const QuadratureOrder& q,
                      bool tieThickness, bool enhanced) {
  if (enhanced && q.inPlane < 4)
    throw SceneError(
        "element.formulation \"ans-eas\" needs quadrature.in_plane >= 4 (its membrane modes are cubic "
        "and vanish at 3 or fewer Gauss points); got " +
        std::to_string(q.inPlane));
  const GaussRule& gp = gaussRule01(q.inPlane);
  const GaussRule& gz = gaussRule01(q.thickness);
  const double abt = size.a * size.b * size.t;
  AnsBasis b;
  b.tieThickness = tieThickness;
  // (ξ, η) of the tying points of each component, and their weights at (ξ, η).
  auto tyingAt = [&](int comp, std::vector<std::pair<double, double>>& at) {
    at.clear();
    const TyingGrid g = tyingGridOf(comp);
    for (size_t j = 0; j < g.v.size(); ++j)
      for (size_t i = 0; i < g.u.size(); ++i)
        at.push_back(comp == 1 ? std::make_pair(g.v[j], g.u[i]) : std::make_pair(g.u[i], g.v[j]));
  };
  auto weightsAt = [&](int comp, double xi, double eta) {
    const TyingGrid g = tyingGridOf(comp);
    const double u = comp == 1 ? eta : xi, v = comp == 1 ? xi : eta;
    std::array<double, kMaxTyingPoints> w{};
    int t = 0;
    for (size_t j = 0; j < g.v.size(); ++j)
      for (size_t i = 0; i < g.u.size(); ++i) w[t++] = lagrange(g.u, i, u) * lagrange(g.v, j, v);
    return w;
  };
  const int tied = tieThickness ? 3 : 2;
  const int n = static_cast<int>(gp.x.size() * gp.x.size() * gz.x.size());
  b.nq = n;
  b.untied = 6 - tied;
  b.order = tieThickness ? kOrderTied : kOrderUntied;
  std::vector<Vec16> rows(3 * n);  // of G: the quadrature points' first, then the tying points'
  std::vector<std::array<int, kTiedComponents>> firstTie(gz.x.size());
  std::vector<std::pair<double, double>> at;
  for (size_t k = 0; k < gz.x.size(); ++k)
    for (int comp = 0; comp < tied; ++comp) {
      firstTie[k][comp] = static_cast<int>(b.ties.size());
      tyingAt(comp, at);
      const int c = kC[kRow[comp]], d = kD[kRow[comp]];
      for (const auto& [xi, eta] : at) {
        const ReferencePoint rp = referencePoint(size, E0, xi, eta, gz.x[k] - 0.5);
        AnsBasis::Tie t;
        t.a = static_cast<int>(rows.size());
        rows.push_back(rp.g.col(c));
        t.b = t.a;
        if (d != c) t.b = static_cast<int>(rows.size()), rows.push_back(rp.g.col(d));
        t.metric0 = rp.J0.col(c).dot(rp.J0.col(d));
        t.ga = rp.g.col(c);
        t.gb = rp.g.col(d);
        b.ties.push_back(t);
      }
    }
  std::vector<double> gauss;  // for the enhanced strains
  std::vector<Mat6> stiffness, maps;
  for (size_t i = 0; i < gp.x.size(); ++i)
    for (size_t j = 0; j < gp.x.size(); ++j)
      for (size_t k = 0; k < gz.x.size(); ++k) {  // the order of buildBasis (Element.cpp)
        const double xi = gp.x[i], eta = gp.x[j], zeta = gz.x[k] - 0.5;
        const int pi = static_cast<int>(b.points.size());
        AnsBasis::Point p;
        const ReferencePoint rp = referencePoint(size, E0, xi, eta, zeta);
        const Mat3& J0 = rp.J0;
        p.g = rp.g;
        for (int c = 0; c < 3; ++c) rows[c * n + pi] = rp.g.col(c);
        for (int r = 0; r < 6; ++r) p.metric0(r) = J0.col(kC[r]).dot(J0.col(kD[r]));
        p.detJ0 = J0.determinant();
        if (!(p.detJ0 > 0)) throw InvertedElementError(-1, xi, eta, zeta, p.detJ0);
        const double w = gp.w[i] * gp.w[j] * gz.w[k] * abt * p.detJ0;
        const Mat6 T = covariantToCartesian(J0.inverse());
        const Mat6 Cv = mat.voigtStiffness(J0.col(0).cross(J0.col(1)));
        const Mat6 C = T.transpose() * Cv * T;
        p.C = 0.5 * w * (C + C.transpose());
        Mat6 Cp;  // C̄ in b.order
        for (int r = 0; r < 6; ++r)
          for (int c = 0; c < 6; ++c) Cp(r, c) = p.C(b.order[r], b.order[c]);
        const Eigen::LLT<Mat6> llt(Cp);
        if (llt.info() != Eigen::Success)
          throw SceneError(std::string("the material law ") + Material::lawName(mat.law) +
                           " is not positive definite for E = " + formatNumber(mat.E) + ", nu = " + formatNumber(mat.nu));
        p.LT = llt.matrixU();
        for (int comp = 0; comp < tied; ++comp)
          p.couples[comp] = (p.LT.block(0, b.untied + comp, b.untied, 1).array() != 0.0).any();
        if (enhanced) {
          gauss.push_back(gp.w[i] * gp.w[j] * gz.w[k]);
          stiffness.push_back(0.5 * (Cv + Cv.transpose()));
          maps.push_back(T);
        }
        p.xez = Vec3(xi, eta, zeta);
        p.layer = static_cast<int>(k);
        p.firstTie = firstTie[k];
        for (int comp = 0; comp < tied; ++comp) p.weight[comp] = weightsAt(comp, xi, eta);
        b.points.push_back(p);
      }
  b.tiesPerLayer = static_cast<int>(b.ties.size() / gz.x.size());
  addTiedRoots(b, static_cast<int>(gz.x.size()));
  shareRows(rows, n, b);
  if (enhanced) addEnhancedStrains(size, E0, gauss, stiffness, maps, b);
  return b;
}

namespace {

/// J at quadrature point pt from s.FT (J(i, c) = FT(row c of pt, i)).
Mat3 gradientAt(const ElasticWorkspace& s, const AnsBasis::Point& pt) {
  Mat3 J;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 3; ++i) J(i, c) = s.FT(pt.row[c], i);
  return J;
}

/// σ (3 × 3, symmetric) of the covariant stress s on the untied rows.
Mat3 untiedStress(const Vec6& s, bool tieThickness) {
  Mat3 sigma;
  sigma << s(0), 0.5 * s(3), 0, 0.5 * s(3), s(1), 0, 0, 0, tieThickness ? 0.0 : s(2);
  return sigma;
}

/// Ē at every quadrature point, s = C̄ Ē (s.stress), U; for "ans-eas" α condensed and s.stress the
/// full C̄ Ē + C̄ G α.
template <bool kEnhanced>
double strainsAndStresses(const AnsBasis& b, ElasticWorkspace& s, int elementId, InversionCount* inversions) {
  const int n = b.nq, nu = b.untied, tied = 6 - nu;
  const int nt = static_cast<int>(b.ties.size());
  s.tied.resize(nt);
  for (int t = 0; t < nt; ++t) {
    const AnsBasis::Tie& tie = b.ties[t];
    s.tied(t) = 0.5 * (s.FT.row(tie.a).dot(s.FT.row(tie.b)) - tie.metric0);
  }
  s.stress.resize(n, 6);
  double u = 0;
  Eigen::Matrix<double, kMaxEnhanced, 1> r = Eigen::Matrix<double, kMaxEnhanced, 1>::Zero();
  for (int p = 0; p < n; ++p) {  // Ē, into s.stress until the second pass (apart: no store-to-load stall)
    const AnsBasis::Point& pt = b.points[p];
    const Mat3 J = gradientAt(s, pt);
    checkPoint(pt, J, elementId, inversions);
    for (int q = 0; q < nu; ++q) {
      const int row = b.order[q];
      s.stress(p, row) = 0.5 * (J.col(kC[row]).dot(J.col(kD[row])) - pt.metric0(row));
    }
    for (int comp = 0; comp < tied; ++comp) {
      double v = 0;
      for (int t = 0; t < kTyingPoints[comp]; ++t) v += pt.weight[comp][t] * s.tied(pt.firstTie[comp] + t);
      s.stress(p, kRow[comp]) = v;
    }
  }
  for (int p = 0; p < n; ++p) {
    const AnsBasis::Point& pt = b.points[p];
    const Vec6 e = s.stress.row(p).transpose();
    const Vec6 sp = pt.C * e;
    u += 0.5 * e.dot(sp);
    if constexpr (kEnhanced) r.noalias() += pt.CG.transpose() * e;
    s.stress.row(p) = sp.transpose();
  }
  if constexpr (kEnhanced) {
    // α = −H⁻¹ r: the enhanced parameters condensed (AssumedStrain.hpp).
    const Eigen::Matrix<double, kMaxEnhanced, 1> alpha = -(b.Hinv * r);
    u += 0.5 * alpha.dot(r);
    for (int p = 0; p < n; ++p) s.stress.row(p) += (b.points[p].CG * alpha).transpose();
  }
  return u;
}

/// Σ weight × s of each tying point's component (s.tiedStress).
void gatherTiedStress(const AnsBasis& b, ElasticWorkspace& s) {
  const int tied = b.tieThickness ? 3 : 2;
  s.tiedStress.setZero(static_cast<int>(b.ties.size()));
  for (int p = 0; p < b.nq; ++p) {
    const AnsBasis::Point& pt = b.points[p];
    for (int comp = 0; comp < tied; ++comp) {
      const double sp = s.stress(p, kRow[comp]);
      for (int t = 0; t < kTyingPoints[comp]; ++t) s.tiedStress(pt.firstTie[comp] + t) += pt.weight[comp][t] * sp;
    }
  }
}

/// out (b.active × m) for X (G's rows × m, rows as J_c or ∂S/∂c): the stress times X summed over
/// the gradients of each row, at a quadrature point Σ_d σ_cd X_d into the row of c, at a tying
/// point its tied stress times the other row (both halved unless a = b).
template <class In, class Out>
void stressTimes(const AnsBasis& b, const ElasticWorkspace& s, const In& X, Out& out) {
  out.setZero();
  for (int p = 0; p < b.nq; ++p) {
    const Mat3 sigma = untiedStress(s.stress.row(p).transpose(), b.tieThickness);
    const std::array<int, 3>& r = b.points[p].row;
    if (b.tieThickness) {  // σ on x and y only
      for (int c = 0; c < 2; ++c) out.row(r[c]) += sigma(c, 0) * X.row(r[0]) + sigma(c, 1) * X.row(r[1]);
    } else {
      for (int c = 0; c < 3; ++c)
        out.row(r[c]) += sigma(c, 0) * X.row(r[0]) + sigma(c, 1) * X.row(r[1]) + sigma(c, 2) * X.row(r[2]);
    }
  }
  for (size_t t = 0; t < b.ties.size(); ++t) {
    const AnsBasis::Tie& tie = b.ties[t];
    const double S = s.tiedStress(static_cast<int>(t));
    if (tie.a == tie.b) {
      out.row(tie.a) += S * X.row(tie.a);
    } else {
      out.row(tie.a) += (0.5 * S) * X.row(tie.b);
      out.row(tie.b) += (0.5 * S) * X.row(tie.a);
    }
  }
}

/// One 16-block of a row of Z: z = a_0 g_0 + a_1 g_1 (+ a_2 g_2) + Σ_j l_j t_j in one pass.
template <int kReach, int kM>
void rowBlock(double* __restrict z, const double* g, const double (&a)[3], const double* l, const double* const* t,
              int offset) {
  for (int k = 0; k < 16; ++k) {
    double v = a[0] * g[k] + a[1] * g[16 + k];
    if constexpr (kReach == 3) v += a[2] * g[32 + k];
    for (int j = 0; j < kM; ++j) v += l[j] * t[j][offset + k];
    z[k] = v;
  }
}

/// The stacked rows Z (i-major) of the material tangent: rows untied p … of Z_p = (top rows of
/// Lᵀ) B̄'_p, B̄'_p's tied rows from the tying points' rows s.Bt; then per layer Λᵀ B̄_t. B̄'s
/// untied row (c d) is ½ (J(i, d) g_c + J(i, c) g_d) in block i, so Z_p's row r is
/// Σ_c a(r, i, c) g_c in block i (a from Lᵀ's upper triangle and J) plus Lᵀ's tied columns times
/// the tied rows, which only the components that Lᵀ couples need. kNu: b.untied.
template <int kNu>
void stackedStrainDerivatives(const AnsBasis& b, ElasticWorkspace& s) {
  constexpr int tied = 6 - kNu, reach = kNu == 3 ? 2 : 3;  // reach: the c of the untied rows
  constexpr const std::array<int, 6>& order = kNu == 3 ? kOrderTied : kOrderUntied;
  constexpr int q01 = kNu == 3 ? 2 : 3;  // the untied rows: 00, 11, (22,) 01
  static_assert(order[0] == 0 && order[1] == 1 && order[q01] == 3 && (kNu == 3 || order[2] == 2));
  const int n = b.nq, nt = static_cast<int>(b.ties.size()), ntl = b.tiesPerLayer;
  s.Bt.resize(nt, 48);
  for (int t = 0; t < nt; ++t) {
    const AnsBasis::Tie& tie = b.ties[t];
    for (int i = 0; i < 3; ++i)
      s.Bt.row(t).segment<16>(16 * i) =
          (0.5 * s.FT(tie.b, i)) * tie.ga.transpose() + (0.5 * s.FT(tie.a, i)) * tie.gb.transpose();
  }
  s.rowsZ.resize(kNu * n + nt, 48);
  Eigen::Matrix<double, tied, 48, Eigen::RowMajor> T;  // the point's tied rows of B̄
  for (int p = 0; p < n; ++p) {
    const AnsBasis::Point& pt = b.points[p];
    const Mat3 J = gradientAt(s, pt);
    for (int comp = 0; comp < tied; ++comp) {
      if (!pt.couples[comp]) continue;
      const int first = pt.firstTie[comp];
      T.row(comp) = pt.weight[comp][0] * s.Bt.row(first);
      for (int t = 1; t < kTyingPoints[comp]; ++t) T.row(comp) += pt.weight[comp][t] * s.Bt.row(first + t);
    }
    for (int r = 0; r < kNu; ++r) {
      double l[tied];
      const double* t[tied];
      int m = 0;
      for (int comp = 0; comp < tied; ++comp)
        if (pt.couples[comp]) l[m] = pt.LT(r, kNu + comp), t[m++] = T.row(comp).data();
      double* z = s.rowsZ.row(kNu * p + r).data();
      // a(r, i, c) = Σ_q Lᵀ(r, q) ½ (J(i, d_q) δ(c, c_q) + J(i, c_q) δ(c, d_q)), q over the untied rows
      const double l00 = pt.LT(r, 0), l11 = pt.LT(r, 1), h01 = 0.5 * pt.LT(r, q01), l22 = kNu == 4 ? pt.LT(r, 2) : 0.0;
      for (int i = 0; i < 3; ++i) {
        const double a[3] = {l00 * J(i, 0) + h01 * J(i, 1), l11 * J(i, 1) + h01 * J(i, 0), l22 * J(i, 2)};
        double* zi = z + 16 * i;
        switch (m) {
          case 0: rowBlock<reach, 0>(zi, pt.g.data(), a, l, t, 16 * i); break;
          case 1: rowBlock<reach, 1>(zi, pt.g.data(), a, l, t, 16 * i); break;
          case 2: rowBlock<reach, 2>(zi, pt.g.data(), a, l, t, 16 * i); break;
          default: rowBlock<reach, 3>(zi, pt.g.data(), a, l, t, 16 * i); break;
        }
      }
    }
  }
  for (size_t l = 0; l < b.tiedRoot.size(); ++l) {
    const int r0 = kNu * n + static_cast<int>(l) * ntl;
    s.rowsZ.middleRows(r0, ntl).noalias() = b.tiedRoot[l] * s.Bt.middleRows(static_cast<int>(l) * ntl, ntl);
  }
}

/// s.enhancedKR (16 × 3 n_α): column n_α i + α, row k of the quadrature points' share of K_eα R
/// (AnsBasis::Xt), gqᵀ Ξ with Ξ(reach p + c, n_α i + α) = Σ_d σ^α_cd J(i, d).
void enhancedForces(const AnsBasis& b, ElasticWorkspace& s) {
  const int reach = b.tieThickness ? 2 : 3;
  s.enhancedP.resize(reach * b.nq, 3 * kMaxEnhanced);
  for (int p = 0; p < b.nq; ++p) {
    const AnsBasis::Point& pt = b.points[p];
    const Mat3 J = gradientAt(s, pt);
    for (int a = 0; a < kMaxEnhanced; ++a) {
      const Mat3 P = J * untiedStress(pt.CGR.col(a), b.tieThickness);
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < reach; ++c) s.enhancedP(reach * p + c, kMaxEnhanced * i + a) = P(i, c);
    }
  }
  s.enhancedKR.noalias() = b.gq.transpose() * s.enhancedP;
}

#ifndef ANCF_ANS_SLICE
#define ANCF_ANS_SLICE 96
#endif
constexpr int kSlice = ANCF_ANS_SLICE;  // rows of Z per rank update (16 points)

template <bool kEnhanced>
void terms(const AnsBasis& b, const Mat3x16& E, ElasticWorkspace& s, double* U, Vec48* Q, Mat48* K, int elementId,
           InversionCount* inversions) {
  s.FT.resize(b.G.rows(), 3);
  for (int i = 0; i < 3; ++i) s.FT.col(i).noalias() = b.G * E.row(i).transpose();  // every gradient
  const double u = strainsAndStresses<kEnhanced>(b, s, elementId, inversions);
  if (U) *U = u;
  if (!Q && !K) return;
  gatherTiedStress(b, s);
  const auto Ga = b.G.topRows(b.active);  // the rows that carry stress
  if (Q) {
    s.PT.resize(b.active, 3);
    stressTimes(b, s, s.FT, s.PT);
    Eigen::Map<Eigen::Matrix<double, 16, 3, Eigen::RowMajor>> Qt(Q->data());  // Qᵀ over Q's storage
    for (int i = 0; i < 3; ++i) Qt.col(i).noalias() = Ga.transpose() * s.PT.col(i);
  }
  if (!K) return;
  s.Y.resize(b.active, 16);
  stressTimes(b, s, b.G, s.Y);
  s.geo.triangularView<Eigen::Lower>() = Ga.transpose() * s.Y;  // symmetric: the lower triangle
  if (b.untied == 3) stackedStrainDerivatives<3>(b, s);
  else stackedStrainDerivatives<4>(b, s);
  // Σ Z_pᵀ Z_p in slices of kSlice rows: Eigen packs both operands of a product on the stack
  // only up to 128 KiB and maps fresh pages beyond (5 × 5 × 3 points, 450 rows: 3 × slower).
  s.M.setZero();
  Eigen::Matrix<double, 48, kMaxEnhanced> KR = Eigen::Matrix<double, 48, kMaxEnhanced>::Zero();
  const int rows = static_cast<int>(s.rowsZ.rows());
  for (int r0 = 0; r0 < rows; r0 += kSlice) {
    const int m = std::min(kSlice, rows - r0);
    s.M.selfadjointView<Eigen::Lower>().rankUpdate(s.rowsZ.middleRows(r0, m).transpose());
  }
  if constexpr (kEnhanced) {
    enhancedForces(b, s);
    KR.noalias() = s.Bt.transpose() * b.Xt;
    for (int i = 0; i < 3; ++i) KR.middleRows<16>(16 * i) += s.enhancedKR.middleCols<kMaxEnhanced>(kMaxEnhanced * i);
    // − K_eα H⁻¹ K_αe = − (K_eα R)(K_eα R)ᵀ
    s.M.selfadjointView<Eigen::Lower>().rankUpdate(KR, -1.0);
  }
  // K(3k + c, 3l + d) = M(16c + k, 16d + l) + δ_cd geo(k, l), M's and geo's lower triangles.
  Mat48& Kout = *K;
  for (int l = 0; l < 16; ++l)
    for (int d = 0; d < 3; ++d)
      for (int k = 0; k < 16; ++k)
        for (int c = 0; c < 3; ++c) {
          const int row = 16 * c + k, col = 16 * d + l;
          Kout(3 * k + c, 3 * l + d) = row >= col ? s.M(row, col) : s.M(col, row);
        }
  for (int l = 0; l < 16; ++l)
    for (int k = 0; k < 16; ++k) {
      const double g = k >= l ? s.geo(k, l) : s.geo(l, k);
      for (int c = 0; c < 3; ++c) Kout(3 * k + c, 3 * l + c) += g;
    }
}

}  // namespace

void assumedStrainTerms(const AnsBasis& b, const Mat3x16& E, ElasticWorkspace& work, double* U, Vec48* Q, Mat48* K,
                        int elementId, InversionCount* inversions) {
  if (b.enhanced) terms<true>(b, E, work, U, Q, K, elementId, inversions);
  else terms<false>(b, E, work, U, Q, K, elementId, inversions);
}

// ---- The assumed strain at any point, for output (AssumedStrain.hpp: AssumedLayerStrains). Built
// on the tying grids, covariantToCartesian and the Legendre modes above and on the public shape
// functions, and of AnsBasis only on each point's (ξ, η, ζ), C̄ G and H⁻¹: the force does not use it.

namespace {

constexpr int kTiedRow[kTiedComponents] = {kXZ, kYZ, kZZ};

/// Ē = ½ (Jᵀ J − J0ᵀ J0) alone (no B̄: the output needs no derivative).
Vec6 covariantValue(const Mat3& J, const Mat3& J0) {
  Vec6 v;
  for (int r = 0; r < 6; ++r) v(r) = 0.5 * (J.col(kC[r]).dot(J.col(kD[r])) - J0.col(kC[r]).dot(J0.col(kD[r])));
  return v;
}

/// The tied components at their tying points on the layer ζ.
std::array<std::vector<double>, kTiedComponents> tiedValues(const ElementReference& ref, const Mat3x16& E, double zeta) {
  std::array<std::vector<double>, kTiedComponents> tied;
  for (int comp = 0; comp < (ref.assumed->tieThickness ? 3 : 2); ++comp) {
    std::vector<std::pair<double, double>> at;
    assumed::tyingWeights(comp, 0, 0, &at);
    for (const auto& [xi, eta] : at) {
      const ShapeValues sv = shapeFunctions(ref.size, xi, eta, zeta);
      tied[comp].push_back(covariantValue(gradient(sv, E), gradient(sv, ref.E0))(kTiedRow[comp]));
    }
  }
  return tied;
}

/// Ē_ans at (ξ, η) of a layer whose tied values are `tied`, the point's compatible gradients J, J0.
Vec6 assumedCovariant(const std::array<std::vector<double>, kTiedComponents>& tied, double xi, double eta,
                      const Mat3& J, const Mat3& J0) {
  Vec6 ebar = covariantValue(J, J0);
  for (int comp = 0; comp < kTiedComponents; ++comp) {
    if (tied[comp].empty()) continue;
    const std::vector<double> w = assumed::tyingWeights(comp, xi, eta);
    double v = 0;
    for (size_t t = 0; t < w.size(); ++t) v += w[t] * tied[comp][t];
    ebar(kTiedRow[comp]) = v;
  }
  return ebar;
}

}  // namespace

EnhancedVector enhancedParameters(const ElementReference& ref, const Mat3x16& E) {
  if (!ref.assumed) throw std::logic_error("enhancedParameters: the element's formulation is \"paper\"");
  const AnsBasis& b = *ref.assumed;
  const int n = b.enhanced;
  EnhancedVector r = EnhancedVector::Zero(n);
  if (!n) return r;
  std::vector<std::pair<double, std::array<std::vector<double>, kTiedComponents>>> layers;  // by ζ
  for (const AnsBasis::Point& p : b.points) {
    const double xi = p.xez.x(), eta = p.xez.y(), zeta = p.xez.z();
    size_t l = 0;
    while (l < layers.size() && layers[l].first != zeta) ++l;
    if (l == layers.size()) layers.emplace_back(zeta, tiedValues(ref, E, zeta));
    const ShapeValues sv = shapeFunctions(ref.size, xi, eta, zeta);
    const Vec6 ebar = assumedCovariant(layers[l].second, xi, eta, gradient(sv, E), gradient(sv, ref.E0));
    r.noalias() += p.CG.leftCols(n).transpose() * ebar;
  }
  return -(b.Hinv.topLeftCorner(n, n) * r);
}

AssumedLayerStrains assumedLayerStrains(const ElementReference& ref, const Mat3x16& E, double zeta) {
  if (!ref.assumed) throw std::logic_error("assumedLayerStrains: the element's formulation is \"paper\"");
  AssumedLayerStrains layer;
  layer.zeta = zeta;
  layer.tied = tiedValues(ref, E, zeta);
  if (ref.assumed->enhanced) {
    layer.alpha = enhancedParameters(ref, E);
    const Mat3 J0c = gradient(shapeFunctions(ref.size, 0.5, 0.5, 0.0), ref.E0);
    layer.detJ0c = J0c.determinant();
    layer.Tc = covariantToCartesian(J0c.inverse());
  }
  return layer;
}

Mat3 assumedGreenStrain(const AssumedLayerStrains& layer, double xi, double eta, const Mat3& J, const Mat3& J0) {
  // Cartesian, engineering shears
  Vec6 eps = covariantToCartesian(J0.inverse()) * assumedCovariant(layer.tied, xi, eta, J, J0);
  const int n = static_cast<int>(layer.alpha.size());
  if (n > 0) {
    const double xb = 2 * xi - 1, yb = 2 * eta - 1, zb = 2 * layer.zeta;
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxEnhanced> M = Eigen::MatrixXd::Zero(6, n);
    for (int a = 0; a < n; ++a) {
      const EnhancedMode& mode = kEnhancedModes[a];
      M(mode.row, a) = legendre(mode.m, xb) * legendre(mode.n, yb) * legendre(mode.k, zb);
    }
    eps.noalias() += (layer.detJ0c / J0.determinant()) * (layer.Tc * (M * layer.alpha));
  }
  Mat3 e;
  e << eps(0), 0.5 * eps(3), 0.5 * eps(4), 0.5 * eps(3), eps(1), 0.5 * eps(5), 0.5 * eps(4), 0.5 * eps(5), eps(2);
  return e;
}

}  // namespace ancf
