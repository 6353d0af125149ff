// Mikkola & Shabana 2000: the constant data of an element — mass (Eq. 11–13), gravity moments
// (Eq. 20), and ∂S/∂X at the elastic quadrature points (Eq. 14–17 are evaluated on them in
// ElasticKernel.cpp and ElasticByBlocks.cpp).
#include "Element.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "AssumedStrain.hpp"
#include "Errors.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

Mat16 integrateMass(const ElementSize& size, const Mat3x16& E0, double rho, bool* unitDet) {
  const GaussRule& gp = gaussRule01(6);
  const GaussRule& gz = gaussRule01(3);
  Mat16 M = Mat16::Zero();
  *unitDet = true;
  for (size_t i = 0; i < gp.x.size(); ++i)
    for (size_t j = 0; j < gp.x.size(); ++j)
      for (size_t k = 0; k < gz.x.size(); ++k) {
        ShapeValues sv = shapeFunctions(size, gp.x[i], gp.x[j], gz.x[k] - 0.5);
        double det = gradient(sv, E0).determinant();
        if (std::abs(det - 1.0) > 1e-12) *unitDet = false;
        double w = gp.w[i] * gp.w[j] * gz.w[k] * size.a * size.b * size.t * det * rho;
        M.noalias() += w * sv.S * sv.S.transpose();
      }
  return M;
}

}  // namespace

std::shared_ptr<const Mat16> scalarMassMatrix(const ElementSize& size, const Mat3x16& E0, double rho,
                                              ElementReferenceCache* cache) {
  if (cache) {
    if (std::shared_ptr<const Mat16> same = cache->unitMass(size, rho)) {
      // Valid only for references with det J0 = 1; check at the element centre and corners.
      bool unit = true;
      for (double xi : {0.0, 0.5, 1.0})
        for (double eta : {0.0, 0.5, 1.0}) {
          ShapeValues sv = shapeFunctions(size, xi, eta, 0.25);
          if (std::abs(gradient(sv, E0).determinant() - 1.0) > 1e-12) unit = false;
        }
      if (unit) return same;
    }
  }
  bool unitDet = false;
  auto M = std::make_shared<const Mat16>(integrateMass(size, E0, rho, &unitDet));
  if (unitDet && cache) cache->insertUnitMass(size, rho, M);
  return M;
}

namespace {
bool keyLess(const std::vector<long long>& a, const std::vector<long long>& b) { return a < b; }
}  // namespace

const ElementReference* ElementReferenceCache::find(const std::vector<long long>& key, double rho) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                             [](const Entry& e, const std::vector<long long>& k) { return keyLess(e.key, k); });
  for (; it != entries_.end() && it->key == key; ++it)
    if (it->rho == rho) return &it->ref;
  return nullptr;
}

void ElementReferenceCache::insert(std::vector<long long> key, double rho, const ElementReference& ref) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                             [](const Entry& e, const std::vector<long long>& k) { return keyLess(e.key, k); });
  entries_.insert(it, Entry{std::move(key), rho, ref});
}

std::shared_ptr<const Mat16> ElementReferenceCache::unitMass(const ElementSize& size, double rho) const {
  for (const MassEntry& m : masses_)
    if (m.a == size.a && m.b == size.b && m.t == size.t && m.rho == rho) return m.mass;
  return nullptr;
}

void ElementReferenceCache::insertUnitMass(const ElementSize& size, double rho, std::shared_ptr<const Mat16> mass) {
  if (!unitMass(size, rho)) masses_.push_back(MassEntry{size.a, size.b, size.t, rho, std::move(mass)});
}

namespace {

/// The reference up to a translation, rounded to 1e-12 of the element's size: sizes, the
/// quadrature orders, positions relative to node A, and the gradients.
std::vector<long long> basisKey(const ElementSize& size, const Mat3x16& E0, const QuadratureOrder& q) {
  const double L = std::max({size.a, size.b, size.t});
  const double unit = 1e-12 * L;
  std::vector<long long> key{q.inPlane, q.thickness};
  auto put = [&](double v, double scale) {
    const double r = std::round(v / scale);
    if (!(std::abs(r) < 9e18)) throw std::overflow_error("no key");  // not shareable
    key.push_back(static_cast<long long>(r));
  };
  put(size.a, unit);
  put(size.b, unit);
  put(size.t, unit);
  for (int j = 0; j < 4; ++j)
    for (int c = 0; c < 3; ++c) {
      put(E0(c, nodalColumn(j, 0)) - E0(c, 0), unit);
      for (int v = 1; v < 4; ++v) put(E0(c, nodalColumn(j, v)), 1e-12);
    }
  return key;
}

std::shared_ptr<const PointBasis> buildBasis(const ElementSize& size, const Mat3x16& E0, const QuadratureOrder& q) {
  const GaussRule& gp = gaussRule01(q.inPlane);
  const GaussRule& gz = gaussRule01(q.thickness);
  const double abt = size.a * size.b * size.t;
  auto basis = std::make_shared<PointBasis>();
  PointBasis& B = *basis;
  const int n = static_cast<int>(gp.x.size() * gp.x.size() * gz.x.size());
  B.n = n;
  B.G.resize(3 * n, 16);
  B.weight.resize(n);
  B.GG.resize(136, n);
  int p = 0;
  for (size_t i = 0; i < gp.x.size(); ++i)
    for (size_t j = 0; j < gp.x.size(); ++j)
      for (size_t k = 0; k < gz.x.size(); ++k, ++p) {
        const double xi = gp.x[i], eta = gp.x[j], zeta = gz.x[k] - 0.5;
        ShapeValues sv = shapeFunctions(size, xi, eta, zeta);
        Mat3 J0 = gradient(sv, E0);
        double det = J0.determinant();
        if (!(det > 0)) throw InvertedElementError(-1, xi, eta, zeta, det);
        const Mat16x3 g = sv.dS * J0.inverse();
        for (int c = 0; c < 3; ++c) B.G.row(c * n + p) = g.col(c).transpose();
        B.weight(p) = gp.w[i] * gp.w[j] * gz.w[k] * abt * det;
        const Mat16 gg = g * g.transpose();
        for (int l = 0; l < 16; ++l)
          for (int kk = 0; kk <= l; ++kk) B.GG(l * (l + 1) / 2 + kk, p) = gg(kk, l);
        B.at.emplace_back(xi, eta, zeta);
        B.normal.push_back(J0.col(0).cross(J0.col(1)));
        B.volume += B.weight(p);
      }
  B.sqrtWeight = B.weight.cwiseSqrt();
  return basis;
}

}  // namespace

