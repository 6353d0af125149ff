// Curved meshes (core/model/ParametricMesh, mesh.kind = "cylinder", "sphere", "annulus"): every
// node on its surface, r_x and r_y the surface's derivatives scaled by the element size (checked
// against central differences of r), r_z the unit normal, the element's cubic interpolation
// between nodes close to the surface (which only holds where shared nodes carry consistent
// gradients), the kinds equal to the general parametricMesh of the same surface, and the scene
// errors with their JSON paths.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "SceneProblems.hpp"
#include "ParametricMesh.hpp"
#include "Scene.hpp"
#include "ShapeFunctions.hpp"

using namespace ancf;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// A surface with the maps from element coordinates: node (i, j) at u(i), v(j).
struct Surface {
  SurfaceMap r;
  std::function<double(int)> u, v;
  double su, sv;  ///< element length per unit of u, v
};

/// Nodes on r, gradients = central differences of r / s, r_z = unit normal of r_x × r_y.
void expectOnSurface(const Mesh& m, int nx, int ny, const Surface& s, double length) {
  ASSERT_EQ(m.nodeCount(), (nx + 1) * (ny + 1));
  ASSERT_EQ(m.elementCount(), nx * ny);
  const double h = 1e-6;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const NodalCoordinates& n = m.nodes[i + (nx + 1) * j];
      const double u = s.u(i), v = s.v(j);
      EXPECT_LT((n.segment<3>(0) - s.r(u, v)).norm(), 1e-14 * length) << i << ", " << j;
      const Vec3 ru = (s.r(u + h, v) - s.r(u - h, v)) / (2 * h), rv = (s.r(u, v + h) - s.r(u, v - h)) / (2 * h);
      EXPECT_LT((n.segment<3>(3) - ru / s.su).norm(), 1e-8) << i << ", " << j;
      EXPECT_LT((n.segment<3>(6) - rv / s.sv).norm(), 1e-8) << i << ", " << j;
      const Vec3 rx = n.segment<3>(3), ry = n.segment<3>(6), rz = n.segment<3>(9);
      EXPECT_NEAR(rz.norm(), 1, 1e-15);
      EXPECT_LT((rz - rx.cross(ry).normalized()).norm(), 1e-15);
    }
}

/// The element's interpolation at interior points lies within `tol` of the surface, per the
/// distance function `off` (0 on the surface): wrong gradient scaling (r_x a ≠ ∂r/∂ξ) shows here.
void expectInterpolationNearSurface(const Mesh& m, const std::function<double(const Vec3&)>& off, double tol) {
  for (int el = 0; el < m.elementCount(); ++el)
    for (double xi : {0.25, 0.5, 0.75})
      for (double eta : {0.3, 0.5}) {
        const Vec3 p = position(shapeFunctions(m.elements[el].size, xi, eta, 0), m.referenceOf(el));
        EXPECT_LT(std::abs(off(p)), tol) << "element " << el << " at " << xi << ", " << eta;
      }
}

void expectSameMesh(const Mesh& a, const Mesh& b, double tol) {
  ASSERT_EQ(a.nodeCount(), b.nodeCount());
  ASSERT_EQ(a.elementCount(), b.elementCount());
  for (int n = 0; n < a.nodeCount(); ++n) EXPECT_LE((a.nodes[n] - b.nodes[n]).cwiseAbs().maxCoeff(), tol) << n;
  for (int e = 0; e < a.elementCount(); ++e) {
    EXPECT_EQ(a.elements[e].nodes, b.elements[e].nodes);
    EXPECT_NEAR(a.elements[e].size.a, b.elements[e].size.a, tol);
    EXPECT_NEAR(a.elements[e].size.b, b.elements[e].size.b, tol);
    EXPECT_EQ(a.elements[e].size.t, b.elements[e].size.t);
  }
}

}  // namespace

