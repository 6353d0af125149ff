// The GUI's edit rules without a window (issue 23, items 22–25): a typed coordinate is refused
// where a constraint fixes it (the spherical joint of the pendulums fixes r of node 0 and
// nothing else; a clamp: the view's own rule, freeComponents), where it is not finite or beyond
// 1e6 × the model's size; nothing is saved into the shipped scenes folder however the path is
// spelled; only regular files are opened (a FIFO or a device would block the UI thread).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "EditRules.hpp"
#include "Manipulation.hpp"
#include "Scene.hpp"

using namespace ancf;
using namespace ancf::ui;
namespace fs = std::filesystem;

namespace {

std::string scenePath(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }
std::string scenesDir() { return std::string(ANCF_SOURCE_DIR) + "/scenes"; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(ANCF_BINARY_DIR) / "test-out" / "ui-edit-rules";
  fs::create_directories(d);
  const fs::path p = d / name;
  std::error_code ec;
  fs::remove(p, ec);
  return p;
}

}  // namespace

TEST(UiEditRules, TheJointNodeOfThePendulumsHasItsPositionFixedAndNothingElse) {
  for (const char* name : {"pendulum-1element", "pendulum-3element"}) {
    const Scene sc = loadSceneFile(scenePath(name));
    const Model& m = sc.model;
    for (int n = 0; n < m.mesh.nodeCount(); ++n)
      for (int k = 0; k < kCoordinatesPerNode; ++k) {
        const bool fixed = n == 0 && k < 3;  // spherical joint at node 0: r only
        EXPECT_EQ(coordinateFixed(m, n, k), fixed) << name << " node " << n << " k " << k;
        const auto why = coordinateRefusal(m, n, k, m.initialPositions[nodeStart(n) + k] + 0.01);
        EXPECT_EQ(why.has_value(), fixed) << name << " node " << n << " k " << k;
        if (why) { EXPECT_NE(why->find("fixed by a constraint"), std::string::npos) << *why; }
      }
  }
}

TEST(UiEditRules, AClampedNodeIsFixedByTheViewsOwnRule) {
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"));
  const Model& m = sc.model;
  int fixedCount = 0;
  for (int n = 0; n < m.mesh.nodeCount(); ++n)
    for (int k = 0; k < kCoordinatesPerNode; ++k) {
      const bool viewFree = freeComponents(m, n, vectorOf(k))[componentOf(k)];  // what the 3D view drags
      EXPECT_EQ(coordinateFixed(m, n, k), !viewFree) << n << " " << k;
      fixedCount += !viewFree;
    }
  // The clamped edge x = 0 holds two nodes; r of each at least is fixed, and nodes at x > 0 are free.
  int atRoot = 0;
  const VecX e0 = m.mesh.referenceVector();
  for (int n = 0; n < m.mesh.nodeCount(); ++n) {
    const bool root = e0[positionIndex(n)] == 0;
    atRoot += root;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(coordinateFixed(m, n, c), root) << n;
  }
  EXPECT_EQ(atRoot, 2);
  EXPECT_GE(fixedCount, 6);
}

TEST(UiEditRules, NonFiniteAndAbsurdValuesAreRefusedSensibleOnesAccepted) {
  const Scene sc = loadSceneFile(scenePath("fig2a-reconstruction"));  // 1 m element, nothing fixed
  const Model& m = sc.model;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k : {0, 5, 11}) {
    for (double bad : {std::nan(""), inf, -inf, 1e308, -1e308, 2e6}) {
      const auto why = coordinateRefusal(m, 1, k, bad);
      ASSERT_TRUE(why.has_value()) << bad << " at k " << k;
      EXPECT_NE(why->find(std::isfinite(bad) ? "beyond" : "not a finite number"), std::string::npos) << *why;
    }
    for (double ok : {0.0, -0.75, 3.0, 999.0, -1e5, 9.9e5})
      EXPECT_FALSE(coordinateRefusal(m, 1, k, ok).has_value()) << ok << " at k " << k;
  }
  // Positions scale with the model: 1e6 × its size (1 m here, the element side).
  EXPECT_NEAR(m.mesh.lengthScale(), 1.0, 1e-12);
  EXPECT_FALSE(coordinateRefusal(m, 1, 0, 0.99e6).has_value());
  EXPECT_TRUE(coordinateRefusal(m, 1, 0, 1.01e6).has_value());
  const Scene strip = loadSceneFile(scenePath("sze-cantilever-strip"));  // 10 m long, sides ≤ 1 m
  const double size = std::max(strip.model.mesh.lengthScale(), 10.0);
  EXPECT_FALSE(coordinateRefusal(strip.model, 5, 2, 0.99e6 * size).has_value());
  EXPECT_TRUE(coordinateRefusal(strip.model, 5, 2, 1.01e6 * size).has_value());
}

TEST(UiEditRules, NothingIsSavedIntoTheShippedScenesFolderHoweverSpelled) {
  const std::string d = scenesDir();
  EXPECT_TRUE(inShippedFolder(d + "/fig2b-style-twist.json", d));
  EXPECT_TRUE(inShippedFolder(d + "/a-new-name.json", d));  // not there yet: still shipped ground
  EXPECT_TRUE(inShippedFolder(d + "/../scenes/./fig2b-style-twist.json", d));
  EXPECT_TRUE(inShippedFolder(d + "/sub/x.json", d + "/"));
  EXPECT_FALSE(inShippedFolder(d + "-copy/x.json", d));  // a sibling with the same prefix
  EXPECT_FALSE(inShippedFolder(scratch("x.json").string(), d));
  // A symlink to the folder (or to a scene in it) leads there too.
  const fs::path link = scratch("scenes-link");
  fs::create_directory_symlink(d, link);
  EXPECT_TRUE(inShippedFolder((link / "fig2b-style-twist.json").string(), d));
  const fs::path fileLink = scratch("twist-link.json");
  fs::create_symlink(d + "/fig2b-style-twist.json", fileLink);
  EXPECT_TRUE(inShippedFolder(fileLink.string(), d));
  // Relative to the working folder.
  const fs::path cwd = fs::current_path();
  fs::current_path(d);
  EXPECT_TRUE(inShippedFolder("fig2b-style-twist.json", d));
  fs::current_path(cwd);
}

TEST(UiEditRules, OnlyRegularFilesAreOpened) {
  EXPECT_FALSE(openRefusal(scenePath("fig2a-reconstruction")).has_value());
  const fs::path fifo = scratch("fifo.json");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto whyFifo = openRefusal(fifo.string());
  ASSERT_TRUE(whyFifo.has_value());
  EXPECT_NE(whyFifo->find("not a regular file"), std::string::npos) << *whyFifo;
  const fs::path zero = scratch("zero.json");
  fs::create_symlink("/dev/zero", zero);
  const auto whyZero = openRefusal(zero.string());
  ASSERT_TRUE(whyZero.has_value());
  EXPECT_NE(whyZero->find("not a regular file"), std::string::npos) << *whyZero;
  const auto whyDir = openRefusal(scenesDir());
  ASSERT_TRUE(whyDir.has_value());
  EXPECT_NE(whyDir->find("folder"), std::string::npos);
  EXPECT_TRUE(openRefusal(scratch("missing.json").string()).has_value());
  // A link to a regular scene is a regular file.
  const fs::path good = scratch("good-link.json");
  fs::create_symlink(scenePath("fig2a-reconstruction"), good);
  EXPECT_FALSE(openRefusal(good.string()).has_value());
}
