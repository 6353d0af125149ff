// A run as a steppable value: a run split by a checkpoint and resumed is bit-identical to one
// that never stopped (explicit, implicit fixed step, implicit adaptive, modified Newton, static
// load stepping); restore() in the same process does the same without files; every double
// survives the checkpoint's JSON; stop requests end a run within one iteration; damaged or
// foreign checkpoints and files are refused with a sentence.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include <unistd.h>

#include "AtomicFile.hpp"
#include "Checkpoint.hpp"
#include "Integrators.hpp"
#include "OutputLock.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "Statics.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using ancf::test::readFile;

namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }
/// A fresh folder of this test's own (CTest runs tests in parallel, one process each).
std::string outDir(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = std::string(t->test_suite_name()) + "." + t->name();
  for (char& c : test)
    if (c == '/') c = '_';
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/checkpoint/" + test + "/" + name;
  fs::remove_all(d);
  return d;
}

const std::vector<std::string> kExplicit = {"analysis.kind=\"explicit\"", "analysis.scheme=null",
                                            "analysis.rho_inf=null", "analysis.dt=2e-4"};

bool sameBits(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

/// Observer that sets a stop flag once the run has taken `after` steps.
struct StopAfter : RunObserver {
  std::atomic<bool>* flag;
  long after;
  StopAfter(std::atomic<bool>* f, long n) : flag(f), after(n) {}
  void stepped(const Simulation& sim) override {
    if (sim.state().record.steps >= after) flag->store(true);
  }
};

}  // namespace

class Resume : public ::testing::TestWithParam<std::vector<std::string>> {};

// The issue's test: 1 s, then resume to 2 s, against 2 s straight (the pendulum).
TEST_P(Resume, SplitRunIsBitIdenticalToAStraightOne) {
  std::vector<std::string> sets = GetParam();
  const Scene straight = loadSceneFile(scenePath("pendulum-1element"), sets);
  RunOptions o;
  o.outDir = outDir("straight");
  const RunSummary s0 = runScene(straight, o);
  ASSERT_TRUE(s0.ok()) << s0.message;
  ASSERT_NEAR(straight.analysis.tEnd, 2.0, 0);

  sets.push_back("analysis.t_end=1");
  const Scene first = loadSceneFile(scenePath("pendulum-1element"), sets);
  RunOptions o1;
  o1.outDir = outDir("split");
  o1.checkpointEvery = 0.3;
  const RunSummary s1 = runScene(first, o1);
  ASSERT_TRUE(s1.ok()) << s1.message;
  ASSERT_DOUBLE_EQ(s1.tReached, 1.0);

  Checkpoint c = readCheckpoint(o1.outDir + "/checkpoint.json");
  EXPECT_DOUBLE_EQ(c.every, 0.3);
  EXPECT_EQ(c.state.record.rowsWritten, 201);  // t = 0, 0.005, …, 1
  const Scene rest = checkpointScene(c, {"analysis.t_end=2"});
  const RunSummary s2 = resumeScene(rest, c, o1);
  ASSERT_TRUE(s2.ok()) << s2.message;

  EXPECT_EQ(readFile(o.outDir + "/points.csv"), readFile(o1.outDir + "/points.csv"));
  EXPECT_EQ(readFile(o.outDir + "/energy.csv"), readFile(o1.outDir + "/energy.csv"));
  EXPECT_EQ(s2.steps, s0.steps);
  EXPECT_EQ(s2.rejectedSteps, s0.rejectedSteps);
  EXPECT_EQ(s2.newtonIterations, s0.newtonIterations);
  EXPECT_EQ(s2.tangentEvaluations, s0.tangentEvaluations);
  EXPECT_EQ(s2.maxEnergyError, s0.maxEnergyError);
  // The end checkpoint of both parts holds the same final state as the straight run's.
  RunOptions o2;
  o2.outDir = outDir("straight-checkpointed");
  o2.checkpointEvery = 10;
  runScene(straight, o2);
  const Checkpoint a = readCheckpoint(o2.outDir + "/checkpoint.json");
  const Checkpoint b = readCheckpoint(o1.outDir + "/checkpoint.json");
  EXPECT_EQ(a.state.solver.t, b.state.solver.t);
  EXPECT_TRUE(sameBits(a.state.solver.e, b.state.solver.e));
  EXPECT_TRUE(sameBits(a.state.solver.v, b.state.solver.v));
  EXPECT_TRUE(sameBits(a.state.solver.a, b.state.solver.a));
  EXPECT_EQ(b.state.record.resumes, 0);  // counted by the command line, not here
}

