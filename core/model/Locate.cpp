// Gauss–Newton on |r0(ξ, η) − X|² over [0, 1]² per element (Locate.hpp).
#include "Locate.hpp"

#include <algorithm>
#include <cmath>

#include "ShapeFunctions.hpp"

namespace ancf {

std::optional<MaterialPoint> locateOnMidSurface(const Mesh& mesh, const Vec3& X, double tolerance) {
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const Mat3x16 E0 = mesh.referenceOf(el);
    const ElementSize& s = mesh.elements[el].size;
    // Skip elements whose nodes are all farther than a side (plus tolerance) from X.
    double nearest = 1e300;
    for (int j = 0; j < 4; ++j) nearest = std::min(nearest, (E0.col(nodalColumn(j, 0)) - X).norm());
    if (nearest > std::max(s.a, s.b) * 1.5 + tolerance) continue;
    double xi = 0.5, eta = 0.5;
    for (int it = 0; it < 30; ++it) {
      const ShapeValues sv = shapeFunctions(s, xi, eta, 0.0);
      const Vec3 r = E0 * sv.S;
      const Mat3 J = E0 * sv.dS;  // columns ∂r/∂x, ∂r/∂y, ∂r/∂z
      Eigen::Matrix<double, 3, 2> D;
      D.col(0) = s.a * J.col(0);  // ∂r/∂ξ
      D.col(1) = s.b * J.col(1);  // ∂r/∂η
      const Eigen::Vector2d step = (D.transpose() * D).ldlt().solve(D.transpose() * (X - r));
      const double nx = std::clamp(xi + step(0), 0.0, 1.0), ny = std::clamp(eta + step(1), 0.0, 1.0);
      const bool done = std::abs(nx - xi) + std::abs(ny - eta) < 1e-15;
      xi = nx, eta = ny;
      if (done) break;
    }
    const ShapeValues sv = shapeFunctions(s, xi, eta, 0.0);
    if ((E0 * sv.S - X).norm() <= tolerance) return MaterialPoint{el, xi, eta};
  }
  return std::nullopt;
}

}  // namespace ancf
