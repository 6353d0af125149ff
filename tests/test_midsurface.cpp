// Mid-surface fields: the first fundamental form (Eq. 9–10) against central differences of
// the position, closed forms for rigid and stretched shapes, and the welded sampling.
#include <gtest/gtest.h>

#include <algorithm>

#include "MidSurface.hpp"
#include "Scene.hpp"
#include "ShapeFunctions.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

TEST(FundamentalForm, MatchesDifferencesOfThePositionOnFig2a) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/fig2a-reconstruction.json");
  const Mat3x16 E = sc.model.mesh.gather(0, sc.model.initialPositions);
  const ElementSize s = sc.model.mesh.elements[0].size;
  const double h = 1e-6;
  for (double xi : {0.1, 0.5, 0.8})
    for (double eta : {0.2, 0.5, 0.9}) {
      const FundamentalForm f = fundamentalForm(s, E, xi, eta);
      const Vec3 rx = (position(shapeFunctions(s, xi + h, eta, 0), E) - position(shapeFunctions(s, xi - h, eta, 0), E)) /
                      (2 * h * s.a);
      const Vec3 ry = (position(shapeFunctions(s, xi, eta + h, 0), E) - position(shapeFunctions(s, xi, eta - h, 0), E)) /
                      (2 * h * s.b);
      EXPECT_NEAR(f.E, rx.dot(rx), 1e-8);
      EXPECT_NEAR(f.F, rx.dot(ry), 1e-8);
      EXPECT_NEAR(f.G, ry.dot(ry), 1e-8);
    }
  // At the nodes r_x and r_y are the nodal gradients: E = |r_x|² of node A = 2 (r_x = (1,0,1)).
  EXPECT_NEAR(fundamentalForm(s, E, 0, 0).E, 2.0, 1e-14);
  EXPECT_NEAR(fundamentalForm(s, E, 0, 0).F, 1.0, 1e-14);  // (1,0,1)·(0,0.5,1)
  EXPECT_NEAR(fundamentalForm(s, E, 0, 0).G, 1.25, 1e-14);
}

TEST(FundamentalForm, RigidAndStretchedShapes) {
  const ElementSize s{0.4, 0.3, 0.02};
  const Mat3x16 E0 = test::flatElement(s);
  const Mat3x16 R = test::rigidlyMoved(E0, test::rotation(2.1, Vec3(1, 1, 1)), Vec3(1, 2, 3));
  Mat3x16 S = E0;  // x ↦ 1.3 x, y ↦ 0.8 y
  for (int j = 0; j < 4; ++j) {
    S(0, nodalColumn(j, 0)) *= 1.3;
    S(1, nodalColumn(j, 0)) *= 0.8;
    S.col(nodalColumn(j, 1)) = Vec3(1.3, 0, 0);
    S.col(nodalColumn(j, 2)) = Vec3(0, 0.8, 0);
  }
  for (double xi : {0.0, 0.37, 1.0})
    for (double eta : {0.0, 0.61}) {
      const FundamentalForm fr = fundamentalForm(s, R, xi, eta), fs = fundamentalForm(s, S, xi, eta);
      EXPECT_NEAR(fr.E, 1, 1e-13);
      EXPECT_NEAR(fr.F, 0, 1e-13);
      EXPECT_NEAR(fr.G, 1, 1e-13);
      EXPECT_NEAR(fs.E, 1.69, 1e-13);
      EXPECT_NEAR(fs.F, 0, 1e-13);
      EXPECT_NEAR(fs.G, 0.64, 1e-13);
    }
}

