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
#include <tuple>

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

// Similarity (issue 23, item 4): a plate s times as large in every length, of the same material,
// has every ω² divided by s² exactly (the element is exact in its own geometry: K ~ E s, M ~ ρ s³
// on the positions, times s² per gradient). A 100 µm × 100 µm × 1 µm silicon plate in SI units
// against the 1 m × 1 m × 1 cm one: the frequencies ×1e4, to 1e-8. Unscaled, the eigensolver
// returned frequencies up to 26 % off from mode 4 on, with residuals of order 1.
TEST(Modes, ASiliconMicroplateHasTheMetrePlatesFrequenciesTimesTenThousand) {
  const std::vector<std::string> silicon = {"mesh.nx=4", "mesh.ny=4", "material.E=1.69e11", "material.nu=0.28",
                                            "material.rho=2329"};
  std::vector<std::string> micro = silicon;
  micro.insert(micro.end(), {"mesh.Lx=1e-4", "mesh.Ly=1e-4", "mesh.thickness=1e-6"});
  const VibrationModes big = vibrationModes(loadSceneFile(scenePath("cantilever-plate-modes"), silicon).model, 10);
  const VibrationModes small = vibrationModes(loadSceneFile(scenePath("cantilever-plate-modes"), micro).model, 10);
  ASSERT_EQ(small.omega2.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(std::sqrt(small.omega2[i] / big.omega2[i]) / 1e4, 1, 1e-8) << "mode " << i + 1;
    EXPECT_LT(small.residual[i], 1e-10) << i;  // measured: 1e-11 at most
    EXPECT_LT(big.residual[i], 1e-10) << i;
  }
  // And the metre plate's pairs are eigenpairs of its K and M as assembled (unscaled).
  const Scene sc = loadSceneFile(scenePath("cantilever-plate-modes"), silicon);
  Eigen::MatrixXd K, M;
  denseKM(sc.model, K, M);
  for (int i = 0; i < 10; ++i) {
    const VecX f = sc.model.freePart(big.shapes[i]);
    EXPECT_LT((K * f - big.omega2[i] * (M * f)).norm(), 1e-8 * (K * f).norm()) << i;
  }
}

// The same problem by the material: ω² ∝ E/ρ, so E = 1e6 · 1e8 on the free 1 m plate has every
// ω² × 1e8; at E/ρ ≥ 1e14 and at E = 1e150 (before the scaling: wrong frequencies, and no
// rigid-body modes at E = 1e150) the six rigid-body modes stay at zero.
TEST(Modes, AFreePlateKeepsItsRigidBodyModesAndItsFrequenciesAtExtremeStiffness) {
  Json j = loadSceneFile(scenePath("cantilever-plate-modes"), {"mesh.nx=4", "mesh.ny=4"}).json;
  j["constraints"] = Json::array();
  const VibrationModes soft = vibrationModes(sceneFromJson(j, "free-plate").model, 9);
  for (double E : {1e14, 1e150}) {
    j["material"]["E"] = E;
    const VibrationModes stiff = vibrationModes(sceneFromJson(j, "free-plate").model, 9);
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(stiff.omega2[i]), 1e-8 * stiff.omega2[6]) << E << " mode " << i;
    for (int i = 6; i < 9; ++i) EXPECT_NEAR(stiff.omega2[i] / soft.omega2[i] / (E / 1e6), 1, 1e-8) << E << " " << i;
  }
}

