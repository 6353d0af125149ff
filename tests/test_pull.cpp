// The pull (core/solve/Pull.hpp): its generalized force against the virtual work of F and its
// resultant, its tangent against finite differences of the assembled forces, the spring rule
// (core/solve/PullSpring.hpp) against a dense inverse of the mass matrix and its closed forms,
// and runs with pulls: the plate follows the pull, the energy balance closes with the pull's
// work as external work, implicit Newton stays quadratic, pulls.csv replays bit for bit, and a
// checkpoint carries the pulls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "Assembly.hpp"
#include "Checkpoint.hpp"
#include "PullSpring.hpp"
#include "PullsCsv.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "ShapeFunctions.hpp"
#include "StableStep.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

std::string outDir(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/pull/" + t->name() + "/" + name;
  fs::remove_all(d);
  return d;
}

bool sameBits(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

const std::vector<std::string> kExplicit = {"analysis.kind=\"explicit\"", "analysis.scheme=null",
                                            "analysis.rho_inf=null", "analysis.dt=2e-4", "analysis.t_end=0.2"};

/// A deformed 2 × 2 plate (clamped edge), its coordinates perturbed so that no term vanishes.
VecX perturbedState(const Model& m, unsigned seed) {
  VecX e = initialState(m).e;
  std::srand(seed);
  for (int i = 0; i < e.size(); ++i) e[i] += 0.01 * (std::rand() / double(RAND_MAX) - 0.5);
  return e;
}

/// Steps sim to t, giving each event when its time has come (as the GUI does, live).
void runTo(Simulation& sim, double t) {
  while (sim.state().solver.t < t - 1e-12 && sim.advance()) {}
}

}  // namespace

TEST(PullLoad, GeneralizedForceIsTheVirtualWorkOfTheSpringDamperForce) {
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"), {"mesh.nx=2", "mesh.ny=2", "output.points=[]"});
  const Model& m = sc.model;
  const VecX e = perturbedState(m, 1), v = perturbedState(m, 2) - initialState(m).e;
  const PullLoad p{3, 0.3, 0.7, Vec3(0.1, -0.2, 0.5), 250.0, 3.0};
  VecX Q = VecX::Zero(m.dofCount());
  addPullForce(m, p, e, &v, Q);
  // F by hand: r and ṙ from the element's nodal vectors and the shape functions.
  const ShapeValues sv = shapeFunctions(m.mesh.elements[3].size, 0.3, 0.7, 0.0);
  const Vec3 r = position(sv, m.mesh.gather(3, e)), rd = position(sv, m.mesh.gather(3, v));
  const Vec3 F = p.stiffness * (p.target - r) - p.damping * rd;
  EXPECT_LT((pullForceVector(m, p, e, &v) - F).norm(), 1e-12 * F.norm());
  // Virtual work: Q · δe = F · δr for any δe.
  const VecX de = perturbedState(m, 3) - initialState(m).e;
  const double dr = F.dot(position(sv, m.mesh.gather(3, de)));
  EXPECT_NEAR(Q.dot(de), dr, 1e-12 * std::abs(dr) + 1e-15);
  // A rigid translation δe = (u on every position, 0 on gradients) gives Q · δe = F · u: the
  // position shape functions sum to 1, so the resultant on the positions is F.
  Vec3 resultant = Vec3::Zero();
  for (int i = 0; i < m.dofCount(); ++i)
    if (isPosition(i)) resultant[withinNode(i)] += Q[i];
  EXPECT_LT((resultant - F).norm(), 1e-12 * F.norm());
}

