// Free vibration (core/solve/Modes, `ancf modes`) against independent truth: a dense
// generalized eigensolver on the same K and M, the six rigid-body modes of a free plate,
// Euler–Bernoulli frequencies of a narrow cantilever strip at ν = 0, and Leissa's cantilever
// square plate at ν = 0.3 (above Kirchhoff by at most the Poisson-locking factor, docs/element.md#locking).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Assembly.hpp"
#include "Cli.hpp"
#include "Modes.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"

using namespace ancf;

namespace {
std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

/// K and M (free × free, dense) of the unloaded reference, assembled directly.
void denseKM(const Model& m, Eigen::MatrixXd& K, Eigen::MatrixXd& M) {
  const SystemPattern p(m);
  AssemblyResult r;
  AssemblyRequest q;
  q.statics = true;
  q.wantMatrix = true;
  q.kK = 1;
  q.kM = 0;
  assemble(m, p, m.mesh.referenceVector(), q, r);
  K = Eigen::MatrixXd(r.A);
  q.kK = 0;
  q.kM = 1;
  assemble(m, p, m.mesh.referenceVector(), q, r);
  M = Eigen::MatrixXd(r.A);
}
}  // namespace

TEST(Modes, AgreeWithADenseGeneralizedEigensolver) {
  const Scene sc = loadSceneFile(scenePath("cantilever-plate-modes"), {"mesh.nx=3", "mesh.ny=3"});
  Eigen::MatrixXd K, M;
  denseKM(sc.model, K, M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(K, M);
  ASSERT_EQ(dense.info(), Eigen::Success);
  const VibrationModes modes = vibrationModes(sc.model, 8);
  ASSERT_EQ(modes.omega2.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    // 1e-7: the dense Cholesky reduction loses about ε · cond(K) on the lowest modes (the
    // thickness stiffness E/t against bending E t³), 1e-8 here.
    EXPECT_NEAR(modes.omega2[i], dense.eigenvalues()(i), 1e-7 * dense.eigenvalues()(i)) << i;
    // M-orthonormal, and K φ = ω² M φ on the free coordinates.
    const VecX f = sc.model.freePart(modes.shapes[i]);
    EXPECT_NEAR(f.dot(M * f), 1.0, 1e-10);
    EXPECT_LT((K * f - modes.omega2[i] * (M * f)).norm(), 1e-8 * (K * f).norm()) << i;
  }
}

TEST(Modes, AFreePlateHasSixRigidBodyModesAtZero) {
  Json j = loadSceneFile(scenePath("cantilever-plate-modes"), {"mesh.nx=4", "mesh.ny=4"}).json;
  j["constraints"] = Json::array();
  const Scene sc = sceneFromJson(j, "free-plate");
  const VibrationModes modes = vibrationModes(sc.model, 8);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(modes.omega2[i]), 1e-8 * modes.omega2[6]) << i;
  EXPECT_GT(modes.omega2[6], 1.0);
}

TEST(Modes, NarrowStripMatchesEulerBernoulli) {
  // The Sze strip (L = 10, b = 1, h = 0.1, E = 1.2e6, ν = 0, ρ = 1, 32 elements): out-of-plane
  // bending ω_n = (β_n L)² √(E I / (ρ A L⁴)) with (β L)² = 3.5160, 22.0345, 61.6972, and the first
  // in-plane mode with I = h b³ / 12. Each within 0.5 % (shear and the strip's width: < 0.3 %).
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"));
  const VibrationModes modes = vibrationModes(sc.model, 4);
  const double s = std::sqrt(1.2e6 * 1e-3 / 12 / (0.1 * 1e4));
  const double sIn = std::sqrt(1.2e6 * 0.1 / 12 / (0.1 * 1e4));
  const double expected[4] = {3.5160 * s, 22.0345 * s, 3.5160 * sIn, 61.6972 * s};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::sqrt(modes.omega2[i]) / expected[i], 1.0, 0.005) << i;
}

