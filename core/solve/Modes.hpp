// Free vibration about the reference state (or a static one): K φ = ω² M φ on the free coordinates (constraints
// eliminated exactly), K = ∂Q_k/∂e at the reference (unstressed, no loads: a reference of zero
// strain has no geometric stiffness), M the consistent mass matrix (Mikkola & Shabana 2000,
// Eq. 11–13). The lowest modes by Spectra's shift-and-invert Lanczos (SymGEigsShiftSolver) with
// a small negative shift, so that a free structure (singular K, rigid-body modes at ω = 0) is
// solved as well. Spectra is header-only on Eigen (libspectra-dev).
#pragma once
#include <vector>

#include "Model.hpp"

namespace ancf {

struct VibrationModes {
  std::vector<double> omega2;  ///< ω² [1/s²], ascending (a rigid-body mode: roundoff about 0)
  std::vector<VecX> shapes;    ///< φ over all coordinates (0 on constrained ones), φᵀ M φ = 1
};

/// The `count` lowest modes of m about its mesh reference, or, with `about`, about that state
/// (a static equilibrium under the model's loads: K then holds the stress of that state, its
/// geometric stiffness, as a hanging plate's swing or a tensioned membrane's frequencies need).
/// Throws NumericalError where the eigensolver does not converge, SceneError where count is not
/// in [1, free coordinates − 1] or where the loads make K unsymmetric (follower pressure, moments).
VibrationModes vibrationModes(const Model& m, int count, const VecX* about = nullptr);

/// ω in Hz: √max(ω², 0) / 2π (a rigid-body mode's roundoff below zero is reported as 0 Hz).
double frequencyHz(double omega2);

}  // namespace ancf
