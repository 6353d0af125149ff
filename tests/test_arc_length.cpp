// The arc-length continuation of static runs (core/solve/ArcLength.hpp, Crisfield 1981) against
// independent truth: load control's path where there is no limit point (Sze 3.1's cantilever
// strip), the equilibrium of every converged point, and a shallow clamped arch whose snap-through
// load control jumps across while arc length traces its limit point and falling branch.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "ArcLength.hpp"
#include "Assembly.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"

using namespace ancf;

namespace {

struct PathPoint {
  double tau;
  VecX e;
};

std::vector<PathPoint> trace(const Scene& sc, RunSummary& sum) {
  std::vector<PathPoint> out;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) { out.push_back({s.t, s.e}); };
  sum = runScene(sc, o);
  return out;
}

Scene strip(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"mesh.nx=8", "analysis.steps=10"};
  all.insert(all.end(), sets.begin(), sets.end());
  return loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-strip.json", all);
}

/// Half of a shallow clamped circular arch (ν = 0, one element wide: a plane arch), R = 100,
/// half-angle 10° (rise 1.52, half-span 17.4), h = 0.2, under a crown line load q = 60 (inward),
/// the crown y = 0 a symmetry plane; nx elements from the crown to the clamp.
Scene arch(int nx, const std::string& continuation, int steps = 20) {
  const double R = 100, angle = 10;
  Json j = {
      {"version", 1},
      {"name", "shallow-arch"},
      {"mesh",
       {{"kind", "cylinder"}, {"radius", R}, {"length", 1.0}, {"angle", angle}, {"nx", nx}, {"ny", 1}, {"thickness", 0.2}}},
      {"material", {{"E", 1e7}, {"nu", 0.0}, {"rho", 1.0}}},
      {"constraints",
       {{{"where", {{"y", 0}}}, {"fix", {"r.y", "r_y.y", "r_z.y", "r_x.x", "r_x.z"}}},
        {{"where", {{"y", R * std::sin(angle * std::numbers::pi / 180)}}}, {"type", "clamp_normal"}}}},
      {"loads", {{{"kind", "line"}, {"where", {{"y", 0}}}, {"force", {-60.0, 0, 0}}}}},
      {"analysis", {{"kind", "static"}, {"steps", steps}, {"continuation", continuation}}},
      {"output", {{"points", {{{"name", "CROWN"}, {"at", {R, 0, 0.5}}}}}}}};
  return sceneFromJson(j, "shallow-arch");
}

/// The crown's inward deflection R − x.
double crownDeflection(const Scene& sc, const VecX& e) {
  const TrackedPoint& p = sc.output.points.at(0);
  return 100.0 - materialPosition(sc.model, e, p.element, p.xi, p.eta, 0).x();
}

/// The relative equilibrium residual |R(e, τ)| / force scale as staticNewton measures it.
double relativeResidual(const Model& m, const VecX& e, double tau) {
  const SystemPattern pattern(m);
  const StaticResidual residual(m, pattern);
  AssemblyRequest req;
  req.time = tau;
  req.statics = true;
  AssemblyResult f;
  assemble(m, pattern, e, req, f);
  VecX rf;
  return residual.free(f, rf) / residual.scale(f);
}

