// A fixed-budget fuzz sweep of the scene loader and the first step of every shipped scene:
// each mutation (a key deleted, a value replaced by another type, by ±1e308, 0, −0, 2³², a
// denormal, NaN as text, a long array) must end in one of two outcome classes: a SceneError
// that names what is wrong, or a scene whose first advance() gives finite numbers or stops
// with a NumericalError sentence. Anything else (a raw library exception, a crash under the
// sanitizer build, a non-finite state) is a finding. Deterministic: a fixed seed per scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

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
    if (gen() % 4 == 0) {
      const Json::json_pointer parent = at.parent_pointer();
      if (j[parent].is_object()) j[parent].erase(at.back());
      else j[parent].erase(static_cast<size_t>(std::stoul(at.back())));
    } else {
      j[at] = replacement(gen);
    }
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
