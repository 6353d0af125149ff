// The static drag (core/solve/StaticDrag.hpp) against independent truth: the reaction of a
// cantilever whose tip is moved a little against beam theory's 3 E I / L³, the reaction where a
// node is held at the loaded equilibrium against the load itself, the equilibrium against a
// static run of the same scene with the node's motion prescribed there, continuation for a large
// move, a stop that interrupts a solve, modified Newton against full Newton, and the tangent
// predictor against Newton from the node alone moved.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "Run.hpp"
#include "Scene.hpp"
#include "StaticDrag.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }

/// The node at reference position (x, y) (−1: none).
int nodeAt(const Model& m, double x, double y) {
  for (int n = 0; n < m.mesh.nodeCount(); ++n)
    if (std::abs(m.mesh.nodes[n][0] - x) < 1e-9 && std::abs(m.mesh.nodes[n][1] - y) < 1e-9) return n;
  return -1;
}

/// The last state of a run of sc.
VecX finalState(const Scene& sc) {
  VecX e;
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) { e = s.e; };
  const RunSummary sum = runScene(sc, o);
  EXPECT_TRUE(sum.ok()) << sum.message;
  return e;
}

/// The clamped plate of scenes/clamped-plate-pressure.json on an n × n mesh.
Scene clampedPlate(int n, std::vector<std::string> more = {}) {
  std::vector<std::string> sets = {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n), "output.points=[]"};
  sets.insert(sets.end(), more.begin(), more.end());
  return loadSceneFile(scenePath("clamped-plate-pressure"), sets);
}

}  // namespace

TEST(StaticDrag, TipReactionOfACantileverIsThreeEIOverLCubedTimesTheDisplacement) {
  // Sze's strip without its load: both tip nodes moved by δ along z (the second held there), the
  // tip free to rotate. Beam theory: F = 3 E I δ / L³ (ν = 0, L/h = 100: shear negligible),
  // half of it on each tip node.
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"), {"loads=[]"});
  const Model& m = sc.model;
  const int a = nodeAt(m, 10, 0), b = nodeAt(m, 10, 1);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const double delta = 1e-3, EI = 1.2e6 * std::pow(0.1, 3) / 12.0, L = 10;
  const VecX e0 = m.initialPositions;
  const Vec3 dz(0, 0, delta);
  StaticDrag drag(m, e0, a, {{b, Vec3(e0.segment<3>(positionIndex(b)) + dz)}});
  const Vec3 target = e0.segment<3>(positionIndex(a)) + dz;
  const StaticDrag::Report rep = drag.moveTo(target);
  EXPECT_EQ(rep.substeps, 1);
  EXPECT_EQ(drag.position(), target);
  const Vec3 R = drag.reaction();
  const double beam = 3 * EI * delta / std::pow(L, 3);
  EXPECT_NEAR(2 * R.z(), beam, 0.01 * beam) << "reaction " << R.transpose();
  // Linear in δ: half the displacement, half the force (to the geometric nonlinearity: the tip's
  // x is held too, which stretches the strip by O(δ²/L²) and adds an axial reaction R.x of that
  // order times E A, not checked here).
  StaticDrag half(m, e0, a, {{b, Vec3(e0.segment<3>(positionIndex(b)) + 0.5 * dz)}});
  half.moveTo(e0.segment<3>(positionIndex(a)) + 0.5 * dz);
  EXPECT_NEAR(half.reaction().z(), 0.5 * R.z(), 1e-3 * R.z());
}

TEST(StaticDrag, ANodeHeldAtTheLoadedEquilibriumCarriesTheLoad) {
  // A point load F at the centre node of a clamped 8 × 8 plate: its equilibrium e*. Without the
  // load, the centre held at e*'s centre gives e* again, and the reaction is F; with the load,
  // holding the centre where the load alone puts it needs no force.
  const double F = 5e-3;
  const std::string load = "loads=[{\"kind\": \"point\", \"node\": 40, \"force\": [0, 0, " + std::to_string(F) + "]}]";
  const Scene loaded = clampedPlate(8, {load});
  ASSERT_EQ(nodeAt(loaded.model, 0.5, 0.5), 40);
  const VecX star = finalState(loaded);
  ASSERT_GT(star[positionIndex(40, 2)], 1e-4);  // a deflection to speak of
  const Vec3 centre = star.segment<3>(positionIndex(40));

  const Scene unloaded = clampedPlate(8, {"loads=[]"});
  StaticDrag drag(unloaded.model, unloaded.model.initialPositions, 40);
  const StaticDrag::Report rep = drag.moveTo(centre);
  EXPECT_GE(rep.substeps, 1);
  EXPECT_LT((drag.equilibrium() - star).lpNorm<Eigen::Infinity>(), 1e-6 * centre.z());
  EXPECT_NEAR(drag.reaction().z(), F, 1e-5 * F);
  EXPECT_LT(drag.reaction().head<2>().norm(), 1e-6 * F);

  StaticDrag held(loaded.model, star, 40);
  held.moveTo(centre);
  EXPECT_LT(held.reaction().norm(), 1e-6 * F);
  EXPECT_LT((held.equilibrium() - star).lpNorm<Eigen::Infinity>(), 1e-6 * centre.z());
}