/// (a) The arc-length points of `sc` (a path without a limit point) lie on load control's path:
/// at each point's τ, load control's equilibrium (Newton at that τ from the previous one) is the
/// same state; returns the largest difference of a free coordinate.
double offTheLoadControlledPath(const Scene& sc) {
  RunSummary sum;
  const std::vector<PathPoint> path = trace(sc, sum);
  EXPECT_TRUE(sum.ok()) << sum.message;
  EXPECT_GE(path.size(), 5u);
  EXPECT_EQ(path.back().tau, 1.0);  // landed on τ = 1 exactly
  const Model& m = sc.model;
  const SystemPattern pattern(m);
  LinearSolver solver(true);
  StaticSettings st;
  st.newton.tolerance = sc.analysis.newtonTol;
  State lc = initialState(m);
  double worst = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    EXPECT_GT(path[k].tau, path[k - 1].tau) << "no limit point on this path";
    StepReport rep;
    AssemblyResult f;
    std::string hist;
    EXPECT_TRUE(staticNewton(m, pattern, solver, lc, path[k].tau, st, rep, f, &hist)) << hist;
    worst = std::max(worst, (m.freePart(lc.e) - m.freePart(path[k].e)).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

}  // namespace

// (a) Sze 3.1's strip under its end shear. Both converged to the relative residual 1e-8: the
// states agree to that scale of the 10 m strip's deflections (measured 1.4e-9 in the largest
// free coordinate).
TEST(ArcLength, StripPathLiesOnTheLoadControlledPath) {
  EXPECT_LT(offTheLoadControlledPath(strip({"analysis.continuation=\"arc-length\""})), 1e-7);
}

// (a) The same strip with no load, its tip edge moved up by 3τ (a prescribed motion: ∂R/∂τ
// comes from the prescribed coordinates alone).
TEST(ArcLength, PrescribedTipMotionFollowsTheLoadControlledPath) {
  Json j = strip({"analysis.continuation=\"arc-length\""}).json;
  j["loads"] = Json::array();
  j["constraints"].push_back({{"where", {{"x", 10}}}, {"fix", {"r.z"}}, {"motion", {{"kind", "linear"}, {"rate", 3.0}}}});
  EXPECT_LT(offTheLoadControlledPath(sceneFromJson(j, "strip-lifted")), 1e-7);
}

// (b) Every converged point of both paths satisfies R(e, τ) = 0 to the Newton tolerance.
TEST(ArcLength, EveryConvergedPointIsInEquilibrium) {
  for (const Scene& sc : {strip({"analysis.continuation=\"arc-length\""}), arch(8, "arc-length")}) {
    RunSummary sum;
    const std::vector<PathPoint> path = trace(sc, sum);
    ASSERT_TRUE(sum.ok()) << sum.message;
    for (size_t k = 1; k < path.size(); ++k)
      EXPECT_LE(relativeResidual(sc.model, path[k].e, path[k].tau), sc.analysis.newtonTol)
          << sc.name << " point " << k << " at tau " << path[k].tau;
  }
}

namespace {

struct Snap {
  double tauMax = 0;  ///< the first limit point's load factor (the parabola through its three points)
  double tauMin = 2;  ///< the lowest τ after it
  bool limit = false;
};

Snap limitPoint(const Scene& sc, const std::vector<PathPoint>& path) {
  Snap s;
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    if (!s.limit && path[k].tau > path[k - 1].tau && path[k].tau > path[k + 1].tau) {
      // τ(w) through the three points about the maximum, w the crown deflection: its vertex.
      const double x0 = crownDeflection(sc, path[k - 1].e), x1 = crownDeflection(sc, path[k].e),
                   x2 = crownDeflection(sc, path[k + 1].e);
      const double y0 = path[k - 1].tau, y1 = path[k].tau, y2 = path[k + 1].tau;
      const double d1 = (y1 - y0) / (x1 - x0), d2 = (y2 - y1) / (x2 - x1), a = (d2 - d1) / (x2 - x0);
      const double xm = 0.5 * (x0 + x1) - d1 / (2 * a);
      s.tauMax = y0 + d1 * (xm - x0) + a * (xm - x0) * (xm - x1);
      s.limit = true;
    } else if (s.limit) {
      s.tauMin = std::min(s.tauMin, path[k].tau);
    }
  }
  return s;
}

}  // namespace

