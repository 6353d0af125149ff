// Scenes written back (scene format version 1, docs/scene-format.md): the GUI's edited shape
// saved as a scene that `ancf validate` accepts and that reloads to the same coordinates, and
// the flat-plate scene of File → New. Only JSON is made here; the caller writes the file.
#pragma once
#include <string>

#include "Scene.hpp"

namespace ancf {

enum class ShapeAs {
  Initial,    ///< the reference mesh stays; e is the initial state (initial.nodes[].e)
  Reference,  ///< e becomes the reference mesh (mesh.kind = "nodes"), at rest at t = 0
};

/// The scene's JSON (as loaded, defaults filled) with coordinates e (12 per node) as its initial
/// state or as its new reference. For Reference, constraints that select nodes by reference
/// position ("where") are given their nodes by id instead (the positions move), loads and tracked
/// points placed by position (`where`, `at`) their elements (and xi, eta, or edges), and initial
/// coordinates are dropped (initial velocities stay). Throws std::invalid_argument where e does
/// not have 12 numbers per node or holds a NaN or Inf.
Json sceneWithShape(const Scene& scene, const VecX& e, ShapeAs as);

/// A flat nx × ny grid plate Lx × Ly of thickness t, kinematic (shape only): File → New.
Json flatPlateScene(int nx, int ny, double Lx, double Ly, double thickness);

}  // namespace ancf