INSTANTIATE_TEST_SUITE_P(Integrators, Resume,
                         ::testing::Values(kExplicit, std::vector<std::string>{},
                                           std::vector<std::string>{"analysis.adaptive=true"},
                                           std::vector<std::string>{"analysis.jacobian=\"reuse\""}));

TEST(Resume, AdaptiveSplitActuallyAdaptsAndModifiedNewtonKeepsItsMatrix) {
  // Guard the two cases above against testing nothing: the adaptive run rejects steps and the
  // modified-Newton checkpoint carries a kept matrix.
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.adaptive=true", "analysis.t_end=1"});
  Simulation sim(sc);
  sim.run();
  EXPECT_GT(sim.state().record.rejectedSteps, 0);
  EXPECT_NE(sim.state().record.stepSize, sc.analysis.dt);
  const Scene re = loadSceneFile(scenePath("pendulum-1element"), {"analysis.jacobian=\"reuse\"", "analysis.t_end=0.2"});
  Simulation sim2(re);
  sim2.run();
  EXPECT_TRUE(sim2.state().solver.newtonMatrix.valid);
  EXPECT_LT(sim2.state().record.tangentEvaluations, sim2.state().record.newtonIterations);
}

TEST(Resume, RestoreInProcessContinuesBitForBit) {
  const Scene sc = loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.2", "analysis.jacobian=\"reuse\""});
  Simulation a(sc);
  while (a.state().solver.t < 0.1 && a.advance()) {}
  const RunState mid = a.state();  // one copy: the whole run
  a.run();
  Simulation b(sc);
  b.restore(mid);
  b.run();
  ASSERT_EQ(b.summary().status, RunStatus::Completed);
  EXPECT_EQ(a.state().solver.t, b.state().solver.t);
  EXPECT_TRUE(sameBits(a.state().solver.e, b.state().solver.e));
  EXPECT_TRUE(sameBits(a.state().solver.v, b.state().solver.v));
  EXPECT_EQ(a.state().energy.last.total, b.state().energy.last.total);
  EXPECT_EQ(a.state().record.newtonIterations, b.state().record.newtonIterations);
  // Restoring an older state into a live Simulation leaves no stale memory behind either.
  a.restore(mid);
  a.run();
  EXPECT_TRUE(sameBits(a.state().solver.e, b.state().solver.e));
}

TEST(Resume, StaticLoadSteppingResumesBitForBit) {
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"));
  RunOptions o;
  o.outDir = outDir("sze-straight");
  ASSERT_TRUE(runScene(sc, o).ok());
  std::atomic<bool> stop{false};
  StopAfter stopper(&stop, 7);
  RunOptions o1;
  o1.outDir = outDir("sze-split");
  o1.checkpointEvery = 0.25;
  o1.stop = &stop;
  o1.observers.push_back(&stopper);
  const RunSummary s1 = runScene(sc, o1);
  EXPECT_EQ(s1.status, RunStatus::Stopped);
  EXPECT_EQ(s1.steps, 7);
  const Checkpoint c = readCheckpoint(o1.outDir + "/checkpoint.json");
  EXPECT_EQ(c.state.record.steps, 7);
  o1.stop = nullptr;
  o1.observers.clear();
  const RunSummary s2 = resumeScene(checkpointScene(c, {}), c, o1);
  ASSERT_TRUE(s2.ok()) << s2.message;
  EXPECT_EQ(readFile(o.outDir + "/points.csv"), readFile(o1.outDir + "/points.csv"));
  EXPECT_EQ(readFile(o.outDir + "/energy.csv"), readFile(o1.outDir + "/energy.csv"));
}

