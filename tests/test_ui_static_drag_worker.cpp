// The static drag's solver thread (ui/StaticDragWorker.hpp) without a window: the newest target
// wins, superseded solves stop early, the published equilibrium is the one StaticDrag reaches
// directly.
#include <gtest/gtest.h>

#include "Scene.hpp"
#include "StaticDragWorker.hpp"

using namespace ancf;

TEST(StaticDragWorker, TheNewestTargetWinsAndItsEquilibriumIsPublished) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json",
                                 {"mesh.nx=8", "mesh.ny=8", "output.points=[]"});
  const Model& m = sc.model;
  const VecX e0 = m.initialPositions;
  const int centre = 40;
  const Vec3 p0 = e0.segment<3>(positionIndex(centre));
  ui::StaticDragWorker w;
  w.begin(m, e0, centre);
  // A fast mouse: many targets, each superseding the last; only the newest must be answered.
  for (int k = 1; k <= 20; ++k) w.moveTo(p0 + Vec3(0, 0, 0.002 * k));
  ASSERT_TRUE(w.waitIdle(60));
  const auto s = w.newest();
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->reached);
  EXPECT_EQ(s->target, p0 + Vec3(0, 0, 0.04));
  EXPECT_EQ(s->position, s->target);
  EXPECT_LT(w.reached(), 21);  // superseded targets were never solved to the end
  StaticDrag direct(m, e0, centre);
  direct.moveTo(s->target);
  EXPECT_LT((direct.equilibrium() - s->e).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_LT((direct.reaction() - s->reaction).norm(), 1e-8 * direct.reaction().norm());
  w.end();
  EXPECT_FALSE(w.active());
  EXPECT_EQ(w.newest(), s);  // the snapshots stay
}

TEST(StaticDragWorker, AFixedNodeIsReportedNotSolved) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json",
                                 {"mesh.nx=4", "mesh.ny=4", "output.points=[]"});
  ui::StaticDragWorker w;
  w.begin(sc.model, sc.model.initialPositions, 0);
  ASSERT_TRUE(w.waitIdle(30));
  ASSERT_NE(w.newest(), nullptr);
  EXPECT_NE(w.newest()->error.find("fixed by a constraint"), std::string::npos) << w.newest()->error;
}
