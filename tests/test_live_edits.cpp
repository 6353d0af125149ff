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

TEST(LiveEdits, AGravityEditKeepsTheScenesRampOfGravity) {
  // The free plate under a gravity that ramps up over 0.1 s: an edit at t = 0.03 sets the vector
  // and the ramp goes on multiplying it, f(t) g1 (the step after it moves every node by
  // h²/2 f(t_n) Δg more than the plain run, its acceleration f(t_n+1) Δg more).
  std::vector<std::string> sets = kExplicit;
  sets.push_back("constraints=[]");
  sets.push_back("loads[0].scale={\"kind\": \"ramp\", \"to\": 1, \"duration\": 0.1}");
  const Scene sc = loadSceneFile(pendulum(), sets);
  Simulation plain(sc), edited(sc);
  runTo(plain, 0.03);
  runTo(edited, 0.03);
  const double tn = edited.state().solver.t, h = sc.analysis.dt;
  const Vec3 g0(0, 0, -9.81), dg(2, -1, -5);
  edited.editNow(gravityEdit(g0 + dg));
  ASSERT_TRUE(plain.advance());
  ASSERT_TRUE(edited.advance());
  ASSERT_EQ(edited.model().loads.size(), 1u);
  const Load& l = edited.model().loads[0];
  EXPECT_EQ(l.vector, g0 + dg);
  ASSERT_TRUE(l.scale);
  EXPECT_EQ(l.scale->kind, TimeFunction::Kind::Ramp);
  const TimeFunction& f = *sc.model.loads[0].scale;
  ASSERT_GT(f(tn), 0.1);
  ASSERT_LT(f(tn), 0.9);  // mid-ramp: a constant g1 would give a step f(tn) times another
  const State &a = plain.state().solver, &b = edited.state().solver;
  for (int i = 0; i < sc.model.dofCount(); ++i) {
    const double g = i % 12 < 3 ? dg[i % 3] : 0.0;
    EXPECT_NEAR(b.e[i] - a.e[i], 0.5 * h * h * f(tn) * g, 1e-15) << "coordinate " << i;
    EXPECT_NEAR(b.a[i] - a.a[i], f(b.t) * g, 1e-8) << "coordinate " << i;
  }
  // Gravity in time counts as work (EnergyAccount): the balance stays closed over the ramp.
  const RunSummary sum = edited.run();
  ASSERT_TRUE(sum.ok()) << sum.message;
  EXPECT_LT(sum.maxEnergyError, 0.01);
  // Off is off, ramp or not; a scene without gravity gets a constant one.
  Simulation off(sc);
  off.editNow(gravityEdit(Vec3::Zero()));
  runTo(off, 0.001);
  EXPECT_EQ(off.model().loads[0].vector, Vec3::Zero());
  std::vector<std::string> none = kExplicit;
  none.push_back("loads=[]");
  const Scene bare = loadSceneFile(pendulum(), none);
  Simulation added(bare);
  added.editNow(gravityEdit(g0));
  runTo(added, 0.001);
  ASSERT_EQ(added.model().loads.size(), 1u);
  EXPECT_FALSE(added.model().loads[0].scale);
}

namespace {

std::string scene(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }

}  // namespace

TEST(LiveEdits, AGravityEditInAMultibodySceneActsAtTheNextStepAndReplaysBitIdentically) {
  // The plate on the swinging arm (a rigid body, a revolute joint, an attachment; implicit): the
  // edit acts on plate and arm from the step after it, the arm's potential jump is the edit's
  // work as the plate's is, and edits.csv replays it bit for bit.
  const Scene sc = loadSceneFile(scene("plate-on-swinging-arm"), {"analysis.t_end=0.12"});
  ASSERT_TRUE(sc.multibody.active());
  Simulation plain(sc), live(sc), late(sc);
  for (Simulation* s : {&plain, &live, &late}) runTo(*s, 0.04);
  const State s0 = live.state().solver;
  const Vec3 g0(0, 0, -9.81), g1(0, 4, -25);
  // The jump of the potential of plate and arm at the same coordinates: −(Q_g1 − Q_g0) · (e, q).
  const double arm = sc.multibody.spec().bodies[0].mass;
  const double jump = -(gravityForce(sc.model, g1) - gravityForce(sc.model, g0)).dot(s0.e) -
                      arm * (g1 - g0).dot(Vec3(s0.bodies.q.head<3>()));
  const double wBefore = live.state().energy.last.externalWork;
  ASSERT_EQ(wBefore, 0.0);
  live.editNow(gravityEdit(g1));
  LiveEdit later = gravityEdit(g1);
  later.t = s0.t + sc.analysis.dt;
  late.addEdit(later);
  ASSERT_TRUE(plain.advance());
  ASSERT_TRUE(live.advance());
  ASSERT_TRUE(late.advance());
  EXPECT_EQ(live.edits().applied, 1);
  EXPECT_EQ(late.edits().applied, 0);
  // The step after the edit is the new gravity's: the arm's (and the plate's) state moved on
  // otherwise than without the edit, and the edit one step later left that step alone.
  EXPECT_TRUE(sameBits(late.state().solver.e, plain.state().solver.e));
  EXPECT_TRUE(sameBits(late.state().solver.bodies.q, plain.state().solver.bodies.q));
  EXPECT_FALSE(sameBits(live.state().solver.bodies.q, plain.state().solver.bodies.q));
  // The arm's tip falls faster: its z acceleration over the step is more negative.
  const double dzLive = live.state().solver.bodies.q[2] - s0.bodies.q[2];
  const double dzPlain = plain.state().solver.bodies.q[2] - s0.bodies.q[2];
  EXPECT_LT(dzLive, dzPlain);
  // W_ext after the step: the jump plus the step's work (none: gravity is a potential, no other
  // load, the joint works nothing).
  EXPECT_NEAR(live.state().energy.last.externalWork, jump, 1e-9 * std::abs(jump));
  const RunSummary sum = live.run();
  ASSERT_TRUE(sum.ok()) << sum.message;
  EXPECT_LT(sum.maxEnergyError, 0.01);
  EXPECT_GT(std::abs(jump) / live.state().energy.scale, 5 * sum.maxEnergyError);
  // edits.csv replays the run bit for bit, the bodies too.
  const std::string dir = outDir("recorded");
  fs::create_directories(dir);
  writeEditsCsv(dir + "/edits.csv", live.edits().events);
  RunOptions opt;
  opt.outDir = outDir("replayed");
  opt.edits = readEditsCsv(dir + "/edits.csv");
  std::optional<State> last;
  opt.onOutput = [&](const State& s, const EnergyRow&) { last = s; };
  const RunSummary replay = runScene(sc, opt);
  ASSERT_TRUE(replay.ok()) << replay.message;
  ASSERT_TRUE(last);
  EXPECT_TRUE(sameBits(last->e, live.state().solver.e));
  EXPECT_TRUE(sameBits(last->bodies.q, live.state().solver.bodies.q));
  EXPECT_TRUE(sameBits(last->bodies.v, live.state().solver.bodies.v));
  EXPECT_EQ(replay.maxEnergyError, sum.maxEnergyError);
}