TEST(StaticDrag, EquilibriumIsThatOfAStaticRunWithTheNodesMotionPrescribed) {
  // The clamped 8 × 8 plate under its pressure, then its centre node dragged to z = d: the same
  // as `ancf run` of the scene with a constraint on the centre's r whose motion is d τ along z
  // (r.x and r.y held, where symmetry leaves them).
  const double d = 0.02;
  const Scene sc = clampedPlate(8);
  const VecX star = finalState(sc);
  const Vec3 target(star[positionIndex(40, 0)], star[positionIndex(40, 1)], d);
  ASSERT_GT(d, 10 * star[positionIndex(40, 2)]);  // a move much larger than the pressure's deflection
  StaticDrag drag(sc.model, star, 40);
  drag.moveTo(target);

  const Scene fixedRun =
      clampedPlate(8, {"constraints=[{\"where\": {\"x\": 0}, \"type\": \"clamp_normal\"}, {\"where\": {\"x\": 1}, "
                       "\"type\": \"clamp_normal\"}, {\"where\": {\"y\": 0}, \"type\": \"clamp_normal\"}, {\"where\": "
                       "{\"y\": 1}, \"type\": \"clamp_normal\"}, {\"nodes\": [40], \"fix\": [\"r.z\"], \"motion\": "
                       "{\"kind\": \"linear\", \"rate\": " +
                           std::to_string(d) + "}}, {\"nodes\": [40], \"fix\": [\"r.x\", \"r.y\"]}]",
                       "analysis.steps=4"});
  const VecX run = finalState(fixedRun);
  ASSERT_NEAR(run[positionIndex(40, 2)], target.z(), 1e-12);
  EXPECT_LT((drag.equilibrium() - run).lpNorm<Eigen::Infinity>(), 1e-8 * d)
      << (drag.equilibrium() - run).lpNorm<Eigen::Infinity>();
}

TEST(StaticDrag, ALargeMoveIsReachedInSubstepsAndOneBackNeedsNoneOfThem) {
  // Sze's strip (nonlinear: the tip lifted by a third of its length): continuation in the
  // prescribed displacement, half an element side at a time at most.
  const Scene sc = loadSceneFile(scenePath("sze-cantilever-strip"), {"loads=[]", "mesh.nx=8"});
  const Model& m = sc.model;
  const int a = nodeAt(m, 10, 0);
  StaticDrag drag(m, m.initialPositions, a);
  const Vec3 p0 = drag.position(), target = p0 + Vec3(0, 0, 3.0);
  const StaticDrag::Report rep = drag.moveTo(target);
  EXPECT_GE(rep.substeps, static_cast<int>(std::ceil(3.0 / drag.maxStep())));
  EXPECT_EQ(drag.position(), target);
  EXPECT_GT(drag.reaction().z(), 0);  // the hand lifts the tip
  EXPECT_GT(drag.reaction().x(), 0);  // and holds it out at x = L: lifted there, the strip is stretched
  const StaticDrag::Report small = drag.moveTo(target + Vec3(0, 0, 0.01));
  EXPECT_EQ(small.substeps, 1);
  EXPECT_LT(small.newtonIterations, rep.newtonIterations);
}

TEST(StaticDrag, AStopSupersedesTheSolveAndKeepsTheLastEquilibrium) {
  const Scene sc = clampedPlate(8);
  const VecX star = finalState(sc);
  StaticDrag drag(sc.model, star, 40);
  std::atomic<bool> stop{true};
  EXPECT_THROW(drag.moveTo(star.segment<3>(positionIndex(40)) + Vec3(0, 0, 0.05), &stop), StopRequested);
  EXPECT_EQ(drag.equilibrium(), star);  // nothing converged: the start stays
  stop = false;
  EXPECT_NO_THROW(drag.moveTo(star.segment<3>(positionIndex(40)) + Vec3(0, 0, 0.05), &stop));
  EXPECT_NEAR(drag.position().z(), star[positionIndex(40, 2)] + 0.05, 1e-15);
}

