// `ancf eval`: one element evaluated on request, for checking our element against another
// implementation. Request: {"element": {"a","b","t"}, "material": {"E","nu","rho"},
// "quadrature": {"in_plane","thickness"}, "e": [48], "e0": [48] (optional: flat, node A at
// the origin, identity gradients), "compute": ["mass","force","energy","stiffness",
// "fundamental_form","stress"], "points": [[xi, eta], …], "zeta" (of the stress points, 0)}.
// Reply: the requested keys; mass and stiffness as 48 rows of 48, force Q_k = +∂U/∂e as 48
// numbers, energy U, fundamental_form as [{"xi","eta","E","F","G"}], stress as
// [{"xi","eta","zeta","green_strain","pk2","von_mises"}] (tensors as [xx, yy, zz, xy, yz, xz]; the
// strain of element.formulation, stressAt of MidSurface.hpp).
#pragma once
#include "SceneSpec.hpp"

namespace ancf {

/// Evaluate a request; throws SceneLoadError (with JSON paths) for a bad request and
/// InvertedElementError where det F ≤ 0.
Json evaluateElementRequest(const Json& request);

/// The request rules (also shown by `ancf eval --help`).
const std::vector<SpecRule>& evalRules();

}  // namespace ancf
