// A fixed-budget fuzz sweep of the scene loader and the first step of every shipped scene:
// each mutation (a key deleted, a value replaced by another type, by ±1e308, 0, −0, 2³², a
// denormal, NaN as text, a long array) must end in one of two outcome classes: a SceneError
// that names what is wrong, or a scene whose first advance() gives finite numbers or stops
// with a NumericalError sentence. Anything else (a raw library exception, a crash under the
// sanitizer build, a non-finite state) is a finding. Deterministic: a fixed seed per scene.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "CliHelpers.hpp"
#include "Cli.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

/// Every path (as a JSON pointer) of a document, containers included.
void collectPaths(const Json& j, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) collectPaths(it.value(), at / it.key(), out);
  else if (j.is_array())
    for (size_t i = 0; i < j.size() && i < 24; ++i) collectPaths(j[i], at / i, out);  // long arrays: a sample
}

Json replacement(std::mt19937& gen) {
  static const std::vector<Json> values = {Json("x"),
                                           Json(true),
                                           Json(nullptr),
                                           Json::array(),
                                           Json::object(),
                                           Json(0),
                                           Json(-0.0),
                                           Json(1e308),
                                           Json(-1e308),
                                           Json(4294967296LL),
                                           Json(-1),
                                           Json(2147483648LL),
                                           Json(4.9e-324),
                                           Json("NaN"),
                                           Json(0.5),
                                           Json(1e-12),
                                           Json(std::vector<double>(2000, 1.0)),
                                           Json({0, 0, 0}),
                                           Json(1),
                                           Json(-2.5)};
  return values[std::uniform_int_distribution<size_t>(0, values.size() - 1)(gen)];
}

/// One mutation at `at`: one time in four the key or entry is deleted, otherwise its value is
/// replaced by one of replacement()'s.
void mutate(Json& j, const Json::json_pointer& at, std::mt19937& gen) {
  if (gen() % 4 == 0) {
    const Json::json_pointer parent = at.parent_pointer();
    if (j[parent].is_object()) j[parent].erase(at.back());
    else j[parent].erase(static_cast<size_t>(std::stoul(at.back())));
  } else {
    j[at] = replacement(gen);
  }
}

struct Outcome {
  int refused = 0, ran = 0, stopped = 0;
};

void sweep(const std::string& name, int mutations, bool step, Outcome& o) {
  const std::string path = std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json";
  const Json original = parseJsonText(test::readFile(path), path);
  std::vector<Json::json_pointer> paths;
  collectPaths(original, Json::json_pointer(), paths);
  std::mt19937 gen(12345u + static_cast<unsigned>(name.size()));
  for (int k = 0; k < mutations; ++k) {
    Json j = original;
    const Json::json_pointer at = paths[std::uniform_int_distribution<size_t>(1, paths.size() - 1)(gen)];
    mutate(j, at, gen);
    SCOPED_TRACE(name + " " + at.to_string() + " = " + j.value(at, Json("(deleted)")).dump().substr(0, 60));
    std::unique_ptr<Scene> sc;
    try {
      sc = std::make_unique<Scene>(sceneFromJson(j, name));
    } catch (const SceneLoadError& e) {
      ASSERT_FALSE(e.issues.empty());
      for (const SceneIssue& i : e.issues) ASSERT_FALSE(i.message.empty());
      ++o.refused;
      continue;
    } catch (const SceneError& e) {
      ASSERT_NE(std::string(e.what()), "");
      ++o.refused;
      continue;
    }
    if (!step) {
      ++o.ran;
      continue;
    }
    Simulation sim(*sc);
    sim.advance();  // the start: initial accelerations (or the kinematic evaluation, or load level 0)
    const RunSummary s = sim.summary();
    if (s.status == RunStatus::Failed) {
      ASSERT_FALSE(s.message.empty());
      ++o.stopped;
      continue;
    }
    ASSERT_TRUE(sim.state().solver.e.allFinite() && sim.state().solver.a.allFinite());
    ASSERT_TRUE(std::isfinite(sim.state().energy.last.total));
    ++o.ran;
  }
}

}  // namespace

