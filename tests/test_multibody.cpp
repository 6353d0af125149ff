// The multibody layer (core/multibody/, docs/multibody.md) against independent truth: the
// constraint Jacobians, second derivatives and time derivatives against finite differences; a
// rigid pendulum released from 90° against the closed-form period 4 √(I_O/(m g d)) K(sin 45°)
// (K by the arithmetic–geometric mean); the paper's one-element pendulum hung from a body fixed
// to the ground against the shipped scene, which pins the node by exact elimination; a statics
// case likewise; and the scene errors of a bad multibody graph, each with its JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Checkpoint.hpp"
#include "Run.hpp"
#include "SaddlePoint.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

/// A plate that takes no part: one element, every coordinate fixed.
Json lockedPlate() {
  return Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 1, "ny": 1, "Lx": 0.1, "Ly": 0.1, "thickness": 0.01, "origin": [5, 5, 0]},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "constraints": [{"nodes": [0, 1, 2, 3], "type": "clamp_normal"}],
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}]})");
}

/// Complete elliptic integral of the first kind K(k) by the arithmetic–geometric mean.
double ellipticK(double k) {
  double a = 1, b = std::sqrt(1 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2 * a);
}

/// A scene with two bodies, every joint kind (drivers included) and every attachment kind.
Json everyJointScene() {
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.4, "Ly": 0.2, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "bodies": [
      {"name": "arm", "mass": 2, "inertia": [[0.1, 0.01, 0], [0.01, 0.2, 0.02], [0, 0.02, 0.25]],
       "position": [0.1, 0.2, 0.3], "orientation": [0.9, 0.1, -0.2, 0.3]},
      {"name": "hub", "mass": 3, "inertia": [0.3, 0.3, 0.5], "position": [-0.2, 0.1, 0.0]}],
    "joints": [
      {"kind": "revolute", "body1": "ground", "body2": "hub", "at": [-0.2, 0.1, 0.0], "axis": [0, 0.3, 1],
       "motion": {"kind": "sine", "amplitude": 0.7, "frequency": 1.3}},
      {"kind": "prismatic", "body1": "hub", "body2": "arm", "at": [0, 0.2, 0.1], "axis": [1, 1, 0],
       "motion": {"kind": "linear", "rate": 0.4}},
      {"kind": "spherical", "body1": "arm", "body2": "hub", "at": [0.3, 0, 0.1]},
      {"kind": "fixed", "body1": "arm", "body2": "ground", "at": [0.0, 0.0, 0.0]},
      {"kind": "revolute", "body1": "arm", "body2": "hub", "at": [0.1, 0.1, 0.1], "axis": [1, 0, 0]}],
    "attachments": [
      {"nodes": [0], "body": "arm", "type": "spherical"},
      {"nodes": [1], "body": "hub", "type": "clamp"},
      {"nodes": [5], "body": "ground", "type": "clamp_normal"}],
    "analysis": {"kind": "kinematic"}})");
  return j;
}

}  // namespace

