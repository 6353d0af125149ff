// The reference "ans" / "ans-eas" evaluation of the tests (see AnsReference.hpp).
#include "AnsReference.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "Element.hpp"
#include "Errors.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"
#include "TyingGrid.hpp"

namespace ancf {

using namespace assumed;  // the formulations' definitions (TyingGrid.hpp)
namespace ansref {

namespace {

NaturalPoint naturalPoint(const ElementSize& size, const Mat3x16& E0, double xi, double eta, double zeta, Mat3* J0) {
  const ShapeValues sv = shapeFunctions(size, xi, eta, zeta);
  NaturalPoint p;
  p.g = sv.dS;
  const Mat3 J = gradient(sv, E0);
  p.metric0 = J.transpose() * J;
  if (J0) *J0 = J;
  return p;
}

/// Ē and B̄ = ∂Ē/∂e at a point (B̄ column 3 k + i: coordinate i of nodal vector k), and J.
struct CovariantStrain {
  Vec6 value;
  Eigen::Matrix<double, 6, 48> B;
  Mat3 J;
};

void covariantStrain(const NaturalPoint& p, const Mat3x16& E, CovariantStrain& s) {
  s.J.noalias() = E * p.g;
  for (int r = 0; r < 6; ++r) {
    const int c = kC[r], d = kD[r];
    s.value(r) = 0.5 * (s.J.col(c).dot(s.J.col(d)) - p.metric0(c, d));
    for (int k = 0; k < 16; ++k)
      for (int i = 0; i < 3; ++i) s.B(r, 3 * k + i) = 0.5 * (p.g(k, c) * s.J(i, d) + p.g(k, d) * s.J(i, c));
  }
}

/// geo += g σ gᵀ with σ the symmetric tensor of the covariant stress components s on `rows`.
void addGeometric(const Mat16x3& g, const Vec6& s, const bool rows[6], Mat16& geo) {
  Mat3 sigma = Mat3::Zero();
  for (int r = 0; r < 6; ++r) {
    if (!rows[r]) continue;
    const int c = kC[r], d = kD[r];
    if (c == d) sigma(c, c) += s(r);
    else sigma(c, d) += 0.5 * s(r), sigma(d, c) += 0.5 * s(r);
  }
  geo.noalias() += g * sigma * g.transpose();
}

void checkPoint(const AnsBasis::Point& p, const Mat3& J, int elementId, InversionCount* inversions) {
  const double d = J.determinant() / p.detJ0;
  if (std::isfinite(d) && d > 0) return;
  if (!std::isfinite(d))
    throw NumericalError(NumericalError::Kind::NotFinite,
                         "the deformation gradient of element " + std::to_string(elementId) +
                             " is NaN or Inf: the coordinates are beyond what double precision can evaluate");
  if (!inversions) throw InvertedElementError(elementId, p.xez.x(), p.xez.y(), p.xez.z(), d);
  inversions->add(elementId, p.xez.x(), p.xez.y(), p.xez.z(), d);
}

}  // namespace

namespace {

/// The enhanced strains of "ans-eas" at every point of b (see AssumedStrain.hpp): C̄ G per point and
/// H⁻¹. `gauss` is the in-plane × thickness Gauss weight of each point, `C` its Voigt stiffness
/// and `T` its covariant-to-Cartesian map.
void addEnhancedStrains(const ElementSize& size, const Mat3x16& E0, const std::vector<double>& gauss,
                        const std::vector<Mat6>& C, const std::vector<Mat6>& T, AnsBasis& b) {
  const auto& modes = kEnhancedModes;
  const int n = kMaxEnhanced;
  Mat3 J0c;
  naturalPoint(size, E0, 0.5, 0.5, 0.0, &J0c);
  const double detc = J0c.determinant();
  const Mat6 Tc = covariantToCartesian(J0c.inverse());
  const double abt = size.a * size.b * size.t;
  EnhancedSquare H = EnhancedSquare::Zero(n, n);
  b.enhanced = n;
  for (size_t p = 0; p < b.points.size(); ++p) {
    AnsBasis::Point& pt = b.points[p];
    const double xb = 2 * pt.xez.x() - 1, yb = 2 * pt.xez.y() - 1, zb = 2 * pt.xez.z();
    EnhancedColumns M = EnhancedColumns::Zero(6, n);
    for (int a = 0; a < n; ++a)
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
  b.Hinv = llt.solve(EnhancedSquare::Identity(n, n));
  b.Hinv = 0.5 * (b.Hinv + b.Hinv.transpose());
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
    std::vector<double> w;
    for (size_t j = 0; j < g.v.size(); ++j)
      for (size_t i = 0; i < g.u.size(); ++i) w.push_back(lagrange(g.u, i, u) * lagrange(g.v, j, v));
    return w;
  };
  const int tied = tieThickness ? 3 : 2;
  std::vector<std::pair<double, double>> at;
  std::vector<double> gauss;  // for the enhanced strains
  std::vector<Mat6> stiffness, maps;
  for (size_t k = 0; k < gz.x.size(); ++k) {
    AnsBasis::Layer layer;
    for (int comp = 0; comp < tied; ++comp) {
      tyingAt(comp, at);
      for (const auto& [xi, eta] : at)
        layer.tying[comp].push_back(naturalPoint(size, E0, xi, eta, gz.x[k] - 0.5, nullptr));
    }
    b.layers.push_back(layer);
  }
  for (size_t i = 0; i < gp.x.size(); ++i)
    for (size_t j = 0; j < gp.x.size(); ++j)
      for (size_t k = 0; k < gz.x.size(); ++k) {  // the order of buildBasis (Element.cpp)
        const double xi = gp.x[i], eta = gp.x[j], zeta = gz.x[k] - 0.5;
        AnsBasis::Point p;
        Mat3 J0;
        p.at = naturalPoint(size, E0, xi, eta, zeta, &J0);
        p.detJ0 = J0.determinant();
        if (!(p.detJ0 > 0)) throw InvertedElementError(-1, xi, eta, zeta, p.detJ0);
        const double w = gp.w[i] * gp.w[j] * gz.w[k] * abt * p.detJ0;
        const Mat6 T = covariantToCartesian(J0.inverse());
        const Mat6 Cv = mat.voigtStiffness(J0.col(0).cross(J0.col(1)));
        const Mat6 C = T.transpose() * Cv * T;
        p.C = 0.5 * w * (C + C.transpose());
        if (enhanced) {
          gauss.push_back(gp.w[i] * gp.w[j] * gz.w[k]);
          stiffness.push_back(0.5 * (Cv + Cv.transpose()));
          maps.push_back(T);
        }
        p.xez = Vec3(xi, eta, zeta);
        p.layer = static_cast<int>(k);
        for (int comp = 0; comp < tied; ++comp) p.weight[comp] = weightsAt(comp, xi, eta);
        b.points.push_back(p);
      }
  if (enhanced) addEnhancedStrains(size, E0, gauss, stiffness, maps, b);
  return b;
}

namespace {

/// The geometric part of the tangent, (Σ g σ gᵀ) ⊗ I₃, from each point's full stress
/// s = C̄ Ē_ans + C̄ G α, added to the symmetrized km: g at the point for the untied components and
/// at the tying points, with the interpolation weights, for the tied ones.
template <class Alpha>
void addGeometricPart(const AnsBasis& b, const Alpha& alpha, const std::vector<Vec6>& stresses,
                      std::vector<std::array<std::vector<double>, kTiedComponents>>& tiedStress, Mat48& km) {
  constexpr int kRow[kTiedComponents] = {kXZ, kYZ, kZZ};
  const int tied = b.tieThickness ? 3 : 2;
  const bool untiedRows[6] = {true, true, !b.tieThickness, true, false, false};
  Mat16 geo = Mat16::Zero();
  for (size_t pi = 0; pi < b.points.size(); ++pi) {
    const AnsBasis::Point& p = b.points[pi];
    Vec6 stress = stresses[pi];
    if (b.enhanced) stress.noalias() += p.CG * alpha;
    addGeometric(p.at.g, stress, untiedRows, geo);
    for (int comp = 0; comp < tied; ++comp)
      for (size_t t = 0; t < p.weight[comp].size(); ++t)
        tiedStress[p.layer][comp][t] += p.weight[comp][t] * stress(kRow[comp]);
  }
  for (size_t l = 0; l < b.layers.size(); ++l)
    for (int comp = 0; comp < tied; ++comp) {
      bool rows[6] = {false, false, false, false, false, false};
      rows[kRow[comp]] = true;
      for (size_t t = 0; t < b.layers[l].tying[comp].size(); ++t) {
        Vec6 st = Vec6::Zero();
        st(kRow[comp]) = tiedStress[l][comp][t];
        addGeometric(b.layers[l].tying[comp][t].g, st, rows, geo);
      }
    }
  geo = 0.5 * (geo + geo.transpose());
  km = 0.5 * (km + km.transpose());
  for (int l = 0; l < 16; ++l)
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 3; ++c) km(3 * k + c, 3 * l + c) += geo(k, l);
}

}  // namespace

void assumedStrainTerms(const AnsBasis& b, const Mat3x16& E, double* U, Vec48* Q, Mat48* K, int elementId,
                        InversionCount* inversions) {
  constexpr int kRow[kTiedComponents] = {kXZ, kYZ, kZZ};
  const int tied = b.tieThickness ? 3 : 2;
  const int ne = b.enhanced;
  // The tying points' strains, layer by layer, and Σ over the points of (weight × s) of each
  // tying point's component (for the geometric part).
  std::vector<std::array<std::vector<CovariantStrain>, kTiedComponents>> strains(b.layers.size());
  std::vector<std::array<std::vector<double>, kTiedComponents>> tiedStress(b.layers.size());
  for (size_t l = 0; l < b.layers.size(); ++l)
    for (int comp = 0; comp < tied; ++comp) {
      const std::vector<NaturalPoint>& tp = b.layers[l].tying[comp];
      strains[l][comp].resize(tp.size());
      tiedStress[l][comp].assign(tp.size(), 0.0);
      for (size_t t = 0; t < tp.size(); ++t) covariantStrain(tp[t], E, strains[l][comp][t]);
    }
  double u = 0;
  Vec48 q = Vec48::Zero();
  Mat48 km;
  if (K) km.setZero();
  std::vector<Vec6> stresses(K ? b.points.size() : 0);  // s = C̄ Ē_ans, for the geometric part
  // "ans-eas": r = Σ (C̄ G)ᵀ Ē and K_eα = Σ B̄ᵀ C̄ G.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxEnhanced, 1> r = Eigen::VectorXd::Zero(ne);
  Eigen::Matrix<double, 48, Eigen::Dynamic, 0, 48, kMaxEnhanced> Kea = Eigen::MatrixXd::Zero(48, ne);
  CovariantStrain s;
  for (size_t pi = 0; pi < b.points.size(); ++pi) {
    const AnsBasis::Point& p = b.points[pi];
    covariantStrain(p.at, E, s);
    checkPoint(p, s.J, elementId, inversions);
    for (int comp = 0; comp < tied; ++comp) {
      const int row = kRow[comp];
      const std::vector<CovariantStrain>& ts = strains[p.layer][comp];
      s.value(row) = 0;
      s.B.row(row).setZero();
      for (size_t t = 0; t < ts.size(); ++t) {
        s.value(row) += p.weight[comp][t] * ts[t].value(row);
        s.B.row(row) += p.weight[comp][t] * ts[t].B.row(row);
      }
    }
    const Vec6 stress = p.C * s.value;
    u += 0.5 * s.value.dot(stress);
    if (Q) q.noalias() += s.B.transpose() * stress;
    if (ne) {
      r.noalias() += p.CG.transpose() * s.value;
      if (Q || K) Kea.noalias() += s.B.transpose() * p.CG;
    }
    if (!K) continue;
    const Eigen::Matrix<double, 6, 48> CB = p.C * s.B;
    km.noalias() += s.B.transpose() * CB;
    stresses[pi] = stress;
  }
  // α = −H⁻¹ r: the enhanced parameters condensed (AssumedStrain.hpp).
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxEnhanced, 1> alpha = -(b.Hinv * r);
  if (U) *U = ne ? u + 0.5 * alpha.dot(r) : u;
  if (Q && ne) q.noalias() += Kea * alpha;
  if (Q) *Q = q;
  if (!K) return;
  if (ne) km.noalias() -= Kea * (b.Hinv * Kea.transpose());  // K_ee − K_eα H⁻¹ K_αe
  addGeometricPart(b, alpha, stresses, tiedStress, km);
  *K = km;
}

}  // namespace ansref
}  // namespace ancf