TEST(Modes, CantileverPlateAgainstLeissaWithinThePoissonLockingFactor) {
  // ν = 0.3, 16 × 16: the plain 3-D law is stiffer in bending than Kirchhoff by at most
  // (1 − ν)² / (1 − 2ν) = 1.225, so λ² lies in [1, √1.225 = 1.107] of Leissa's (measured on
  // 32 × 32: 1.083, 1.024, 1.053, 1.079, 1.040; docs/verification.md).
  const Scene sc = loadSceneFile(scenePath("cantilever-plate-modes"));
  const VibrationModes modes = vibrationModes(sc.model, 5);
  const double nu = 0.3, D = 1e6 * 1e-6 / (12 * (1 - nu * nu)), rhoH = 1 * 0.01;
  const double leissa[5] = {3.4917, 8.5246, 21.429, 27.331, 31.111};
  for (int i = 0; i < 5; ++i) {
    const double lambda2 = std::sqrt(modes.omega2[i]) * std::sqrt(rhoH / D);
    EXPECT_GT(lambda2 / leissa[i], 1.0) << i;
    EXPECT_LT(lambda2 / leissa[i], std::sqrt(1.225)) << i;
  }
}

// With the remedy law (material.law = "svk-decoupled-thickness") the Poisson locking is gone:
// issue 9's target, the first five λ² within 4 % of Leissa at ν = 0.3 (16 × 16: 0.4 %).
TEST(Modes, CantileverPlateWithTheDecoupledThicknessLawMatchesLeissa) {
  const Scene sc = loadSceneFile(scenePath("cantilever-plate-modes"), {"material.law=svk-decoupled-thickness"});
  const VibrationModes modes = vibrationModes(sc.model, 5);
  const double nu = 0.3, D = 1e6 * 1e-6 / (12 * (1 - nu * nu)), rhoH = 1 * 0.01;
  const double leissa[5] = {3.4917, 8.5246, 21.429, 27.331, 31.111};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(std::sqrt(modes.omega2[i]) * std::sqrt(rhoH / D) / leissa[i], 1, 0.01) << i;
}

// Modes about a static state: a stiff plate hanging in its own plane from a hinge (every node
// of its top edge pinned), under gravity along −y. About the unstressed reference the swing
// about the hinge is a rigid rotation at 0 Hz; about the equilibrium under its weight, the
// tension's geometric stiffness makes it a compound pendulum, ω² = m g (H/2) / (m H²/3) =
// 3 g / (2 H), independent of the plate's stiffness (E = 1e9: its own modes lie far above).
TEST(Modes, AboutAStaticStateAHangingPlateSwingsAsACompoundPendulum) {
  const double H = 1.0, g = 9.81;
  Json j = Json::parse(R"({
    "version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 4, "Lx": 0.5, "Ly": 1.0, "thickness": 0.01},
    "material": {"E": 1e9, "nu": 0.3, "rho": 1000},
    "constraints": [{"where": {"y": 1.0}, "type": "spherical"}],
    "loads": [{"kind": "gravity", "g": [0, -9.81, 0]}],
    "analysis": {"kind": "static", "steps": 1},
    "output": {"points": [{"name": "P", "element": 0, "xi": 0, "eta": 0}]}
  })");
  const Scene sc = sceneFromJson(j, "hanging.json");
  const VibrationModes unstressed = vibrationModes(sc.model, 2);
  // The equilibrium under the weight is in the plate's plane; the swing has no stiffness at the
  // unstressed start, so Newton finds it with the plate held in its plane.
  j["constraints"].push_back({{"where", {{"z", 0.0}}}, {"fix", {"r.z", "r_x.z", "r_y.z"}}});
  const Scene inPlane = sceneFromJson(j, "hanging-in-plane.json");  // the Simulation keeps a reference
  Simulation sim(inPlane);
  sim.run();
  ASSERT_TRUE(sim.summary().ok()) << sim.summary().message;
  const VecX hanging = sim.state().solver.e;
  EXPECT_GT((hanging - sc.model.mesh.referenceVector()).norm(), 0);  // it did sag
  const VibrationModes loaded = vibrationModes(sc.model, 2, &hanging);
  EXPECT_LT(std::abs(unstressed.omega2[0]), 1e-6 * 1.5 * g / H);
  EXPECT_NEAR(loaded.omega2[0] / (1.5 * g / H), 1, 0.005);  // measured 0.99895
  EXPECT_GT(loaded.omega2[1], 100 * loaded.omega2[0]);      // the plate's own modes far above
}

