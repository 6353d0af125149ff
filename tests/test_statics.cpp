// Statics against published and closed-form truth: Sze, Liu & Lo (2004) test 3.1, the
// cantilever strip under end shear (docs/element.md#published-values), small-load beam theory, and the clamped square
// plate under pressure (Kirchhoff, and the Poisson-locking factor of docs/element.md#locking), and the curved
// references of Sze 3.3 (slit annular plate) and 3.4 (hemisphere).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "Assembly.hpp"
#include "Run.hpp"
#include "Scene.hpp"

using namespace ancf;

namespace {

struct Tip {
  double tau, U, W;
};

std::vector<Tip> runStrip(const std::vector<std::string>& sets) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-strip.json", sets);
  std::vector<Tip> out;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) {
    const TrackedPoint& p = sc.output.points[0];
    const Vec3 r = materialPosition(sc.model, s.e, p.element, p.xi, p.eta, 0);
    out.push_back({s.t, r.x() - 10.0, r.z()});
  };
  const RunSummary sum = runScene(sc, o);
  EXPECT_TRUE(sum.ok()) << sum.message;
  EXPECT_LT(sum.maxEnergyError, 2e-3);  // trapezoidal work of the load steps
  return out;
}

}  // namespace

TEST(SzeStrip, TipDisplacementWithinOnePercentOfTheElasticaAtPmax) {
  const std::vector<Tip> tips = runStrip({});
  ASSERT_FALSE(tips.empty());
  const Tip& end = tips.back();
  ASSERT_NEAR(end.tau, 1.0, 1e-12);
  EXPECT_NEAR(-end.U, 3.2894, 0.01 * 3.2894);
  EXPECT_NEAR(end.W, 6.6996, 0.01 * 6.6996);
  // Sze's S4R values at P/P_max = 0.25, 0.5, 0.75 (within 2 %: a different element).
  const double tau[3] = {0.25, 0.5, 0.75}, mU[3] = {0.563, 1.604, 2.541}, W[3] = {3.015, 4.933, 6.031};
  for (int k = 0; k < 3; ++k) {
    const Tip* t = nullptr;
    for (const Tip& x : tips)
      if (std::abs(x.tau - tau[k]) < 1e-9) t = &x;
    ASSERT_NE(t, nullptr) << "no output at tau = " << tau[k];
    EXPECT_NEAR(-t->U, mU[k], 0.02 * mU[k]) << tau[k];
    EXPECT_NEAR(t->W, W[k], 0.02 * W[k]) << tau[k];
  }
}

TEST(SzeStrip, SmallLoadMatchesBeamTheory) {
  // P = 4e-4 (P L²/EI = 4e-4): W = P L³ / (3 E I) within 1 %, U of second order.
  const std::vector<Tip> tips = runStrip({"loads[0].force=[0,0,0.0004]", "analysis.steps=1"});
  const double EI = 1.2e6 * std::pow(0.1, 3) / 12.0;
  EXPECT_NEAR(tips.back().W, 4e-4 * 1000 / (3 * EI), 0.01 * 4e-4 * 1000 / (3 * EI));
}

TEST(ClampedPlate, CentreDeflectionMatchesKirchhoffAndThePoissonLockingFactor) {
  // ν = 0: Kirchhoff within 1 % on 32 × 32 (no Poisson locking). ν = 0.3: the element's missing z²
  // term makes bending stiffer by 1 / ((1 − 2ν)/(1 − ν)²) = 1 / 0.816 (docs/element.md#locking), within 1 %.
  for (double nu : {0.0, 0.3}) {
    const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json",
                                   {"material.nu=" + std::to_string(nu)});
    const TrackedPoint& c = sc.output.points[0];
    ASSERT_LT(
        (materialPosition(sc.model, sc.model.initialPositions, c.element, c.xi, c.eta, 0) - Vec3(0.5, 0.5, 0)).norm(),
        1e-14);
    double w = 0;
    RunOptions o;
    o.onOutput = [&](const State& s, const EnergyRow&) {
      w = materialPosition(sc.model, s.e, c.element, c.xi, c.eta, 0).z();
    };
    const RunSummary sum = runScene(sc, o);
    ASSERT_TRUE(sum.ok()) << sum.message;
    const double D = 1e6 * 1e-6 / (12 * (1 - nu * nu));
    const double kirchhoff = 0.00126532 * 1e-3 / D;
    const double locking = (1 - 2 * nu) / ((1 - nu) * (1 - nu));
    EXPECT_NEAR(w / kirchhoff, locking, 0.01 * locking) << "nu = " << nu;
  }
}