// (c) The shallow arch's snap-through: arc length traces τ up to a maximum, down the unstable
// branch (to below 60 % of the maximum) and up again to τ = 1 on the snapped side. The limit
// load converges with the mesh (measured 0.4826, 0.4630, 0.4590 of q on 8, 16, 32 elements),
// and it lies inside load control's jump, which lands on the arc-length path's snapped branch.
TEST(ArcLength, ShallowArchTracesItsSnapThrough) {
  Snap snaps[2];
  std::vector<PathPoint> path8;
  for (int r = 0; r < 2; ++r) {
    const Scene sc = arch(8 << r, "arc-length", 40);
    RunSummary sum;
    std::vector<PathPoint> path = trace(sc, sum);
    ASSERT_TRUE(sum.ok()) << sum.message;
    EXPECT_EQ(path.back().tau, 1.0);
    snaps[r] = limitPoint(sc, path);
    ASSERT_TRUE(snaps[r].limit) << "no limit point on " << (8 << r) << " elements";
    EXPECT_LT(snaps[r].tauMin, 0.6 * snaps[r].tauMax);
    if (r == 0) path8 = std::move(path);
  }
  EXPECT_GT(snaps[0].tauMax, snaps[1].tauMax);  // the coarse mesh is the stiffer
  EXPECT_NEAR(snaps[0].tauMax / snaps[1].tauMax, 1.0, 0.05);
  EXPECT_NEAR(snaps[1].tauMax, 0.463, 0.005);  // measured; 0.459 on 32 elements
  // Load control on 8 elements: its largest jump of the crown brackets the limit load.
  const Scene lc = arch(8, "load", 40);
  RunSummary sum;
  const std::vector<PathPoint> levels = trace(lc, sum);
  ASSERT_TRUE(sum.ok()) << sum.message;
  size_t jump = 1;
  for (size_t k = 1; k < levels.size(); ++k)
    if (crownDeflection(lc, levels[k].e) - crownDeflection(lc, levels[k - 1].e) >
        crownDeflection(lc, levels[jump].e) - crownDeflection(lc, levels[jump - 1].e))
      jump = k;
  EXPECT_LE(levels[jump - 1].tau, snaps[0].tauMax);
  EXPECT_GE(levels[jump].tau, snaps[0].tauMax);
  // Where it lands: the arc-length path's snapped branch at the same τ (after its minimum).
  const double wJump = crownDeflection(lc, levels[jump].e);
  EXPECT_GT(wJump, 4 * crownDeflection(lc, levels[jump - 1].e));
  bool found = false;
  for (size_t k = 1; k < path8.size(); ++k) {
    const double t0 = path8[k - 1].tau, t1 = path8[k].tau;
    if (t1 > t0 && t0 <= levels[jump].tau && levels[jump].tau <= t1 && crownDeflection(lc, path8[k].e) > wJump / 2) {
      const double f = (levels[jump].tau - t0) / (t1 - t0);
      const double w = (1 - f) * crownDeflection(lc, path8[k - 1].e) + f * crownDeflection(lc, path8[k].e);
      EXPECT_NEAR(w, wJump, 0.01 * wJump);
      found = true;
    }
  }
  EXPECT_TRUE(found) << "the arc-length path never reaches load control's level " << levels[jump].tau << " again";
}

// Where the method cannot apply, the scene says so with the JSON path.
TEST(ArcLength, RefusedWithConjugateGradients) {
  Json j = strip({}).json;
  j["analysis"]["continuation"] = "arc-length";
  j["analysis"]["linear_solver"] = "pcg";
  try {
    (void)sceneFromJson(j, "strip-pcg");
    FAIL() << "accepted";
  } catch (const SceneLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("analysis.linear_solver"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("indefinite"), std::string::npos) << e.what();
  }
}

// The arc length's memory (Δs, the previous point) is all in the State: a run restored past the
// limit point, where τ falls, goes on bit for bit; and a stop between iterations keeps the last
// converged point.
TEST(ArcLength, RestoredPastTheLimitPointContinuesBitForBitAndStops) {
  const Scene sc = arch(8, "arc-length", 40);
  Simulation a(sc);
  double peak = 0;
  while (a.advance() && !(a.state().solver.t < peak - 0.05)) peak = std::max(peak, a.state().solver.t);
  ASSERT_LT(a.state().solver.t, peak - 0.05) << "never past the limit point";
  const RunState mid = a.state();
  a.run();
  Simulation b(sc);
  b.restore(mid);
  b.run();
  ASSERT_EQ(b.summary().status, RunStatus::Completed) << b.summary().message;
  EXPECT_EQ(b.state().solver.t, 1.0);
  EXPECT_TRUE((a.state().solver.e.array() == b.state().solver.e.array()).all());
  EXPECT_EQ(a.state().record.newtonIterations, b.state().record.newtonIterations);
  std::atomic<bool> stop{true};
  Simulation c(sc, &stop);
  c.run();
  EXPECT_EQ(c.summary().status, RunStatus::Stopped);
  EXPECT_EQ(c.state().solver.t, 0.0);
}
