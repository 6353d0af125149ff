// SceneLoad (ui/SceneLoad.hpp): a scene file loaded on a thread of its own for File → Open
// (issue 23, item 22), without a window: the scene, or the loader's own exception, handed over once.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "SceneLoad.hpp"

using namespace ancf;

namespace {
std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

void waitDone(const ui::SceneLoad& l) {
  for (int i = 0; i < 6000 && !l.done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}
}  // namespace

TEST(SceneLoad, GivesTheLoadersSceneOrItsExceptionOnce) {
  ui::SceneLoad good(scenePath("pendulum-3element"), {"material.E=2e7"});
  waitDone(good);
  ASSERT_TRUE(good.done());
  const std::unique_ptr<Scene> sc = good.take();
  ASSERT_NE(sc, nullptr);
  const Scene direct = loadSceneFile(scenePath("pendulum-3element"), {"material.E=2e7"});
  EXPECT_EQ(sc->model.mesh.nodeCount(), direct.model.mesh.nodeCount());
  EXPECT_EQ(sc->json, direct.json);
  EXPECT_THROW(good.take(), std::logic_error);  // once
  ui::SceneLoad bad("/nonexistent/scene.json");
  bad.wait();
  EXPECT_TRUE(bad.done());
  try {
    (void)bad.take();
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.json"), std::string::npos) << e.what();
  }
  // Destroyed while it loads: the destructor waits for the thread (no use after free).
  { ui::SceneLoad dropped(scenePath("fig2a-reconstruction")); }
}
