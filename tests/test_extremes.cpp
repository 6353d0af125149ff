// Stability at the extremes (issue 9, section 3; docs/extremes.md has the tables and plots,
// scripts/extremes.py regenerates them). Each test states its outcome:
//  - the element's thickness ratio a/t from 10 to 1e4, Young's modulus from 1e5 to 2e11 Pa and
//    Poisson's ratio from 0 to 0.499 on the static clamped plate and cantilever strip, against
//    the Kirchhoff and beam closed forms: Newton converges (in how many iterations) and how far
//    the element is off (shear locking as (t/a)^2, Poisson thickness locking as nu -> 1/2); where
//    the statics' load floor hides a load (the strip at a/t >= 1000), the current outcome;
//  - a free steel strip spun at 100 rad/s (scenes/extreme-spinning-strip.json): energy
//    lost at the integrator's order and never gained, the shape steady at the closed-form
//    centrifugal stretch; 20 turns here, the full 1000 turns in ExtremesLong;
//  - the implicit scheme at 100x (and 1000x) the explicit stable step;
//  - the one-element pendulum to 10 s;
//  - 1e6 explicit steps without growth of the resident memory (ExtremesLong);
//  - every bad number refused at load time with its JSON path (beside test_scene.cpp's and
//    test_fuzz.cpp's checks, referenced where they already pin the message).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "Run.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

/// How a run went, and where its first tracked point was at each output.
struct Outcome {
  RunSummary summary;
  std::vector<double> t;
  std::vector<Vec3> r;   ///< first tracked point
  std::vector<Vec3> r2;  ///< second tracked point, where there is one
  std::vector<EnergyRow> energy;
  Vec3 last() const { return r.empty() ? Vec3(Vec3::Constant(std::nan(""))) : r.back(); }
};

Outcome runTracked(const Scene& sc) {
  Outcome out;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow& e) {
    const TrackedPoint& p = sc.output.points.at(0);
    out.t.push_back(s.t);
    out.r.push_back(materialPosition(sc.model, s.e, p.element, p.xi, p.eta, 0));
    if (sc.output.points.size() > 1) {
      const TrackedPoint& q = sc.output.points[1];
      out.r2.push_back(materialPosition(sc.model, s.e, q.element, q.xi, q.eta, 0));
    }
    out.energy.push_back(e);
  };
  out.summary = runScene(sc, o);
  return out;
}

struct Static {
  RunSummary summary;
  double ratio = 0;  ///< deflection over the closed form
};

/// The clamped square plate (scenes/clamped-plate-pressure.json, side 1 m) on n x n elements of
/// thickness h, its pressure scaled to a Kirchhoff centre deflection w: the centre deflection
/// over Kirchhoff's 0.00126532 q a^4 / D.
Static clampedPlate(int n, double h, double nu = 0.0, double E = 1e6, double w = 1e-3) {
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double q = w * D / 0.00126532;
  const Scene sc =
      loadSceneFile(scenePath("clamped-plate-pressure"),
                    {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n), "mesh.thickness=" + num(h),
                     "material.nu=" + num(nu), "material.E=" + num(E), "loads[0].pressure=" + num(q),
                     R"(output.points=[{"name": "C", "at": [0.5, 0.5, 0]}])"});
  const Outcome o = runTracked(sc);
  return {o.summary, o.last().z() / w};
}

/// Sze's cantilever strip (L = 10, b = 1, nu = 0, 32 x 1 elements) of thickness h under a tip
/// shear scaled to a beam-theory deflection of wOverL L: W / (P L^3 / (3 E I)), I = b h^3 / 12.
Scene stripScene(double h, double E, double wOverL) {
  const double L = 10, EI = E * h * h * h / 12;
  const double P = 3 * EI * wOverL * L / (L * L * L);
  return loadSceneFile(scenePath("sze-cantilever-strip"), {"mesh.thickness=" + num(h), "material.E=" + num(E),
                                                           "loads[0].force=[0,0," + num(P) + "]", "analysis.steps=1"});
}