TEST(Fuzz, MutatedShippedScenesAreRefusedWithAPathOrRunFinite) {
  Outcome o;
  for (const char* name :
       {"pendulum-1element", "pendulum-3element", "fig2a-reconstruction", "fig2b-style-twist", "sze-cantilever-strip"})
    sweep(name, 800, true, o);
  sweep("clamped-plate-pressure", 40, false, o);  // 1024 elements: loading only
  // The sweep exercised both classes (a sweep that only ever refuses tests nothing).
  EXPECT_GT(o.refused, 1000);
  EXPECT_GT(o.ran + o.stopped, 400);
  std::printf("fuzz: %d refused, %d ran, %d stopped with a sentence\n", o.refused, o.ran, o.stopped);
}

// `ancf run --resume` and `ancf study` join the sweep (issue 23): a mutated checkpoint (a key
// deleted, a value replaced as above) is resumed to the end with finite files, or refused
// with a sentence (exit 2, or 3 for an analysis that then fails); a mutated --sweep line is a
// usage error, a bad scene, or a study; a signal at any moment of a study ends it by exit
// 130/143 with complete tables, or it completes. Never exit 4 (a raw exception), never a crash.
namespace {

using ancf::test::ancfCli;
using ancf::test::CliResult;

std::string fuzzDir(const std::string& name) {
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/fuzz-" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(Fuzz, MutatedCheckpointsResumeFiniteOrAreRefusedWithASentence) {
  namespace fs = std::filesystem;
  const std::string base = fuzzDir("checkpoint-base"), work = fuzzDir("checkpoint");
  const std::string scenePath = std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json";
  // Stopped at t = 0.02 of 0.04 by its t_end, with a checkpoint: the resume runs to 0.04.
  ASSERT_EQ(
      ancfCli({"run", scenePath, "--out", base, "--quiet", "--checkpoint-every", "0.01", "--set", "analysis.t_end=0.02"})
          .code,
      0);
  const Json original = parseJsonText(test::readFile(base + "/checkpoint.json"), "checkpoint.json");
  std::vector<Json::json_pointer> paths;
  collectPaths(original, Json::json_pointer(), paths);
  std::mt19937 gen(4242u);
  std::map<int, int> codes;
  for (int k = 0; k < 150; ++k) {
    Json j = original;
    const Json::json_pointer at = paths[std::uniform_int_distribution<size_t>(1, paths.size() - 1)(gen)];
    mutate(j, at, gen);
    SCOPED_TRACE(at.to_string() + " = " + j.value(at, Json("(deleted)")).dump().substr(0, 60));
    fs::remove_all(work);
    fs::copy(base, work, fs::copy_options::recursive);
    std::ofstream(work + "/checkpoint.json") << j.dump();
    const CliResult r = ancfCli({"run", "--resume", work, "--quiet", "--set", "analysis.t_end=0.04"});
    ++codes[r.code];
    ASSERT_TRUE(r.code == 0 || r.code == 2 || r.code == 3) << "exit " << r.code << ": " << r.err;
    if (r.code != 0) {
      ASSERT_FALSE(r.err.empty());
      continue;
    }
    // Resumed: every number it wrote is finite, and the run says it completed.
    for (const char* f : {"points.csv", "energy.csv"})
      for (const char* bad : {"nan", "inf"}) ASSERT_EQ(test::readFile(work + "/" + f).find(bad), std::string::npos);
    ASSERT_EQ(Json::parse(test::readFile(work + "/summary.json"))["status"], "completed");
  }
  // Both classes were exercised.
  EXPECT_GT(codes[2], 50);
  EXPECT_GT(codes[0], 5);
  std::printf("fuzz resume: %d resumed, %d refused, %d failed with a sentence\n", codes[0], codes[2], codes[3]);
  fs::remove_all(work);
  fs::remove_all(base);
}

TEST(Fuzz, MutatedSweepLinesAreUsageErrorsBadScenesOrStudies) {
  const std::string d = fuzzDir("sweep");
  const std::string scenePath = std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json";
  const std::vector<std::string> lines = {"analysis.dt=1e-3,5e-4", "analysis.newton_tol=1e-8,1e-10",
                                          "material.E=1e6,2e6", "analysis.scheme=\"hht\",\"generalized_alpha\""};
  const std::string structural = ",=[]{}\" .";
  std::mt19937 gen(777u);
  std::map<int, int> codes;
  for (int k = 0; k < 60; ++k) {
    std::string s = lines[gen() % lines.size()];
    for (int m = static_cast<int>(gen() % 3); m > 0 && !s.empty(); --m) {  // 0 to 2 mutations
      const size_t at = gen() % s.size();
      switch (gen() % 3) {
        case 0: s.erase(at, 1); break;                                            // a character dropped
        case 1: s.insert(at, 1, structural[gen() % structural.size()]); break;    // a separator added
        default: s.insert(at, s.substr(at, std::min<size_t>(4, s.size() - at)));  // a piece repeated
      }
    }
    SCOPED_TRACE("--sweep " + s);
    const CliResult r = ancfCli({"study", scenePath, "--sweep", s, "--set", "analysis.t_end=0.004", "--out", d + "/s",
                                 "--quiet", "--reference", "auto"});
    ++codes[r.code];
    if (std::getenv("ANCF_FUZZ_VERBOSE")) std::printf("--sweep %s: exit %d: %s\n", s.c_str(), r.code, r.err.c_str());
    ASSERT_TRUE(r.code >= 0 && r.code <= 3) << "exit " << r.code << ": " << r.err;
    if (r.code != 0) { ASSERT_FALSE(r.err.empty()); }
  }
  EXPECT_GT(codes[1] + codes[2], 15);
  EXPECT_GT(codes[0] + codes[3], 3);
  std::printf("fuzz sweep: %d ran, %d usage errors, %d bad scenes, %d without a sound reference\n", codes[0], codes[1],
              codes[2], codes[3]);
  std::filesystem::remove_all(d);
}

TEST(Fuzz, ASignalAtAnyMomentOfAStudyLeavesCompleteTables) {
  namespace fs = std::filesystem;
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string scenePath = std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json";
  const std::string d = fuzzDir("signal");
  std::mt19937 gen(99u);
  for (int k = 0; k < 4; ++k) {
    const std::string out = d + "/s" + std::to_string(k), log = d + "/log" + std::to_string(k);
    const int signal = k % 2 ? SIGTERM : SIGINT;
    const double delay = 0.1 * static_cast<double>(gen() % 6);  // 0 to 0.5 s: before, during and after cases
    SCOPED_TRACE("signal " + std::to_string(signal) + " after " + std::to_string(delay) + " s");
    const std::string cmd = "bash -c '" + bin + " study " + scenePath + " --out " + out +
                            " --quiet --sweep analysis.dt=1e-3,5e-4,2.5e-4 --set analysis.t_end=0.2 > " + log +
                            ".out 2>&1 & p=$!; sleep " + std::to_string(delay) + "; kill -" + std::to_string(signal) +
                            " $p 2>/dev/null; wait $p; echo $? > " + log + ".rc'";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const int rc = std::stoi(test::readFile(log + ".rc"));
    const std::string err = test::readFile(log + ".out");
    ASSERT_TRUE(rc == 0 || rc == 128 + signal) << "exit " << rc << ": " << err;
    ASSERT_EQ(err.find("vtk"), std::string::npos) << err;
    if (!fs::exists(out + "/study.csv")) {
      // Stopped before the folder was claimed: nothing is there but what the lock left.
      ASSERT_EQ(rc, 128 + signal) << err;
      continue;
    }
    std::istringstream csv(test::readFile(out + "/study.csv"));
    std::string line;
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    ASSERT_EQ(rows, 4) << test::readFile(out + "/study.csv");  // the header and every case, run or not
    ASSERT_TRUE(fs::exists(out + "/study.md"));
    for (const auto& e : fs::recursive_directory_iterator(out))
      ASSERT_NE(e.path().filename(), ".ancf-reserve") << e.path();
  }
  fs::remove_all(d);
}