TEST(SampledSurface, WeldsSharedEdgesAndCarriesCoreValues) {
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 3, "ny": 2, "Lx": 0.6, "Ly": 0.4, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "analysis": {"kind": "kinematic"}})");
  const Scene sc = sceneFromJson(j);
  VecX e = sc.model.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 0.01 * std::sin(0.9 * i);  // any smooth-ish shape
  const int n = 5;
  const SampledSurface surf = sampleMidSurface(sc.model, e, n);
  EXPECT_EQ(surf.pointCount(), (3 * (n - 1) + 1) * (2 * (n - 1) + 1));
  EXPECT_EQ(surf.triangles.size(), 3u * 2 * 6 * (n - 1) * (n - 1));
  const auto& E = surf.field("E");
  const auto& disp = surf.field("displacement");
  for (int p = 0; p < surf.pointCount(); ++p) {
    const int el = surf.sourceElement[p];
    const FundamentalForm f = fundamentalForm(sc.model.mesh.elements[el].size, sc.model.mesh.gather(el, e),
                                              surf.sourceXi[p], surf.sourceEta[p]);
    EXPECT_NEAR(surf.points[3 * p], f.r.x(), 1e-15);
    const bool interior = surf.sourceXi[p] > 0 && surf.sourceXi[p] < 1 && surf.sourceEta[p] > 0 && surf.sourceEta[p] < 1;
    if (interior) {
      EXPECT_NEAR(E[p], f.E, 1e-14);  // edge points average the elements that share them
    }
    EXPECT_GE(disp[p], 0.0);
  }
  EXPECT_THROW(surf.field("nonsense"), std::out_of_range);
}

TEST(Stress, UniaxialStretchGivesTheClosedForm) {
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 1, "ny": 1, "Lx": 1, "Ly": 1, "thickness": 0.01},
    "material": {"E": 2e5, "nu": 0.0, "rho": 1},
    "analysis": {"kind": "kinematic"}})");
  const Scene sc = sceneFromJson(j);
  VecX e = sc.model.initialPositions;
  const double s = 1.1;
  for (int n = 0; n < 4; ++n) {
    e[positionIndex(n, 0)] *= s;                     // r.x
    e[coordinateIndex(n, NodalVector::r_x, 0)] = s;  // r_x.x
  }
  const MaterialPointStress st = stressAt(sc.model, e, 0, 0.3, 0.6, 0.2);
  const double exx = 0.5 * (s * s - 1);
  EXPECT_NEAR(st.greenStrain(0, 0), exx, 1e-14);
  EXPECT_NEAR(st.pk2(0, 0), 2e5 * exx, 1e-8);
  // Cauchy σ_xx = s² S_xx / s (ν = 0: no lateral stress), von Mises = |σ_xx|.
  EXPECT_NEAR(st.vonMises, s * 2e5 * exx, 1e-8);
}

// Nothing non-finite is sampled for files: where det F = 0 (node B of the Fig. 2a shape) the
// Cauchy stress is undefined and von Mises carries the documented marker −1; a reference with a
// zero gradient at a node is refused when loaded; coordinates near 1e300 are refused by name.
TEST(SampledSurface, EveryFieldIsFiniteOrRefused) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/fig2a-reconstruction.json");
  const SampledSurface s = sampleMidSurface(sc.model, sc.model.initialPositions, 9);
  EXPECT_NO_THROW(requireFinite(s));
  const std::vector<double>& vm = s.field("von_mises");
  EXPECT_EQ(*std::min_element(vm.begin(), vm.end()), kUndefinedStress);
  for (double v : vm) EXPECT_TRUE(v == kUndefinedStress || v >= 0);
  VecX zero = VecX::Zero(sc.model.dofCount());  // every coordinate 0: the plate collapsed to a point
  EXPECT_NO_THROW(requireFinite(sampleMidSurface(sc.model, zero, 5)));
  VecX huge = sc.model.initialPositions * 1e300;
  EXPECT_THROW(requireFinite(sampleMidSurface(sc.model, huge, 5)), NumericalError);

  Json j = sc.json;
  for (int k = 3; k < 6; ++k) j["mesh"]["nodes"][1][k] = 0.0;  // r_x of node 1 (B) zero in the reference
  j["initial"] = Json::object();
  try {
    sceneFromJson(j, "degenerate.json");
    FAIL() << "a reference with a zero gradient at a node was accepted";
  } catch (const SceneLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh: the reference mesh is invalid"), std::string::npos) << e.what();
  }
}
