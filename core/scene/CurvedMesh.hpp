// The curved mesh kinds of a scene (mesh.kind = "cylinder", "sphere", "annulus"): the keys read
// and the relations between them checked, the mesh built by core/model/ParametricMesh.
#pragma once
#include <vector>

#include "Mesh.hpp"
#include "SceneSpec.hpp"

namespace ancf {

/// True for the kinds this file builds.
bool isCurvedMeshKind(const std::string& kind);

/// The mesh of a curved kind from the validated, defaulted `mesh` object; a relation between its
/// keys that no single rule can state (inner_radius < outer_radius, λ0 < λ1 within one turn,
/// β0 < β1) is added to `issues` under its JSON path and an empty mesh returned.
Mesh readCurvedMesh(const Json& mesh, std::vector<SceneIssue>& issues);

}  // namespace ancf