TEST(Resume, FilesWithExtraRowsAreCutBackAndMissingRowsRefused) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), kExplicit);
  RunOptions o;
  o.outDir = outDir("cut");
  o.checkpointEvery = 0.5;
  std::atomic<bool> stop{false};
  StopAfter stopper(&stop, 3000);  // at t = 0.6: the last periodic checkpoint is at 0.5
  o.stop = &stop;
  o.observers.push_back(&stopper);
  runScene(sc, o);
  // Put back the checkpoint at t = 0.5 as a killed run would have left it: rows beyond it in
  // the CSV files, a partial last row too.
  Simulation sim(sc);
  while (sim.state().solver.t < 0.5 - 1e-9 && sim.advance()) {}
  writeCheckpoint(o.outDir + "/checkpoint.json", sim, 0.5, readCheckpoint(o.outDir + "/checkpoint.json").run);
  std::ofstream(o.outDir + "/points.csv", std::ios::app) << "0.61,1.2";  // a torn row
  const Checkpoint c = readCheckpoint(o.outDir + "/checkpoint.json");
  o.stop = nullptr;
  o.observers.clear();
  ASSERT_TRUE(resumeScene(sc, c, o).ok());
  RunOptions straight;
  straight.outDir = outDir("cut-straight");
  runScene(sc, straight);
  EXPECT_EQ(readFile(straight.outDir + "/points.csv"), readFile(o.outDir + "/points.csv"));
  EXPECT_EQ(readFile(straight.outDir + "/energy.csv"), readFile(o.outDir + "/energy.csv"));

  // Fewer rows than the checkpoint saw: these files are not that run's.
  std::ofstream(o.outDir + "/points.csv", std::ios::trunc) << "t,H_x,H_y,H_z\n0,0,0,0\n";
  try {
    resumeScene(sc, c, o);
    FAIL() << "resumed onto files that lack rows";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 complete rows, but the checkpoint was taken after"), std::string::npos)
        << e.what();
  }
}

TEST(Checkpoint, EveryDoubleSurvivesTheJson) {
  RunState s;
  const double tricky[] = {0.1,
                           -0.0,
                           1e-300,
                           4.9e-324,
                           std::numeric_limits<double>::max(),
                           1.0 / 3.0,
                           2.0 / 3.0 * 1e-17,
                           123456789.123456789,
                           -2.5e-8};
  VecX v(9);
  for (int i = 0; i < 9; ++i) v[i] = tricky[i];
  s.solver.t = 1.0 / 3.0;
  s.solver.e = s.solver.v = s.solver.a = s.solver.residual = v;
  s.solver.newtonMatrix = {true, 0.7, 1.0 / 7.0, v};
  s.energy.ePrevious = v;
  s.energy.scale = 1.0 / 3.0;
  s.record.stepSize = 1.0 / 7.0;
  s.record.status = RunStatus::Stopped;
  s.record.warnings = {"a warning"};
  const RunState r = runStateFromJson(Json::parse(runStateToJson(s).dump()));
  EXPECT_TRUE(sameBits(r.solver.e, v));
  EXPECT_TRUE(sameBits(r.solver.residual, v));
  EXPECT_TRUE(sameBits(r.solver.newtonMatrix.e, v));
  EXPECT_TRUE(sameBits(r.energy.ePrevious, v));
  EXPECT_TRUE(std::signbit(r.solver.e[1]));
  EXPECT_EQ(r.solver.t, 1.0 / 3.0);
  EXPECT_EQ(r.solver.newtonMatrix.h, 1.0 / 7.0);
  EXPECT_EQ(r.record.stepSize, 1.0 / 7.0);
  EXPECT_EQ(r.record.status, RunStatus::Stopped);
  EXPECT_EQ(r.record.warnings, s.record.warnings);
  EXPECT_FALSE(r.solver.loadStepping.step > 0);
}