TEST(ParametricMesh, CylinderNodesGradientsNormalAndInterpolation) {
  const double R = 2.5, L = 4, angle = 120;
  const int nx = 6, ny = 3;
  const Mesh m = cylinderMesh(R, L, angle, nx, ny, 0.01);
  const auto r = [&](double phi, double z) { return Vec3(R * std::cos(phi), R * std::sin(phi), z); };
  expectOnSurface(m, nx, ny, {r, [&](int i) { return angle * kDeg * i / nx; }, [&](int j) { return L * j / ny; }, R, 1},
                  R);
  EXPECT_NEAR(m.elements[0].size.a, R * angle * kDeg / nx, 1e-15);  // the arc
  EXPECT_NEAR(m.elements[0].size.b, L / ny, 1e-15);
  // Outward normal: r_z = e_r.
  EXPECT_LT((m.nodes[1].segment<3>(9) - m.nodes[1].segment<3>(0) / R).norm(), 1e-15);
  expectInterpolationNearSurface(
      m, [&](const Vec3& p) { return std::hypot(p.x(), p.y()) - R; }, 2e-4 * R);
  expectSameMesh(m,
                 parametricMesh(
                     r, [&](double phi, double) { return Vec3(-R * std::sin(phi), R * std::cos(phi), 0); },
                     [](double, double) { return Vec3(0, 0, 1); }, {0, angle * kDeg}, {0, L}, nx, ny, 0.01),
                 1e-14 * R);
}

TEST(ParametricMesh, SphereNodesGradientsNormalAndInterpolation) {
  const double R = 10;
  const std::array<double, 2> lon{-30, 90}, lat{10, 72};
  const int nx = 8, ny = 5;
  const Mesh m = sphereMesh(R, lon, lat, nx, ny, 0.04);
  const auto r = [&](double l, double b) {
    return Vec3(R * std::cos(b) * std::cos(l), R * std::cos(b) * std::sin(l), R * std::sin(b));
  };
  const auto at = [](std::array<double, 2> range, int n) {
    return [=](int i) { return (range[0] + (range[1] - range[0]) * i / n) * kDeg; };
  };
  expectOnSurface(m, nx, ny, {r, at(lon, nx), at(lat, ny), R, R}, R);
  EXPECT_NEAR(m.elements[0].size.a, R * 120 * kDeg / nx, 1e-14);
  EXPECT_NEAR(m.elements[0].size.b, R * 62 * kDeg / ny, 1e-14);
  for (const NodalCoordinates& n : m.nodes) EXPECT_LT((n.segment<3>(9) - n.segment<3>(0) / R).norm(), 1e-15);
  // The last longitude (90°) is exact: x = 0 to the bit, as a symmetry plane needs.
  for (int j = 0; j <= ny; ++j) EXPECT_EQ(m.nodes[nx + (nx + 1) * j](0), 0.0);
  expectInterpolationNearSurface(
      m, [&](const Vec3& p) { return p.norm() - R; }, 1e-4 * R);
  const auto ru = [&](double l, double b) {
    return Vec3(-R * std::cos(b) * std::sin(l), R * std::cos(b) * std::cos(l), 0);
  };
  const auto rv = [&](double l, double b) {
    return Vec3(-R * std::sin(b) * std::cos(l), -R * std::sin(b) * std::sin(l), R * std::cos(b));
  };
  expectSameMesh(
      m, parametricMesh(r, ru, rv, {lon[0] * kDeg, lon[1] * kDeg}, {lat[0] * kDeg, lat[1] * kDeg}, nx, ny, 0.04, {R, R}),
      1e-14 * R);
}

