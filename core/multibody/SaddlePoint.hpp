// The saddle-point Newton matrix of a multibody model on [plate free coordinates, body
// coordinates, multipliers]:
//     [ A + k_M M_b + k_H Σ μ_k Φ_k,xx   Φ_xᵀ ]
//     [ Φ_x                               0    ]
// with A the plate's assembled free × free matrix. With unknowns Δë and λ̃ = (1 − α_f) λ and the
// constraint rows divided by β h², the scaling of Bottasso, Bauchau & Cardona (2007): both
// blocks stay of the order of the mass matrix as h → 0, so the condition number does not grow
// like 1/h⁴. Indefinite: factorized by LU (LinearSolver, unsymmetric).
#pragma once
#include "Multibody.hpp"

namespace ancf {

SparseMatrix saddleMatrix(const Model& m, const Multibody& mb, const SparseMatrix& plateA, const SparseMatrix& G,
                          double t, double kM, double kH, const VecX& mu);

/// [plate free part; body part] of one vector.
VecX stacked(const Model& m, const VecX& plate, const VecX& body);

}  // namespace ancf
