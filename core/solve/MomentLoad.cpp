// The moment load of MomentLoad.hpp: Q = ∫ (∂S/∂z)ᵀ (m × d)/|d_⊥|² ds0 with d = r_z, and its
// Jacobian ∂Q/∂e = ∫ (∂S/∂z)(∂S/∂z)ᵀ ⊗ H ds0, H = [m]×/|d_⊥|² − 2 (m × d) d_⊥ᵀ/|d_⊥|⁴
// (docs/verification.md, "The moment load").
#include "MomentLoad.hpp"

#include <cmath>

#include "Errors.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

EdgePoint edgePoint(int edge, double u) {
  switch (edge) {
    case 0: return {u, 0, 0};
    case 1: return {1, u, 1};
    case 2: return {1 - u, 1, 0};
    default: return {0, 1 - u, 1};
  }
}

void momentLoad(const ElementReference& ref, int edge, const Vec3& m, const Mat3x16& E, Vec48& Q, Mat48* dQde) {
  Q.setZero();
  if (dQde) dQde->setZero();
  const double M = m.norm();
  if (M == 0) return;
  const Vec3 axis = m / M;
  Mat3 skewM;
  skewM << 0, -m.z(), m.y(), m.z(), 0, -m.x(), -m.y(), m.x(), 0;
  const GaussRule& g = gaussRule01(6);
  for (size_t k = 0; k < g.x.size(); ++k) {
    const EdgePoint p = edgePoint(edge, g.x[k]);
    const ShapeValues sv = shapeFunctions(ref.size, p.xi, p.eta, 0.0);
    const Mat3 J0 = gradient(sv, ref.E0);
    const double ds0 = g.w[k] * (p.dir == 0 ? ref.size.a : ref.size.b) * J0.col(p.dir).norm();
    const Vec3 d = gradient(sv, E).col(2);  // r_z at the edge point
    const Vec3 dPerp = d - axis.dot(d) * axis;
    const double q = dPerp.squaredNorm();
    if (!(q > 1e-24 * std::max(1.0, d.squaredNorm())))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "a moment load's fibre r_z is parallel to its axis: the rotation it works on is undefined");
    const Vec3 md = m.cross(d);
    const Vec3 f = ds0 * md / q;  // ∂(M θ ds0)/∂d
    for (int a = 0; a < 16; ++a) {
      const double za = sv.dS(a, 2);
      if (za != 0) Q.segment<3>(columnCoordinate(a)) += za * f;
    }
    if (!dQde) continue;
    const Mat3 H = ds0 * (skewM / q - 2.0 * md * dPerp.transpose() / (q * q));
    for (int a = 0; a < 16; ++a) {
      const double za = sv.dS(a, 2);
      if (za == 0) continue;
      for (int b = 0; b < 16; ++b) {
        const double zb = sv.dS(b, 2);
        if (zb != 0) dQde->block<3, 3>(columnCoordinate(a), columnCoordinate(b)) += za * zb * H;
      }
    }
  }
}

}  // namespace ancf