// The remedy law (material.law = "svk-decoupled-thickness") removes the Poisson locking:
// issue 9's target, the 32 × 32 clamped plate at ν = 0.3 within 2 % of Kirchhoff (0.9973).
TEST(ClampedPlate, DecoupledThicknessLawReachesKirchhoffAtNuThreeTenths) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json",
                                 {"material.nu=0.3", "material.law=svk-decoupled-thickness"});
  const TrackedPoint& c = sc.output.points[0];
  double w = 0;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) {
    w = materialPosition(sc.model, s.e, c.element, c.xi, c.eta, 0).z();
  };
  const RunSummary sum = runScene(sc, o);
  ASSERT_TRUE(sum.ok()) << sum.message;
  const double kirchhoff = 0.00126532 * 1e-3 / (1e6 * 1e-6 / (12 * (1 - 0.09)));
  EXPECT_NEAR(w / kirchhoff, 1, 0.02);
}

// No load, or a load at 1e-9 of Sze's (4e-9 N, a tip deflection of 1.3e-8 m, whose residual
// cannot reach a relative tolerance over the roundoff of the elastic forces, about 1e-16 E t L):
// converged, not "did not converge after 8 step halvings", and the tiny load's deflection right.
TEST(Statics, ZeroAndTinyLoadsAreInEquilibrium) {
  const std::string path = std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-strip.json";
  auto tipDeflection = [&](double factor, RunSummary& sum) {
    Json j = loadSceneFile(path, {"analysis.steps=1"}).json;
    if (factor == 0) j["loads"] = Json::array();
    else j["loads"][0]["force"][2] = j["loads"][0]["force"][2].get<double>() * factor;
    const Scene sc = sceneFromJson(j, "sze-scaled");
    const TrackedPoint tip = sc.output.points.at(0);
    double w = 0;
    RunOptions o;
    o.onOutput = [&](const State& s, const EnergyRow&) {
      w = materialPosition(sc.model, s.e, tip.element, tip.xi, tip.eta, 0).z();
    };
    sum = runScene(sc, o);
    return w;
  };
  RunSummary s;
  EXPECT_EQ(tipDeflection(0, s), 0.0);
  EXPECT_TRUE(s.ok()) << s.message;
  // 4e-9 N: solved, not taken for the start (which returned 0, the wrong answer, until the
  // slender strips of tests/test_extremes.cpp showed it): P L³ / (3 E I) = 1.3e-8 m.
  const double tiny = tipDeflection(1e-9, s);
  EXPECT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(tiny, 4e-9 * 1000 / (3 * 1.2e6 * 1e-3 / 12), 0.01 * 4e-9 * 1000 / (3 * 1.2e6 * 1e-3 / 12));
  // 4e-4 N: linear, P L³ / (3 E I) with L = 10, E I = 1.2e6 · 1 · 0.1³ / 12.
  const double w = tipDeflection(1e-4, s);
  ASSERT_TRUE(s.ok()) << s.message;
  const double P = 4e-4, EI = 1.2e6 * 1e-3 / 12;
  EXPECT_NEAR(w, P * 1000 / (3 * EI), 0.01 * P * 1000 / (3 * EI));
}

// The curved references of Sze 3.3's slit annular plate (mesh.kind annulus: r_x = e_r,
// r_y = (R/8) e_φ) and 3.4's hemisphere (mesh.kind sphere: doubly curved). Each is
// stress-free (U and Q_k at roundoff, F = J J0⁻¹ = I), and so is any rigid motion of it (frame
// invariance with a curved J0); the tracked points sit where the benchmarks put them.
namespace {
void expectStressFreeUnderRigidMotion(const Model& m) {
  const SystemPattern pattern(m);
  const VecX e0 = m.mesh.referenceVector();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  VecX e1 = e0;
  for (int n = 0; n < m.mesh.nodeCount(); ++n)
    for (int q = 0; q < 4; ++q)
      e1.segment<3>(coordinateIndex(n, q)) =
          R * e0.segment<3>(coordinateIndex(n, q)) + (q == 0 ? Vec3(1, 2, 3) : Vec3::Zero());
  for (const VecX* e : {&e0, static_cast<const VecX*>(&e1)}) {
    AssemblyRequest req;
    req.statics = true;
    AssemblyResult r;
    assemble(m, pattern, *e, req, r);
    EXPECT_LT(std::abs(r.strainEnergy), 1e-12 * m.elasticEnergyScale());
    EXPECT_LT(r.Qk.cwiseAbs().maxCoeff(), 1e-9 * m.elasticForceScale());
  }
}
}  // namespace

