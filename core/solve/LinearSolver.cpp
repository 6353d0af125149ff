// The factorizations of LinearSolver.hpp. CHOLMOD through Eigen's CholmodSupport wrapper
// (supernodal LLᵀ on the lower triangle; its BLAS does the dense supernode work).
#include "LinearSolver.hpp"

// GCC 12 sees a null dereference inside Eigen's sparse wrappers once inlined here (a false
// positive: the matrices are never empty-pointered when used).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <Eigen/CholmodSupport>
#include <limits>

#include "BlasThreads.hpp"

namespace ancf {

struct LinearSolver::Cholmod {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  bool analyzed = false;
};

LinearSolver::LinearSolver(bool symmetric, LinearSolverKind kind, int denseBelow)
    : symmetric_(symmetric), kind_(kind), denseBelow_(denseBelow), cholmod_(std::make_unique<Cholmod>()) {
  cholmod_->llt.cholmod().print = 0;  // "not positive definite" is an answer here, not a message
}

LinearSolver::~LinearSolver() = default;

bool LinearSolver::factorize(const SparseMatrix& A) {
  used_ = Used::None;
  if (A.nonZeros() == 0) return A.rows() == 0;  // all zero: singular (CHOLMOD refuses an empty pattern)
  if (A.rows() < denseBelow_) {
    const Eigen::MatrixXd D(A);
    // Singular where a pivot vanishes against the matrix's size (the sparse factorizations'
    // criterion is their own; this one matches LU's exact-zero test up to roundoff).
    const double tiny = 1e-14 * D.cwiseAbs().maxCoeff();
    if (symmetric_) {
      denseLdlt_.compute(D);
      if (denseLdlt_.info() == Eigen::Success && denseLdlt_.vectorD().cwiseAbs().minCoeff() > tiny) {
        used_ = Used::DenseLdlt;
        return true;
      }
    }
    denseLu_.compute(D);
    if (!(denseLu_.matrixLU().diagonal().cwiseAbs().minCoeff() > tiny)) return false;
    used_ = Used::DenseLu;
    return true;
  }
  if (symmetric_ && kind_ == LinearSolverKind::Cholmod) {
    const BlasThreads serial;
    if (!cholmod_->analyzed) {
      cholmod_->llt.analyzePattern(A);
      cholmod_->analyzed = true;
    }
    cholmod_->llt.factorize(A);
    if (cholmod_->llt.info() == Eigen::Success) {
      used_ = Used::Cholmod;
      return true;
    }
  }
  if (symmetric_) {
    if (!analyzed_) {
      ldlt_.analyzePattern(A);
      analyzed_ = true;
    }
    ldlt_.factorize(A);
    if (ldlt_.info() == Eigen::Success) {
      used_ = Used::Ldlt;
      return true;
    }
  }
  if (!luAnalyzed_) {
    lu_.analyzePattern(A);
    luAnalyzed_ = true;
  }
  lu_.factorize(A);
  if (lu_.info() != Eigen::Success) return false;
  used_ = Used::Lu;
  return true;
}

VecX LinearSolver::solve(const VecX& b) const {
  switch (used_) {
    case Used::DenseLdlt: return denseLdlt_.solve(b);
    case Used::DenseLu: return denseLu_.solve(b);
    case Used::Cholmod: {
      const BlasThreads serial;
      return cholmod_->llt.solve(b);
    }
    case Used::Ldlt: return ldlt_.solve(b);
    case Used::Lu: return lu_.solve(b);
    case Used::None: break;
  }
  return VecX::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
}

const char* LinearSolver::method() const {
  switch (used_) {
    case Used::DenseLdlt: return "dense-ldlt";
    case Used::DenseLu: return "dense-lu";
    case Used::Cholmod: return "cholmod-llt";
    case Used::Ldlt: return "eigen-ldlt";
    case Used::Lu: return "eigen-lu";
    case Used::None: break;
  }
  return "none";
}

std::string cholmodVersion() {
  return std::to_string(CHOLMOD_MAIN_VERSION) + "." + std::to_string(CHOLMOD_SUB_VERSION) + "." +
         std::to_string(CHOLMOD_SUBSUB_VERSION);
}

}  // namespace ancf
