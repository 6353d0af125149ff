// Dynamics against independent truth: rigid free fall with numerical damping on (every
// coordinate, gradients included), second-order energy convergence of the explicit scheme,
// energy conservation of the trapezoidal rule, agreement of the explicit and implicit
// integrators, adaptive steps, prescribed motion and damping in the energy balance, the
// stable-step refusal, and the follower-pressure load stiffness against finite differences.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "Assembly.hpp"
#include "Integrators.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

struct Recorded {
  RunSummary summary;
  std::vector<State> states;
  std::vector<EnergyRow> energy;
};

Recorded record(const Scene& sc) {
  Recorded r;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow& e) {
    r.states.push_back(s);
    r.energy.push_back(e);
  };
  r.summary = runScene(sc, o);
  return r;
}

Vec3 cornerH(const Scene& sc, const State& s) {
  const TrackedPoint& h = sc.output.points.at(0);
  return materialPosition(sc.model, s.e, h.element, h.xi, h.eta, h.zeta);
}

Json freeFallScene() {
  return Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 2, "Lx": 0.4, "Ly": 0.3, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 2000},
    "loads": [{"kind": "gravity", "g": [0.5, -1.0, -9.81]}],
    "analysis": {"kind": "implicit", "t_end": 1.0, "dt": 0.01},
    "output": {"interval": 0.1}})");
}

}  // namespace

class FreeFall : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(FreeFall, StressFreePlateStaysRigidWithNumericalDamping) {
  const Scene sc = sceneFromJson(freeFallScene(), "free-fall", GetParam());
  const Recorded r = record(sc);
  ASSERT_TRUE(r.summary.ok()) << r.summary.message;
  const State& s = r.states.back();
  ASSERT_NEAR(s.t, 1.0, 1e-12);
  const Vec3 g(0.5, -1.0, -9.81);
  const VecX e0 = sc.model.initialPositions;
  for (int n = 0; n < sc.model.mesh.nodeCount(); ++n) {
    const Vec3 expect = e0.segment<3>(positionIndex(n)) + 0.5 * g * s.t * s.t;
    EXPECT_LT((s.e.segment<3>(positionIndex(n)) - expect).norm(), 1e-10) << "node " << n;
    // Roundoff accumulates to ~1e-11 over 100 steps; a scheme that drops the previous-step
    // forces on the gradients (whose gravity terms m a/24 are not zero) drifts by O(α g t²).
    const int rx = coordinateIndex(n, NodalVector::r_x);  // the 9 gradient coordinates follow
    EXPECT_LT((s.e.segment<9>(rx) - e0.segment<9>(rx)).norm(), 1e-9) << "gradients of node " << n;
    EXPECT_LT((s.v.segment<3>(positionIndex(n)) - g * s.t).norm(), 1e-9);
  }
  EXPECT_LT(r.energy.back().strain, 1e-15);
  EXPECT_LT(std::abs(r.energy.back().error), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Schemes, FreeFall,
                         ::testing::Values(std::vector<std::string>{"analysis.rho_inf=0.0"},
                                           std::vector<std::string>{"analysis.rho_inf=0.5"},
                                           std::vector<std::string>{"analysis.scheme=\"hht\"",
                                                                    "analysis.alpha=-0.3333"},
                                           std::vector<std::string>{"analysis.kind=\"explicit\"",
                                                                    "analysis.rho_inf=null", "analysis.dt=1e-4"}));

TEST(Pendulum, ExplicitEnergyErrorIsSecondOrderInTheStep) {
  double err[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 4e-4 : 2e-4;
    const Scene sc = loadSceneFile(scenePath("pendulum-1element"),
                                   {"analysis.kind=\"explicit\"", "analysis.scheme=null", "analysis.rho_inf=null",
                                    "analysis.dt=" + std::to_string(dt), "analysis.t_end=0.4"});
    const Recorded r = record(sc);
    ASSERT_TRUE(r.summary.ok()) << r.summary.message;
    err[k] = r.summary.maxEnergyError;
  }
  EXPECT_LT(err[1], 1e-4);
  const double ratio = err[0] / err[1];
  EXPECT_GT(ratio, 3.0) << err[0] << " " << err[1];
  EXPECT_LT(ratio, 5.0) << err[0] << " " << err[1];
}

TEST(Pendulum, TrapezoidalRuleEnergyErrorIsSecondOrder) {
  double err[2];
  for (int k = 0; k < 2; ++k) {
    const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.rho_inf=1.0", "analysis.t_end=0.6",
                                                                    std::string("analysis.dt=") + (k ? "5e-4" : "1e-3")});
    const Recorded r = record(sc);
    ASSERT_TRUE(r.summary.ok()) << r.summary.message;
    err[k] = r.summary.maxEnergyError;
  }
  EXPECT_LT(err[1], 2e-4);
  EXPECT_GT(err[0] / err[1], 3.0) << err[0] << " " << err[1];
  EXPECT_LT(err[0] / err[1], 5.0) << err[0] << " " << err[1];
}