TEST(StaticDrag, ModifiedNewtonReachesFullNewtonsEquilibriaWithFewerTangents) {
  // The centre of the clamped 8 × 8 plate under its pressure moved in small steps, as a mouse
  // does: modified Newton (the kept tangent) against full Newton (a tangent per iteration), each
  // at the scene's tolerance; and a looser tolerance first, then the scene's from there.
  const Scene sc = clampedPlate(8, {"loads[0].pressure=0.5"});
  const VecX star = finalState(sc);
  StaticDrag modified(sc.model, star, 40), full(sc.model, star, 40), loose(sc.model, star, 40);
  full.setModifiedNewton(false);
  const Vec3 p0 = star.segment<3>(positionIndex(40));
  int tangentsModified = 0, tangentsFull = 0;
  for (int k = 1; k <= 4; ++k) {
    const Vec3 target = p0 + Vec3(0, 0, 0.02 * std::sin(0.6 * k));
    tangentsModified += modified.moveTo(target).tangents;
    tangentsFull += full.moveTo(target).tangents;
    const StaticDrag::Report l = loose.moveTo(target, nullptr, 1e-6);
    EXPECT_LE(l.residual, 1e-6);
    EXPECT_GT(l.residual, 1e-10);  // it stopped early
    const StaticDrag::Report polished = loose.moveTo(target);
    EXPECT_LE(polished.residual, StaticSettings{}.newton.tolerance);
    const double move = 0.02;
    EXPECT_LT((modified.equilibrium() - full.equilibrium()).lpNorm<Eigen::Infinity>(), 1e-9 * move) << k;
    EXPECT_LT((loose.equilibrium() - full.equilibrium()).lpNorm<Eigen::Infinity>(), 1e-9 * move) << k;
    EXPECT_LT((modified.reaction() - full.reaction()).norm(), 1e-6 * full.reaction().norm()) << k;
  }
  EXPECT_LT(2 * tangentsModified, tangentsFull) << tangentsModified << " against " << tangentsFull;
}

TEST(StaticDrag, TheTangentPredictorReachesTheSameEquilibriaWithFewerTangents) {
  // The centre of the clamped 8 × 8 plate moved as a fast mouse does (up to 5 cm a move, 0.4 of
  // an element side, four times the plate's thickness): Newton from the last equilibrium plus
  // its linear response to the move, against Newton from the last equilibrium with the node
  // alone moved. The same equilibria at the scene's tolerance, and at the moving tolerance the
  // predictor takes fewer tangents.
  const Scene sc = clampedPlate(8, {"loads[0].pressure=0.5"});
  const VecX star = finalState(sc);
  StaticDrag tangent(sc.model, star, 40), node(sc.model, star, 40), movingT(sc.model, star, 40),
      movingN(sc.model, star, 40);
  node.setPredictor(StaticDrag::Predictor::Node);
  movingN.setPredictor(StaticDrag::Predictor::Node);
  const Vec3 p0 = star.segment<3>(positionIndex(40));
  int tangentsT = 0, tangentsN = 0;
  double largest = 0;  // |R| is about 0 where the node is back at p0
  for (int k = 1; k <= 7; ++k) {
    const double move = 0.1;
    const Vec3 target = p0 + Vec3(0, 0, move * std::sin(2 * M_PI * k / 12));
    tangent.moveTo(target);
    node.moveTo(target);
    EXPECT_LT((tangent.equilibrium() - node.equilibrium()).lpNorm<Eigen::Infinity>(), 1e-9 * move) << k;
    largest = std::max(largest, node.reaction().norm());
    EXPECT_LT((tangent.reaction() - node.reaction()).norm(), 1e-6 * largest) << k;
    tangentsT += movingT.moveTo(target, nullptr, 1e-6).tangents;
    tangentsN += movingN.moveTo(target, nullptr, 1e-6).tangents;
    EXPECT_LT((movingT.equilibrium() - tangent.equilibrium()).lpNorm<Eigen::Infinity>(), 1e-5 * move) << k;
  }
  EXPECT_LT(tangentsT, tangentsN) << tangentsT << " against " << tangentsN;
}

TEST(StaticDrag, AFixedNodeIsRefused) {
  const Scene sc = clampedPlate(4);
  EXPECT_THROW(StaticDrag(sc.model, sc.model.initialPositions, 0), std::invalid_argument);
  EXPECT_THROW(StaticDrag(sc.model, sc.model.initialPositions, 1000), std::invalid_argument);
}