TEST(ParametricMesh, AnnulusNodesGradientsNormalSlitAndInterpolation) {
  const double Ri = 6, Ro = 10, R0 = 8;
  const int nx = 4, ny = 32;
  const Mesh m = annulusMesh(Ri, Ro, 360, nx, ny, 0.03);
  const auto r = [](double R, double phi) { return Vec3(R * std::cos(phi), R * std::sin(phi), 0); };
  expectOnSurface(
      m, nx, ny,
      {r, [&](int i) { return Ri + (Ro - Ri) * i / nx; }, [&](int j) { return 2 * std::numbers::pi * j / ny; }, 1, R0},
      Ro);
  EXPECT_EQ(m.elements[0].size.a, 1.0);
  EXPECT_NEAR(m.elements[0].size.b, R0 * 2 * std::numbers::pi / ny, 1e-15);
  // The slit: rows j = 0 and j = ny are distinct nodes with the same coordinates to the bit.
  for (int i = 0; i <= nx; ++i) EXPECT_EQ(m.nodes[i], m.nodes[i + (nx + 1) * ny]);
  expectInterpolationNearSurface(
      m, [&](const Vec3& p) { return std::abs(p.z()) + std::max(0.0, Ri - std::hypot(p.x(), p.y())); }, 1e-15);
  // Circumferential interpolation stays on the circle of its radius (r_y = (R/R0) e_φ is right).
  for (int el : {0, 5, 31})
    for (double eta : {0.25, 0.5}) {
      const Vec3 p = position(shapeFunctions(m.elements[el].size, 0, eta, 0), m.referenceOf(el));
      EXPECT_NEAR(std::hypot(p.x(), p.y()), Ri + (Ro - Ri) * (el % nx) / nx, 1e-4);
    }
  expectSameMesh(m,
                 parametricMesh(
                     r, [](double, double phi) { return Vec3(std::cos(phi), std::sin(phi), 0); },
                     [](double R, double phi) { return Vec3(-R * std::sin(phi), R * std::cos(phi), 0); }, {Ri, Ro},
                     {0, 2 * std::numbers::pi}, nx, ny, 0.03),
                 1e-14 * Ro);
}

TEST(ParametricMesh, RejectsBadCountsRangesAndSingularSurfaces) {
  const SurfaceMap plane = [](double u, double v) { return Vec3(u, v, 0); };
  const SurfaceMap ex = [](double, double) { return Vec3(1, 0, 0); }, ey = [](double, double) { return Vec3(0, 1, 0); };
  EXPECT_THROW(parametricMesh(plane, ex, ey, {0, 1}, {0, 1}, 0, 1, 0.01), SceneError);
  EXPECT_THROW(parametricMesh(plane, ex, ey, {0, 0}, {0, 1}, 1, 1, 0.01), SceneError);
  EXPECT_THROW(parametricMesh(plane, ex, ex, {0, 1}, {0, 1}, 1, 1, 0.01), SceneError);  // r_u × r_v = 0
  EXPECT_THROW(cylinderMesh(1, 1, 90, 1, 0, 0.01), SceneError);
  // The flat case equals the grid.
  expectSameMesh(parametricMesh(plane, ex, ey, {0, 0.6}, {0, 0.4}, 3, 2, 0.01), gridMesh(3, 2, 0.6, 0.4, 0.01), 1e-15);
}

namespace {

Json curvedScene(const Json& mesh) {
  Json j = Json::parse(R"({"version": 1, "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
                           "analysis": {"kind": "static", "steps": 1}})");
  j["mesh"] = mesh;
  return j;
}

using ancf::test::problems;

}  // namespace

TEST(ParametricMeshScene, KindsBuildTheirMeshes) {
  const Scene c = sceneFromJson(
      curvedScene({{"kind", "cylinder"}, {"radius", 2}, {"length", 3}, {"nx", 4}, {"ny", 2}, {"thickness", 0.01}}),
      "c.json", {});
  expectSameMesh(c.model.mesh, cylinderMesh(2, 3, 360, 4, 2, 0.01), 0);
  const Scene s = sceneFromJson(curvedScene({{"kind", "sphere"},
                                             {"radius", 10},
                                             {"longitude", {0, 90}},
                                             {"latitude", {0, 72}},
                                             {"nx", 3},
                                             {"ny", 2},
                                             {"thickness", 0.04}}),
                                "s.json", {});
  expectSameMesh(s.model.mesh, sphereMesh(10, {0, 90}, {0, 72}, 3, 2, 0.04), 0);
  const Scene a = sceneFromJson(curvedScene({{"kind", "annulus"},
                                             {"inner_radius", 6},
                                             {"outer_radius", 10},
                                             {"angle", 90},
                                             {"nx", 2},
                                             {"ny", 3},
                                             {"thickness", 0.03}}),
                                "a.json", {"mesh.nx=3"});
  expectSameMesh(a.model.mesh, annulusMesh(6, 10, 90, 3, 3, 0.03), 0);
}

