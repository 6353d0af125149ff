// Published benchmarks that take seconds (CTest label `long`; CI runs them with the rest):
// Sze, Liu & Lo (2004) test 3.2, the cantilever rolled into a full circle by an end moment,
// against the inextensible elastica, and the simply supported square plate under pressure against
// Kirchhoff (docs/verification.md has the convergence tables).
#include <gtest/gtest.h>

#include <cmath>

#include "Run.hpp"
#include "Scene.hpp"

using namespace ancf;

TEST(SzeMoment, RollsIntoAFullCircleWithinTheConvergedDistanceFromTheElastica) {
  // The shipped 64-element scene. Converged by refinement (64, 128, 256 elements) the tip at
  // M_max stays 1.2e-3 L from the elastica (finite-thickness St. Venant–Kirchhoff is not the
  // inextensible elastica); 32 elements are 2e-2 L off. Hold every quarter of the load to 2e-3 L.
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-moment.json");
  const double L = 12, EI = 1.2e6 * 1.0 * 1e-3 / 12;
  const double Mmax = 2 * M_PI * EI / L;
  ASSERT_NEAR(-sc.json["loads"][0]["moment"][1].get<double>(), Mmax, 1e-12 * Mmax);
  const TrackedPoint& p = sc.output.points.at(0);
  ASSERT_EQ(p.name, "TIP");
  int checked = 0;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) {
    for (int q = 1; q <= 4; ++q) {
      if (std::abs(s.t - q / 4.0) > 1e-9) continue;
      const double kappa = s.t * Mmax / EI, theta = kappa * L;
      const Vec3 exact(std::sin(theta) / kappa, 0.5, (1 - std::cos(theta)) / kappa);
      const Vec3 r = materialPosition(sc.model, s.e, p.element, p.xi, p.eta, 0);
      EXPECT_LT((r - exact).norm(), 2e-3 * L) << "M/M_max = " << s.t << ": tip " << r.transpose();
      ++checked;
    }
  };
  const RunSummary sum = runScene(sc, o);
  ASSERT_TRUE(sum.ok()) << sum.message;
  EXPECT_EQ(checked, 4);
  EXPECT_LT(sum.maxEnergyError, 3e-3);  // trapezoidal work of the load steps
}

TEST(SimplySupportedPlate, CentreDeflectionMatchesKirchhoffAndThePoissonLockingFactor) {
  // The shipped 32 × 32 scene, q = 1e-3: w_c = 0.00406235 q a⁴ / D (Timoshenko & Woinowsky-Krieger).
  // ν = 0: within 1 % (measured 1.0028: shear deformation at a/h = 100 and the mesh); ν = 0.3: the
  // Poisson-locking factor (1 − 2ν)/(1 − ν)² = 0.816 of docs/element.md#locking within 1 % (measured 0.8178).
  for (double nu : {0.0, 0.3}) {
    const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/simply-supported-plate-pressure.json",
                                   {"material.nu=" + std::to_string(nu)});
    const TrackedPoint& c = sc.output.points.at(0);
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
    const double kirchhoff = 0.00406235 * 1e-3 / D;
    const double locking = (1 - 2 * nu) / ((1 - nu) * (1 - nu));
    EXPECT_NEAR(w / kirchhoff, locking, 0.01 * locking) << "nu = " << nu;
  }
}