TEST(Checkpoint, BadCheckpointsAreRefusedWithASentence) {
  const std::string d = outDir("bad");
  fs::create_directories(d);
  auto expectRefused = [&](const std::string& text, const std::string& words) {
    std::ofstream(d + "/checkpoint.json", std::ios::trunc) << text;
    try {
      readCheckpoint(d + "/checkpoint.json");
      FAIL() << "accepted: " << text;
    } catch (const SceneError& e) { EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what(); }
  };
  expectRefused("{\"format\": \"ancf-checkpoint\", \"vers", "not a complete checkpoint");
  expectRefused("{\"scene\": {}}", "this is not an ancf checkpoint");
  expectRefused("{\"format\": \"ancf-checkpoint\", \"version\": 9}", "checkpoint version 9");
  expectRefused(R"({"format": "ancf-checkpoint", "version": 1, "source": "x", "checkpoint_every": 1, "scene": {},
                    "state": {"solver": {"t": 0, "e": [1, null]}}})",
                "state.solver.e[1]: expected a finite number");
  try {
    readCheckpoint(d + "/none.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("--checkpoint-every"), std::string::npos) << e.what();
  }
  // A state of another model, and scene changes other than t_end.
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  const Scene other = loadSceneFile(scenePath("pendulum-3element"));
  Simulation sim(other);
  sim.advance();
  Simulation mine(sc);
  EXPECT_THROW(mine.restore(sim.state()), SceneError);
  Checkpoint c;
  c.scene = resolvedSceneJson(sc);
  c.source = sc.source;
  EXPECT_THROW(checkpointScene(c, {"analysis.dt=1e-3"}), SceneError);
  EXPECT_NO_THROW(checkpointScene(c, {"analysis.t_end=3"}));
}

TEST(Stop, RequestsEndRunsWithinOneIteration) {
  std::atomic<bool> stop{true};
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  // Inside Newton: the step throws before its first iteration and leaves the state as it was.
  NewtonSettings ns{1e-8, 20, false, &stop};
  auto ga = GeneralizedAlpha::chungHulbert(sc.model, 0.9, ns);
  State s = initialState(sc.model);
  ga->initialize(s);
  const State before = s;
  EXPECT_THROW(ga->step(s, 5e-4), StopRequested);
  EXPECT_TRUE(sameBits(s.e, before.e));
  // The stable-step power iteration, and a static load step.
  EXPECT_THROW(maxEigenFrequencySquared(sc.model, s.e, 0, &stop), StopRequested);
  const Scene st = loadSceneFile(scenePath("sze-cantilever-strip"));
  StaticSettings ss;
  ss.newton.stop = &stop;
  StaticSolver solver(st.model, ss);
  State s2 = initialState(st.model);
  solver.initialize(s2);
  EXPECT_THROW(solver.step(s2), StopRequested);
  EXPECT_EQ(s2.t, 0);
  // A Simulation: the first advance gives the t = 0 row, the next one stops, files complete.
  Simulation sim(sc, &stop);
  EXPECT_TRUE(sim.advance());
  EXPECT_FALSE(sim.advance());
  EXPECT_EQ(sim.summary().status, RunStatus::Stopped);
  EXPECT_EQ(sim.state().record.rowsWritten, 1);
}

TEST(Simulation, AdvanceToNextOutputAndObserversSeeEveryRow) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.02"});
  Simulation sim(sc);
  std::vector<double> times;
  long stepped = 0, finished = 0;
  FunctionObserver obs;
  obs.onOutput = [&](const Simulation&, const State& s, const EnergyRow& r) {
    times.push_back(s.t);
    EXPECT_EQ(r.t, s.t);
  };
  obs.onStep = [&](const Simulation&) { ++stepped; };
  obs.onFinish = [&](const Simulation&, const RunSummary& sum) {
    ++finished;
    EXPECT_EQ(sum.status, RunStatus::Completed);
  };
  sim.addObserver(obs);
  EXPECT_TRUE(sim.advanceToNextOutput());  // t = 0
  EXPECT_TRUE(sim.advanceToNextOutput());  // t = 0.005 (10 steps of 5e-4)
  EXPECT_EQ(times.size(), 2u);
  EXPECT_DOUBLE_EQ(times.back(), 0.005);
  EXPECT_EQ(stepped, 10);
  sim.run();
  EXPECT_EQ(times.size(), 5u);
  EXPECT_EQ(finished, 1);
  EXPECT_FALSE(sim.advance());
  EXPECT_EQ(finished, 1);
}