TEST(PullLoad, TangentMatchesFiniteDifferencesOfTheAssembledForces) {
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"), {"mesh.nx=2", "mesh.ny=2", "output.points=[]"});
  const Model& m = sc.model;
  const SystemPattern pattern(m);
  const VecX e = perturbedState(m, 4), v = perturbedState(m, 5) - initialState(m).e;
  const PullLoad p{2, 0.6, 0.25, Vec3(0.3, 0.2, -0.4), 1e4, 40.0};
  // A with and without the pull, kK = 0 and kM = 0, so only the pull's kE k SᵀS + kV c SᵀS is
  // left; kE and kV distinct so that a swapped factor shows.
  auto matrix = [&](const PullLoad* pull, double kE, double kV) {
    AssemblyRequest req;
    req.velocity = &v;
    req.wantMatrix = true;
    req.kK = 0;
    req.kM = 0;
    req.pull = pull;
    req.kE = kE;
    req.kV = kV;
    AssemblyResult out;
    assemble(m, pattern, e, req, out);
    return Eigen::MatrixXd(out.A);
  };
  const Eigen::MatrixXd Ae = matrix(&p, 1, 0) - matrix(nullptr, 1, 0);
  const Eigen::MatrixXd Av = matrix(&p, 0, 1) - matrix(nullptr, 0, 1);
  const Eigen::MatrixXd Ab = matrix(&p, 0.3, 0.7) - matrix(nullptr, 0.3, 0.7);
  auto force = [&](const VecX& x, const VecX& xd) {
    AssemblyRequest req;
    req.velocity = &xd;
    req.pull = &p;
    AssemblyResult out;
    assemble(m, pattern, x, req, out);
    return m.freePart(out.Qe);
  };
  const double h = 1e-6;
  const int nf = m.freeCount();
  ASSERT_EQ(Ae.rows(), nf);
  double errE = 0, errV = 0, errB = 0, scaleE = 0, scaleV = 0;
  for (int j = 0; j < nf; ++j) {
    VecX dj = VecX::Zero(nf);
    dj[j] = h;
    VecX ep = e, em = e, vp = v, vm = v;
    m.addFree(ep, dj);
    m.addFree(em, -dj);
    m.addFree(vp, dj);
    m.addFree(vm, -dj);
    const VecX dQde = (force(ep, v) - force(em, v)) / (2 * h);  // A holds −∂Q/∂e
    const VecX dQdv = (force(e, vp) - force(e, vm)) / (2 * h);
    errE = std::max(errE, (Ae.col(j) + dQde).lpNorm<Eigen::Infinity>());
    errV = std::max(errV, (Av.col(j) + dQdv).lpNorm<Eigen::Infinity>());
    errB = std::max(errB, (Ab.col(j) + 0.3 * dQde + 0.7 * dQdv).lpNorm<Eigen::Infinity>());
    scaleE = std::max(scaleE, dQde.lpNorm<Eigen::Infinity>());
    scaleV = std::max(scaleV, dQdv.lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(scaleE, 0.01 * p.stiffness);
  EXPECT_GT(scaleV, 0.01 * p.damping);
  EXPECT_LT(errE, 1e-6 * scaleE);
  EXPECT_LT(errV, 1e-6 * scaleV);
  EXPECT_LT(errB, 1e-6 * scaleE);
}

TEST(PullSpringRule, GrabbedMassIsTheInverseMobilityOfTheDenseMassMatrix) {
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"), {"mesh.nx=2", "mesh.ny=2", "output.points=[]"});
  const Model& m = sc.model;
  const PullSpringRule rule(m, 1000.0);
  // M_ff dense, column by column from massTimes.
  const int nf = m.freeCount();
  Eigen::MatrixXd M(nf, nf);
  for (int j = 0; j < nf; ++j) {
    VecX x = VecX::Zero(m.dofCount()), u = VecX::Zero(nf);
    u[j] = 1;
    m.setFree(x, u);
    M.col(j) = m.freePart(massTimes(m, x));
  }
  const Eigen::MatrixXd Minv = M.inverse();
  for (auto [el, xi, eta] : {std::tuple{3, 1.0, 1.0}, std::tuple{1, 0.4, 0.8}, std::tuple{0, 0.5, 0.5}}) {
    const Vec16 S = shapeFunctions(m.mesh.elements[el].size, xi, eta, 0.0).S;
    double mobility = 0;
    for (int c = 0; c < 3; ++c) {
      VecX Q = VecX::Zero(m.dofCount());
      for (int i = 0; i < 16; ++i) Q[m.mesh.globalDof(el, columnCoordinate(i, c))] += S[i];
      const VecX q = m.freePart(Q);
      mobility += q.dot(Minv * q);
    }
    EXPECT_NEAR(rule.grabbedMass(el, xi, eta), 3 / mobility, 1e-9 * 3 / mobility);
  }
  // The far corner of the free edge moves more easily than a point near the clamped edge.
  EXPECT_LT(rule.grabbedMass(3, 1, 1), rule.grabbedMass(0, 0.5, 0.5));
}

TEST(PullSpringRule, SpringFrequencyIsTheFractionOfTheStableBoundAndTheDamperCritical) {
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"), {"mesh.nx=2", "mesh.ny=2", "output.points=[]"});
  const Model& m = sc.model;
  const VecX e0 = initialState(m).e;
  const PullSpringRule rule(m, e0);
  EXPECT_DOUBLE_EQ(rule.omegaMax(), std::sqrt(elementFrequencyBound(m, e0)));
  for (double s : {1.0, 4.0, 0.25}) {
    const PullSpring p = rule.spring(3, 1, 1, s, 1.0);
    EXPECT_NEAR(std::sqrt(p.stiffness / p.grabbedMass), 0.1 * std::sqrt(s) * rule.omegaMax(), 1e-12 * rule.omegaMax());
    EXPECT_NEAR(p.damping, 2 * std::sqrt(p.stiffness * p.grabbedMass), 1e-12 * p.damping);
  }
  EXPECT_DOUBLE_EQ(rule.spring(3, 1, 1, 1e6).stiffness, rule.spring(3, 1, 1, PullSpringRule::kMaxStrength).stiffness);
  EXPECT_NEAR(rule.spring(3, 1, 1, 1, 0.5).damping, 0.5 * rule.spring(3, 1, 1, 1, 1).damping, 1e-12);
  // The claim of PullSpring.hpp: the spring raises ω_max² by at most k / m_grab, since
  // |S x|² / xᵀMx ≤ 1 / m_grab (here every constraint fixes x, y and z alike): checked on random x.
  const Vec16 S = shapeFunctions(m.mesh.elements[3].size, 1, 1, 0.0).S;
  for (unsigned seed = 1; seed < 20; ++seed) {
    VecX x = perturbedState(m, seed) - e0;
    x = m.freePart(x);
    VecX full = VecX::Zero(m.dofCount());
    m.setFree(full, x);
    const Vec3 r = m.mesh.gather(3, full) * S;
    const double xMx = x.dot(m.freePart(massTimes(m, full)));
    EXPECT_LE(r.squaredNorm() / xMx, 1 / rule.grabbedMass(3, 1, 1) * (1 + 1e-9));
  }
}

namespace {

/// The pendulum's free corner C (element 0, ξ = η = 1) pulled up to 0.1 m above its start from
/// t = 0.02 s, the target moved at 0.06 s, released at 0.12 s.
std::vector<PullEvent> pendulumPulls(const Model& m, double strength) {
  const VecX e0 = initialState(m).e;
  const PullSpring k = PullSpringRule(m, e0).spring(0, 1, 1, strength);
  PullLoad p{0, 1, 1, Vec3(0.3, 0.3, 0.1), k.stiffness, k.damping};
  PullLoad q = p;
  q.target = Vec3(0.25, 0.35, 0.15);
  return {{0.02, PullEvent::Kind::Start, p}, {0.06, PullEvent::Kind::Move, q}, {0.12, PullEvent::Kind::Release, q}};
}

Vec3 cornerC(const Simulation& sim) {
  return pullPoint(sim.model(), {0, 1, 1, Vec3::Zero(), 0, 0}, sim.state().solver.e);
}

}  // namespace

class PullRun : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(PullRun, MovesThePlateAndEntersTheEnergyBalance) {
  std::vector<std::string> sets = GetParam();
  sets.push_back("analysis.t_end=0.2");
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), sets);
  Simulation free(sc), pulled(sc);
  for (const PullEvent& ev : pendulumPulls(sc.model, 1)) pulled.addPullEvent(ev);
  runTo(free, 0.12);
  runTo(pulled, 0.12);
  // Without the pull C falls under gravity; with it, C is held near its target 0.15 m up.
  EXPECT_LT(cornerC(free).z(), -0.02);
  EXPECT_GT(cornerC(pulled).z(), 0.08);
  EXPECT_LT((cornerC(pulled) - Vec3(0.25, 0.35, 0.15)).norm(), 0.05);
  EXPECT_EQ(pulled.pulls().applied, 2);
  const RunSummary sum = pulled.run();
  ASSERT_TRUE(sum.ok()) << sum.message;
  EXPECT_FALSE(pulled.pulls().active.has_value());
  // The pull did work of the order of the energies, and the balance closes with it.
  const EnergyRow& row = pulled.state().energy.last;
  EXPECT_GT(std::abs(row.externalWork), 0.05 * pulled.state().energy.scale);
  EXPECT_LT(sum.maxEnergyError, 0.01);
  // The same run with the pull's work left out of the balance would be off by that work.
  EXPECT_GT(std::abs(row.externalWork) / pulled.state().energy.scale, 5 * sum.maxEnergyError);
}

