#include "LinearSolver.hpp"

namespace ancf {

bool LinearSolver::factorize(const SparseMatrix& A) {
  if (symmetric_) {
    if (!analyzed_) {
      ldlt_.analyzePattern(A);
      analyzed_ = true;
    }
    ldlt_.factorize(A);
    if (ldlt_.info() == Eigen::Success) {
      useLU_ = false;
      return true;
    }
  }
  if (!luAnalyzed_) {
    lu_.analyzePattern(A);
    luAnalyzed_ = true;
  }
  lu_.factorize(A);
  useLU_ = true;
  return lu_.info() == Eigen::Success;
}

VecX LinearSolver::solve(const VecX& b) const {
  return useLU_ ? VecX(lu_.solve(b)) : VecX(ldlt_.solve(b));
}

}  // namespace ancf