ElementReference makeElementReference(const ElementSize& size, const Mat3x16& E0, const Material& mat,
                                      const QuadratureOrder& q, ElementReferenceCache* cache,
                                      ElementFormulation formulation) {
  std::vector<long long> key;
  if (cache) {
    try {
      key = basisKey(size, E0, q);
      // The law's stiffness roots are shared too: same law and constants.
      key.push_back(static_cast<long long>(mat.law));
      key.push_back(static_cast<long long>(formulation));
      for (const double v : {mat.E, mat.nu}) {
        long long bits;
        std::memcpy(&bits, &v, sizeof bits);
        key.push_back(bits);
      }
      if (const ElementReference* same = cache->find(key, mat.rho)) {
        ElementReference ref = *same;
        ref.E0 = E0;
        return ref;
      }
    } catch (const std::overflow_error&) { key.clear(); }
  }
  ElementReference ref;
  ref.size = size;
  ref.E0 = E0;
  const double abt = size.a * size.b * size.t;
  ref.basis = buildBasis(size, E0, q);
  ref.volume = ref.basis->volume;
  // Also at the nodes and mid-edges, where fields are sampled (a zero or parallel reference
  // gradient at a node passes every Gauss point but makes the strains there NaN).
  for (double xi : {0.0, 0.5, 1.0})
    for (double eta : {0.0, 0.5, 1.0})
      for (double zeta : {-0.5, 0.0, 0.5}) {
        const double det = gradient(shapeFunctions(size, xi, eta, zeta), E0).determinant();
        if (!(det > 0)) throw InvertedElementError(-1, xi, eta, zeta, det);
      }
  if (!mat.isotropic()) {
    auto roots = std::make_shared<std::vector<Mat6>>();
    for (const Vec3& nrm : ref.basis->normal) {
      Eigen::LLT<Mat6> llt(mat.voigtStiffness(nrm));
      if (llt.info() != Eigen::Success)
        throw SceneError(std::string("the material law ") + Material::lawName(mat.law) +
                         " is not positive definite for E = " + formatNumber(mat.E) + ", nu = " + formatNumber(mat.nu));
      roots->push_back(llt.matrixL());
    }
    ref.stiffnessRoots = std::move(roots);
  }
  ref.scalarMass = scalarMassMatrix(size, E0, mat.rho, cache);
  // m_i = ∫ ρ S_i dV0 = Σ_j M̄_ij because Σ_j S_j (over position functions) reproduces 1 …
  // only for flat references; integrate directly instead.
  ref.massMoments.setZero();
  const GaussRule& mp = gaussRule01(6);
  const GaussRule& mz = gaussRule01(3);
  for (size_t i = 0; i < mp.x.size(); ++i)
    for (size_t j = 0; j < mp.x.size(); ++j)
      for (size_t k = 0; k < mz.x.size(); ++k) {
        ShapeValues sv = shapeFunctions(size, mp.x[i], mp.x[j], mz.x[k] - 0.5);
        double det = gradient(sv, E0).determinant();
        ref.massMoments += mp.w[i] * mp.w[j] * mz.w[k] * abt * det * mat.rho * sv.S;
      }
  ref.formulation = formulation;
  if (formulation != ElementFormulation::Paper)
    ref.assumed = std::make_shared<const AnsBasis>(
        makeAnsBasis(size, E0, mat, q, kAnsTiesThickness, formulation == ElementFormulation::AnsEas));
  if (cache && !key.empty()) cache->insert(std::move(key), mat.rho, ref);
  return ref;
}

Mat48 expandMass(const Mat16& Mbar) {
  Mat48 M = Mat48::Zero();
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int c = 0; c < 3; ++c) M(3 * i + c, 3 * j + c) = Mbar(i, j);
  return M;
}

}  // namespace ancf