TEST(LiveEdits, ASpeedOfPlayIsRecordedAndChangesNoNumber) {
  // The GUI's speed box during a run: a play_speed edit, in the record (edits.csv, checkpoints),
  // with no restart of the integrator: the run with speed changes among its edits steps the same
  // bits as the run with only its other edits.
  for (const std::vector<std::string>& sets : {kExplicit, std::vector<std::string>{"analysis.t_end=0.1"}}) {
    const Scene sc = loadSceneFile(pendulum(), sets);
    LiveEdit speed;
    speed.kind = LiveEdit::Kind::PlaySpeed;
    Simulation watched(sc), plain(sc);
    runTo(watched, 0.01);
    runTo(plain, 0.01);
    speed.playSpeed = 0.25;
    watched.editNow(speed);
    runTo(watched, 0.03);
    runTo(plain, 0.03);
    watched.editNow(gravityEdit(Vec3(0, 1, -5)));
    plain.editNow(gravityEdit(Vec3(0, 1, -5)));
    speed.playSpeed = 0;  // as computed
    watched.editNow(speed);
    runTo(watched, 0.06);
    runTo(plain, 0.06);
    speed.playSpeed = 10;
    watched.editNow(speed);
    const RunState mid = runStateFromJson(Json::parse(runStateToJson(watched.state()).dump()));
    ASSERT_EQ(mid.edits.events.size(), 4u);
    EXPECT_EQ(mid.edits.events[3].kind, LiveEdit::Kind::PlaySpeed);
    EXPECT_EQ(mid.edits.events[3].playSpeed, 10);
    watched.run();
    plain.run();
    EXPECT_EQ(watched.edits().applied, 4);
    EXPECT_TRUE(sameBits(watched.state().solver.e, plain.state().solver.e));
    EXPECT_TRUE(sameBits(watched.state().solver.v, plain.state().solver.v));
    EXPECT_EQ(watched.state().energy.last.externalWork, plain.state().energy.last.externalWork);
    EXPECT_EQ(watched.state().energy.last.error, plain.state().energy.last.error);
    // edits.csv shows the speeds; the replay of it is the same run, and writes it again.
    const std::string dir = outDir("recorded");
    fs::create_directories(dir);
    writeEditsCsv(dir + "/edits.csv", watched.edits().events);
    const std::string csv = ancf::test::readFile(dir + "/edits.csv");
    EXPECT_NE(csv.find(",play_speed,0.25,0,0"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",play_speed,10,0,0"), std::string::npos) << csv;
    RunOptions opt;
    opt.outDir = outDir("replayed");
    opt.edits = readEditsCsv(dir + "/edits.csv");
    std::optional<State> last;
    opt.onOutput = [&](const State& s, const EnergyRow&) { last = s; };
    ASSERT_TRUE(runScene(sc, opt).ok());
    ASSERT_TRUE(last);
    EXPECT_TRUE(sameBits(last->e, plain.state().solver.e));
    EXPECT_EQ(ancf::test::readFile(opt.outDir + "/edits.csv"), csv);
    // A checkpoint taken after speed edits alone resumes on the scene's own model.
    Simulation onlySpeed(sc), none(sc), resumed(sc);
    runTo(onlySpeed, 0.01);
    speed.playSpeed = 2;
    onlySpeed.editNow(speed);
    runTo(onlySpeed, 0.02);
    resumed.restore(runStateFromJson(Json::parse(runStateToJson(onlySpeed.state()).dump())));
    onlySpeed.run();
    resumed.run();
    none.run();
    EXPECT_TRUE(sameBits(onlySpeed.state().solver.e, none.state().solver.e));
    EXPECT_TRUE(sameBits(resumed.state().solver.e, none.state().solver.e));
  }
  LiveEdit backwards;
  backwards.kind = LiveEdit::Kind::PlaySpeed;
  backwards.playSpeed = -1;
  EXPECT_THROW(checkLiveEdit(backwards), std::invalid_argument);
}
