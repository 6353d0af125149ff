// Free vibration about the reference state (or a static one): K φ = ω² M φ on the free coordinates (constraints
// eliminated exactly), K = ∂Q_k/∂e at the reference (unstressed, no loads: a reference of zero
// strain has no geometric stiffness), M the consistent mass matrix (Mikkola & Shabana 2000,
// Eq. 11–13). The lowest modes by Spectra's shift-and-invert Lanczos (SymGEigsShiftSolver) with
// a small negative shift, so that a free structure (singular K, rigid-body modes at ω = 0) is
// solved as well. Spectra is header-only on Eigen (libspectra-dev). The problem is scaled to O(1)
// first (D = diag(M)^(-1/2) on both sides, K then by its mean diagonal), so that the units, the
// size and the material do not move the eigensolver's tolerances, and every pair returned is
// checked by its residual (issue 23, items 4, 9, 14).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Errors.hpp"
#include "Model.hpp"
#include "SparseMatrix.hpp"

namespace ancf {

/// The eigensolver failed, did not converge, or returned a pair that is not an eigenpair of the
/// model (its residual above kModeResidualLimit): the frequencies would be wrong.
class ModesError : public NumericalError {
 public:
  explicit ModesError(const std::string& what) : NumericalError(Kind::NotFinite, what) {}
};

/// The largest relative residual of a pair returned (modeResiduals; converged pairs: < 1e-12).
inline constexpr double kModeResidualLimit = 1e-8;
/// The residual's floor for modes at ω² = 0 (rigid-body modes, whose K φ is roundoff): a fraction
/// of ‖K‖₁ ‖φ‖ on the scaled problem.
inline constexpr double kResidualFloor = 1e-6;
/// |ω²| below this fraction of ‖K̃‖₁ (on the scaled problem) is a zero eigenvalue's roundoff
/// (measured: 1e-20 on a free plate, at E = 1e6 and 1e150 alike).
inline constexpr double kZeroEigenvalue = 1e-14;

struct VibrationModes {
  std::vector<double> omega2;    ///< ω² [1/s²], ascending (a rigid-body mode: roundoff about 0)
  std::vector<VecX> shapes;      ///< φ over all coordinates (0 on constrained ones), φᵀ M φ = 1
  std::vector<double> residual;  ///< each pair's relative residual (kModeResidualLimit)
  /// |ω²| below this [1/s²] is roundoff of ω² = 0 (a rigid-body mode); a negative ω² beyond it is
  /// an unstable state (compressed past buckling).
  double zeroBelow = 0;
};

/// The `count` lowest modes of m about its mesh reference, or, with `about`, about that state
/// (a static equilibrium under the model's loads: K then holds the stress of that state, its
/// geometric stiffness, as a hanging plate's swing or a tensioned membrane's frequencies need).
/// Throws ModesError where the eigensolver fails, does not converge or returns a pair whose residual
/// is above kModeResidualLimit, SceneError where count is not
/// in [1, free coordinates − 1] or where the loads make K unsymmetric (follower pressure, moments).
VibrationModes vibrationModes(const Model& m, int count, const VecX* about = nullptr);

/// ω in Hz: √max(ω², 0) / 2π (a rigid-body mode's roundoff below zero is reported as 0 Hz).
double frequencyHz(double omega2);

/// The frequency with its sign: −√(−ω²) / 2π where ω² < −zeroBelow (an unstable mode: its ω is
/// imaginary, e^(|ω| t) grows), else frequencyHz(ω²).
double signedFrequencyHz(double omega2, double zeroBelow);

/// A sentence for each mode with ω² < −zeroBelow (an unstable state); none for a stable one.
std::vector<std::string> modeWarnings(const VibrationModes& modes);

/// Each pair's relative residual on the scaled problem (K̃ = D K D / κ, M̃ = D M D, D =
/// diag(M)^(-1/2), φ̃ = D⁻¹ φ, λ̃ = λ / κ): ‖K̃ φ̃ − λ̃ M̃ φ̃‖ / (‖K̃ φ̃‖ + |λ̃| ‖M̃ φ̃‖ +
/// kResidualFloor ‖K̃‖₁ ‖φ̃‖), the error of the pair relative to its own size, in the units of
/// no coordinate. The columns of phi are the φ (free coordinates), lambda the λ = ω² [1/s²].
std::vector<double> modeResiduals(const SparseMatrix& K, const SparseMatrix& M, const VecX& lambda,
                                  const Eigen::MatrixXd& phi);

}  // namespace ancf