Static strip(double h, double E, double wOverL = 1e-3) {
  const Scene sc = stripScene(h, E, wOverL);
  const Outcome o = runTracked(sc);
  return {o.summary, o.last().z() / (wOverL * 10)};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Statics at the extremes of a/t, E and nu.

TEST(Extremes, ClampedPlateFromAOverT10To1e4ConvergesAndShearLocksAsTOverASquared) {
  // 8 x 8 elements of side a = 1/8. Outcome: Newton converges in at most 3 iterations at every
  // a/t; the centre deflection is 0.733 of Kirchhoff at a/t = 10 and then falls as (t/a)^2
  // (transverse shear locking of the fully integrated element): 3.34e-2, 3.47e-4, 3.47e-6.
  struct Case {
    double at, ratio;
  };
  for (const Case& c : std::vector<Case>{{10, 0.7328}, {100, 3.339e-2}, {1000, 3.466e-4}, {10000, 3.467e-6}}) {
    const Static s = clampedPlate(8, 0.125 / c.at);
    ASSERT_TRUE(s.summary.ok()) << "a/t = " << c.at << ": " << s.summary.message;
    EXPECT_LE(s.summary.newtonIterations, 3) << "a/t = " << c.at;
    EXPECT_NEAR(s.ratio, c.ratio, 2e-3 * c.ratio) << "a/t = " << c.at;
  }
}

TEST(Extremes, ClampedPlateFromNu0To0499ConvergesAndLocksByThePoissonFactor) {
  // 16 x 16, a/h = 100 (element a/t = 6.25), Kirchhoff deflection 1e-4 m = h/100. Outcome:
  // converges in at most 3 iterations at every nu; the deflection over Kirchhoff is (its value
  // at nu = 0, 0.966: shear locking) times the Poisson thickness-locking factor
  // (1 - 2 nu)/(1 - nu)^2 of docs/element.md#locking within 3 % up to nu = 0.45; 1.055 times that product at
  // nu = 0.49 and 1.30 times at nu = 0.499 (deflection 0.0100 of Kirchhoff: locked by a factor
  // of 100, the 3-D law's volumetric stiffness more than the factor says), still converged.
  const Static at0 = clampedPlate(16, 0.01, 0.0, 1e6, 1e-4);
  ASSERT_TRUE(at0.summary.ok()) << at0.summary.message;
  EXPECT_NEAR(at0.ratio, 0.9659, 1e-3);
  struct Case {
    double nu, overFactor, tol;
  };
  for (const Case& c :
       std::vector<Case>{{0.1, 1, 0.03}, {0.3, 1, 0.03}, {0.45, 1, 0.03}, {0.49, 1.055, 0.01}, {0.499, 1.30, 0.02}}) {
    const Static s = clampedPlate(16, 0.01, c.nu, 1e6, 1e-4);
    ASSERT_TRUE(s.summary.ok()) << "nu = " << c.nu << ": " << s.summary.message;
    EXPECT_LE(s.summary.newtonIterations, 3) << "nu = " << c.nu;
    const double locking = (1 - 2 * c.nu) / ((1 - c.nu) * (1 - c.nu));
    EXPECT_NEAR(s.ratio / (at0.ratio * locking), c.overFactor, c.tol) << "nu = " << c.nu;
  }
}

TEST(Extremes, YoungsModulusFrom1e5To2e11GivesTheSameScaledDeflection) {
  // The load scaled with E (the same deflection): the problem is the same up to units, so the
  // ratio to the closed form must not depend on E (no floor, tolerance or scale in Pa that
  // breaks). Outcome: identical to 1e-9 on the clamped plate (16 x 16, nu = 0.3) and the strip
  // (a/t = 3.1), at most 3 Newton iterations for the plate and 6 for the strip.
  const Static plate0 = clampedPlate(16, 0.01, 0.3, 1e6, 1e-4);
  const Static strip0 = strip(0.1, 1.2e6);
  ASSERT_TRUE(plate0.summary.ok() && strip0.summary.ok());
  EXPECT_NEAR(strip0.ratio, 0.99976, 1e-4);
  for (double E : {1e5, 1e7, 1e9, 2e11}) {
    const Static p = clampedPlate(16, 0.01, 0.3, E, 1e-4), s = strip(0.1, E);
    ASSERT_TRUE(p.summary.ok()) << "E = " << E << ": " << p.summary.message;
    ASSERT_TRUE(s.summary.ok()) << "E = " << E << ": " << s.summary.message;
    EXPECT_NEAR(p.ratio, plate0.ratio, 1e-9 * plate0.ratio) << "E = " << E;
    EXPECT_NEAR(s.ratio, strip0.ratio, 1e-9 * strip0.ratio) << "E = " << E;
    EXPECT_LE(p.summary.newtonIterations, 3) << "E = " << E;
    EXPECT_LE(s.summary.newtonIterations, 6) << "E = " << E;
  }
  // The load of E = 1e6 held fixed on the steel plate: w = 4e-10 m, below the reference's own
  // roundoff forces (0.8 of this load) until the statics took those out as a bias; once
  // "converged" with w = 0, then "did not converge". Now the same ratio.
  const Static fixedLoad = clampedPlate(16, 0.01, 0.3, 2e11, 1e-4 * 1e6 / 2e11);
  ASSERT_TRUE(fixedLoad.summary.ok()) << fixedLoad.summary.message;
  EXPECT_NEAR(fixedLoad.ratio, plate0.ratio, 1e-3 * plate0.ratio);
}

TEST(Extremes, CantileverStripFromAOverT10To300MatchesBeamTheory) {
  // 32 x 1 elements, a = 0.3125: W/L = 1e-3. Outcome: converges (6, 12, 19 Newton iterations),
  // within 0.03 % of P L^3 / (3 E I) at a/t = 10, 100, 300 (a slender strip does not shear-lock
  // in this load case: its shear strain vanishes with the constant shear force).
  for (double at : {10.0, 100.0, 300.0}) {
    const Static s = strip(0.3125 / at, 1.2e6);
    ASSERT_TRUE(s.summary.ok()) << "a/t = " << at << ": " << s.summary.message;
    EXPECT_NEAR(s.ratio, 1.0, 3e-4) << "a/t = " << at;
    EXPECT_LE(s.summary.newtonIterations, 20) << "a/t = " << at;
  }
}

// Found by this file: the statics once took a load below 1e-13 E t L for "below the roundoff of
// the elastic forces" and accepted the start as the equilibrium, so that the strip at
// a/t = 3000 "completed" with W = 0, and at a/t = 1000 the load steps crept towards the floor
// without end. Now a residual at roundoff is accepted only once Newton stops reducing it:
// W / beam = 1 within 1 % at a/t = 1000 and 3000. At a/t = 1e4 (t/L = 3e-6) the strip is 2 %
// stiff (0.9804, the same with 1 or 4 load steps: the discrete model's answer, not a solver
// floor).
TEST(Extremes, CantileverStripAtAOverT1000To1e4MatchesBeamTheory) {
  for (double at : {1000.0, 3000.0, 1e4}) {
    const Static s = strip(0.3125 / at, 1.2e6);
    ASSERT_TRUE(s.summary.ok()) << "a/t = " << at << ": " << s.summary.message;
    if (at < 5000) EXPECT_NEAR(s.ratio, 1.0, 0.01) << "a/t = " << at;
    else EXPECT_NEAR(s.ratio, 0.9804, 0.005) << "a/t = " << at;
  }
}

// ---------------------------------------------------------------------------------------------
// The spinning strip.

namespace {

/// The spinning strip's tip radius from the centre and the closed-form radius, the tip's angle.
struct Spin {
  Outcome o;
  double closedRadius;
};

Spin spin(int turns, int stepsPerTurn, double rhoInf) {
  const double T = 2 * M_PI / 100;
  const Scene sc = loadSceneFile(
      scenePath("extreme-spinning-strip"),
      {"analysis.t_end=" + num(turns * T), "analysis.dt=" + num(T / stepsPerTurn), "analysis.rho_inf=" + num(rhoInf)});
  const double rho = 7810, w = 100, E = 2e11, L = 1;
  return {runTracked(sc), L / 2 + rho * w * w * L * L * L / (24 * E)};
}

}  // namespace

TEST(Extremes, SpinningStripKeepsItsCentrifugalStretchAndLosesEnergyAtTheSchemesOrder) {
  // 20 turns at 100 rad/s, rho_inf = 0.9, 80 and 160 steps a turn (690 and 345 times the
  // explicit stable step 1.14e-6 s). Outcome: the energy never grows; it loses 5e-5 and 1.2e-5 of
  // itself in the first turn (the damped start-up transient: second order, ratio 4) and then
  // 8.8e-7 and 1.1e-7 a turn (generalized-alpha's algorithmic damping of the resolved rotation,
  // O((omega dt)^3) a cycle: ratio 8); the tip stays at the closed-form radius L/2 + 1.627e-5 m
  // within 1 % of the stretch at every turn, the centre at the origin, the strip in its plane.
  // 40 steps a turn invert an element within 0.3 s (the unresolved axial and thickness modes are
  // not damped enough at rho_inf = 0.9; docs/extremes.md has rho_inf = 0.5 and 1 too).
  double first[2], perTurn[2];
  for (int k = 0; k < 2; ++k) {
    const Spin s = spin(20, k ? 160 : 80, 0.9);
    ASSERT_TRUE(s.o.summary.ok()) << s.o.summary.message;
    ASSERT_EQ(s.o.r.size(), 21u);
    const double stretch = s.closedRadius - 0.5;
    for (size_t i = 0; i < s.o.r.size(); ++i) {
      EXPECT_NEAR((s.o.r[i] - s.o.r2[i]).norm(), s.closedRadius, 0.01 * stretch) << "turn " << i;
      EXPECT_LT(s.o.r2[i].norm(), 1e-12) << "turn " << i;
      EXPECT_EQ(s.o.r[i].z(), 0.0);
      if (i > 0) {
        EXPECT_LE(s.o.energy[i].error, s.o.energy[i - 1].error + 1e-13) << "turn " << i << ": the energy grew";
      }
    }
    first[k] = -s.o.energy[1].error;
    perTurn[k] = -(s.o.energy[20].error - s.o.energy[10].error) / 10;
  }
  EXPECT_NEAR(first[0], 4.8e-5, 0.5e-5);
  EXPECT_NEAR(perTurn[0], 8.8e-7, 0.5e-7);
  EXPECT_GT(first[0] / first[1], 3.5);
  EXPECT_LT(first[0] / first[1], 5.0);
  EXPECT_GT(perTurn[0] / perTurn[1], 7.0);
  EXPECT_LT(perTurn[0] / perTurn[1], 9.0);
  const Spin coarse = spin(20, 40, 0.9);
  EXPECT_FALSE(coarse.o.summary.ok());
  EXPECT_EQ(coarse.o.summary.failureKind, "inverted_element") << coarse.o.summary.message;
}

TEST(ExtremesLong, SpinningStripFor1000Turns) {
  // The shipped scene: 1000 turns, 80 000 steps (about 35 s). Outcome: completes; the energy
  // falls by 9.3e-4 of itself (5e-5 in the first turn, then 8.8e-7 a turn: rho_inf = 0.9's
  // algorithmic damping, monotone), the tip radius stays within
  // 1 % of the stretch of the closed form at every turn (1.6256e-5 at the end against 1.6271e-5:
  // the 4.6e-4 lower angular velocity of the lost energy gives exactly that).
  const Scene sc = loadSceneFile(scenePath("extreme-spinning-strip"));
  const Outcome o = runTracked(sc);
  ASSERT_TRUE(o.summary.ok()) << o.summary.message;
  ASSERT_EQ(o.r.size(), 1001u);
  const double closed = 0.5 + 7810 * 1e4 / (24 * 2e11);
  double previous = 0;
  for (size_t i = 0; i < o.r.size(); ++i) {
    EXPECT_NEAR((o.r[i] - o.r2[i]).norm(), closed, 0.01 * (closed - 0.5)) << "turn " << i;
    EXPECT_LE(o.energy[i].error, previous + 1e-12) << "turn " << i;  // never grows
    previous = o.energy[i].error;
  }
  EXPECT_NEAR(-o.energy.back().error, 9.3e-4, 0.5e-4);
}

// ---------------------------------------------------------------------------------------------
// The implicit scheme far beyond the explicit limit.

TEST(Extremes, ImplicitSchemeIsStableAt100And1000TimesTheExplicitLimit) {
  // A steel cantilever strip (Sze's geometry on 8 elements, E = 2e11, rho = 7810) released under
  // gravity; explicit stable step 2/omega_max = 1.136e-5 s (power iteration). Outcome at 100x
  // and 1000x that step over two first-mode periods (2.44 s): completes, the energy error stays
  // below 1e-4 (about 6e-6 and 4e-5), and the tip swings down to 1.98 of the static deflection
  // 1.5 rho g L^4 / (E h^2) = 0.5746 m (the step response of the first mode: 2) with a mean of
  // 0.97 of it; the two runs agree on the lowest point within 0.5 %.
  const std::string path = scenePath("sze-cantilever-strip");
  const std::vector<std::string> steel = {"mesh.nx=8", "material.E=2e11", "material.rho=7810",
                                          R"(loads=[{"kind": "gravity", "g": [0, 0, -9.81]}])"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> sets = steel;
    sets.insert(sets.end(), extra.begin(), extra.end());
    return loadSceneFile(path, sets);
  };
  const Scene probe = with({R"(analysis={"kind": "explicit", "t_end": 1e-7, "dt": 1e-8, "stable_step": "power"})"});
  const RunSummary ps = runScene(probe, {});
  ASSERT_TRUE(ps.ok()) << ps.message;
  EXPECT_NEAR(ps.stableStep, 1.1363e-5, 1e-8);
  const double wStatic = 1.5 * 7810 * 9.81 * 1e4 / (2e11 * 0.01);
  double lowest[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = (k ? 1000 : 100) * ps.stableStep;
    const Outcome o =
        runTracked(with({R"(analysis={"kind": "implicit", "t_end": 2.44, "rho_inf": 0.9, "dt": )" + num(dt) + "}",
                         "output.interval=" + num(dt)}));
    ASSERT_TRUE(o.summary.ok()) << o.summary.message;
    EXPECT_LT(o.summary.maxEnergyError, 1e-4);
    double low = 0, mean = 0;
    for (const Vec3& r : o.r) low = std::min(low, r.z()), mean += r.z() / o.r.size();
    EXPECT_NEAR(-low / wStatic, 1.98, 0.03) << "dt = " << dt;
    EXPECT_NEAR(-mean / wStatic, 0.97, 0.03) << "dt = " << dt;
    lowest[k] = low;
  }
  EXPECT_NEAR(lowest[1] / lowest[0], 1.0, 5e-3);
}

TEST(Extremes, SoftPendulumAt100TimesTheExplicitLimitNeedsFullNumericalDamping) {
  // The one-element pendulum (E = 1e5: the stable step 1.39e-3 s is set by its swing, not by a
  // stiff mode). Outcome at 100x (dt = 0.139 s, 15 steps over 2 s): with the scene's
  // rho_inf = 0.9 Newton does not converge at t = 0.42 s; with rho_inf = 0 it completes with no
  // energy growth (the energy falls by up to 47 % of its scale: stable, not accurate).
  const std::string path = scenePath("pendulum-1element");
  const double dt = 100 * 1.3894550298075327e-3;
  const Outcome damped =
      runTracked(loadSceneFile(path, {"analysis.dt=" + num(dt), "output.interval=" + num(dt), "analysis.rho_inf=0"}));
  ASSERT_TRUE(damped.summary.ok()) << damped.summary.message;
  for (const EnergyRow& e : damped.energy) EXPECT_LE(e.error, 1e-9) << "t = " << e.t;
  EXPECT_NEAR(damped.summary.maxEnergyError, 0.475, 0.02);
  const Outcome scene = runTracked(loadSceneFile(path, {"analysis.dt=" + num(dt), "output.interval=" + num(dt)}));
  EXPECT_FALSE(scene.summary.ok());
  EXPECT_EQ(scene.summary.failureKind, "newton_diverged") << scene.summary.message;
}

// ---------------------------------------------------------------------------------------------
// The one-element pendulum to 10 s.

TEST(Extremes, OneElementPendulumTo10Seconds) {
  // The shipped scene (generalized-alpha rho_inf = 0.9, dt = 5e-4, inversion "warn") run to 10 s:
  // 20 000 steps, about 2 s. Outcome: completes, every output finite, H stays within the reach
  // of the joint (stretched by at most 60 %), the energy never grows: within 1e-4 of its scale
  // until Gauss points start to invert at t = 3.18 s (at most 18 at once; the 2 s run's
  // description says the default quadrature inverts at 1.087 s), then falling to -0.89 % at
  // 10 s, -0.96 % at most, with the default modified Newton (full Newton's path through the
  // inversions differs: -0.99 % at 10 s, -1.35 % at most).
  const Outcome o = runTracked(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=10"}));
  ASSERT_TRUE(o.summary.ok()) << o.summary.message;
  EXPECT_NEAR(o.t.back(), 10.0, 1e-9);
  EXPECT_EQ(o.r.size(), 2001u);
  for (size_t i = 0; i < o.r.size(); ++i) {
    ASSERT_TRUE(o.r[i].allFinite()) << "t = " << o.t[i];
    EXPECT_LT(o.r[i].norm(), 1.6 * std::sqrt(2.0) * 0.3) << "t = " << o.t[i];
    EXPECT_LT(std::abs(o.energy[i].error), 0.015) << "t = " << o.t[i];
    EXPECT_LE(o.energy[i].error, 1e-9) << "t = " << o.t[i];
    if (o.t[i] < 3.17) { EXPECT_LT(std::abs(o.energy[i].error), 1e-4) << "t = " << o.t[i]; }
  }
  EXPECT_NEAR(o.summary.maxEnergyError, 0.00965, 5e-4);
  ASSERT_TRUE(o.summary.inversion.happened());
  EXPECT_NEAR(o.summary.inversion.t, 3.179, 2e-3);
  EXPECT_EQ(o.summary.inversion.maxPoints, 18);
}

// ---------------------------------------------------------------------------------------------
// A million explicit steps.

namespace {
long residentKiB() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}
}  // namespace

TEST(ExtremesLong, AMillionExplicitStepsWithoutMemoryGrowth) {
  // scenes/extreme-million-explicit-steps.json: one clamped element vibrating, 1e6 central-
  // difference steps (about 11 s), stepped by Simulation::advance() with its 200 output rows.
  // Outcome: the resident memory after 1e6 steps is that after 1e4 within 256 KiB (a leak of one
  // byte a step would show as 1 MB), the run completes with the energy within 1e-4.
  const Scene sc = loadSceneFile(scenePath("extreme-million-explicit-steps"));
  Simulation sim(sc);
  long steps = 0, early = -1;
  while (sim.advance()) {
    if (++steps == 10000) early = residentKiB();
  }
  const long late = residentKiB();
  const RunSummary s = sim.summary();
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(s.steps, 1000000);
  ASSERT_GT(early, 0);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed blocks in its quarantine (256 MB), so RSS grows by design
  // there; the sanitizer build still runs the million steps for its own checks.
  std::printf("under AddressSanitizer: the RSS bound is not checked (quarantine)\n");
#else
  EXPECT_LT(late - early, 256) << "VmRSS " << early << " KiB after 1e4 steps, " << late << " KiB after 1e6";
#endif
  EXPECT_LT(s.maxEnergyError, 1e-4);
  std::printf("VmRSS: %ld KiB after 1e4 steps, %ld KiB after %ld\n", early, late, steps);
}

// ---------------------------------------------------------------------------------------------
// Bad numbers are refused when the scene is loaded, each with its JSON path. Already pinned in
// test_scene.cpp: nu = 0.5 and dt < 0 (Scene.WrongTypesAndRangesSayWhatWasExpected), nx = 0.5,
// ids and counts beyond an int and 1e400 in a file or a --set (Scene.IdsAndCountsDoNotWrap...),
// an inverted reference (Scene.InvertedReferenceMeshIsReported), two constraints that disagree
// on a coordinate and a mesh with every coordinate constrained (Scene.WrongButWellFormed... and
// Scene.EveryOtherSemanticMessage); test_fuzz.cpp's 4000 mutations (±1e308, 0, -0, denormals,
// "NaN" as text) each refused with a sentence or run finite. Here: NaN and Inf as the numbers a
// program (the GUI, a script through sceneFromJson) can hand over, zero sizes, coincident nodes,
// and over-constrained coordinates.

namespace {

Json small() {
  return Json::parse(R"({
    "version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 1, "Ly": 0.5, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "constraints": [{"where": {"x": 0}, "type": "clamp"}],
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "analysis": {"kind": "implicit", "t_end": 0.1, "dt": 0.01},
    "output": {"points": [{"name": "P", "element": 1, "xi": 1, "eta": 1}]}
  })");
}

/// A one-element explicit mesh with its four nodes given (node k at corners[k]).
Json nodesMesh(const std::vector<Vec3>& corners) {
  Json nodes = Json::array();
  for (const Vec3& c : corners) nodes.push_back({c.x(), c.y(), c.z(), 1, 0, 0, 0, 1, 0, 0, 0, 1});
  return {{"kind", "nodes"},
          {"thickness", 0.01},
          {"nodes", nodes},
          {"elements", {{{"nodes", {0, 1, 2, 3}}, {"a", 1}, {"b", 1}}}}};
}

std::vector<std::string> refusals(const Json& j, const std::vector<std::string>& sets = {}) {
  try {
    sceneFromJson(j, "extreme.json", sets);
  } catch (const SceneLoadError& e) {
    std::vector<std::string> out;
    for (const SceneIssue& i : e.issues) out.push_back(i.str());
    return out;
  }
  return {};
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(ExtremesRefused, NaNAndInfEverywhereANumberGoes) {
  // Every number of the scene, one at a time, set to NaN, +Inf and -Inf: refused with the path
  // of that number (and only that problem).
  const Json base = small();
  std::vector<std::pair<Json::json_pointer, std::string>> numbers;  // where, and its path a.b[0]
  std::function<void(const Json&, const Json::json_pointer&, const std::string&)> walk =
      [&](const Json& j, const Json::json_pointer& at, const std::string& path) {
        if (j.is_number() && path != "version") numbers.emplace_back(at, path);
        if (j.is_object())
          for (auto it = j.begin(); it != j.end(); ++it)
            walk(it.value(), at / it.key(), path.empty() ? it.key() : path + "." + it.key());
        if (j.is_array())
          for (size_t i = 0; i < j.size(); ++i) walk(j[i], at / i, path + "[" + std::to_string(i) + "]");
      };
  walk(base, Json::json_pointer(), "");
  ASSERT_GE(numbers.size(), 15u);
  for (const auto& [at, path] : numbers)
    for (double bad : {kNaN, kInf, -kInf}) {
      Json j = base;
      j[at] = bad;
      const auto p = refusals(j);
      ASSERT_EQ(p.size(), 1u) << path << " = " << bad << (p.empty() ? ": accepted" : "");
      EXPECT_EQ(p[0].rfind(path + ": expected ", 0), 0u) << p[0];
    }
}

TEST(ExtremesRefused, NaNAndInfSentencesArePinned) {
  Json j = small();
  j["material"]["E"] = kNaN;
  j["mesh"]["thickness"] = kInf;
  j["loads"][0]["g"][2] = -kInf;
  j["analysis"]["dt"] = kNaN;
  const auto p = refusals(j);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "analysis.dt: expected a number > 0, got null");
  EXPECT_EQ(p[1], "loads[0].g[2]: expected a number, got null");
  EXPECT_EQ(p[2], "material.E: expected a number > 0, got null");
  EXPECT_EQ(p[3], "mesh.thickness: expected a number > 0, got null");
  // The same through --set, where the text is not JSON: "nan", "inf", "1e999".
  const auto q = refusals(small(), {"material.E=nan", "material.rho=inf", "mesh.Lx=-inf"});
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0], "material.E: expected a number > 0, got \"nan\"");
  EXPECT_EQ(q[1], "material.rho: expected a number > 0, got \"inf\"");
  EXPECT_EQ(q[2], "mesh.Lx: expected a number > 0, got \"-inf\"");
  EXPECT_EQ(refusals(small(), {"material.E=1e999"}),
            std::vector<std::string>{"(scene): --set material.E: the number 1e999 is too large for a double"});
  // Initial coordinates and velocities of a node, and the rows of an explicit mesh.
  j = small();
  j["initial"]["nodes"] = {{{"node", 2}, {"v", std::vector<double>(12, 0.0)}, {"e", std::vector<double>(12, 0.0)}}};
  j["initial"]["nodes"][0]["v"][4] = kInf;
  j["initial"]["nodes"][0]["e"][0] = kNaN;
  j["initial"]["velocity"] = {0, kNaN, 0};
  const auto r = refusals(j);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], "initial.nodes[0].e[0]: expected a number, got null");
  EXPECT_EQ(r[1], "initial.nodes[0].v[4]: expected a number, got null");
  EXPECT_EQ(r[2], "initial.velocity[1]: expected a number, got null");
  j = small();
  j["mesh"] = nodesMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  j["mesh"]["nodes"][2][7] = kNaN;
  j["constraints"] = Json::array();
  j["output"]["points"][0]["element"] = 0;
  EXPECT_EQ(refusals(j), std::vector<std::string>{"mesh.nodes[2][7]: expected a number, got null"});
}

