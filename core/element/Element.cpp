// Mikkola & Shabana 2000: mass (Eq. 11–13), elastic force (Eq. 14–17) in the continuum form
// Q_k = ∫ P : ∂F/∂e dV0 with P = F S (first Piola–Kirchhoff), and its tangent
// K = ∂Q_k/∂e, material plus geometric parts, in 3×3 blocks per pair of shape functions (see
// elasticTerms); the paper's K1..K6 of Eq. 19 is the same derivative written with b_i matrices.
#include "Element.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "Errors.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

struct MassKey {
  double a, b, t, rho;
  bool operator<(const MassKey& o) const {
    return std::tie(a, b, t, rho) < std::tie(o.a, o.b, o.t, o.rho);
  }
};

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

std::shared_ptr<const Mat16> scalarMassMatrix(const ElementSize& size, const Mat3x16& E0,
                                              double rho) {
  static std::mutex mutex;
  static std::map<MassKey, std::shared_ptr<const Mat16>> cache;
  MassKey key{size.a, size.b, size.t, rho};
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) {
      // Valid only for references with det J0 = 1; check at the element centre and corners.
      bool unit = true;
      for (double xi : {0.0, 0.5, 1.0})
        for (double eta : {0.0, 0.5, 1.0}) {
          ShapeValues sv = shapeFunctions(size, xi, eta, 0.25);
          if (std::abs(gradient(sv, E0).determinant() - 1.0) > 1e-12) unit = false;
        }
      if (unit) return it->second;
    }
  }
  bool unitDet = false;
  auto M = std::make_shared<const Mat16>(integrateMass(size, E0, rho, &unitDet));
  if (unitDet) {
    std::lock_guard<std::mutex> lock(mutex);
    cache.emplace(key, M);
  }
  return M;
}

Mat3 referenceJacobian(const ElementReference& ref, double xi, double eta, double zeta) {
  return gradient(shapeFunctions(ref.size, xi, eta, zeta), ref.E0);
}

ElementReference makeElementReference(const ElementSize& size, const Mat3x16& E0,
                                      const Material& mat, const QuadratureOrder& q) {
  ElementReference ref;
  ref.size = size;
  ref.E0 = E0;
  const GaussRule& gp = gaussRule01(q.inPlane);
  const GaussRule& gz = gaussRule01(q.thickness);
  const double abt = size.a * size.b * size.t;
  for (size_t i = 0; i < gp.x.size(); ++i)
    for (size_t j = 0; j < gp.x.size(); ++j)
      for (size_t k = 0; k < gz.x.size(); ++k) {
        const double xi = gp.x[i], eta = gp.x[j], zeta = gz.x[k] - 0.5;
        ShapeValues sv = shapeFunctions(size, xi, eta, zeta);
        Mat3 J0 = gradient(sv, E0);
        double det = J0.determinant();
        if (!(det > 0)) throw InvertedElementError(-1, xi, eta, zeta, det);
        QuadraturePoint p;
        p.G = sv.dS * J0.inverse();
        p.weight = gp.w[i] * gp.w[j] * gz.w[k] * abt * det;
        p.xi = xi;
        p.eta = eta;
        p.zeta = zeta;
        ref.points.push_back(p);
        ref.volume += p.weight;
      }
  // Also at the nodes and mid-edges, where fields are sampled (a zero or parallel reference
  // gradient at a node passes every Gauss point but makes the strains there NaN).
  for (double xi : {0.0, 0.5, 1.0})
    for (double eta : {0.0, 0.5, 1.0})
      for (double zeta : {-0.5, 0.0, 0.5}) {
        const double det = gradient(shapeFunctions(size, xi, eta, zeta), E0).determinant();
        if (!(det > 0)) throw InvertedElementError(-1, xi, eta, zeta, det);
      }
  ref.scalarMass = scalarMassMatrix(size, E0, mat.rho);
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
  return ref;
}