// One run at a time in an output folder; a lock file left by a killed run does not block.
TEST(OutputFolder, ASecondRunIsRefusedAndAStaleLockTakenOver) {
  const Scene sc = loadSceneFile(scenePath("fig2a-reconstruction"));
  RunOptions o;
  o.outDir = outDir("locked");
  {
    OutputLock other(o.outDir, "scene other-run");  // a run in progress
    try {
      runScene(sc, o);
      FAIL() << "ran into a folder another run holds";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by another run (process " + std::to_string(getpid()) +
                                           ", scene other-run)"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(o.outDir + "/summary.json"));
  }
  std::ofstream(o.outDir + "/.ancf-lock", std::ios::trunc) << "99999999\nscene killed-run\n";  // its text only
  EXPECT_TRUE(runScene(sc, o).ok());
  EXPECT_TRUE(fs::exists(o.outDir + "/summary.json"));
  OutputLock after(o.outDir, "scene next");  // released at the end of the run
}

// Files are written only as regular files: a symlink's target is replaced (the link stays), a
// folder or a device is refused.
TEST(OutputFolder, OnlyRegularFilesAreWritten) {
  const std::string d = outDir("regular");
  fs::create_directories(d + "/folder");
  EXPECT_THROW(writeFileAtomically(d + "/folder", "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(d + "/folder"));
  EXPECT_FALSE(fs::exists(d + "/folder.tmp"));
  EXPECT_THROW(writeFileAtomically("/dev/null", "x"), std::runtime_error);
  std::ofstream(d + "/target") << "old";
  fs::create_symlink(d + "/target", d + "/link");
  writeFileAtomically(d + "/link", "new");
  EXPECT_TRUE(fs::is_symlink(d + "/link"));
  EXPECT_EQ(readFile(d + "/target"), "new");
}

// An output that fails mid-run (a full disk, say) stops the run with summary.json saying so.
TEST(OutputFolder, AFailedOutputIsReportedInTheSummary) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.05"});
  struct FailingDisk : RunObserver {
    void output(const Simulation& sim, const State&, const EnergyRow&) override {
      if (sim.state().record.rowsWritten == 3)
        throw std::runtime_error("cannot write vtk/surface_00002.vtp: No space left on device");
    }
  } disk;
  RunOptions o;
  o.outDir = outDir("failing");
  o.observers.push_back(&disk);
  EXPECT_THROW(runScene(sc, o), std::runtime_error);
  const Json s = Json::parse(readFile(o.outDir + "/summary.json"));
  EXPECT_EQ(s["status"], "failed");
  EXPECT_EQ(s["failure"], "output");
  EXPECT_NE(s["message"].get<std::string>().find("output failed: cannot write vtk/surface_00002.vtp"), std::string::npos);
  OutputLock released(o.outDir, "scene next");  // the failed run let go of its folder
  // The rows before the failure are complete: header + 3 rows.
  std::istringstream rows(readFile(o.outDir + "/points.csv"));
  int n = 0;
  for (std::string line; std::getline(rows, line);) ++n;
  EXPECT_EQ(n, 4);
}

// Review findings, pinned: a run stopped inside its start (the stable-step estimate) resumes by
// starting over; a completed run resumed past a t_end off the step grid goes back onto it.
TEST(Resume, StoppedInsideTheStartStartsOverAndOffGridEndsGoBackOntoTheGrid) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), kExplicit);
  std::atomic<bool> stop{true};
  Simulation first(sc, &stop);
  first.advance();  // the stable-step power iteration sees the stop
  ASSERT_EQ(first.summary().status, RunStatus::Stopped);
  ASSERT_EQ(first.state().record.rowsWritten, 0);
  Simulation again(sc);
  again.restore(first.state());
  again.advance();
  EXPECT_EQ(again.state().record.rowsWritten, 1);
  EXPECT_GT(again.state().solver.a.norm(), 0);  // initial accelerations computed
  EXPECT_GT(again.summary().stableStep, 0);     // and the stable step checked

  std::vector<std::string> sets = kExplicit;
  sets.push_back("analysis.t_end=0.0105");
  sets.push_back("output.interval=2e-4");
  const Scene shortRun = loadSceneFile(scenePath("pendulum-1element"), sets);
  Simulation a(shortRun);
  a.run();
  ASSERT_DOUBLE_EQ(a.state().solver.t, 0.0105);
  sets.back() = "output.interval=2e-4";
  sets[sets.size() - 2] = "analysis.t_end=0.02";
  const Scene longer = loadSceneFile(scenePath("pendulum-1element"), sets);
  Simulation b(longer);
  b.restore(a.state());
  b.advance();
  EXPECT_NEAR(b.state().solver.t, 0.0106, 1e-15);  // 53 · 2e-4, not 0.0105 + 2e-4
}

