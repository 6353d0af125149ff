// The Southwell relation of a rotating cantilever (docs/multibody.md, verification): a uniform
// strip clamped at the spin axis (hub radius r = 0) to a hub that a `spinup` driver brings to a
// constant rate Ω about the axis normal to the strip; its first flapwise (out-of-plane) bending
// frequency obeys ω² = ω₀² + K Ω² (centrifugal stiffening). In the dimensionless variables
// ω̄ = ω / √(EI/(ρA L⁴)), Ω̄ = Ω / √(EI/(ρA L⁴)), Wright, Smith, Thresher & Wang (1982, Table 1),
// and Hodges & Rutkowski (1981) tabulate the exact first flapwise frequency of the uniform
// cantilever: ω̄ = 3.5160 at Ω̄ = 0, 3.6816 at Ω̄ = 1, 4.1373 at Ω̄ = 2, so that
// K(Ω̄) = (ω̄² − ω̄₀²)/Ω̄² = 1.1922 at Ω̄ = 1 and 1.1888 at Ω̄ = 2 (K → 1.1933 as Ω̄ → 0, the
// Rayleigh quotient ∫ ½ (L² − x²) φ'² dx / ∫ φ² dx of the non-rotating mode; the coefficient
// is not quite constant). The test measures ω from the zero crossings of the tip's flapwise
// displacement after a small velocity kick in the shape of the first mode, at Ω̄ = 0 and 2.
#include <gtest/gtest.h>

#include <cmath>

#include "Scene.hpp"
#include "Simulation.hpp"

using namespace ancf;

namespace {

/// The strip: L = 1 m, b = 0.05 m, h = 5 mm, aluminium with ν = 0 (the plate bends as the beam
/// EI = E b h³/12), no gravity; nx elements along the span, clamped at x = 0 (the spin axis) to
/// the hub, which a revolute driver spins about world z at Ω after the spin-up of duration Ts.
Json southwellStrip(int nx, double Omega, double Ts, double tEnd, double dt) {
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "ny": 1, "Lx": 1.0, "Ly": 0.05, "thickness": 0.005, "origin": [0, -0.025, 0]},
    "material": {"E": 7e10, "nu": 0.0, "rho": 2700},
    "bodies": [{"name": "hub", "mass": 5.0, "inertia": [0.01, 0.01, 0.00625], "position": [0, 0, 0]}],
    "joints": [{"kind": "revolute", "name": "spindle", "body1": "ground", "body2": "hub", "at": [0, 0, 0],
                "axis": [0, 0, 1], "motion": {"kind": "spinup"}}],
    "attachments": [{"where": {"x": 0}, "body": "hub", "type": "clamp"}],
    "analysis": {"kind": "implicit", "rho_inf": 0.9, "newton_tol": 1e-10, "energy_bound": 0}})");
  j["mesh"]["nx"] = nx;
  j["joints"][0]["motion"]["rate"] = Omega;
  j["joints"][0]["motion"]["duration"] = Ts;
  j["analysis"]["t_end"] = tEnd;
  j["analysis"]["dt"] = dt;
  return j;
}

/// √(EI/(ρA L⁴)) of the strip [rad/s]: the unit of ω̄ and Ω̄.
double frequencyUnit() {
  const double E = 7e10, b = 0.05, h = 0.005, rho = 2700, L = 1.0;
  return std::sqrt(E * b * h * h * h / 12 / (rho * b * h * L * L * L * L));
}