// The residual check itself: a pair that is not an eigenpair (ω² off by 1 %, or a vector
// that is not the mode) has a relative residual far above the limit; the true pairs, far below.
TEST(Modes, TheResidualOfAWrongPairIsFarAboveTheLimit) {
  const Scene sc = loadSceneFile(scenePath("cantilever-plate-modes"), {"mesh.nx=3", "mesh.ny=3"});
  Eigen::MatrixXd Kd, Md;
  denseKM(sc.model, Kd, Md);
  const SparseMatrix K = Kd.sparseView(), M = Md.sparseView();
  const VibrationModes modes = vibrationModes(sc.model, 3);
  Eigen::MatrixXd phi(K.rows(), 3);
  VecX w2(3);
  for (int i = 0; i < 3; ++i) {
    phi.col(i) = sc.model.freePart(modes.shapes[i]);
    w2(i) = modes.omega2[i];
  }
  for (double r : modeResiduals(K, M, w2, phi)) EXPECT_LT(r, 1e-10);
  VecX off = w2 * (1 + 1e-2);
  for (double r : modeResiduals(K, M, off, phi)) EXPECT_GT(r, 100 * kModeResidualLimit);
  Eigen::MatrixXd swapped = phi;
  swapped.col(0) = phi.col(1) + phi.col(2);
  EXPECT_GT(modeResiduals(K, M, w2, swapped)[0], 100 * kModeResidualLimit);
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

// Past buckling (issue 23, item 9): the Sze strip (EI = 100, L = 10, ρA = 0.1, ν = 0) simply
// supported at both ends (the end x = 10 free to move along x) and compressed along its axis by
// P = 30, 3.04 times its Euler load P_cr = π² EI / L² = 9.87, stays straight in the static
// analysis (nothing bends it out of its plane), an unstable equilibrium. The beam-column's
// ω² = ω₀² (1 − P / P_cr) (exact for the pinned strip: the sine mode of both) is −2.04 ω₀². The
// command gives that mode a negative frequency and a warning, not 0 Hz in silence.
TEST(Modes, PastBucklingTheNegativeOmegaSquaredIsReportedNotHidden) {
  const std::vector<std::string> sets = {
      "mesh.nx=16", "loads[0].force=[-30,0,0]", "analysis.steps=2",
      R"(constraints=[{"where": {"x": 0}, "type": "spherical"}, {"where": {"x": 10}, "fix": ["r.y", "r.z"]}])"};
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"), sets);
  Simulation sim(sc);
  sim.run();
  ASSERT_TRUE(sim.summary().ok()) << sim.summary().message;
  const VecX state = sim.state().solver.e;
  const VibrationModes loaded = vibrationModes(sc.model, 2, &state);
  const double pCr = M_PI * M_PI * 100 / 100, omega0Squared = std::pow(M_PI, 4) * 100 / (0.1 * 1e4);
  EXPECT_NEAR(vibrationModes(sc.model, 1).omega2[0] / omega0Squared, 1, 0.01);
  EXPECT_LT(loaded.omega2[0], 0);
  EXPECT_NEAR(loaded.omega2[0] / omega0Squared / (1 - 30 / pCr), 1, 0.02);
  EXPECT_GT(loaded.omega2[1], 0);  // 16 ω₀² (1 − P / (4 P_cr)) = 3.85 ω₀²
  std::vector<std::string> args = {"modes", scenePath("sze-cantilever-strip"), "--count", "2", "--about", "static"};
  for (const std::string& k : sets) args.insert(args.end(), {"--set", k});
  std::istringstream in;
  std::ostringstream out, err;
  ASSERT_EQ(cli::run(args, in, out, err), 0) << err.str();
  const Json r = Json::parse(out.str());
  EXPECT_NEAR(r["frequencies_hz"][0].get<double>(), -std::sqrt(-loaded.omega2[0]) / (2 * M_PI),
              1e-6 * std::sqrt(-loaded.omega2[0]));
  ASSERT_EQ(r["warnings"].size(), 1u) << r.dump();
  EXPECT_NE(r["warnings"][0].get<std::string>().find("mode 1 has omega^2 = "), std::string::npos) << r.dump();
  EXPECT_NE(err.str().find("unstable"), std::string::npos) << err.str();
  // The unloaded strip: no warning, and a free plate's rigid-body roundoff stays 0 Hz, unflagged.
  std::ostringstream out2, err2;
  ASSERT_EQ(cli::run({"modes", scenePath("pendulum-3element"), "--count", "4"}, in, out2, err2), 0) << err2.str();
  const Json p = Json::parse(out2.str());
  EXPECT_TRUE(p["warnings"].empty()) << p.dump();
  for (int i = 0; i < 3; ++i) EXPECT_GE(p["frequencies_hz"][i].get<double>(), 0) << p.dump();
}

// Materials at the ends of double precision (issue 23, item 14): what the scaling makes
// solvable gives the frequencies of the similarity (ω ∝ √(E / ρ)); what is beyond double gives
// ModesError with a sentence, never Spectra's own message ("TridiagEigen: eigen decomposition
// failed", "SymShiftInvert: factorization failed"), exit 3.
TEST(Modes, ExtremeMaterialsGiveTheirFrequenciesOrASentence) {
  const std::vector<std::string> base = {"mesh.nx=4", "mesh.ny=4"};
  const double f0 =
      std::sqrt(vibrationModes(loadSceneFile(scenePath("cantilever-plate-modes"), base).model, 1).omega2[0]);
  for (const auto& [key, value, ratio] : std::vector<std::tuple<std::string, double, double>>{{"E", 1e-300, 1e-153},
                                                                                              {"rho", 1e-300, 1e150},
                                                                                              {"rho", 1e300, 1e-150},
                                                                                              {"E", 1e-150, 1e-78},
                                                                                              {"rho", 1e150, 1e-75},
                                                                                              {"rho", 1e-150, 1e75},
                                                                                              {"E", 1e300, 1e147}}) {
    std::vector<std::string> sets = base;
    sets.push_back("material." + key + "=" + formatNumber(value, 17));
    const VibrationModes m = vibrationModes(loadSceneFile(scenePath("cantilever-plate-modes"), sets).model, 1);
    EXPECT_NEAR(std::sqrt(m.omega2[0]) / f0 / ratio, 1, 1e-8) << key << " = " << value;
  }
  // Beyond double: ω² = E / ρ / size² past 1e308 (ρ = 1e-307), a thickness whose mass t³ ρ
  // underflows (before: frequencies of 0 and 1e-5 Hz in silence).
  for (const char* set : {"material.rho=1e-307", "mesh.thickness=1e-200"}) {
    std::istringstream in;
    std::ostringstream out, err;
    const int code = cli::run({"modes", scenePath("cantilever-plate-modes"), "--count", "2", "--set", "mesh.nx=4",
                               "--set", "mesh.ny=4", "--set", set},
                              in, out, err);
    EXPECT_EQ(code, 3) << set << ": " << err.str() << out.str();
    EXPECT_EQ(err.str().find("TridiagEigen"), std::string::npos) << err.str();
    EXPECT_EQ(err.str().find("SymShiftInvert"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("beyond double precision"), std::string::npos) << err.str();
    EXPECT_EQ(out.str(), "");
  }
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