TEST(ExtremesRefused, ZeroSizes) {
  Json j = small();
  j["mesh"]["Lx"] = 0;
  j["mesh"]["Ly"] = -0.0;
  j["mesh"]["thickness"] = 0;
  j["mesh"]["ny"] = 0;
  auto p = refusals(j);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "mesh.Lx: expected a number > 0, got 0");
  EXPECT_EQ(p[1], "mesh.Ly: expected a number > 0, got -0.0");
  EXPECT_EQ(p[2], "mesh.ny: expected an integer ≥ 1, got 0");
  EXPECT_EQ(p[3], "mesh.thickness: expected a number > 0, got 0");
  j = small();
  j["mesh"] = nodesMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  j["mesh"]["elements"][0]["a"] = 0;
  j["mesh"]["elements"][0]["thickness"] = 0;
  j["constraints"] = Json::array();
  j["output"]["points"][0]["element"] = 0;
  p = refusals(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "mesh.elements[0].a: expected a number > 0, got 0");
  EXPECT_EQ(p[1], "mesh.elements[0].thickness: expected a number > 0, got 0");
  // A zero time step, end time, output interval, ramp duration.
  j = small();
  j["analysis"]["dt"] = 0;
  j["analysis"]["t_end"] = 0;
  j["output"]["interval"] = 0;
  j["loads"][0]["scale"] = {{"kind", "ramp"}, {"duration", 0}};
  p = refusals(j);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "analysis.dt: expected a number > 0, got 0");
  EXPECT_EQ(p[1], "analysis.t_end: expected a number > 0, got 0");
  EXPECT_EQ(p[2], "loads[0].scale.duration: expected a number > 0, got 0");
  EXPECT_EQ(p[3], "output.interval: expected a number > 0, got 0");
  // A zero gradient in the reference (a node's r_z of length 0): the element is degenerate.
  j = small();
  j["mesh"] = nodesMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  for (int k = 9; k < 12; ++k) j["mesh"]["nodes"][1][k] = 0.0;
  j["constraints"] = Json::array();
  j["output"]["points"][0]["element"] = 0;
  p = refusals(j);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("mesh: the reference mesh is invalid: element 0 ", 0), 0u) << p[0];
}