TEST(Multibody, ConstraintDerivativesMatchFiniteDifferences) {
  const Scene sc = sceneFromJson(everyJointScene(), "every-joint");
  const Multibody& mb = sc.multibody;
  const Model& m = sc.model;
  ASSERT_GT(mb.constraintCount(), 40);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  State s = initialState(m);
  mb.initialize(s);
  // A state off the constraint manifold, with velocities, at a time where the drivers move.
  for (int i = 0; i < s.e.size(); ++i) s.e[i] += u(rng), s.v[i] = u(rng);
  for (int i = 0; i < s.bodies.q.size(); ++i) s.bodies.q[i] += u(rng), s.bodies.v[i] = u(rng);
  const double t = 0.37, h = 1e-6;
  const SparseMatrix G = mb.jacobian(m, s.e, s.bodies.q, t);
  const Eigen::MatrixXd Gd(G);
  const int nf = m.freeCount(), nq = mb.coordinateCount();
  double worst = 0, scale = Gd.cwiseAbs().maxCoeff();
  auto perturbed = [&](int col, double d) {
    State x = s;
    if (col < nf) x.e[m.freeDofs[static_cast<size_t>(col)]] += d;
    else x.bodies.q[col - nf] += d;
    return x;
  };
  for (int col = 0; col < nf + nq; ++col) {
    const State p = perturbed(col, h), q = perturbed(col, -h);
    const VecX fd = (mb.values(p.e, p.bodies.q, t) - mb.values(q.e, q.bodies.q, t)) / (2 * h);
    worst = std::max(worst, (fd - Gd.col(col)).lpNorm<Eigen::Infinity>());
  }
  std::printf("Jacobian: largest |Phi_x - FD| = %.3g (entries up to %.3g)\n", worst, scale);
  EXPECT_LT(worst, 1e-8 * scale);
  // Second derivatives: Σ μ_k Φ_k,xx against the finite difference of Φ_xᵀ μ.
  VecX mu(mb.constraintCount());
  for (int k = 0; k < mu.size(); ++k) mu[k] = u(rng);
  const SparseMatrix zero(nf, nf);
  const SparseMatrix S = saddleMatrix(m, mb, zero, G, t, 0.0, 1.0, mu);
  const Eigen::MatrixXd H = Eigen::MatrixXd(S).topLeftCorner(nf + nq, nf + nq);
  double worstH = 0;
  for (int col = 0; col < nf + nq; ++col) {
    const State p = perturbed(col, h), q = perturbed(col, -h);
    const VecX fd = (Eigen::MatrixXd(mb.jacobian(m, p.e, p.bodies.q, t)).transpose() * mu -
                     Eigen::MatrixXd(mb.jacobian(m, q.e, q.bodies.q, t)).transpose() * mu) /
                    (2 * h);
    worstH = std::max(worstH, (fd - H.col(col)).lpNorm<Eigen::Infinity>());
  }
  std::printf("Hessian: largest |sum mu Phi_xx - FD| = %.3g\n", worstH);
  EXPECT_LT(worstH, 1e-7);
  // Time derivatives along x(t) = x + t' ẋ: Φ̇ = Φ_x ẋ + Φ_t and Φ̈ = Φ_x ẍ + bias with ẍ = 0.
  const SlotReader x = mb.reader(s.e, s.bodies.q), v = mb.reader(s.v, s.bodies.v);
  auto along = [&](double d) {
    const VecX e = s.e + d * s.v, q = s.bodies.q + d * s.bodies.v;
    return mb.values(e, q, t + d);
  };
  // Central differences with one Richardson extrapolation (error O(h⁴)).
  auto rateAt = [&](double d) { return VecX((along(d) - along(-d)) / (2 * d)); };
  auto accAt = [&](double d) { return VecX((along(d) - 2 * along(0) + along(-d)) / (d * d)); };
  const double ht = 1e-3;
  const VecX rate = (4 * rateAt(ht / 2) - rateAt(ht)) / 3, acc = (4 * accAt(ht / 2) - accAt(ht)) / 3;
  VecX rateA = G * VecX((VecX(nf + nq) << m.freePart(s.v), s.bodies.v).finished());
  double worstRate = 0, worstAcc = 0;
  for (int k = 0; k < mb.constraintCount(); ++k) {
    const ScalarConstraint& c = mb.constraints()[static_cast<size_t>(k)];
    // Prescribed plate coordinates have velocities too: Φ̇ from every slot, not only the free ones.
    double r = c.timeRate(x, t, mb.drivers());
    c.gradient(x, t, mb.drivers(), [&](int slot, const Vec3& g) { r += g.dot(v(slot)); });
    worstRate = std::max(worstRate, std::abs(r - rate[k]));
    worstAcc = std::max(worstAcc, std::abs(c.accelerationBias(x, v, t, mb.drivers()) - acc[k]));
  }
  (void)rateA;
  std::printf("time derivatives: |dPhi/dt - FD| = %.3g, |d2Phi/dt2 - FD| = %.3g\n", worstRate, worstAcc);
  EXPECT_LT(worstRate, 1e-7);
  EXPECT_LT(worstAcc, 1e-6);
}