/// The first flapwise frequency [rad/s] of the strip spinning at Ω: spin up over Ts, kick the
/// flapwise velocity in the shape of the uniform-load deflection φ(X) = X²(6 − 4X + X²)/3 (close
/// to the first mode), then time `halfPeriods` + 1 zero crossings of the tip's z.
double flapFrequency(int nx, double Omega, int halfPeriods, double dt, double Ts) {
  // The kick 50 ms after the spin-up; at once without spin (a strip left at rest for long, with
  // no load at all, meets Newton's relative test at the roundoff of a zero residual).
  const double tKick = Omega > 0 ? Ts + 0.05 : 0.0, guess = 2 * M_PI / (3.5 * frequencyUnit());
  const double tEnd = tKick + (halfPeriods + 2) * guess / 2;
  const Scene sc = sceneFromJson(southwellStrip(nx, Omega, Ts, tEnd, dt), "southwell");
  Simulation sim(sc);
  EXPECT_TRUE(sim.advance());  // the start: t = 0
  while (sim.state().solver.t < tKick - 1e-12)
    if (!sim.advance()) {
      ADD_FAILURE() << "the spin-up ended: " << sim.summary().message;
      return 0;
    }
  RunState kicked = sim.state();
  State& s = kicked.solver;
  const VecX e0 = initialState(sc.model).e;
  const double theta = Omega * Ts / 2 + Omega * (s.t - Ts), eps = 1e-3;  // hub angle; kick [m/s]
  const Vec3 span(std::cos(theta), std::sin(theta), 0);
  for (int n = 0; n < sc.model.mesh.nodeCount(); ++n) {
    const double X = e0[coordinateIndex(n, NodalVector::r, 0)];
    const double phi = X * X * (6 - 4 * X + X * X) / 3, dphi = (12 * X - 12 * X * X + 4 * X * X * X) / 3;
    s.v[coordinateIndex(n, NodalVector::r, 2)] += eps * phi;
    s.v[coordinateIndex(n, NodalVector::r_x, 2)] += eps * dphi;
    for (int c = 0; c < 3; ++c) s.v[coordinateIndex(n, NodalVector::r_z, c)] -= eps * dphi * span[c];
  }
  sim.restore(kicked);
  std::vector<double> crossings;
  double tPrev = s.t, zPrev = 0;
  FunctionObserver obs;
  obs.onStep = [&](const Simulation& run) {
    const State& st = run.state().solver;
    const double z = materialPosition(sc.model, st.e, nx - 1, 1.0, 0.5, 0.0).z();
    if (st.t > tPrev && zPrev != 0 && (z < 0) != (zPrev < 0))
      crossings.push_back(tPrev + (st.t - tPrev) * zPrev / (zPrev - z));
    tPrev = st.t;
    zPrev = z;
  };
  sim.addObserver(obs);
  const RunSummary sum = sim.run();
  EXPECT_EQ(sum.status, RunStatus::Completed) << sum.message;
  if (crossings.size() < static_cast<size_t>(halfPeriods) + 1) {
    ADD_FAILURE() << "only " << crossings.size() << " zero crossings";
    return 0;
  }
  return M_PI * halfPeriods / (crossings[static_cast<size_t>(halfPeriods)] - crossings[0]);
}

/// ω̄₀ and ω̄ at Ω̄ of the exact solution (Wright et al. 1982, Table 1; Hodges & Rutkowski 1981).
double exactFlapwise(double Wbar) {
  if (Wbar == 0) return 3.5160;
  if (Wbar == 1) return 3.6816;
  if (Wbar == 2) return 4.1373;
  throw std::invalid_argument("no tabulated value");
}

struct Southwell {
  double w0, w, K, KExact;
};

/// ω̄₀, ω̄ at Ω̄ and K = (ω̄² − ω̄₀²)/Ω̄², measured and exact.
Southwell measure(int nx, double Wbar, int halfPeriods, double dt, double Ts) {
  const double unit = frequencyUnit();
  Southwell r{};
  r.w0 = flapFrequency(nx, 0.0, halfPeriods, dt, Ts) / unit;
  r.w = flapFrequency(nx, Wbar * unit, halfPeriods, dt, Ts) / unit;
  r.K = (r.w * r.w - r.w0 * r.w0) / (Wbar * Wbar);
  const double we = exactFlapwise(Wbar), w0e = exactFlapwise(0);
  r.KExact = (we * we - w0e * w0e) / (Wbar * Wbar);
  std::printf("| %d | %g | %g | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f %% |\n", nx, dt, Wbar, r.w0, r.w,
              exactFlapwise(Wbar), r.K, r.KExact, 100 * (r.K / r.KExact - 1));
  return r;
}

}  // namespace

// The short check (CI): 4 elements, dt = 4 ms, Ω̄ = 2, two periods. The mesh study of the long
// test below (docs/multibody.md) gives K within 4.3 % at 2 elements, 1.1 % at 4 (the plate's
// frequencies converge to the beam's from above), hence the 2.5 % bound here; ω̄₀ within 2 %.
TEST(MultibodySouthwell, FlapwiseFrequencyRisesWithTheSpinRateAsSouthwellSays) {
  std::printf("| elements | dt [s] | Omega bar | w0 bar | w bar | w bar exact | K | K exact | K error |\n");
  const Southwell r = measure(4, 2.0, 4, 4e-3, 0.25);
  EXPECT_NEAR(r.w0, exactFlapwise(0), 0.02 * exactFlapwise(0));
  EXPECT_NEAR(r.K, r.KExact, 0.025 * r.KExact);
  EXPECT_GT(r.w, r.w0 * 1.1);  // it does stiffen
}

// The mesh and step study of docs/multibody.md (tens of seconds: labelled `long`).
TEST(MultibodySouthwellLong, MeshStudy) {
  std::printf("| elements | dt [s] | Omega bar | w0 bar | w bar | w bar exact | K | K exact | K error |\n");
  for (int nx : {2, 4, 8})
    for (double Wbar : {1.0, 2.0}) {
      const Southwell r = measure(nx, Wbar, 6, 2e-3, 0.25);
      EXPECT_NEAR(r.K, r.KExact, (nx == 2 ? 0.08 : 0.025) * r.KExact);
    }
  const Southwell r = measure(8, 2.0, 6, 1e-3, 0.25);  // the step's share
  EXPECT_NEAR(r.K, r.KExact, 0.025 * r.KExact);
}