namespace {
const std::vector<std::string> kModifiedNewton = {"analysis.jacobian=\"reuse\""};
std::string integratorName(const ::testing::TestParamInfo<std::vector<std::string>>& i) {
  const char* names[] = {"Implicit", "Explicit", "ModifiedNewton"};
  return names[i.index];
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Integrators, PullRun,
                         ::testing::Values(std::vector<std::string>{}, kExplicit, kModifiedNewton), integratorName);

TEST(Pulls, ImplicitNewtonStaysQuadraticWithAStiffPull) {
  // The strongest spring: without its tangent in the Newton matrix, Newton needs many more
  // iterations (or diverges); with it, about as many as without a pull. Full Newton, whose
  // quadratic convergence is what the tangent decides.
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.1", "analysis.jacobian=\"fresh\""});
  Simulation free(sc), pulled(sc);
  for (const PullEvent& ev : pendulumPulls(sc.model, PullSpringRule::kMaxStrength)) pulled.addPullEvent(ev);
  const RunSummary a = free.run(), b = pulled.run();
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_LE(double(b.newtonIterations) / b.steps, double(a.newtonIterations) / a.steps + 1.0);
}

TEST(Pulls, RecordedPullsReplayBitIdenticallyFromPullsCsv) {
  const std::string dir = outDir("replay"), dir2 = outDir("again");
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), kExplicit);
  // Recorded: the events given live, each at the t the run had reached (Simulation::pullNow).
  Simulation live(sc);
  const std::vector<PullEvent> plan = pendulumPulls(sc.model, 2);
  for (const PullEvent& ev : plan) {
    runTo(live, ev.t + 3.3e-5);  // between two steps, as a mouse would
    live.pullNow(ev.kind, ev.pull);
  }
  live.run();
  fs::create_directories(dir);
  writePullsCsv(dir + "/pulls.csv", live.pulls().events);
  RunOptions opt;
  opt.outDir = dir2;
  opt.pulls = readPullsCsv(dir + "/pulls.csv");
  ASSERT_EQ(opt.pulls.size(), 3u);
  EXPECT_GT(opt.pulls[0].t, plan[0].t);
  // Replayed through runScene, as `ancf run --replay-pulls` does.
  std::optional<State> last;
  opt.onOutput = [&](const State& s, const EnergyRow&) { last = s; };
  const RunSummary sum = runScene(sc, opt);
  ASSERT_TRUE(sum.ok());
  ASSERT_TRUE(last);
  EXPECT_TRUE(sameBits(last->e, live.state().solver.e));
  EXPECT_TRUE(sameBits(last->v, live.state().solver.v));
  EXPECT_EQ(sum.maxEnergyError, live.summary().maxEnergyError);
  // The replayed run writes the same pulls.csv again; a run without pulls writes none.
  EXPECT_EQ(ancf::test::readFile(dir + "/pulls.csv"), ancf::test::readFile(dir2 + "/pulls.csv"));
  const std::string dir3 = outDir("none");
  RunOptions plain;
  plain.outDir = dir3;
  runScene(sc, plain);
  EXPECT_FALSE(fs::exists(dir3 + "/pulls.csv"));
  EXPECT_TRUE(fs::exists(dir3 + "/energy.csv"));
}

