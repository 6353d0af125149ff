// The GUI's Save: an edited shape written as a scene (as the initial state or as the new
// reference) reloads to exactly the same coordinates and the same constraints, for every shipped
// scene, and `ancf validate` accepts the file; the flat plate of File → New is a valid scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "SceneWrite.hpp"

using namespace ancf;
namespace fs = std::filesystem;

namespace {

/// A shape moved a little on every free coordinate (the constrained ones stay).
VecX edited(const Model& m, VecX e) {
  for (int i : m.freeDofs) e[i] += 0.01 * m.mesh.lengthScale() * std::sin(1.0 + i) / 3.0;
  return e;
}

std::vector<int> prescribedDofs(const Model& m) {
  std::vector<int> d;
  for (const auto& p : m.prescribed) d.push_back(p.dof);
  return d;
}

std::string writeScene(const Json& j, const std::string& name) {
  const fs::path dir = fs::path(ANCF_BINARY_DIR) / "test-out" / "scene-write";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".json");
  std::ofstream(p) << j.dump(2);
  return p.string();
}

}  // namespace

TEST(SceneWrite, EditedShapeReloadsExactlyAsInitialStateOrAsReference) {
  for (const auto& entry : fs::directory_iterator(fs::path(ANCF_SOURCE_DIR) / "scenes")) {
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const Scene sc = loadSceneFile(entry.path().string());
    const VecX e = edited(sc.model, sc.model.initialPositions);
    const Scene asInitial = sceneFromJson(sceneWithShape(sc, e, ShapeAs::Initial));
    EXPECT_EQ(asInitial.model.initialPositions, e);
    EXPECT_EQ(asInitial.model.mesh.referenceVector(), sc.model.mesh.referenceVector());
    EXPECT_EQ(prescribedDofs(asInitial.model), prescribedDofs(sc.model));
    EXPECT_EQ(asInitial.model.initialVelocities, sc.model.initialVelocities);
    // As reference: a shape near the old reference (Fig. 2a's folded shape would be an inverted
    // reference element, which the loader refuses; see below).
    const VecX eRef = edited(sc.model, sc.model.mesh.referenceVector());
    const Scene asReference = sceneFromJson(sceneWithShape(sc, eRef, ShapeAs::Reference));
    EXPECT_EQ(asReference.model.mesh.referenceVector(), eRef);
    EXPECT_EQ(asReference.model.initialPositions, eRef);                     // at rest in its new reference
    EXPECT_EQ(prescribedDofs(asReference.model), prescribedDofs(sc.model));  // "where" became node ids
    EXPECT_EQ(asReference.model.initialVelocities, sc.model.initialVelocities);
    // The file, through the CLI's validate.
    const std::string path = writeScene(sceneWithShape(sc, e, ShapeAs::Initial), name);
    const std::string cmd = std::string(ANCF_BINARY_DIR) + "/app/ancf validate " + path + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(loadSceneFile(path).model.initialPositions, e);
  }
}

TEST(SceneWrite, AFoldedShapeAsReferenceIsRefusedByTheLoaderWithItsReason) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/fig2a-reconstruction.json");
  try {
    sceneFromJson(sceneWithShape(sc, sc.model.initialPositions, ShapeAs::Reference));
    ADD_FAILURE() << "an inverted reference element was accepted";
  } catch (const SceneError& e) { EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what(); }
}

TEST(SceneWrite, RefusesAShapeOfTheWrongSizeOrNotFinite) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/fig2a-reconstruction.json");
  EXPECT_THROW(sceneWithShape(sc, VecX::Zero(12), ShapeAs::Initial), std::invalid_argument);
  VecX e = sc.model.initialPositions;
  e[3] = std::nan("");
  EXPECT_THROW(sceneWithShape(sc, e, ShapeAs::Reference), std::invalid_argument);
}

TEST(SceneWrite, FlatPlateIsAValidKinematicScene) {
  const Scene sc = sceneFromJson(flatPlateScene(3, 2, 1.5, 1.0, 0.02));
  EXPECT_EQ(sc.model.mesh.elementCount(), 6);
  EXPECT_EQ(sc.model.mesh.nodeCount(), 12);
  EXPECT_EQ(sc.analysis.kind, AnalysisSettings::Kind::Kinematic);
  EXPECT_NEAR(sc.model.mesh.nodes[11](0), 1.5, 1e-15);
  EXPECT_NEAR(sc.model.mesh.elements[0].size.t, 0.02, 1e-15);
  EXPECT_EQ(sc.name, "plate-3x2");
}