TEST(ParametricMeshScene, ErrorsNameTheirJsonPaths) {
  EXPECT_EQ(
      problems(curvedScene(
          {{"kind", "cylinder"}, {"radius", 0}, {"length", 3}, {"angle", 400}, {"nx", 0}, {"ny", 2}, {"thickness", 0.01}})),
      (std::vector<std::string>{"mesh.angle: expected a number in (0, 360], got 400",
                                "mesh.nx: expected an integer ≥ 1, got 0",
                                "mesh.radius: expected a number > 0, got 0"}));
  EXPECT_EQ(
      problems(curvedScene(
          {{"kind", "annulus"}, {"inner_radius", 10}, {"outer_radius", 6}, {"nx", 2}, {"ny", 3}, {"thickness", 0.03}})),
      (std::vector<std::string>{"mesh.outer_radius: expected more than inner_radius = 10, got 6"}));
  EXPECT_EQ(problems(curvedScene({{"kind", "sphere"},
                                  {"radius", 10},
                                  {"longitude", {90, 0}},
                                  {"latitude", {0, 90}},
                                  {"nx", 3},
                                  {"ny", 2},
                                  {"thickness", 0.04}})),
            (std::vector<std::string>{"mesh.latitude[1]: expected a number in (-90, 90), got 90"}));
  EXPECT_EQ(problems(curvedScene({{"kind", "sphere"},
                                  {"radius", 10},
                                  {"longitude", {90, 0}},
                                  {"latitude", {0, 72}},
                                  {"nx", 3},
                                  {"ny", 2},
                                  {"thickness", 0.04}})),
            (std::vector<std::string>{"mesh.longitude: expected [from, to] with from < to, got [90, 0]"}));
  EXPECT_EQ(
      problems(curvedScene(
          {{"kind", "sphere"}, {"radius", 10}, {"latitude", {0, 72}}, {"nx", 3}, {"ny", 2}, {"thickness", 0.04}, {"Lx", 1}})),
      (std::vector<std::string>{
          "mesh.Lx: applies only when mesh.kind is \"grid\", not \"sphere\"",
          "mesh.longitude: required key is missing (Longitude range [λ0, λ1] of the `sphere` [°], λ0 < λ1, λ "
          "from the x axis towards y.)"}));
}

TEST(ParametricMeshScene, HemisphereSymmetryPlanesSelectTheColumnsOfNodes) {
  // The sphere kind's λ = 0 and λ = 90° columns lie on y = 0 and x = 0 (exact cos, sin), so
  // the shipped scene's `where` selectors take the nodes i = 0 and i = n (ids i + 17 j), and the
  // r.z fix the one node at λ = 0 on the hole's edge.
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-hemisphere.json");
  const Json j = Json::parse(std::ifstream(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-hemisphere.json"));
  std::vector<int> column0, column16;
  for (int r = 0; r <= 16; ++r) {
    column0.push_back(17 * r);
    column16.push_back(16 + 17 * r);
  }
  EXPECT_EQ(nodesWhere(j["constraints"][0]["where"], sc.model.mesh), column0);
  EXPECT_EQ(nodesWhere(j["constraints"][1]["where"], sc.model.mesh), column16);
  EXPECT_EQ(nodesWhere(j["constraints"][2]["where"], sc.model.mesh), std::vector<int>{272});
}
