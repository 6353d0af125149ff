// Live edits of a running analysis (core/run/LiveEdits.hpp): the step after a gravity edit is the
// new gravity's (on a free plate, whose strains do not see a translation, the explicit step moves
// every node by exactly h²/2 Δg more and its acceleration is Δg more), the edit's jump of the
// gravity potential enters the energy account as work, and a run with live edits (and a pull)
// replays bit for bit from edits.csv and pulls.csv and resumes bit for bit from a checkpoint.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "Checkpoint.hpp"
#include "PullSpring.hpp"
#include "PullsCsv.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

namespace fs = std::filesystem;

std::string pendulum() { return std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json"; }

std::string outDir(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/live-edits/" + t->name() + "/" + name;
  fs::remove_all(d);
  return d;
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool sameBits(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

const std::vector<std::string> kExplicit = {"analysis.kind=\"explicit\"", "analysis.scheme=null",
                                            "analysis.rho_inf=null", "analysis.dt=2e-4", "analysis.t_end=0.2"};

void runTo(Simulation& sim, double t) {
  while (sim.state().solver.t < t - 1e-12 && sim.advance()) {}
}

LiveEdit gravityEdit(const Vec3& g) {
  LiveEdit e;
  e.kind = LiveEdit::Kind::Gravity;
  e.gravity = g;
  return e;
}

}  // namespace

TEST(LiveEdits, TheExplicitStepAfterAGravityEditIsTheNewGravitys) {
  // The pendulum's element without its joint: a free plate, falling and deforming.
  std::vector<std::string> sets = kExplicit;
  sets.push_back("constraints=[]");
  const Scene sc = loadSceneFile(pendulum(), sets);
  ASSERT_EQ(sc.model.freeCount(), sc.model.dofCount());
  Simulation plain(sc), edited(sc);
  runTo(plain, 0.01);
  runTo(edited, 0.01);
  ASSERT_TRUE(sameBits(plain.state().solver.e, edited.state().solver.e));
  const Vec3 dg(1.5, -2, 4);
  edited.editNow(gravityEdit(Vec3(0, 0, -9.81) + dg));
  ASSERT_TRUE(plain.advance());
  ASSERT_TRUE(edited.advance());
  EXPECT_EQ(edited.edits().applied, 1);
  const double h = sc.analysis.dt;
  const State &a = plain.state().solver, &b = edited.state().solver;
  for (int i = 0; i < sc.model.dofCount(); ++i) {
    const bool position = i % 12 < 3;
    const double g = position ? dg[i % 3] : 0.0;
    EXPECT_NEAR(b.e[i] - a.e[i], 0.5 * h * h * g, 1e-15) << "coordinate " << i;
    EXPECT_NEAR(b.v[i] - a.v[i], h * g, 1e-12) << "coordinate " << i;
    EXPECT_NEAR(b.a[i] - a.a[i], g, 1e-8) << "coordinate " << i;
  }
}

TEST(LiveEdits, AGravityEditsJumpOfThePotentialIsWorkAndTheBalanceCloses) {
  const Scene sc = loadSceneFile(pendulum(), {"analysis.t_end=0.2"});
  Simulation sim(sc);
  runTo(sim, 0.05);
  ASSERT_EQ(sim.state().energy.last.externalWork, 0.0);  // gravity only: a potential, no work
  const Vec3 g1(0, 3, -20);
  const VecX e = sim.state().solver.e;
  const double jump = -(gravityForce(sc.model, g1) - gravityForce(sc.model, Vec3(0, 0, -9.81))).dot(e);
  sim.editNow(gravityEdit(g1));
  ASSERT_TRUE(sim.advance());
  // The joint's coordinates are fixed (no work), and no other load: W_ext is the edit's work.
  EXPECT_NEAR(sim.state().energy.last.externalWork, jump, 1e-12 * std::abs(jump));
  const RunSummary sum = sim.run();
  ASSERT_TRUE(sum.ok()) << sum.message;
  EXPECT_LT(sum.maxEnergyError, 0.01);
  // Left out of the account, the jump would be an error many times that.
  EXPECT_GT(std::abs(jump) / sim.state().energy.scale, 5 * sum.maxEnergyError);
  // From the edit on the model is the edited one: gravity g1, constant.
  ASSERT_EQ(sim.model().loads.size(), 1u);
  EXPECT_EQ(sim.model().loads[0].vector, g1);
  EXPECT_EQ(sc.model.loads[0].vector, Vec3(0, 0, -9.81));
}

namespace {

/// A live run with edits of every kind and a pull, each given between two steps at the t the
/// run has reached (as the GUI gives them).
void liveRun(Simulation& live) {
  const VecX e0 = initialState(live.model()).e;
  const PullSpring k = PullSpringRule(live.model(), e0).spring(0, 1, 1, 1);
  const PullLoad p{0, 1, 1, Vec3(0.3, 0.3, 0.1), k.stiffness, k.damping};
  runTo(live, 0.0203);
  live.editNow(gravityEdit(Vec3(0, 0, -3)));
  runTo(live, 0.0411);
  live.pullNow(PullEvent::Kind::Start, p);
  LiveEdit damping;
  damping.kind = LiveEdit::Kind::Damping;
  damping.damping = {2.0, 1e-4};
  live.editNow(damping);
  runTo(live, 0.0702);
  live.editNow(gravityEdit(Vec3::Zero()));  // gravity off
  LiveEdit scale;
  scale.kind = LiveEdit::Kind::LoadScale;
  scale.loadScale = 0.5;
  live.editNow(scale);
  runTo(live, 0.0905);
  live.pullNow(PullEvent::Kind::Release, p);
}

}  // namespace

TEST(LiveEdits, ARunWithLiveEditsReplaysBitIdenticallyFromEditsCsv) {
  for (const std::vector<std::string>& sets : {kExplicit, std::vector<std::string>{"analysis.t_end=0.15"}}) {
    const Scene sc = loadSceneFile(pendulum(), sets);
    Simulation live(sc);
    liveRun(live);
    const RunSummary recorded = live.run();
    ASSERT_TRUE(recorded.ok()) << recorded.message;
    ASSERT_EQ(live.edits().events.size(), 4u);
    EXPECT_EQ(live.edits().applied, 4);
    const std::string dir = outDir("recorded"), dir2 = outDir("replayed");
    fs::create_directories(dir);
    writeEditsCsv(dir + "/edits.csv", live.edits().events);
    writePullsCsv(dir + "/pulls.csv", live.pulls().events);
    RunOptions opt;
    opt.outDir = dir2;
    opt.edits = readEditsCsv(dir + "/edits.csv");
    opt.pulls = readPullsCsv(dir + "/pulls.csv");
    std::optional<State> last;
    opt.onOutput = [&](const State& s, const EnergyRow&) { last = s; };
    const RunSummary sum = runScene(sc, opt);
    ASSERT_TRUE(sum.ok()) << sum.message;
    ASSERT_TRUE(last);
    EXPECT_TRUE(sameBits(last->e, live.state().solver.e));
    EXPECT_TRUE(sameBits(last->v, live.state().solver.v));
    EXPECT_EQ(sum.maxEnergyError, recorded.maxEnergyError);
    EXPECT_LT(sum.maxEnergyError, 0.02);
    EXPECT_EQ(ancf::test::readFile(dir + "/edits.csv"), ancf::test::readFile(dir2 + "/edits.csv"));
    // Without the edits the run is another one.
    Simulation pullsOnly(sc);
    for (const PullEvent& ev : opt.pulls) pullsOnly.addPullEvent(ev);
    pullsOnly.run();
    EXPECT_GT((pullsOnly.state().solver.e - live.state().solver.e).norm(), 1e-3);
  }
}

TEST(LiveEdits, ACheckpointCarriesTheEditsAndResumesBitIdentically) {
  const Scene sc = loadSceneFile(pendulum(), {"analysis.t_end=0.15"});
  LiveEdit later;  // one edit still to come at the checkpoint
  later.t = 0.13;
  later.kind = LiveEdit::Kind::LoadScale;
  later.loadScale = 2;
  Simulation straight(sc), first(sc);
  liveRun(straight);
  straight.addEdit(later);
  straight.run();
  liveRun(first);
  first.addEdit(later);
  runTo(first, 0.12);
  const RunState saved = runStateFromJson(Json::parse(runStateToJson(first.state()).dump()));
  ASSERT_EQ(saved.edits.events.size(), 5u);
  EXPECT_EQ(saved.edits.applied, 4);
  Simulation second(sc);
  second.restore(saved);
  EXPECT_EQ(second.model().loads[0].vector, Vec3::Zero());  // the edited model: gravity off
  second.run();
  EXPECT_EQ(second.edits().applied, 5);
  EXPECT_TRUE(sameBits(second.state().solver.e, straight.state().solver.e));
  EXPECT_EQ(second.state().energy.last.externalWork, straight.state().energy.last.externalWork);
}

TEST(LiveEdits, BadEditsAndEditsOfAStaticRunAreRefused) {
  const Scene sc = loadSceneFile(pendulum(), {});
  Simulation sim(sc);
  sim.addEdit(gravityEdit(Vec3(0, 0, -1)));
  LiveEdit late = gravityEdit(Vec3::Zero());
  late.t = 0.5;
  sim.addEdit(late);
  EXPECT_THROW(sim.addEdit(gravityEdit(Vec3::Zero())), std::invalid_argument);  // t = 0 < 0.5
  LiveEdit nan = gravityEdit(Vec3(0, std::nan(""), 0));
  nan.t = 1;
  EXPECT_THROW(sim.addEdit(nan), std::invalid_argument);
  LiveEdit damping;
  damping.t = 1;
  damping.kind = LiveEdit::Kind::Damping;
  damping.damping = {-1, 0};
  EXPECT_THROW(sim.addEdit(damping), std::invalid_argument);
  const Scene st = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json", {});
  Simulation statics(st);
  EXPECT_THROW(statics.addEdit(gravityEdit(Vec3::Zero())), std::invalid_argument);
  // edits.csv: a bad header, an unknown edit, rows out of order.
  const std::string dir = outDir("bad");
  fs::create_directories(dir);
  writeFile(dir + "/a.csv", "t,edit\n");
  EXPECT_THROW(readEditsCsv(dir + "/a.csv"), SceneError);
  writeFile(dir + "/b.csv", std::string(kEditsCsvHeader) + "\n0,wind,1,2,3\n");
  EXPECT_THROW(readEditsCsv(dir + "/b.csv"), SceneError);
  writeFile(dir + "/c.csv", std::string(kEditsCsvHeader) + "\n1,load_scale,2,0,0\n0.5,damping,0,0,0\n");
  EXPECT_THROW(readEditsCsv(dir + "/c.csv"), SceneError);
}