// A resumed run goes on from its checkpoint; it cannot end before it (issue 23, item 8). A run
// that failed at t = 1.087 (the pendulum with 5 × 5 × 3 points inverts), resumed with
// --set analysis.t_end=0.5, became "completed" with t_reached = 1.0865 past its t_end, the
// failure erased. Now a t_end below the checkpoint's t is refused with a sentence, for a failed
// run as for a stopped or completed one, and its files keep saying "failed".
TEST(Resume, ATEndBelowTheCheckpointIsRefusedAndTheFailureKept) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"),
                                 {"quadrature.in_plane=5", "quadrature.thickness=3", "analysis.inversion=\"stop\""});
  RunOptions o;
  o.outDir = outDir("failed");
  o.checkpointEvery = 0.25;
  const RunSummary failed = runScene(sc, o);
  ASSERT_EQ(failed.status, RunStatus::Failed) << failed.message;
  const Checkpoint c = readCheckpoint(o.outDir + "/checkpoint.json");
  EXPECT_EQ(c.state.record.status, RunStatus::Failed);
  const double t = c.state.solver.t;
  EXPECT_NEAR(t, 1.0865, 1e-3);
  try {
    checkpointScene(c, {"analysis.t_end=0.5"});
    FAIL() << "a t_end of 0.5 below the checkpoint's t = " << t << " was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("analysis.t_end = 0.5 is before the checkpoint's t = 1.0865"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Json::parse(readFile(o.outDir + "/summary.json"))["status"], "failed");
  EXPECT_NO_THROW(checkpointScene(c, {"analysis.t_end=" + formatNumber(t, 17)}));  // at t itself: ends there
  EXPECT_NO_THROW(checkpointScene(c, {"analysis.t_end=3"}));                       // on: it tries again
  EXPECT_NO_THROW(checkpointScene(c, {}));
}

