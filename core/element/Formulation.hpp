// The element's strain formulation (element.formulation in a scene, docs/element.md#formulations):
// "paper", the Mikkola–Shabana element as published (every strain from F = J J0⁻¹), or "ans",
// assumed natural strains for the transverse shears and the thickness strain, tied at points in
// the manner of MITC4 (Dvorkin & Bathe 1984) as used for ANCF shells (Betsch & Stein 1995;
// Yamashita, Valkeapää, Jayakumar & Sugiyama 2015), see AssumedStrain.hpp, or "ans-eas", the same
// with enhanced assumed membrane strains condensed at the element level (Simo & Rifai 1990;
// Büchter, Ramm & Roehl 1994), see AssumedStrain.hpp.
#pragma once
#include <array>

#include "EnumNames.hpp"

namespace ancf {

enum class ElementFormulation { Paper, Ans, AnsEas };

/// element.formulation.
inline constexpr std::array<EnumName<ElementFormulation>, 3> kElementFormulations{
    {{ElementFormulation::Paper, "paper"}, {ElementFormulation::Ans, "ans"}, {ElementFormulation::AnsEas, "ans-eas"}}};

}  // namespace ancf