TEST(Multibody, RigidPendulumPeriodMatchesTheEllipticIntegral) {
  // A body of mass m = 1 kg with its centre d = 1 m from a horizontal revolute axis (y),
  // released from rest at 90° (centre level with the pivot): I_O = I_yy + m d².
  const double m = 1, d = 1, Iyy = 0.02, g = 9.81;
  Json j = lockedPlate();
  j["bodies"] = Json::parse(R"([{"name": "bob", "mass": 1, "inertia": [0.02, 0.02, 0.02], "position": [1, 0, 0]}])");
  j["joints"] =
      Json::parse(R"([{"kind": "revolute", "body1": "ground", "body2": "bob", "at": [0, 0, 0], "axis": [0, 1, 0]}])");
  j["analysis"] = Json::parse(R"({"kind": "implicit", "rho_inf": 0.9, "t_end": 2.5, "dt": 1e-3, "newton_tol": 1e-10})");
  const double T = 4 * std::sqrt((Iyy + m * d * d) / (m * g * d)) * ellipticK(std::sin(M_PI / 4));
  for (double dt : {2e-3, 1e-3}) {
    const Scene sc = sceneFromJson(j, "rigid-pendulum", {"analysis.dt=" + std::to_string(dt)});
    Simulation sim(sc);
    // Crossings of x = 0 (the bottom) at T/4 and 3T/4, interpolated linearly (x is nearly
    // linear in t there: no torque at the bottom).
    std::vector<double> crossings;
    double tPrev = 0, xPrev = d;
    FunctionObserver obs;
    obs.onStep = [&](const Simulation& s) {
      const State& st = s.state().solver;
      const double x = st.bodies.q[0];
      if ((x < 0) != (xPrev < 0)) crossings.push_back(tPrev + (st.t - tPrev) * xPrev / (xPrev - x));
      tPrev = st.t;
      xPrev = x;
    };
    sim.addObserver(obs);
    const RunSummary sum = sim.run();
    ASSERT_EQ(sum.status, RunStatus::Completed) << sum.message;
    ASSERT_GE(crossings.size(), 2u);
    const double period = 2 * (crossings[1] - crossings[0]);
    std::printf("dt = %g: period %.10f s, closed form %.10f s, relative error %.3g\n", dt, period, T,
                std::abs(period / T - 1));
    if (dt == 1e-3) { EXPECT_LT(std::abs(period / T - 1), 1e-4); }
  }
}

TEST(Multibody, PendulumHungFromAFixedBodyMatchesTheShippedScene) {
  const std::vector<std::string> o = {"analysis.newton_tol=1e-12", "analysis.t_end=1.0"};
  const Scene ref = loadSceneFile(scenePath("pendulum-1element"), o);
  Json j = ref.json;
  j["constraints"] = Json::array();
  j["bodies"] = Json::parse(R"([{"name": "base", "mass": 2, "inertia": [0.01, 0.01, 0.01], "position": [0, 0, 0.05]}])");
  j["joints"] = Json::parse(R"([{"kind": "fixed", "body1": "ground", "body2": "base", "at": [0, 0, 0.05]}])");
  j["attachments"] = Json::parse(R"([{"nodes": [0], "body": "base", "type": "spherical"}])");
  const Scene hung = sceneFromJson(j, "hung", o);
  auto trajectory = [](const Scene& sc) {
    std::vector<Vec3> h;
    RunOptions opt;
    opt.onOutput = [&](const State& s, const EnergyRow&) {
      const TrackedPoint& p = sc.output.points.at(0);
      h.push_back(materialPosition(sc.model, s.e, p.element, p.xi, p.eta, p.zeta));
    };
    const RunSummary sum = runScene(sc, opt);
    EXPECT_EQ(sum.status, RunStatus::Completed) << sum.message;
    return h;
  };
  const std::vector<Vec3> a = trajectory(ref), b = trajectory(hung);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm() / 0.3);
  std::printf("pendulum hung from a fixed body: largest |H - H_ref| / L = %.3g over %zu rows\n", worst, a.size());
  EXPECT_LT(worst, 1e-9);
}

