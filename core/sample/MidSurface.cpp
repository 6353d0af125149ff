// Sampling of Eq. 9–10 and the strain/stress fields on the mid-surface.
#include "MidSurface.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "AssumedStrain.hpp"
#include "Format.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

/// ∂r/∂(x, y, z) = E ∂S as a coefficient-based product: for 3 × 16 × 3, Eigen's E * dS takes
/// its general (packed, blocked) product, which made up half the sampling time. Pictures
/// only: the solver keeps gradient(), whose rounding its results are pinned to.
Mat3 gradientAt(const ShapeValues& sv, const Mat3x16& E) { return E.lazyProduct(sv.dS); }

/// The form at a point where J = ∂r/∂(x, y, z) = gradientAt(sv, En).
FundamentalForm formFrom(const ShapeValues& sv, const Mat3x16& En, const Mat3& J) {
  FundamentalForm f;
  f.r = position(sv, En);
  f.rx = J.col(0);
  f.ry = J.col(1);
  f.rz = J.col(2);
  f.E = f.rx.dot(f.rx);
  f.F = f.rx.dot(f.ry);
  f.G = f.ry.dot(f.ry);
  return f;
}

/// The stress at (ξ, η) of a layer where the current gradient is J = gradientAt(sv, En): the strain
/// of the element's formulation, "paper" from F, "ans"/"ans-eas" from `assumed` (that layer's
/// AssumedLayerStrains, null for "paper").
MaterialPointStress stressFrom(const Material& mat, const ElementReference& ref, const Mat3& J, const ShapeValues& sv,
                               const AssumedLayerStrains* assumed, double xi, double eta) {
  const Mat3 J0 = gradientAt(sv, ref.E0);
  MaterialPointStress s;
  s.F = J * J0.inverse();
  s.greenStrain = assumed ? assumedGreenStrain(*assumed, xi, eta, J, J0) : ancf::greenStrain(s.F);
  s.pk2 = mat.secondPiolaKirchhoff(s.greenStrain, J0.col(0).cross(J0.col(1)));
  const double detF = s.F.determinant();
  if (!(detF > 0)) {
    // Cauchy stress σ = F S Fᵀ / det F is undefined where the material is inverted or
    // collapsed (det F ≤ 0): the documented marker is −1 (a von Mises stress is never negative).
    s.vonMises = kUndefinedStress;
    return s;
  }
  const Mat3 sigma = s.F * s.pk2 * s.F.transpose() / detF;
  const Mat3 dev = sigma - sigma.trace() / 3.0 * Mat3::Identity();
  s.vonMises = std::sqrt(1.5 * dev.squaredNorm());
  return s;
}