TEST(GeneralizedAlpha, DampsUnresolvedHighFrequenciesOnlyWhenAsked) {
  // A free plate whose thickness "breathes" (r_z velocity): a mode far above 1/dt.
  Json j = freeFallScene();
  j["loads"] = Json::array();
  j["initial"]["nodes"] = Json::array();
  for (int n = 0; n < 9; ++n)
    j["initial"]["nodes"].push_back({{"node", n}, {"v", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.05}}});
  j["analysis"]["t_end"] = 0.1;
  j["analysis"]["dt"] = 1e-3;  // ω h ≈ 5 for the breathing mode
  j["output"]["interval"] = 0.01;
  const Recorded keep = record(sceneFromJson(j, "breathing", {"analysis.rho_inf=1.0"}));
  const Recorded damp = record(sceneFromJson(j, "breathing", {"analysis.rho_inf=0.0"}));
  ASSERT_TRUE(keep.summary.ok() && damp.summary.ok()) << keep.summary.message << damp.summary.message;
  const auto mech = [](const EnergyRow& e) { return e.kinetic + e.strain; };
  const double e0 = mech(keep.energy.front());
  EXPECT_GT(e0, 0);
  EXPECT_NEAR(mech(keep.energy.back()), e0, 1e-2 * e0);
  EXPECT_LT(mech(damp.energy.back()), 1e-3 * e0);
}

TEST(Pendulum, ExplicitAndImplicitIntegratorsAgree) {
  const Scene imp =
      loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.8", "analysis.dt=2.5e-4", "analysis.rho_inf=1"});
  const Scene exp =
      loadSceneFile(scenePath("pendulum-1element"), {"analysis.kind=\"explicit\"", "analysis.scheme=null",
                                                     "analysis.rho_inf=null", "analysis.t_end=0.8", "analysis.dt=1e-4"});
  const Recorded ri = record(imp), re = record(exp);
  ASSERT_TRUE(ri.summary.ok() && re.summary.ok());
  ASSERT_EQ(ri.states.size(), re.states.size());
  double maxDiff = 0, minZ = 0;
  for (size_t k = 0; k < ri.states.size(); ++k) {
    ASSERT_NEAR(ri.states[k].t, re.states[k].t, 1e-12);
    const Vec3 hi = cornerH(imp, ri.states[k]), he = cornerH(exp, re.states[k]);
    maxDiff = std::max(maxDiff, (hi - he).norm());
    minZ = std::min(minZ, hi.z());
  }
  EXPECT_LT(maxDiff, 2e-3);
  EXPECT_LT(minZ, -0.3);  // it did swing down
}

TEST(Pendulum, ModifiedNewtonReachesTheSameSolutionWithFewerTangents) {
  // Up to 0.45 s, before the first inversion: both converge to the same smooth motion.
  const Scene fresh =
      loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.45", "analysis.jacobian=\"fresh\""});
  const Scene reuse =
      loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.45", "analysis.jacobian=\"reuse\""});
  const Recorded rf = record(fresh), rr = record(reuse);
  ASSERT_TRUE(rf.summary.ok() && rr.summary.ok());
  ASSERT_EQ(rf.states.size(), rr.states.size());
  double maxDiff = 0;
  for (size_t k = 0; k < rf.states.size(); ++k)
    maxDiff = std::max(maxDiff, (cornerH(fresh, rf.states[k]) - cornerH(reuse, rr.states[k])).norm());
  EXPECT_LT(maxDiff, 1e-6);  // both converge each step to the Newton tolerance
  EXPECT_EQ(rf.summary.tangentEvaluations, rf.summary.newtonIterations);
  EXPECT_LT(rr.summary.tangentEvaluations, rf.summary.tangentEvaluations / 4);
}