TEST(Pulls, ACheckpointCarriesThePullsAndResumesBitIdentically) {
  for (const std::vector<std::string>& sets :
       {kExplicit, std::vector<std::string>{"analysis.jacobian=\"reuse\"", "analysis.t_end=0.2"}}) {
    const Scene sc = loadSceneFile(scenePath("pendulum-1element"), sets);
    Simulation straight(sc), first(sc);
    for (const PullEvent& ev : pendulumPulls(sc.model, 1)) {
      straight.addPullEvent(ev);
      first.addPullEvent(ev);
    }
    straight.run();
    runTo(first, 0.08);  // the pull acting, one event still to come
    ASSERT_TRUE(first.pulls().active.has_value());
    const RunState saved = runStateFromJson(Json::parse(runStateToJson(first.state()).dump()));
    EXPECT_EQ(saved.pulls.events.size(), 3u);
    EXPECT_EQ(saved.pulls.applied, 2);
    Simulation second(sc);
    second.restore(saved);
    second.run();
    EXPECT_TRUE(sameBits(second.state().solver.e, straight.state().solver.e));
    EXPECT_EQ(second.state().energy.last.externalWork, straight.state().energy.last.externalWork);
  }
}

TEST(Pulls, EventsOutOfOrderOrOffTheModelOrInStaticsAreRefused) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {});
  Simulation sim(sc);
  const PullLoad p{0, 0.5, 0.5, Vec3::Zero(), 10, 1};
  sim.addPullEvent({0.5, PullEvent::Kind::Start, p});
  EXPECT_THROW(sim.addPullEvent({0.4, PullEvent::Kind::Release, p}), std::invalid_argument);
  EXPECT_THROW(sim.addPullEvent({0.6, PullEvent::Kind::Move, PullLoad{1, 0.5, 0.5, Vec3::Zero(), 10, 1}}),
               std::invalid_argument);
  EXPECT_THROW(sim.addPullEvent({0.6, PullEvent::Kind::Move, PullLoad{0, 1.5, 0.5, Vec3::Zero(), 10, 1}}),
               std::invalid_argument);
  const Scene st = loadSceneFile(scenePath("clamped-plate-pressure"), {});
  Simulation statics(st);
  EXPECT_THROW(statics.addPullEvent({0, PullEvent::Kind::Start, p}), std::invalid_argument);
}