/// The weld key of a reference point: its coordinates in units of `quantum`.
struct WeldKey {
  long long x, y, z;
  bool operator==(const WeldKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct WeldHash {
  size_t operator()(const WeldKey& k) const {
    size_t h = std::hash<long long>()(k.x);
    h ^= std::hash<long long>()(k.y) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h ^= std::hash<long long>()(k.z) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  }
};

}  // namespace

FundamentalForm fundamentalForm(const ElementSize& size, const Mat3x16& En, double xi, double eta) {
  const ShapeValues sv = shapeFunctions(size, xi, eta, 0.0);
  return formFrom(sv, En, gradientAt(sv, En));
}

MaterialPointStress stressAt(const ElementReference& ref, const Material& mat, const Mat3x16& En, double xi, double eta,
                             double zeta) {
  const ShapeValues sv = shapeFunctions(ref.size, xi, eta, zeta);
  if (!ref.assumed) return stressFrom(mat, ref, gradientAt(sv, En), sv, nullptr, xi, eta);
  const AssumedLayerStrains layer = assumedLayerStrains(ref, En, zeta);
  return stressFrom(mat, ref, gradientAt(sv, En), sv, &layer, xi, eta);
}

MaterialPointStress stressAt(const Model& m, const VecX& e, int el, double xi, double eta, double zeta) {
  return stressAt(m.elements[el], m.material, m.mesh.gather(el, e), xi, eta, zeta);
}

void requireFinite(const SampledSurface& s) {
  for (size_t i = 0; i < s.points.size(); ++i)
    if (!std::isfinite(s.points[i]))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the sampled surface has a NaN or Inf position (point " + std::to_string(i / 3) +
                               "): the coordinates are beyond what double precision can sample");
  for (size_t f = 0; f < s.fields.size(); ++f)
    for (size_t i = 0; i < s.fields[f].size(); ++i)
      if (!std::isfinite(s.fields[f][i]))
        throw NumericalError(NumericalError::Kind::NotFinite,
                             "the field " + s.fieldNames[f] + " is NaN or Inf at sampled point " + std::to_string(i) +
                                 " (element " + std::to_string(s.sourceElement.at(i)) + ", xi = " +
                                 formatNumber(s.sourceXi.at(i)) + ", eta = " + formatNumber(s.sourceEta.at(i)) +
                                 "): the coordinates are beyond what double precision can sample");
}

const std::vector<std::string>& surfaceFieldNames() {
  static const std::vector<std::string> names = {"E",         "F",           "G",         "norm_rx",   "norm_ry",
                                                 "norm_rz",   "rx_dot_ry",   "ry_dot_rz", "rx_dot_rz", "strain_xx",
                                                 "strain_yy", "strain_zz",   "strain_xy", "strain_yz", "strain_xz",
                                                 "von_mises", "displacement"};
  return names;
}

const std::vector<double>& SampledSurface::field(const std::string& name) const {
  for (size_t i = 0; i < fieldNames.size(); ++i)
    if (fieldNames[i] == name) return fields[i];
  throw std::out_of_range("no sampled field named \"" + name + "\"");
}

SampledSurface sampleMidSurface(const Model& m, const VecX& e, int n, double zeta, double faceScale) {
  if (n < 2) throw std::invalid_argument("sampling needs at least 2 points per edge");
  SampledSurface out;
  out.fieldNames = surfaceFieldNames();
  const size_t nf = out.fieldNames.size();
  out.fields.assign(nf, {});
  std::vector<int> count;
  const double quantum = 1e-7 * m.mesh.lengthScale();
  // Points shared by elements are welded by their reference position (one hash lookup each).
  std::unordered_map<WeldKey, int, WeldHash> weld;
  weld.reserve(static_cast<size_t>(m.mesh.elementCount()) * n * n);
  std::vector<double> values(nf);
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const ElementReference& ref = m.elements[el];
    const Mat3x16 En = m.mesh.gather(el, e);
    AssumedLayerStrains layer;  // "ans", "ans-eas": the tied strains and α of the element on ζ
    if (ref.assumed) layer = assumedLayerStrains(ref, En, zeta);
    std::vector<int> ids(n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double xi = double(i) / (n - 1), eta = double(j) / (n - 1);
        // The shape functions once on the mid-surface and once on the layer ζ (the same when ζ = 0).
        const ShapeValues sv0 = shapeFunctions(ref.size, xi, eta, 0.0);
        const ShapeValues svz = zeta == 0.0 ? sv0 : shapeFunctions(ref.size, xi, eta, zeta);
        Vec3 X0 = position(sv0, ref.E0);
        Vec3 offset = Vec3::Zero();  // of the face layer from the mid-surface, current
        if (faceScale > 0) {
          X0 += faceScale * (position(svz, ref.E0) - X0);
          offset = faceScale * (position(svz, En) - position(sv0, En));
        }
        const WeldKey key{std::llround(X0.x() / quantum), std::llround(X0.y() / quantum), std::llround(X0.z() / quantum)};
        const Mat3 J = gradientAt(sv0, En);
        FundamentalForm f = formFrom(sv0, En, J);
        f.r += offset;
        const MaterialPointStress s = stressFrom(m.material, ref, zeta == 0.0 ? J : gradientAt(svz, En), svz,
                                                 ref.assumed ? &layer : nullptr, xi, eta);
        const Mat3& eps = s.greenStrain;
        values = {f.E,
                  f.F,
                  f.G,
                  f.rx.norm(),
                  f.ry.norm(),
                  f.rz.norm(),
                  f.rx.dot(f.ry),
                  f.ry.dot(f.rz),
                  f.rx.dot(f.rz),
                  eps(0, 0),
                  eps(1, 1),
                  eps(2, 2),
                  eps(0, 1),
                  eps(1, 2),
                  eps(0, 2),
                  s.vonMises,
                  (f.r - X0).norm()};
        auto it = weld.find(key);
        int id;
        if (it == weld.end()) {
          id = out.pointCount();
          weld.emplace(key, id);
          out.points.insert(out.points.end(), {f.r.x(), f.r.y(), f.r.z()});
          for (size_t k = 0; k < nf; ++k) out.fields[k].push_back(values[k]);
          count.push_back(1);
          out.sourceElement.push_back(el);
          out.sourceXi.push_back(xi);
          out.sourceEta.push_back(eta);
        } else {
          id = it->second;
          for (size_t k = 0; k < nf; ++k) out.fields[k][id] += values[k];
          ++count[id];
        }
        ids[i + n * j] = id;
      }
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const int a = ids[i + n * j], b = ids[i + 1 + n * j], c = ids[i + 1 + n * (j + 1)], d = ids[i + n * (j + 1)];
        out.triangles.insert(out.triangles.end(), {a, b, c, a, c, d});
      }
  }
  for (size_t k = 0; k < nf; ++k)
    for (int p = 0; p < out.pointCount(); ++p) out.fields[k][p] /= count[p];
  return out;
}

}  // namespace ancf
