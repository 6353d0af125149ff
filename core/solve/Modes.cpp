// K φ = ω² M φ by shift-and-invert Lanczos (Spectra 1.0: SymGEigsShiftSolver, SymShiftInvert
// with a sparse LU of K − σ M, SparseSymMatProd for M), on the problem scaled to O(1), each
// pair checked by its residual; see Modes.hpp.
#include "Modes.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "Assembly.hpp"
#include "Errors.hpp"

namespace ancf {

namespace {

/// ‖A‖₁, the largest column sum of |a_ij| (A symmetric: the largest row sum too).
double norm1(const SparseMatrix& A) {
  double n = 0;
  for (int c = 0; c < A.outerSize(); ++c) {
    double sum = 0;
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) sum += std::abs(it.value());
    n = std::max(n, sum);
  }
  return n;
}

bool finite(const SparseMatrix& A) { return Eigen::Map<const VecX>(A.valuePtr(), A.nonZeros()).allFinite(); }

/// K and M of m about e0 (free × free).
void stiffnessAndMass(const Model& m, const VecX& e0, SparseMatrix& K, SparseMatrix& M) {
  const SystemPattern pattern(m);
  AssemblyResult k, mass;
  AssemblyRequest rk;
  rk.statics = true;
  rk.wantMatrix = true;
  rk.kK = 1;
  rk.kM = 0;
  assemble(m, pattern, e0, rk, k);
  AssemblyRequest rm = rk;
  rm.kK = 0;
  rm.kM = 1;
  assemble(m, pattern, e0, rm, mass);
  K = std::move(k.A);
  M = std::move(mass.A);
}

/// K φ = ω² M φ scaled to O(1): M̃ = D M D / m̄ with a unit diagonal (D = diag(M / m̄)^(-1/2),
/// m̄ the mean diagonal of M), K̃ = D K D / k̄ / κ with a mean diagonal of 1; ω² = λ̃ κ k̄ / m̄,
/// φ = D φ̃. Dividing by the means first keeps D K D finite for any ρ and E that are.
struct ScaledProblem {
  SparseMatrix K, M;
  VecX d;
  double ratio = 1, kappa = 1;  ///< k̄ / m̄ [1/s²] and κ: ω² = (λ̃ κ) ratio
  double omega2(double lambda) const { return lambda * kappa * ratio; }  // in this order: no overflow
};

ScaledProblem scaledProblem(const SparseMatrix& K, const SparseMatrix& M) {
  const double n = double(K.rows()), mBar = M.diagonal().sum() / n, kBar = K.diagonal().sum() / n;
  if (!(mBar > 0) || !std::isfinite(mBar))
    throw ModesError("modes: the mass matrix has no positive finite diagonal (mean " + formatNumber(mBar, 3) +
                     "): rho and the plate's volume are beyond double precision");
  if (!(kBar > 0) || !std::isfinite(kBar) || !finite(K))
    throw ModesError("modes: the stiffness matrix is not finite or has no positive diagonal (mean " +
                     formatNumber(kBar, 3) + "): E and the plate's size are beyond double precision");
  ScaledProblem p;
  p.d = (M.diagonal() / mBar).cwiseMax(0.0).cwiseSqrt().cwiseInverse();
  if (!p.d.allFinite())
    throw ModesError(
        "modes: a free coordinate has no mass (a zero on the mass matrix's diagonal): rho or the thickness is beyond "
        "double precision");
  p.M = p.d.asDiagonal() * (M / mBar) * p.d.asDiagonal();
  p.K = p.d.asDiagonal() * (K / kBar) * p.d.asDiagonal();
  p.kappa = p.K.diagonal().sum() / n;
  p.K /= p.kappa;
  p.ratio = kBar / mBar;
  if (!(p.ratio > 0) || !std::isfinite(p.ratio) || !finite(p.K))
    throw ModesError("modes: the stiffness over the mass (about " + formatNumber(kBar / mBar, 3) +
                     " 1/s^2) is beyond double precision");
  return p;
}

/// The `count` eigenpairs of K φ = λ M φ nearest σ (K, M scaled to O(1)); ModesError where the
/// eigensolver fails or does not converge, with a sentence instead of Spectra's own.
void lowestPairs(const SparseMatrix& K, const SparseMatrix& M, int count, VecX& lambda, Eigen::MatrixXd& phi) {
  // σ < 0: K − σ M is positive definite even for a free structure, and the eigenvalues nearest σ
  // are the lowest ones. Its size, 1e-8 of the mean diagonal ratio (1 after the scaling), keeps
  // the factor well conditioned.
  const double sigma = -1e-8;
  const int nf = static_cast<int>(K.rows());
  const int ncv = std::min(nf, std::max(2 * count + 1, count + 20));
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOp = Spectra::SparseSymMatProd<double>;
  bool converged = false;
  try {
    Op op(K, M);
    BOp bop(M);
    Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, count, ncv, sigma);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12);
    converged = solver.info() == Spectra::CompInfo::Successful;
    if (converged) {
      lambda = solver.eigenvalues();
      phi = solver.eigenvectors();
    }
  } catch (const std::exception& e) {  // "SymShiftInvert: factorization failed", "TridiagEigen: ..."
    throw ModesError("modes: the eigensolver failed on " + std::to_string(nf) +
                     " free coordinates (K - sigma M could not be factorized or its eigenproblem not solved: " +
                     e.what() + "); the stiffness and mass are beyond what double precision resolves");
  }
  if (!converged)
    throw ModesError("modes: the eigensolver did not converge on " + std::to_string(count) + " modes of " +
                     std::to_string(nf) + " free coordinates");
}

}  // namespace