TEST(Pendulum, ModifiedNewtonFallsBackToFullNewtonWhereItStalls) {
  // The one-element pendulum at 100 times its explicit stable step (dt = 0.139 s), rho_inf = 0:
  // full Newton takes every step; modified Newton alone stalled at t = 0.42 s (relative residual
  // 0.68 -> 0.042 after 20 iterations, "newton_diverged"). The failed step is now taken again by
  // full Newton, so the run completes with the same motion to the Newton tolerance.
  const std::string dt = "0.13894550298075327";
  const std::vector<std::string> big = {"analysis.dt=" + dt, "output.interval=" + dt, "analysis.rho_inf=0"};
  std::vector<std::string> fullNewton = big, modified = big;
  fullNewton.push_back("analysis.jacobian=\"fresh\"");
  modified.push_back("analysis.jacobian=\"reuse\"");
  const Scene f = loadSceneFile(scenePath("pendulum-1element"), fullNewton);
  const Scene r = loadSceneFile(scenePath("pendulum-1element"), modified);
  const Recorded rf = record(f), rr = record(r);
  ASSERT_TRUE(rf.summary.ok()) << rf.summary.message;
  ASSERT_TRUE(rr.summary.ok()) << rr.summary.message;
  ASSERT_EQ(rf.states.size(), rr.states.size());
  double maxDiff = 0;
  for (size_t k = 0; k < rf.states.size(); ++k)
    maxDiff = std::max(maxDiff, (cornerH(f, rf.states[k]) - cornerH(r, rr.states[k])).norm());
  EXPECT_LT(maxDiff, 1e-6);
}

TEST(Pendulum, AdaptiveStepFollowsTheFineSolutionWithFewerSteps) {
  const Scene fine =
      loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.6", "analysis.dt=1e-4", "analysis.rho_inf=1"});
  const Scene adap =
      loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.6", "analysis.dt=1e-3", "analysis.rho_inf=1",
                                                     "analysis.adaptive=true", "analysis.error_tol=1e-6"});
  const Recorded rf = record(fine), ra = record(adap);
  ASSERT_TRUE(rf.summary.ok() && ra.summary.ok()) << ra.summary.message;
  EXPECT_NEAR(ra.states.back().t, 0.6, 1e-12);
  EXPECT_LT(ra.summary.steps, rf.summary.steps / 2);
  EXPECT_LT((cornerH(fine, rf.states.back()) - cornerH(adap, ra.states.back())).norm(), 2e-3);
}

TEST(Run, StopsBeforeTheNextStepWhenAsked) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/stopped";
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  std::atomic<bool> stop{false};
  RunOptions o;
  o.outDir = dir;
  o.stop = &stop;
  int outputs = 0;
  o.onOutput = [&](const State&, const EnergyRow&) {
    if (++outputs == 3) stop = true;
  };
  const RunSummary s = runScene(sc, o);
  EXPECT_EQ(s.status, RunStatus::Stopped);
  EXPECT_FALSE(s.ok());
  EXPECT_NEAR(s.tReached, 0.01, 1e-12);  // outputs at 0, 0.005, 0.01
  std::ifstream js(dir + "/summary.json");
  EXPECT_EQ(Json::parse(js)["status"], "stopped");
}

TEST(Explicit, RefusesAStepAboveTheStableEstimate) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.kind=\"explicit\"", "analysis.scheme=null",
                                                                  "analysis.rho_inf=null", "analysis.dt=0.01"});
  const Recorded r = record(sc);
  EXPECT_FALSE(r.summary.ok());
  EXPECT_EQ(r.summary.failureKind, "unstable_step");
  EXPECT_NE(r.summary.message.find("exceeds the stable step 2/omega_max"), std::string::npos) << r.summary.message;
  EXPECT_GT(r.summary.stableStep, 1e-4);
  EXPECT_LT(r.summary.stableStep, 0.01);
}