TEST(Multibody, CantileverClampedToAFixedBodyMatchesTheEliminatedClampInStatics) {
  const Json base = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 4, "ny": 1, "Lx": 1.0, "Ly": 0.1, "thickness": 0.01},
    "material": {"E": 2e8, "nu": 0.3, "rho": 1000},
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "analysis": {"kind": "static", "steps": 4, "newton_tol": 1e-11},
    "output": {"points": [{"name": "tip", "element": 3, "xi": 1, "eta": 0.5}]}})");
  Json clamped = base;
  clamped["constraints"] = Json::parse(R"([{"where": {"x": 0}, "type": "clamp"}])");
  Json onBody = base;
  onBody["bodies"] = Json::parse(R"([{"name": "wall", "mass": 5, "inertia": [1, 1, 1], "position": [-0.1, 0.05, 0]}])");
  onBody["joints"] = Json::parse(R"([{"kind": "fixed", "body1": "wall", "body2": "ground", "at": [0, 0, 0]}])");
  onBody["attachments"] = Json::parse(R"([{"where": {"x": 0}, "body": "wall", "type": "clamp"}])");
  auto tip = [](const Json& j) {
    const Scene sc = sceneFromJson(j, "cantilever");
    Vec3 r = Vec3::Zero();
    RunOptions opt;
    opt.onOutput = [&](const State& s, const EnergyRow&) {
      const TrackedPoint& p = sc.output.points.at(0);
      r = materialPosition(sc.model, s.e, p.element, p.xi, p.eta, p.zeta);
    };
    const RunSummary sum = runScene(sc, opt);
    EXPECT_EQ(sum.status, RunStatus::Completed) << sum.message;
    return r;
  };
  const Vec3 a = tip(clamped), b = tip(onBody);
  std::printf("static tip: eliminated clamp z = %.12f, clamp to a fixed body z = %.12f\n", a.z(), b.z());
  EXPECT_LT(a.z(), -0.01);  // it does bend
  EXPECT_LT((a - b).norm(), 1e-9);
}

namespace {

/// The problems a scene has, as "path: message" lines.
std::string problems(const Json& j) {
  try {
    sceneFromJson(j, "bad");
  } catch (const SceneLoadError& e) { return e.what(); }
  return "";
}

Json pendulumScene() {
  Json j = lockedPlate();
  j["bodies"] = Json::parse(R"([{"name": "bob", "mass": 1, "inertia": [0.02, 0.02, 0.02], "position": [1, 0, 0]}])");
  j["joints"] =
      Json::parse(R"([{"kind": "revolute", "body1": "ground", "body2": "bob", "at": [0, 0, 0], "axis": [0, 1, 0]}])");
  j["analysis"] = Json::parse(R"({"kind": "implicit", "t_end": 0.1, "dt": 1e-2})");
  return j;
}

}  // namespace

