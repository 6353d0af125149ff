// Curved meshes from a parametric surface (docs/element.md#curved-meshes): the nodal
// coordinates [r, r_x, r_y, r_z] of Mikkola & Shabana (2000), Eq. 2, taken from the surface
// exactly, r_x = ∂r/∂x, r_y = ∂r/∂y with x, y proportional to the parameters, r_z the normal.
#include "ParametricMesh.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "Errors.hpp"

namespace ancf {

double patchParameter(double from, double to, int i, int n) { return i == n ? to : from + (to - from) * i / n; }

Mesh patchMesh(int nx, int ny, const ElementSize& size, const std::function<NodalCoordinates(int i, int j)>& node) {
  if (nx < 1 || ny < 1)
    throw SceneError("a patch needs at least 1 × 1 elements, not " + std::to_string(nx) + " × " + std::to_string(ny));
  Mesh m;
  m.nodes.reserve(static_cast<size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.push_back(node(i, j).array() + 0.0);  // + 0: no −0, as JSON gives
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int A = i + (nx + 1) * j;
      m.elements.push_back({{A, A + 1, A + nx + 2, A + nx + 1}, size});
    }
  return m;
}

namespace {

NodalCoordinates nodal(const Vec3& r, const Vec3& rx, const Vec3& ry, const Vec3& rz) {
  NodalCoordinates n;
  n << r, rx, ry, rz;
  return n;
}

/// cos and sin of the angle of node i of n on [from, to] [°]: exact at the range's ends and at a
/// half turn where these are multiples of 90° (ParametricMesh.hpp).
struct CosSin {
  double c, s;
};
CosSin nodeCosSin(double from, double to, int i, int n) {
  const double deg = patchParameter(from, to, i, n);
  if ((i == 0 || i == n || std::abs(deg) == 180) && std::fmod(deg, 90) == 0) {
    static constexpr CosSin kQuarter[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    return kQuarter[((static_cast<long>(deg / 90) % 4) + 4) % 4];
  }
  constexpr double kRad = std::numbers::pi / 180;
  const double rad = patchParameter(from * kRad, to * kRad, i, n);
  return {std::cos(rad), std::sin(rad)};
}

void requireCounts(int nx, int ny) {
  if (nx < 1 || ny < 1)
    throw SceneError("a curved mesh needs at least 1 × 1 elements, not " + std::to_string(nx) + " × " +
                     std::to_string(ny));
}

}  // namespace

Mesh parametricMesh(const SurfaceMap& r, const SurfaceMap& dr_du, const SurfaceMap& dr_dv, std::array<double, 2> u,
                    std::array<double, 2> v, int nu, int nv, double t, std::array<double, 2> scale) {
  requireCounts(nu, nv);
  if (!(u[1] != u[0]) || !(v[1] != v[0])) throw SceneError("a parametric mesh needs u and v ranges of nonzero length");
  if (!(scale[0] >= 0) || !(scale[1] >= 0)) throw SceneError("the scales s_u, s_v must be ≥ 0 (0: from the surface)");
  const double uc = (u[0] + u[1]) / 2, vc = (v[0] + v[1]) / 2;
  const double su = scale[0] > 0 ? scale[0] : dr_du(uc, vc).norm();
  const double sv = scale[1] > 0 ? scale[1] : dr_dv(uc, vc).norm();
  if (!(su > 0 && sv > 0 && std::isfinite(su) && std::isfinite(sv)))
    throw SceneError("the surface has no tangent at the centre of its parameter range (|∂r/∂u| or |∂r/∂v| is 0)");
  const ElementSize size{std::abs(su * (u[1] - u[0]) / nu), std::abs(sv * (v[1] - v[0]) / nv), t};
  return patchMesh(nu, nv, size, [&](int i, int j) {
    const double ui = patchParameter(u[0], u[1], i, nu), vj = patchParameter(v[0], v[1], j, nv);
    const Vec3 rx = dr_du(ui, vj) / su, ry = dr_dv(ui, vj) / sv, n = rx.cross(ry);
    if (!(n.norm() > 0) || !n.allFinite())
      throw SceneError("the surface is singular at node (" + std::to_string(i) + ", " + std::to_string(j) +
                       "): ∂r/∂u × ∂r/∂v = 0");
    return nodal(r(ui, vj), rx, ry, n.normalized());
  });
}

Mesh cylinderMesh(double radius, double length, double angle, int nx, int ny, double t) {
  requireCounts(nx, ny);
  const double arc = radius * (angle * std::numbers::pi / 180);
  return patchMesh(nx, ny, {arc / nx, length / ny, t}, [&](int i, int j) {
    const auto [c, s] = nodeCosSin(0, angle, i, nx);
    const double z = patchParameter(0, length, j, ny);
    return nodal(Vec3(radius * c, radius * s, z), Vec3(-s, c, 0), Vec3(0, 0, 1), Vec3(c, s, 0));
  });
}

Mesh sphereMesh(double radius, std::array<double, 2> longitude, std::array<double, 2> latitude, int nx, int ny, double t) {
  requireCounts(nx, ny);
  constexpr double kRad = std::numbers::pi / 180;
  const double a = radius * (longitude[1] * kRad - longitude[0] * kRad) / nx;
  const double b = radius * (latitude[1] * kRad - latitude[0] * kRad) / ny;
  return patchMesh(nx, ny, {a, b, t}, [&](int i, int j) {
    const auto [cl, sl] = nodeCosSin(longitude[0], longitude[1], i, nx);
    const auto [cb, sb] = nodeCosSin(latitude[0], latitude[1], j, ny);
    return nodal(Vec3(radius * cb * cl, radius * cb * sl, radius * sb), Vec3(-cb * sl, cb * cl, 0),
                 Vec3(-sb * cl, -sb * sl, cb), Vec3(cb * cl, cb * sl, sb));
  });
}

Mesh annulusMesh(double inner, double outer, double angle, int nx, int ny, double t) {
  requireCounts(nx, ny);
  const double R0 = (inner + outer) / 2;
  return patchMesh(nx, ny, {(outer - inner) / nx, R0 * (angle * std::numbers::pi / 180) / ny, t}, [&](int i, int j) {
    const double R = patchParameter(inner, outer, i, nx);
    const auto [c, s] = nodeCosSin(0, angle, j, ny);
    return nodal(Vec3(R * c, R * s, 0), Vec3(c, s, 0), Vec3(-R / R0 * s, R / R0 * c, 0), Vec3(0, 0, 1));
  });
}

}  // namespace ancf