Mat48 expandMass(const Mat16& Mbar) {
  Mat48 M = Mat48::Zero();
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int c = 0; c < 3; ++c) M(3 * i + c, 3 * j + c) = Mbar(i, j);
  return M;
}

void elasticTerms(const ElementReference& ref, const Material& mat, const Mat3x16& E,
                  double* U, Vec48* Q, Mat48* K, int elementId, InversionCount* inversions) {
  const double lam = mat.lambda(), mu = mat.mu();
  double energy = 0;
  Mat3x16 Qm = Mat3x16::Zero();
  if (K) K->setZero();
  for (const QuadraturePoint& p : ref.points) {
    const Mat3 F = E * p.G;
    const double detF = F.determinant();
    if (!std::isfinite(detF))  // overflow (coordinates or E near double's limits), not an inversion
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the deformation gradient of element " + std::to_string(elementId) +
                               " is NaN or Inf: the coordinates are beyond what double precision can evaluate");
    if (!(detF > 0)) {
      if (!inversions) throw InvertedElementError(elementId, p.xi, p.eta, p.zeta, detF);
      inversions->add(elementId, p.xi, p.eta, p.zeta, detF);
    }
    const Mat3 eps = 0.5 * (F.transpose() * F - Mat3::Identity());
    const double tr = eps.trace();
    const Mat3 S = mat.secondPiolaKirchhoff(eps);
    const double w = p.weight;
    if (U) energy += w * (0.5 * lam * tr * tr + mu * eps.squaredNorm());
    if (Q) Qm.noalias() += w * (F * S) * p.G.transpose();
    if (K) {
      // With g_k = row k of G and h_k = F g_k, the 3×3 block (k, l) of the tangent is
      //   λ h_k h_lᵀ + μ h_l h_kᵀ + μ (g_k·g_l) F Fᵀ   (material part, isotropic SVK)
      //   + (g_kᵀ S g_l) I                           (geometric part).
      const Mat3x16 H = F * p.G.transpose();
      const Mat16 GG = p.G * p.G.transpose();
      const Mat16 GSG = p.G * S * p.G.transpose();
      const Mat3 FFt = mu * F * F.transpose();
      const Mat3x16 Hl = (w * lam) * H, Hm = (w * mu) * H;
      for (int l = 0; l < 16; ++l)
        for (int k = 0; k <= l; ++k) {
          Mat3 blk = Hl.col(k) * H.col(l).transpose() + Hm.col(l) * H.col(k).transpose() + (w * GG(k, l)) * FFt;
          blk.diagonal().array() += w * GSG(k, l);
          K->block<3, 3>(3 * k, 3 * l) += blk;
        }
    }
  }
  if (U) *U = energy;
  if (Q) *Q = asVector(Qm);
  if (K) {
    for (int l = 0; l < 16; ++l)
      for (int k = 0; k < l; ++k) K->block<3, 3>(3 * l, 3 * k) = K->block<3, 3>(3 * k, 3 * l).transpose();
  }
}

Vec48 tangentTimes(const ElementReference& ref, const Material& mat, const Mat3x16& E,
                   const Mat3x16& V) {
  Mat3x16 R = Mat3x16::Zero();
  for (const QuadraturePoint& p : ref.points) {
    const Mat3 F = E * p.G;
    const Mat3 dF = V * p.G;
    const Mat3 eps = 0.5 * (F.transpose() * F - Mat3::Identity());
    const Mat3 S = mat.secondPiolaKirchhoff(eps);
    const Mat3 FtdF = F.transpose() * dF;
    const Mat3 deps = 0.5 * (FtdF + FtdF.transpose());
    const Mat3 dS = mat.secondPiolaKirchhoff(deps);  // S is linear in ε
    R.noalias() += p.weight * (dF * S + F * dS) * p.G.transpose();
  }
  return asVector(R);
}

}  // namespace ancf