TEST(ExtremesRefused, CoincidentNodes) {
  // Two corners of one element at the same point (a triangle, or all four at one point): the
  // reference Jacobian is singular there; refused naming the element.
  for (const std::vector<Vec3>& corners :
       std::vector<std::vector<Vec3>>{{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}},  // B = C
                                      {{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}},  // A = B
                                      {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}}) {
    Json j = small();
    j["mesh"] = nodesMesh(corners);
    j["constraints"] = Json::array();
    j["output"]["points"][0]["element"] = 0;
    const auto p = refusals(j);
    ASSERT_EQ(p.size(), 1u) << (p.empty() ? "accepted" : p[0]);
    EXPECT_EQ(p[0].rfind("mesh: the reference mesh is invalid: element 0 ", 0), 0u) << p[0];
  }
  // One node id used twice by an element.
  Json j = small();
  j["mesh"] = nodesMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  j["mesh"]["elements"][0]["nodes"] = {0, 1, 1, 3};
  j["constraints"] = Json::array();
  j["output"]["points"][0]["element"] = 0;
  const auto p = refusals(j);
  ASSERT_FALSE(p.empty());
  EXPECT_NE(p[0].find("mesh"), std::string::npos) << p[0];
}

TEST(ExtremesRefused, OverConstrainedCoordinates) {
  // Disagreeing constraints on one coordinate and a fully constrained mesh are pinned in
  // test_scene.cpp; here: the whole model fixed by `where` and by explicit nodes, and a
  // coordinate fixed and prescribed to move in the same constraint list.
  Json j = small();
  j["constraints"] = {{{"nodes", {0, 1, 2, 3, 4, 5}}, {"type", "clamp_normal"}}};
  EXPECT_EQ(refusals(j), std::vector<std::string>{"constraints: every coordinate is constrained: nothing to solve"});
  j = small();
  j["constraints"].push_back(
      {{"where", {{"x", 0}}}, {"fix", {"r.z"}}, {"motion", {{"kind", "sine"}, {"amplitude", 0.1}, {"frequency", 1}}}});
  const auto p = refusals(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0],
            "constraints[1]: coordinate r.z of node 0 is also constrained by constraints[0], with another motion");
  EXPECT_EQ(p[1],
            "constraints[1]: coordinate r.z of node 3 is also constrained by constraints[0], with another motion");
}

