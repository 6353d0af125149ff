// Sparse direct solution of the free × free systems: LDLᵀ (Eigen SimplicialLDLT) for
// symmetric matrices, LU (Eigen SparseLU) for unsymmetric ones (follower loads) and as the
// fallback when LDLᵀ breaks down. The symbolic analysis is done once per pattern.
#pragma once
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <memory>

#include "Assembly.hpp"

namespace ancf {

class LinearSolver {
 public:
  explicit LinearSolver(bool symmetric) : symmetric_(symmetric) {}
  /// Factorize A; false where the matrix is singular.
  bool factorize(const SparseMatrix& A);
  VecX solve(const VecX& b) const;

 private:
  bool symmetric_;
  bool analyzed_ = false, luAnalyzed_ = false, useLU_ = false;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

}  // namespace ancf