double frequencyHz(double omega2) { return std::sqrt(std::max(omega2, 0.0)) / (2 * M_PI); }

double signedFrequencyHz(double omega2, double zeroBelow) {
  if (omega2 < 0 && -omega2 > zeroBelow) return -std::sqrt(-omega2) / (2 * M_PI);
  return frequencyHz(omega2);
}

std::vector<std::string> modeWarnings(const VibrationModes& modes) {
  std::vector<std::string> out;
  for (size_t i = 0; i < modes.omega2.size(); ++i)
    if (signedFrequencyHz(modes.omega2[i], modes.zeroBelow) < 0)
      out.push_back("mode " + std::to_string(i + 1) + " has omega^2 = " + formatNumber(modes.omega2[i], 4) +
                    " 1/s^2 < 0: the state it is about is unstable (compressed past buckling, say); its frequency "
                    "is given as -|omega| / 2 pi = " +
                    formatNumber(signedFrequencyHz(modes.omega2[i], modes.zeroBelow), 4) +
                    " Hz (omega is imaginary: the mode grows as exp(|omega| t))");
  return out;
}

std::vector<double> modeResiduals(const SparseMatrix& K, const SparseMatrix& M, const VecX& lambda,
                                  const Eigen::MatrixXd& phi) {
  const ScaledProblem p = scaledProblem(K, M);  // an already scaled problem stays as it is
  const SparseMatrix& Ks = p.K;
  const SparseMatrix& Ms = p.M;
  const double nK = norm1(Ks);
  std::vector<double> out;
  for (int i = 0; i < lambda.size(); ++i) {
    const VecX f = p.d.cwiseInverse().cwiseProduct(phi.col(i));
    const double l = lambda(i) / p.ratio / p.kappa;
    const VecX kf = Ks * f, mf = Ms * f;
    const double scale = kf.norm() + std::abs(l) * mf.norm() + kResidualFloor * nK * f.norm();
    const double r = (kf - l * mf).norm() / scale;
    out.push_back(std::isfinite(r) ? r : std::numeric_limits<double>::infinity());
  }
  return out;
}

VibrationModes vibrationModes(const Model& model, int count, const VecX* about) {
  ModelSpec spec = model.spec();
  if (about && model.hasFollowerLoads())
    throw SceneError(
        "modes about a static state: follower loads (pressure with follower = true, moments) make the "
        "stiffness unsymmetric, which this symmetric eigensolver cannot take");
  if (about && about->size() != model.dofCount()) throw SceneError("modes: the state has the wrong length");
  spec.loads.clear();  // dead loads add no stiffness; only the state's stress does
  spec.initialPositions.resize(0);
  spec.initialVelocities.resize(0);
  const Model m = Model::compile(std::move(spec));
  const int nf = m.freeCount();
  if (count < 1 || count >= nf)
    throw SceneError("modes: the count must be in [1, " + std::to_string(nf - 1) +
                     "] (the free coordinates less one), got " + std::to_string(count));
  SparseMatrix K, M;
  stiffnessAndMass(m, about ? *about : m.mesh.referenceVector(), K, M);
  // Scaled to O(1) (issue 23, item 4): the coordinates mix metres and dimensionless gradients,
  // and E/ρ, the size or the units make K/M anything from 1e-300 to 1e300, where the
  // eigensolver's convergence test (relative to 1, not to the eigenvalues) passes pairs that are
  // not eigenpairs. Scaled by D = diag(M)^(-1/2) on both sides (ScaledProblem), it is the same
  // problem for every similar plate (s times as large in every length: ω² / s²), and for every
  // E / ρ (ω² ∝ E / ρ).
  const ScaledProblem p = scaledProblem(K, M);
  VecX lambda;
  Eigen::MatrixXd phi;
  lowestPairs(p.K, p.M, count, lambda, phi);
  const std::vector<double> residual = modeResiduals(p.K, p.M, lambda, phi);  // scaled already: λ̃, φ̃
  std::vector<int> order(static_cast<size_t>(lambda.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda(a) < lambda(b); });
  VibrationModes out;
  // A zero eigenvalue (a rigid-body mode) comes out as roundoff of ‖K̃‖ ε; far below this.
  out.zeroBelow = p.omega2(kZeroEigenvalue * norm1(p.K));
  for (int i : order) {
    const size_t n = out.omega2.size();
    out.omega2.push_back(p.omega2(lambda(i)));
    out.residual.push_back(residual[static_cast<size_t>(i)]);
    if (!(out.residual[n] <= kModeResidualLimit))
      throw ModesError("modes: mode " + std::to_string(n + 1) + " (omega^2 = " + formatNumber(out.omega2[n], 4) +
                       " 1/s^2) is not an eigenpair of the model: its relative residual |K phi - omega^2 M phi| is " +
                       formatNumber(out.residual[n], 3) + ", above " + formatNumber(kModeResidualLimit, 3) +
                       " (the stiffness and mass are beyond what double precision resolves); no frequencies are "
                       "given");
    VecX full = VecX::Zero(m.dofCount());
    VecX f = p.d.cwiseProduct(phi.col(i));
    f /= std::sqrt(f.dot(M * f));  // φᵀ M φ = 1
    m.setFree(full, f);
    out.shapes.push_back(full);
  }
  return out;
}

}  // namespace ancf
