// The names of the scene format's enumerations, each in one table {value, "name"}: the same
// table gives the rule's `choices` (SceneSpec.cpp), the reader's string → enum (Scene.cpp) and
// the enum → string of summaries and messages (kindName, …). One generic lookup serves all.
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "LinearSolver.hpp"
#include "Material.hpp"
#include "Model.hpp"

namespace ancf {

/// One row of a name table: an enumerator and its name in scenes, JSON and messages.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The names of a table, in its order (a rule's `choices`).
template <class E, size_t N>
std::vector<std::string> namesOf(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> out;
  for (const EnumName<E>& row : table) out.push_back(row.name);
  return out;
}

/// The enumerator named `name`; std::invalid_argument where the table has no such name (the
/// scene's rules refuse unknown names before a reader looks one up).
template <class E, size_t N>
E valueOf(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const EnumName<E>& row : table)
    if (name == row.name) return row.value;
  throw std::invalid_argument("unknown name \"" + std::string(name) + "\"");
}

/// The name of an enumerator ("?" where the table lacks it).
template <class E, size_t N>
const char* nameOf(const std::array<EnumName<E>, N>& table, E value) {
  for (const EnumName<E>& row : table)
    if (row.value == value) return row.name;
  return "?";
}

// ---- The tables of the enumerations below the scene layer ---------------------------------

/// material.law (Material.hpp).
inline constexpr std::array<EnumName<MaterialLaw>, 2> kMaterialLaws{{
    {MaterialLaw::Svk, "svk"}, {MaterialLaw::SvkDecoupledThickness, "svk-decoupled-thickness"}}};

/// analysis.linear_solver (LinearSolver.hpp).
inline constexpr std::array<EnumName<LinearSolverKind>, 2> kLinearSolvers{{
    {LinearSolverKind::Cholmod, "cholmod"}, {LinearSolverKind::Eigen, "eigen"}}};

/// The kind of a time function (TimeFunction.hpp): constraints[].motion.kind, loads[].scale.kind.
inline constexpr std::array<EnumName<TimeFunction::Kind>, 4> kTimeFunctionKinds{{{TimeFunction::Kind::Constant, "constant"},
                                                                                {TimeFunction::Kind::Linear, "linear"},
                                                                                {TimeFunction::Kind::Ramp, "ramp"},
                                                                                {TimeFunction::Kind::Sine, "sine"}}};

/// loads[].kind (Loads.hpp).
inline constexpr std::array<EnumName<Load::Kind>, 5> kLoadKinds{{{Load::Kind::Gravity, "gravity"},
                                                                 {Load::Kind::Point, "point"},
                                                                 {Load::Kind::Line, "line"},
                                                                 {Load::Kind::Pressure, "pressure"},
                                                                 {Load::Kind::Moment, "moment"}}};

/// loads[].edge: the element edge 0–3 (Load::edge) from node A round to D.
inline constexpr std::array<EnumName<int>, 4> kEdgeNames{{{0, "AB"}, {1, "BC"}, {2, "CD"}, {3, "DA"}}};

}  // namespace ancf