// Issue 23, item 7: a checkpoint edited by hand, whose counters disagree with its t, its scene or
// the CSV files it claims, is refused with the JSON path and a sentence (before: rows deleted,
// 7 fields under a 4-column header, t = 1e300 "completed", steps = 2^63 - 1 overflowing).
TEST(Resume, CountersThatDisagreeWithTheSceneOrTheFilesAreRefused) {
  std::vector<std::string> sets = kExplicit;
  sets.push_back("analysis.t_end=0.2");
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), sets);
  RunOptions o;
  o.outDir = outDir("edited");
  o.checkpointEvery = 0.1;
  ASSERT_TRUE(runScene(sc, o).ok());
  const std::string path = o.outDir + "/checkpoint.json";
  const Json good = Json::parse(readFile(path));
  const std::string points = readFile(o.outDir + "/points.csv"), energy = readFile(o.outDir + "/energy.csv");
  auto expectRefused = [&](const std::function<void(Json&)>& edit, const std::string& words) {
    Json j = good;
    edit(j);
    writeFileAtomically(path, j.dump() + "\n");
    writeFileAtomically(o.outDir + "/points.csv", points);
    writeFileAtomically(o.outDir + "/energy.csv", energy);
    try {
      const Checkpoint c = readCheckpoint(path);
      const Scene resumed = checkpointScene(c, {"analysis.t_end=0.3"});
      const RunSummary s = resumeScene(resumed, c, o);
      FAIL() << "accepted (" << runStatusName(s.status) << ") a checkpoint edited for: " << words;
    } catch (const std::exception& e) { EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what(); }
  };
  // Rows deleted: fewer rows than the outputs up to t (a gap in the series).
  expectRefused(
      [](Json& j) { j["state"]["progress"]["rows_written"] = j["state"]["progress"]["rows_written"].get<long>() - 2; },
      "state.progress.rows_written");
  // A point added to the scene: points.csv has the columns of one point.
  expectRefused(
      [](Json& j) {
        Json p = j["scene"]["output"]["points"][0];
        p["name"] = "K";
        j["scene"]["output"]["points"].push_back(p);
      },
      "points.csv");
  // t far past the outputs counted.
  expectRefused([](Json& j) { j["state"]["solver"]["t"] = 1e300; }, "state.solver.t");
  // A count no run reaches (the next step would overflow it).
  expectRefused([](Json& j) { j["state"]["progress"]["steps"] = std::numeric_limits<long>::max(); },
                "state.progress.steps");
  // The last row of energy.csv is not the one the checkpoint wrote.
  expectRefused([](Json& j) { j["state"]["energy"]["last"]["t"] = 0.15; }, "state.energy.last.t");
  // The untouched checkpoint still resumes.
  writeFileAtomically(path, good.dump() + "\n");
  writeFileAtomically(o.outDir + "/points.csv", points);
  writeFileAtomically(o.outDir + "/energy.csv", energy);
  const Checkpoint c = readCheckpoint(path);
  EXPECT_TRUE(resumeScene(checkpointScene(c, {"analysis.t_end=0.3"}), c, o).ok());
}

// Issue 23, item 19: checkpoints as strict as scenes: a key given twice, a negative wall time,
// a resume count past what an int holds, a checkpoint interval below the run's step.
TEST(Checkpoint, DuplicateKeysNegativeWallTimeAndOverflowingResumesAreRefused) {
  std::vector<std::string> sets = kExplicit;
  sets.push_back("analysis.t_end=0.01");
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), sets);
  RunOptions o;
  o.outDir = outDir("strict");
  o.checkpointEvery = 0.01;
  ASSERT_TRUE(runScene(sc, o).ok());
  const std::string path = o.outDir + "/checkpoint.json";
  const std::string good = readFile(path);
  auto expectRefused = [&](const std::string& text, const std::string& words) {
    writeFileAtomically(path, text);
    try {
      const Checkpoint c = readCheckpoint(path);
      (void)checkpointScene(c, {});
      FAIL() << "accepted a checkpoint with " << words;
    } catch (const SceneError& e) { EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what(); }
  };
  // A key twice: nlohmann would keep the last one silently.
  std::string twice = good;
  twice.insert(twice.find("\"wall_seconds\""), "\"steps\":7,");
  expectRefused(twice, "state.progress.steps: given twice");
  Json j = Json::parse(good);
  j["state"]["progress"]["wall_seconds"] = -1.0;
  expectRefused(j.dump(), "state.progress.wall_seconds");
  j = Json::parse(good);
  j["state"]["progress"]["resumes"] = 4294967296LL;
  expectRefused(j.dump(), "state.progress.resumes");
  j = Json::parse(good);
  j["checkpoint_every"] = 1e-300;
  expectRefused(j.dump(), "checkpoint_every");
  // And a run asked for checkpoints more often than its steps.
  RunOptions tiny;
  tiny.outDir = outDir("tiny");
  tiny.checkpointEvery = 1e-300;
  EXPECT_THROW(runScene(sc, tiny), std::invalid_argument);
  writeFileAtomically(path, good);
  EXPECT_NO_THROW(checkpointScene(readCheckpoint(path), {}));
}