TEST(MultibodyScene, BadGraphsAreRefusedWithTheirJsonPath) {
  EXPECT_EQ(problems(pendulumScene()), "");
  Json j = pendulumScene();
  j["bodies"].push_back(j["bodies"][0]);
  EXPECT_NE(problems(j).find("bodies[1].name: the name \"bob\" is already bodies[0]'s"), std::string::npos)
      << problems(j);
  j = pendulumScene();
  j["joints"][0]["body2"] = "bobb";
  EXPECT_NE(problems(j).find("joints[0].body2: no body is named \"bobb\"; did you mean \"bob\"?"), std::string::npos)
      << problems(j);
  j = pendulumScene();
  j["joints"][0]["axis"] = Json::array({0, 0, 0});
  EXPECT_NE(problems(j).find("joints[0].axis: the axis has zero length"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["joints"][0]["body1"] = "bob";
  EXPECT_NE(problems(j).find("joints[0].body2: a joint between a body and itself"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["bodies"][0]["orientation"] = Json::array({0, 0, 0, 0});
  EXPECT_NE(problems(j).find("bodies[0].orientation: a quaternion of zero length"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["bodies"][0]["inertia"] = Json::array({1, 1, 3});
  EXPECT_NE(problems(j).find("bodies[0].inertia: the principal moments"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["bodies"][0]["inertia"] = Json::parse("[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]");
  EXPECT_NE(problems(j).find("bodies[0].inertia: the inertia tensor must be symmetric"), std::string::npos);
  j = pendulumScene();
  j["bodies"][0]["name"] = "ground";
  EXPECT_NE(problems(j).find("bodies[0].name: \"ground\" is the name"), std::string::npos);
  j = pendulumScene();
  j["attachments"] = Json::parse(R"([{"nodes": [2], "body": "bob", "type": "clamp"}])");
  EXPECT_NE(
      problems(j).find("attachments[0]: coordinate r.x of node 2 is also fixed by constraints[]: over-constrained"),
      std::string::npos)
      << problems(j);
  j = pendulumScene();
  j["constraints"] = Json::array();
  j["attachments"] = Json::parse(
      R"([{"nodes": [2], "body": "bob", "type": "spherical"}, {"nodes": [2], "body": "ground", "type": "clamp"}])");
  EXPECT_NE(problems(j).find("attachments[1]: coordinate r.x of node 2 is also fixed by attachments[0]"), std::string::npos)
      << problems(j);
  j = pendulumScene();
  j["joints"][0]["kind"] = "spherical";
  EXPECT_NE(problems(j).find("joints[0].axis: applies only when"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["analysis"]["kind"] = "explicit";
  EXPECT_NE(problems(j).find("analysis.kind: an explicit analysis cannot run bodies"), std::string::npos) << problems(j);
  j = pendulumScene();
  j["bodies"][0]["orientation"] = Json::array({2, 0, 0, 0});  // normalized, not refused
  EXPECT_EQ(problems(j), "");
}

TEST(Multibody, TorqueFreeBodySpunAboutItsIntermediateAxisFlipsConservingEnergyAndMomentum) {
  // Principal moments 1, 2, 2.5 kg m², spun at 2 rad/s about the intermediate (body y) axis with
  // a small disturbance: the spin axis turns over (Dzhanibekov), the kinetic energy
  // ½ ωᵀ I ω and the angular momentum A I Aᵀ ω stay (to the scheme's second order). ρ∞ = 0.8:
  // at ρ∞ = 1 the index-3 multipliers' oscillation is undamped and grows (docs/multibody.md).
  const Mat3 I = Vec3(1, 2, 2.5).asDiagonal();
  auto run = [&](double dt, double& minSpin, double& energyDrift, double& momentumDrift) {
    Json j = lockedPlate();
    j["loads"] = Json::array();
    j["bodies"] =
        Json::parse(R"([{"name": "tumbler", "mass": 1, "inertia": [1, 2, 2.5], "angular_velocity": [0.02, 2, 0.01]}])");
    j["analysis"] = {{"kind", "implicit"}, {"rho_inf", 0.8}, {"t_end", 12.0}, {"dt", dt}, {"newton_tol", 1e-11}};
    const Scene sc = sceneFromJson(j, "dzhanibekov");
    const Multibody& mb = sc.multibody;
    Simulation sim(sc);
    double T0 = -1;
    Vec3 L0 = Vec3::Zero();
    minSpin = 1e300;
    energyDrift = momentumDrift = 0;
    FunctionObserver obs;
    obs.onOutput = [&](const Simulation&, const State& s, const EnergyRow&) {
      const Mat3 A = mb.rotation(s.bodies.q, 0);
      const Vec3 w = mb.angularVelocity(s.bodies.q, s.bodies.v, 0), wb = A.transpose() * w;
      const double T = 0.5 * wb.dot(I * wb);
      const Vec3 L = A * (I * wb);
      if (T0 < 0) T0 = T, L0 = L;
      minSpin = std::min(minSpin, wb.y());
      energyDrift = std::max(energyDrift, std::abs(T / T0 - 1));
      momentumDrift = std::max(momentumDrift, (L - L0).norm() / L0.norm());
    };
    sim.addObserver(obs);
    const RunSummary sum = sim.run();
    EXPECT_EQ(sum.status, RunStatus::Completed) << sum.message;
  };
  double spin1, e1, l1, spin2, e2, l2;
  run(4e-3, spin1, e1, l1);
  run(2e-3, spin2, e2, l2);
  std::printf(
      "Dzhanibekov: body-y spin reaches %.3f rad/s; energy drift %.3g -> %.3g, momentum drift %.3g -> %.3g "
      "(dt 4e-3 -> 2e-3)\n",
      spin2, e1, e2, l1, l2);
  EXPECT_LT(spin2, -1.5);  // turned over
  EXPECT_LT(e2, 1e-4);
  EXPECT_LT(l2, 1e-4);
  EXPECT_LT(e2, e1 / 3);  // second order: a halved step divides the drift by about 4
  EXPECT_LT(l2, l1 / 3);
}

TEST(Multibody, HangingBodyCarriesItsWeightInTheJointReaction) {
  Json j = lockedPlate();
  j["bodies"] = Json::parse(R"([{"name": "bob", "mass": 2, "inertia": [0.02, 0.02, 0.02], "position": [0, 0, -1]}])");
  j["joints"] =
      Json::parse(R"([{"kind": "revolute", "body1": "ground", "body2": "bob", "at": [0, 0, 0], "axis": [0, 1, 0]}])");
  j["analysis"] = Json::parse(R"({"kind": "implicit", "t_end": 0.05, "dt": 1e-2})");
  const Scene sc = sceneFromJson(j, "hanging");
  Simulation sim(sc);
  ASSERT_EQ(sim.run().status, RunStatus::Completed);
  const State& s = sim.state().solver;
  const auto [f, m] = sc.multibody.jointReaction(s.e, s.bodies.q, s.t, s.bodies.lambda, 0);
  EXPECT_NEAR(f.z(), 2 * 9.81, 1e-9);
  EXPECT_LT(Vec3(f.x(), f.y(), 0).norm() + m.norm(), 1e-9);
}

TEST(Multibody, SpinupDriverHasExactDerivatives) {
  TimeFunction f;
  f.kind = TimeFunction::Kind::Spinup;
  f.rate = 3.0;
  f.duration = 2.0;
  const double h = 1e-5;
  for (double t : {0.3, 1.1, 1.9, 2.5}) {
    EXPECT_NEAR(f.rateAt(t), (f(t + h) - f(t - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(f.accelerationAt(t), (f.rateAt(t + h) - f.rateAt(t - h)) / (2 * h), 1e-7);
  }
  // Kane, Ryan & Banerjee's spin-up: continuous with its rate and acceleration at T, rate Ω after.
  const double T = 2.0, e = 1e-9;
  EXPECT_NEAR(f(T - e), f(T + e), 1e-8);
  EXPECT_NEAR(f(T), 3.0 * T / 2, 1e-12);
  EXPECT_NEAR(f.rateAt(T - e), 3.0, 1e-8);
  EXPECT_NEAR(f.accelerationAt(T - e), 0.0, 1e-6);
  EXPECT_NEAR(f.accelerationAt(T / 2), 2 * 3.0 / T, 1e-12);
  EXPECT_NEAR(f(2.5), 3.0 * (2.5 - 1.0), 1e-15);
  EXPECT_EQ(f.rateAt(0.0), 0.0);
}

TEST(Multibody, RestoredStateContinuesBitForBit) {
  // A plate hung from a driven arm: body, plate, multipliers and energy memory all in play.
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.4, "Ly": 0.2, "thickness": 0.01},
    "material": {"E": 1e9, "nu": 0.3, "rho": 1000},
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "bodies": [{"name": "arm", "mass": 1, "inertia": [0.01, 0.02, 0.02], "position": [-0.1, 0.1, 0]}],
    "joints": [{"kind": "revolute", "body1": "ground", "body2": "arm", "at": [-0.2, 0.1, 0], "axis": [0, 0, 1],
                "motion": {"kind": "spinup", "rate": 2, "duration": 0.1}}],
    "attachments": [{"where": {"x": 0}, "body": "arm", "type": "clamp"}],
    "analysis": {"kind": "implicit", "t_end": 0.2, "dt": 2e-3},
    "output": {"interval": 0.02}})");
  const Scene sc = sceneFromJson(j, "arm");
  Simulation straight(sc);
  const RunSummary a = straight.run();
  ASSERT_EQ(a.status, RunStatus::Completed) << a.message;
  Simulation first(sc);
  while (first.state().solver.t < 0.1 - 1e-12) ASSERT_TRUE(first.advance());
  const RunState mid = runStateFromJson(Json::parse(runStateToJson(first.state()).dump()));
  Simulation second(sc);
  second.restore(mid);
  const RunSummary b = second.run();
  ASSERT_EQ(b.status, RunStatus::Completed) << b.message;
  const State &x = straight.state().solver, &y = second.state().solver;
  EXPECT_TRUE(x.e == y.e);
  EXPECT_TRUE(x.bodies.q == y.bodies.q);
  EXPECT_TRUE(x.bodies.lambda == y.bodies.lambda);
  EXPECT_EQ(straight.state().energy.last.total, second.state().energy.last.total);
  EXPECT_GE(a.maxConstraintViolation, 0);
  EXPECT_LT(a.maxConstraintViolation, 1e-8);
  // The arm turned by the driver's angle f(0.2) = 2 (0.2 − 0.05) = 0.3 rad about z.
  const Mat3 A = sc.multibody.rotation(x.bodies.q, 0);
  EXPECT_NEAR(std::atan2(A(1, 0), A(0, 0)), 0.3, 1e-8);
}