TEST(CurvedBenchmarks, AnnularPlateReferenceIsStressFreeAndStaysSoUnderRigidMotion) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-annular-plate.json");
  expectStressFreeUnderRigidMotion(sc.model);
  const VecX e0 = sc.model.mesh.referenceVector();
  const Vec3 A = materialPosition(sc.model, e0, sc.output.points.at(0).element, 0, 1, 0);
  const Vec3 B = materialPosition(sc.model, e0, sc.output.points.at(1).element, 1, 1, 0);
  EXPECT_LT((A - Vec3(6, 0, 0)).norm(), 1e-12);
  EXPECT_LT((B - Vec3(10, 0, 0)).norm(), 1e-12);
}

TEST(CurvedBenchmarks, HemisphereReferenceIsStressFreeAndStaysSoUnderRigidMotion) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-hemisphere.json");
  expectStressFreeUnderRigidMotion(sc.model);
  const VecX e0 = sc.model.mesh.referenceVector();
  const TrackedPoint &pOut = sc.output.points.at(0), &pIn = sc.output.points.at(1);  // placed by position
  const Vec3 out = materialPosition(sc.model, e0, pOut.element, pOut.xi, pOut.eta, 0);
  const Vec3 in = materialPosition(sc.model, e0, pIn.element, pIn.xi, pIn.eta, 0);
  EXPECT_LT((out - Vec3(10, 0, 0)).norm(), 1e-12);
  EXPECT_LT((in - Vec3(0, 10, 0)).norm(), 1e-12);
  // On the nodes of the equator at λ = 0 and 90° (corners A of element 0 and B of element 15), as
  // the loads, which act there (so that the mesh can change: ancf study --sweep mesh.nx+mesh.ny).
  EXPECT_EQ(pOut.element, 0);
  EXPECT_EQ(pIn.element, 15);
  EXPECT_EQ(pOut.xi, 0.0);
  EXPECT_EQ(pIn.xi, 1.0);
  EXPECT_EQ(pOut.eta, 0.0);
  EXPECT_EQ(pIn.eta, 0.0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(sc.model.loads.at(k).element, sc.output.points.at(k).element);
    EXPECT_EQ(sc.model.loads.at(k).xi, sc.output.points.at(k).xi);
    EXPECT_EQ(sc.model.loads.at(k).eta, sc.output.points.at(k).eta);
  }
  // Every node on the sphere R = 10, its r_z the outward normal.
  for (int n = 0; n < sc.model.mesh.nodeCount(); ++n) {
    const Vec3 r = e0.segment<3>(positionIndex(n)), rz = e0.segment<3>(coordinateIndex(n, NodalVector::r_z));
    EXPECT_NEAR(r.norm(), 10.0, 1e-12);
    EXPECT_LT((rz - r / 10).norm(), 1e-12);
  }
}

TEST(CurvedBenchmarks, HemisphereQuarterRespondsAlikeToItsOutwardAndInwardLoadsInTheLinearRange) {
  // At 1/200 of the load (P = 2 on the whole shell) the response is nearly linear, and in a
  // linear response the outward and inward loads, 90° apart, move their points equally: the two
  // symmetry planes and loads are set up alike (measured 0.07511 and 0.07597 on 16 × 16).
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-hemisphere.json",
                                 {"analysis.steps=1", "loads[0].force=[1,0,0]", "loads[1].force=[0,-1,0]"});
  Vec3 out = Vec3::Zero(), in = Vec3::Zero();
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) {
    const TrackedPoint &pOut = sc.output.points.at(0), &pIn = sc.output.points.at(1);
    out = materialPosition(sc.model, s.e, pOut.element, pOut.xi, pOut.eta, 0);
    in = materialPosition(sc.model, s.e, pIn.element, pIn.xi, pIn.eta, 0);
  };
  const RunSummary sum = runScene(sc, o);
  ASSERT_TRUE(sum.ok()) << sum.message;
  const double uOut = out.x() - 10, uIn = 10 - in.y();
  EXPECT_GT(uOut, 0.05);
  EXPECT_NEAR(uIn / uOut, 1.0, 0.02);
  EXPECT_NEAR(out.y(), 0.0, 1e-12);  // on the symmetry plane y = 0
  EXPECT_NEAR(in.x(), 0.0, 1e-12);   // on the symmetry plane x = 0
}
