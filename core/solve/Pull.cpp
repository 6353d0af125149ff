// The pull's spring–damper point load (Pull.hpp): Q = Sᵀ [k (p − S e) − c S ė].
#include "Pull.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

Vec16 shapeAt(const Model& m, const PullLoad& p) {
  return shapeFunctions(m.mesh.elements[p.element].size, p.xi, p.eta, 0.0).S;
}

Vec3 combine(const Model& m, const PullLoad& p, const Vec16& S, const VecX& q) {
  const Mat3x16 E = m.mesh.gather(p.element, q);
  return E * S;
}

}  // namespace

Vec3 pullPoint(const Model& m, const PullLoad& p, const VecX& e) { return combine(m, p, shapeAt(m, p), e); }

Vec3 pullForceVector(const Model& m, const PullLoad& p, const VecX& e, const VecX* v) {
  const Vec16 S = shapeAt(m, p);
  Vec3 F = p.stiffness * (p.target - combine(m, p, S, e));
  if (v && p.damping != 0) F -= p.damping * combine(m, p, S, *v);
  return F;
}

void addPullForce(const Model& m, const PullLoad& p, const VecX& e, const VecX* v, VecX& Q) {
  const Vec16 S = shapeAt(m, p);
  const Vec3 F = pullForceVector(m, p, e, v);
  for (int i = 0; i < 16; ++i)
    for (int k = 0; k < 3; ++k) Q[m.mesh.globalDof(p.element, columnCoordinate(i, k))] += S[i] * F[k];
}

Mat48 pullShapeProduct(const Model& m, const PullLoad& p) {
  const Vec16 S = shapeAt(m, p);
  Mat48 A = Mat48::Zero();
  for (int a = 0; a < 16; ++a)
    for (int b = 0; b < 16; ++b)
      A.block<3, 3>(columnCoordinate(a), columnCoordinate(b)) = S[a] * S[b] * Mat3::Identity();
  return A;
}

void checkPull(const Model& m, const PullLoad& p) {
  const int ne = m.mesh.elementCount();
  if (p.element < 0 || p.element >= ne)
    throw std::invalid_argument("pull: element " + std::to_string(p.element) + " does not exist (the model has " +
                                std::to_string(ne) + " elements)");
  if (!(p.xi >= 0 && p.xi <= 1 && p.eta >= 0 && p.eta <= 1))
    throw std::invalid_argument("pull: the material point (xi, eta) must lie in [0, 1] x [0, 1]");
  if (!p.target.allFinite()) throw std::invalid_argument("pull: the target point is not finite");
  if (!(p.stiffness >= 0 && std::isfinite(p.stiffness) && p.damping >= 0 && std::isfinite(p.damping)))
    throw std::invalid_argument("pull: stiffness and damping must be finite and >= 0");
}

}  // namespace ancf
