// K φ = ω² M φ by shift-and-invert Lanczos (Spectra 1.0: SymGEigsShiftSolver, SymShiftInvert
// with a sparse LU of K − σ M, SparseSymMatProd for M); see Modes.hpp.
#include "Modes.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "Assembly.hpp"
#include "Errors.hpp"

namespace ancf {

double frequencyHz(double omega2) { return std::sqrt(std::max(omega2, 0.0)) / (2 * M_PI); }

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
  const SystemPattern pattern(m);
  const VecX e0 = about ? *about : m.mesh.referenceVector();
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
  const SparseMatrix& K = k.A;
  const SparseMatrix& M = mass.A;
  // σ < 0: K − σ M is positive definite even for a free structure, and the eigenvalues nearest σ
  // are the lowest ones. Its size, 1e-8 of the mean diagonal ratio, keeps the factor well conditioned.
  const double sigma = -1e-8 * K.diagonal().sum() / M.diagonal().sum();
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOp = Spectra::SparseSymMatProd<double>;
  Op op(K, M);
  BOp bop(M);
  const int ncv = std::min(nf, std::max(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, count, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw NumericalError(NumericalError::Kind::NotFinite, "modes: the eigensolver did not converge on " +
                                                              std::to_string(count) + " modes of " +
                                                              std::to_string(nf) + " free coordinates");
  const VecX w2 = solver.eigenvalues();
  const Eigen::MatrixXd phi = solver.eigenvectors();
  std::vector<int> order(static_cast<size_t>(w2.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return w2(a) < w2(b); });
  VibrationModes out;
  for (int i : order) {
    out.omega2.push_back(w2(i));
    VecX full = VecX::Zero(m.dofCount());
    VecX f = phi.col(i);
    f /= std::sqrt(f.dot(M * f));  // φᵀ M φ = 1
    m.setFree(full, f);
    out.shapes.push_back(full);
  }
  return out;
}

}  // namespace ancf