TEST(ExtremesRefused, HugeButFiniteNumbersAreRefusedOrStopWithASentence) {
  // Numbers above 1e300 are refused by every rule, with a sentence that hides that bound
  // (reported in docs/extremes.md): "expected a number > 0, got 1e+308".
  Json j = small();
  j["material"]["E"] = 1e308;
  EXPECT_EQ(refusals(j), std::vector<std::string>{"material.E: expected a number > 0, got 1e+308"});
  // Finite numbers the rules accept whose products overflow: E and rho of 1e299, a velocity of
  // 1e200 m/s, a gravity of 1e299. Outcome: loaded (not refused), and the first step stops as
  // "not_finite" with a sentence and the last good state t = 0: never a NaN state. (For
  // E = 1e299 the sentence blames the coordinates: "the deformation gradient of element 0 is NaN
  // or Inf: the coordinates are beyond what double precision can evaluate".)
  for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
           {"material.E=1e299"}, {"material.rho=1e299"}, {"initial.velocity=[1e200,0,0]"}, {"loads[0].g=[0,0,-1e299]"}}) {
    const Scene sc = sceneFromJson(small(), "huge", sets);
    Simulation sim(sc);
    sim.advance();
    sim.advance();
    const RunSummary s = sim.summary();
    EXPECT_EQ(s.status, RunStatus::Failed) << sets[0];
    EXPECT_EQ(s.failureKind, "not_finite") << sets[0];
    EXPECT_NE(s.message.find("(last good state: t = 0)"), std::string::npos) << s.message;
    EXPECT_TRUE(sim.state().solver.e.allFinite()) << sets[0];
  }
}
