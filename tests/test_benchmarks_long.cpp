// Published benchmarks that take seconds (CTest label `long`; CI runs them with the rest):
// Sze, Liu & Lo (2004) test 3.2, the cantilever rolled into a full circle by an end moment,
// against the inextensible elastica (docs/verification.md has the convergence table).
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
