// The stable step of the central-difference scheme, h ≤ 2/ω_max (Mikkola & Shabana 2000,
// Eq. 23 integrated explicitly), from the largest eigenvalue ω² of K φ = ω² M φ on the free
// coordinates:
//  - elementFrequencyBound: max over elements of the largest eigenvalue of the pair (K_e, M_e).
//    The Rayleigh quotient of the assembly, Σ xₑᵀKₑxₑ / Σ xₑᵀMₑxₑ, never exceeds the largest
//    element quotient, and constraints restrict x to a subspace, so this bounds ω²_max from
//    above (the step it gives is safe), at the cost of one 48 × 48 eigenproblem per distinct
//    element (Irons & Treharne 1971; Belytschko, Liu & Moran, Nonlinear FE, §6.3). K_e is the
//    tangent of the element's formulation (for "ans-eas" condensed at the element, so still the
//    element's share of the assembly): the argument holds for all three (tests/test_solvers.cpp).
//  - maxEigenFrequencySquared: power iteration on M⁻¹K over the whole model: sharper (it is
//    ω²_max itself, up to its tolerance), up to 1000 global solves.
#pragma once
#include "Model.hpp"
#include "Stop.hpp"

namespace ancf {

/// Upper bound of ω²_max [1/s²] at coordinates e: the largest element eigenvalue of (K_e, M_e)
/// with the elastic tangent K_e at e (load stiffness not included). Elements of one shape in
/// one deformation (a flat grid at rest) are computed once. Checks stop between elements.
double elementFrequencyBound(const Model& m, const VecX& e, StopFlag stop = nullptr);

/// Largest eigenvalue ω² of M⁻¹K on the free coordinates at e, K including the load
/// stiffness (power iteration, at most 1000 iterations, each one checking stop).
double maxEigenFrequencySquared(const Model& m, const VecX& e, double t, StopFlag stop = nullptr);

}  // namespace ancf
