// The names of the scene format's enumerations: each table sits beside its enumeration
// (EnumNames.hpp has the generic lookup); this header gathers them for the scene layer and adds
// the one that belongs to the scene format itself, the element edges.
#pragma once
#include "EnumNames.hpp"
#include "LinearSolver.hpp"
#include "Material.hpp"
#include "Model.hpp"

namespace ancf {

/// loads[].edge: the element edge 0–3 (Load::edge) from node A round to D.
inline constexpr std::array<EnumName<int>, 4> kEdgeNames{{{0, "AB"}, {1, "BC"}, {2, "CD"}, {3, "DA"}}};

}  // namespace ancf