// `ancf modes --about static`: the static analysis, then the modes about where it ended (the
// same as the library call on that state); a scene that is not static is refused.
TEST(Modes, CommandAboutAStaticStateRunsTheStaticAnalysisFirst) {
  const std::vector<std::string> sets = {"mesh.nx=4", "mesh.ny=4", "output.points[0].element=10", "loads[0].pressure=1"};
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"), sets);
  Simulation sim(sc);
  sim.run();
  ASSERT_TRUE(sim.summary().ok()) << sim.summary().message;
  const VecX state = sim.state().solver.e;
  const VibrationModes loaded = vibrationModes(sc.model, 2, &state);
  std::vector<std::string> args = {"modes", scenePath("clamped-plate-pressure"), "--count", "2", "--about", "static"};
  for (const std::string& k : sets) args.insert(args.end(), {"--set", k});
  std::istringstream in;
  std::ostringstream out, err;
  ASSERT_EQ(cli::run(args, in, out, err), 0) << err.str();
  const Json r = Json::parse(out.str());
  EXPECT_EQ(r["about"], "static");
  EXPECT_NEAR(r["frequencies_hz"][0].get<double>(), frequencyHz(loaded.omega2[0]), 1e-9 * frequencyHz(loaded.omega2[0]));
  // Stiffened by its membrane stress: above the unloaded plate's first frequency.
  EXPECT_GT(loaded.omega2[0], vibrationModes(sc.model, 1).omega2[0]);
  std::ostringstream out2, err2;
  EXPECT_EQ(cli::run({"modes", scenePath("pendulum-1element"), "--about", "static"}, in, out2, err2), 2);
  EXPECT_NE(err2.str().find("modes about the static state need a static scene"), std::string::npos) << err2.str();
}

TEST(Modes, CommandPrintsAscendingFrequenciesAndWritesTheShapes) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/modes";
  std::filesystem::remove_all(dir);
  std::istringstream in;
  std::ostringstream out, err;
  const int code = cli::run({"modes", scenePath("cantilever-plate-modes"), "--count", "4", "--out", dir, "--set",
                             "mesh.nx=4", "--set", "mesh.ny=4"},
                            in, out, err);
  ASSERT_EQ(code, 0) << err.str();
  const Json j = Json::parse(out.str());
  ASSERT_EQ(j["frequencies_hz"].size(), 4u);
  for (int i = 1; i < 4; ++i) EXPECT_GT(j["frequencies_hz"][i].get<double>(), j["frequencies_hz"][i - 1].get<double>());
  EXPECT_GT(j["frequencies_hz"][0].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/run.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/surface_00003.vtp"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/nodes_00003.vtp"));
  std::ostringstream out2, err2;
  EXPECT_EQ(cli::run({"modes", scenePath("cantilever-plate-modes"), "--count", "0"}, in, out2, err2), 1);
  EXPECT_EQ(cli::run({"modes", scenePath("cantilever-plate-modes"), "--count", "100000", "--set", "mesh.nx=2", "--set",
                      "mesh.ny=2"},
                     in, out2, err2),
            2)
      << err2.str();
}

TEST(Plot, CommandDrawsACsvAndRefusesBadRows) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/plot";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir + "/ok.csv");
    f << "x,a,b\n0,0,1\n1,1,0\n2,4,1\n";
    std::ofstream g(dir + "/bad.csv");
    g << "x,a\n0,1\n1,abc\n";
  }
  std::filesystem::remove(dir + "/ok.png");
  std::istringstream in;
  std::ostringstream out, err;
  EXPECT_EQ(cli::run({"plot", dir + "/ok.csv", "--png", dir + "/ok.png"}, in, out, err), 0) << err.str();
  EXPECT_GT(std::filesystem::file_size(dir + "/ok.png"), 1000u);
  std::ostringstream err2;
  EXPECT_EQ(cli::run({"plot", dir + "/bad.csv", "--png", dir + "/bad.png"}, in, out, err2), 2);
  EXPECT_NE(err2.str().find("line 3"), std::string::npos) << err2.str();
}