TEST(Explicit, UnstableRunStopsWithADiagnosticAndCompleteFiles) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/unstable";
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"),
                                 {"analysis.kind=\"explicit\"", "analysis.scheme=null", "analysis.rho_inf=null",
                                  "analysis.dt=0.004", "analysis.stability=\"warn\"", "output.interval=0.004"});
  RunOptions o;
  o.outDir = dir;
  const RunSummary s = runScene(sc, o);
  ASSERT_FALSE(s.ok());
  EXPECT_FALSE(s.warnings.empty());
  EXPECT_TRUE(s.failureKind == "energy_growth" || s.failureKind == "not_finite" || s.failureKind == "inverted_element")
      << s.failureKind;
  EXPECT_NE(s.message.find("last good state: t = "), std::string::npos);
  // Every row of every file is complete and finite.
  for (const char* f : {"/points.csv", "/energy.csv"}) {
    std::ifstream in(dir + f);
    std::string header, line;
    std::getline(in, header);
    const auto cols = std::count(header.begin(), header.end(), ',');
    int rows = 0;
    while (std::getline(in, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), cols) << f << ": " << line;
      EXPECT_EQ(line.find("nan"), std::string::npos) << f << ": " << line;
      ++rows;
    }
    EXPECT_GE(rows, 1);
  }
  std::ifstream js(dir + "/summary.json");
  const Json summary = Json::parse(js);
  EXPECT_EQ(summary["status"], "failed");
}

TEST(EnergyBalance, PrescribedMotionAndDampingAreAccounted) {
  // A strip shaken at its clamped edge, with mass and stiffness damping: the work of the
  // reactions and the dissipated energy close the balance, to second order in the step.
  const Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 4, "ny": 1, "Lx": 1.0, "Ly": 0.2, "thickness": 0.02},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "constraints": [{"where": {"x": 0}, "fix": ["r.z"], "motion": {"kind": "sine", "amplitude": 0.05, "frequency": 2}},
                    {"where": {"x": 0}, "fix": ["r.x", "r.y", "r_x", "r_y", "r_z"]}],
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "damping": {"mass": 0.5, "stiffness": 1e-3},
    "analysis": {"kind": "implicit", "t_end": 0.3, "dt": 1e-3, "rho_inf": 1.0},
    "output": {"interval": 0.01, "points": [{"name": "TIP", "element": 3, "xi": 1, "eta": 0.5}]}})");
  double err[2];
  for (int k = 0; k < 2; ++k) {
    const Scene sc = sceneFromJson(j, "shake", {k ? "analysis.dt=5e-4" : "analysis.dt=1e-3"});
    const Recorded r = record(sc);
    ASSERT_TRUE(r.summary.ok()) << r.summary.message;
    const State& s = r.states.back();
    EXPECT_NEAR(s.e[2], 0.05 * std::sin(2 * M_PI * 2 * s.t), 1e-14);  // prescribed exactly
    EXPECT_GT(r.energy.back().dissipated, 1e-4);
    EXPECT_GT(std::abs(r.energy.back().constraintWork), 1e-4);
    err[k] = r.summary.maxEnergyError;
  }
  EXPECT_LT(err[1], 2e-3);
  EXPECT_GT(err[0] / err[1], 3.0) << err[0] << " " << err[1];
  EXPECT_LT(err[0] / err[1], 5.0) << err[0] << " " << err[1];
}

TEST(Loads, FollowerPressureStiffnessMatchesFiniteDifferences) {
  ModelSpec spec;
  spec.mesh = gridMesh(1, 1, 0.5, 0.4, 0.02);
  spec.mesh.nodes = {spec.mesh.nodes[0], spec.mesh.nodes[1], spec.mesh.nodes[3], spec.mesh.nodes[2]};
  spec.mesh.elements[0].nodes = {0, 1, 2, 3};  // global order = element order A, B, C, D
  spec.material = {1e6, 0.3, 1000};
  Load p;
  p.kind = Load::Kind::Pressure;
  p.pressure = 1234;
  p.follower = true;
  p.elements = {0};
  spec.loads.push_back(p);
  const Model m = Model::compile(spec);
  VecX e = m.initialPositions;
  const Mat3x16 E = test::perturbed(m.mesh.referenceOf(0), 0.05, 3);
  e = asVector(E);
  std::vector<Mat48> dQ(1, Mat48::Zero());
  externalForce(m, e, 0.0, false, &dQ);
  Mat48 fd;
  const double h = 1e-6;
  for (int i = 0; i < 48; ++i) {
    VecX ep = e, em = e;
    ep[i] += h;
    em[i] -= h;
    fd.col(i) = (externalForce(m, ep, 0.0, false) - externalForce(m, em, 0.0, false)) / (2 * h);
  }
  EXPECT_LT((dQ[0] - fd).norm(), 1e-7 * fd.norm());
  // Total force of a fixed-direction pressure on the flat plate: p × area along z.
  spec.loads[0].follower = false;
  const Model fixed = Model::compile(spec);
  const VecX Q = externalForce(fixed, fixed.initialPositions, 0.0, false);
  double fz = 0;
  for (int n = 0; n < 4; ++n) fz += Q[positionIndex(n, 2)];
  EXPECT_NEAR(fz, 1234 * 0.5 * 0.4, 1e-9);
}

