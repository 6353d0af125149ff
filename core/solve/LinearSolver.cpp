// The factorizations of LinearSolver.hpp. CHOLMOD through Eigen's CholmodSupport wrapper
// (supernodal LLᵀ on the lower triangle; its BLAS does the dense supernode work); PCG by
// Eigen's ConjugateGradient with a block-Jacobi preconditioner (the inverses of A's diagonal
// blocks, the nodes' free coordinates: Eigen's incomplete Cholesky took 2.5× CHOLMOD's whole
// factorization to set up on the 32 × 32 grid, docs/performance.md).
#include "LinearSolver.hpp"

// GCC 12 sees a null dereference inside Eigen's sparse wrappers once inlined here (a false
// positive: the matrices are never empty-pointered when used).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <limits>
#include <stdexcept>

#include "BlasThreads.hpp"
#include "Errors.hpp"
#include "Format.hpp"

namespace ancf {

struct LinearSolver::Cholmod {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  bool analyzed = false;
};

namespace {

/// M⁻¹ of Eigen's iterative solvers: the inverses of A's diagonal blocks [starts[k], starts[k+1])
/// (one a row where no blocks were given), each by LLᵀ; fails where a block is not positive
/// definite.
class BlockJacobi {
 public:
  BlockJacobi() = default;
  void setBlocks(std::vector<int> starts) { starts_ = std::move(starts); }
  template <class M>
  BlockJacobi& analyzePattern(const M&) {
    return *this;
  }
  template <class M>
  BlockJacobi& factorize(const M& A) {
    const int n = static_cast<int>(A.rows());
    if (starts_.empty() || starts_.back() != n) {
      starts_.resize(n + 1);
      for (int i = 0; i <= n; ++i) starts_[i] = i;
    }
    const size_t blocks = starts_.size() - 1;
    inverses_.resize(blocks);
    info_ = Eigen::Success;
    for (size_t k = 0; k < blocks; ++k) {
      const int s = starts_[k], w = starts_[k + 1] - s;
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(w, w);
      for (int j = 0; j < w; ++j)
        for (typename M::InnerIterator it(A, s + j); it; ++it)
          if (it.row() >= s && it.row() < s + w) B(it.row() - s, j) = it.value();
      const Eigen::LLT<Eigen::MatrixXd> llt(B);
      if (llt.info() != Eigen::Success) {
        info_ = Eigen::NumericalIssue;
        return *this;
      }
      inverses_[k] = llt.solve(Eigen::MatrixXd::Identity(w, w));
    }
    return *this;
  }
  template <class M>
  BlockJacobi& compute(const M& A) {
    return factorize(A);
  }
  template <class V>
  VecX solve(const V& r) const {
    VecX z(r.size());
    for (size_t k = 0; k < inverses_.size(); ++k) {
      const int s = starts_[k], w = starts_[k + 1] - s;
      z.segment(s, w).noalias() = inverses_[k] * r.segment(s, w);
    }
    return z;
  }
  Eigen::ComputationInfo info() const { return info_; }

 private:
  std::vector<int> starts_;
  std::vector<Eigen::MatrixXd> inverses_;
  Eigen::ComputationInfo info_ = Eigen::Success;
};

}  // namespace

struct LinearSolver::Pcg {
  // Both triangles: the plain column-major product, serial (the same bits at any thread count).
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, BlockJacobi> cg;
  SparseMatrix A;  // the solver refers to its matrix at every solve: a copy, not the caller's
  bool analyzed = false;
};

LinearSolver::LinearSolver(bool symmetric, LinearSolverKind kind, int denseBelow)
    : symmetric_(symmetric), kind_(kind), denseBelow_(denseBelow), cholmod_(std::make_unique<Cholmod>()) {
  cholmod_->llt.cholmod().print = 0;  // "not positive definite" is an answer here, not a message
  if (kind == LinearSolverKind::Pcg) {
    if (!symmetric)
      throw std::invalid_argument(
          "linear_solver \"pcg\" needs a symmetric Newton matrix; follower loads make it unsymmetric (use "
          "\"cholmod\": it falls back to LU)");
    pcg_ = std::make_unique<Pcg>();
  }
}

namespace {

/// CHOLMOD's method list for the ordering o (before cholmod_analyze).
void chooseOrdering(cholmod_common& c, SparseOrdering o) {
  if (o == SparseOrdering::Cholmod) return;  // nmethods = 0: CHOLMOD's own strategy
  c.nmethods = 1;
  c.method[0].ordering = o == SparseOrdering::Amd     ? CHOLMOD_AMD
                         : o == SparseOrdering::Metis ? CHOLMOD_METIS
                                                      : CHOLMOD_NESDIS;
  c.postorder = 1;
}

}  // namespace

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
      chooseOrdering(cholmod_->llt.cholmod(), ordering_);
      cholmod_->llt.analyzePattern(A);
      cholmod_->analyzed = true;
    }
    cholmod_->llt.factorize(A);
    if (cholmod_->llt.info() == Eigen::Success) {
      used_ = Used::Cholmod;
      return true;
    }
  }
  if (symmetric_ && kind_ == LinearSolverKind::Pcg) {
    Pcg& p = *pcg_;
    p.A = A;
    if (!p.analyzed) {
      p.cg.preconditioner().setBlocks(blocks_);
      p.cg.analyzePattern(p.A);
      p.analyzed = true;
    }
    p.cg.factorize(p.A);
    if (p.cg.info() != Eigen::Success) return false;
    used_ = Used::Pcg;
    return true;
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
    case Used::Pcg: return pcgSolve(b);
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
    case Used::Pcg: return "pcg-block-jacobi";
    case Used::None: break;
  }
  return "none";
}

VecX LinearSolver::pcgSolve(const VecX& b) const {
  Pcg& p = *pcg_;
  p.cg.setTolerance(tolerance_);
  p.cg.setMaxIterations(kPcgMaxIterations);
  VecX x = p.cg.solve(b);
  pcgIterations_ += p.cg.iterations();
  if (p.cg.info() != Eigen::Success || !x.allFinite())
    throw NumericalError(NumericalError::Kind::NewtonDiverged,
                         "PCG did not converge in " + std::to_string(p.cg.iterations()) +
                             " iterations (relative residual " + formatNumber(p.cg.error(), 3) + " > " +
                             formatNumber(tolerance_, 3) +
                             "): the Newton matrix is ill-conditioned or not positive definite; use linear_solver "
                             "\"cholmod\"");
  return x;
}

std::string LinearSolver::orderingUsed() const {
  if (!cholmod_->analyzed) return "";
  const cholmod_common& c = cholmod_->llt.cholmod();
  switch (c.method[c.selected].ordering) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "amd";
    case CHOLMOD_METIS: return "metis";
    case CHOLMOD_NESDIS: return "nesdis";
    case CHOLMOD_COLAMD: return "colamd";
    case CHOLMOD_POSTORDERED: return "postordered";
    default: return "unknown";
  }
}

std::string cholmodVersion() {
  return std::to_string(CHOLMOD_MAIN_VERSION) + "." + std::to_string(CHOLMOD_SUB_VERSION) + "." +
         std::to_string(CHOLMOD_SUBSUB_VERSION);
}

}  // namespace ancf