// analysis.inversion: "stop" ends the three-element pendulum where a Gauss point of the folding
// corner reaches det F = 0; "warn" gives the same motion up to there, then goes on, counts the
// inverted points of each output row and reports the first one, with the energy still balanced.
TEST(Pendulum, InversionStopsOrIsReportedAndTheRunGoesOn) {
  const Scene stop =
      loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.6", "analysis.inversion=\"stop\""});
  const Scene warn = loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.6"});
  ASSERT_EQ(warn.analysis.inversion, AnalysisSettings::Inversion::Warn);  // the shipped scene's choice
  const Recorded rs = record(stop), rw = record(warn);
  EXPECT_EQ(rs.summary.status, RunStatus::Failed);
  EXPECT_EQ(rs.summary.failureKind, "inverted_element");
  ASSERT_TRUE(rw.summary.ok()) << rw.summary.message;
  EXPECT_DOUBLE_EQ(rw.summary.tReached, 0.6);
  // Up to the failure the two runs are the same run, bit for bit.
  ASSERT_GT(rs.states.size(), 10u);
  for (size_t k = 0; k < rs.states.size(); ++k) {
    ASSERT_EQ(rs.states[k].e, rw.states[k].e) << "row " << k;
    EXPECT_EQ(rw.energy[k].invertedPoints, 0);
  }
  // The first inversion is one step after the stop run's last good state, in element 0.
  const InversionReport& inv = rw.summary.inversion;
  ASSERT_TRUE(inv.happened());
  EXPECT_NEAR(inv.t, rs.summary.tReached + warn.analysis.dt, 1e-12);
  EXPECT_EQ(inv.element, 0);
  EXPECT_LE(inv.detF, 0.0);
  EXPECT_GE(inv.maxPoints, 1);
  int rowsWithInversion = 0;
  for (const EnergyRow& r : rw.energy) rowsWithInversion += r.invertedPoints > 0;
  EXPECT_GT(rowsWithInversion, 0);
  EXPECT_LT(rw.summary.maxEnergyError, 1e-3);
  bool warned = false;
  for (const std::string& w : rw.summary.warnings)
    warned = warned || w.find("det F <= 0 first at t = ") != std::string::npos;
  EXPECT_TRUE(warned);
}

// A model with no load at all (or gravity zero): every force is roundoff. It is at rest, in
// equilibrium, and its energy balance is exact; it must not fail Newton or the energy bound.
TEST(Dynamics, UnloadedPlateStaysAtRestWithoutFalseFailures) {
  const Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.4, "Ly": 0.2, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 2000},
    "analysis": {"kind": "implicit", "t_end": 0.1, "dt": 0.01}})");
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{},
        {"loads=[{\"kind\": \"gravity\", \"g\": [0, 0, 0]}]"},
        {"analysis.kind=\"explicit\"", "analysis.scheme=null", "analysis.rho_inf=null", "analysis.dt=1e-4"}}) {
    const Scene sc = sceneFromJson(j, "unloaded", sets);
    const Recorded r = record(sc);
    ASSERT_TRUE(r.summary.ok()) << r.summary.message;
    EXPECT_LT(r.summary.maxEnergyError, 1e-4);  // roundoff against 1e-24 E V; the bound is 5 %
    EXPECT_LT((r.states.back().e - sc.model.initialPositions).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}
