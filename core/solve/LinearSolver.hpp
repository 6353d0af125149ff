// Sparse direct solution of the free × free Newton systems A = k_K (K − ∂Q_e/∂e) + k_M M:
//  - symmetric A: CHOLMOD's supernodal Cholesky LLᵀ (SuiteSparse; Chen, Davis, Hager &
//    Rajamanickam 2008) by default, or Eigen's SimplicialLDLT; where LLᵀ finds A not positive
//    definite (statics past a limit point), SimplicialLDLT, then LU;
//  - unsymmetric A (follower loads) and the last fallback: Eigen's SparseLU;
//  - small A (fewer than denseBelow rows: one or a few elements): dense LDLᵀ with pivoting
//    (symmetric, definite or not) or partial-pivoting LU, where the sparse machinery would cost
//    more than the factorization (threshold by bench_solve's factorize benchmark).
// The symbolic analysis (ordering, elimination tree, supernodes) is done once per pattern.
#pragma once
#include "EnumNames.hpp"
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <memory>
#include <string>

#include "SparseMatrix.hpp"
#include "Types.hpp"

namespace ancf {

/// The factorization of symmetric Newton matrices (analysis.linear_solver).
enum class LinearSolverKind { Cholmod, Eigen };

/// analysis.linear_solver.
inline constexpr std::array<EnumName<LinearSolverKind>, 2> kLinearSolvers{
    {{LinearSolverKind::Cholmod, "cholmod"}, {LinearSolverKind::Eigen, "eigen"}}};

class LinearSolver {
 public:
  /// Below this many rows the dense factorizations are faster (bench_solve, factorize/N/…:
  /// dense 0.2 ms against CHOLMOD 0.16 ms at 168 rows, 0.8 against 0.3 ms at 270).
  static constexpr int kDenseBelow = 200;
  explicit LinearSolver(bool symmetric, LinearSolverKind kind = LinearSolverKind::Cholmod, int denseBelow = kDenseBelow);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;
  /// Factorize A; false where the matrix is singular.
  bool factorize(const SparseMatrix& A);
  VecX solve(const VecX& b) const;
  /// What the last successful factorization used: "dense-ldlt", "dense-lu", "cholmod-llt",
  /// "eigen-ldlt" or "eigen-lu".
  const char* method() const;

 private:
  struct Cholmod;  // CHOLMOD's state, kept out of this header
  bool symmetric_;
  LinearSolverKind kind_;
  int denseBelow_;
  enum class Used { None, DenseLdlt, DenseLu, Cholmod, Ldlt, Lu } used_ = Used::None;
  Eigen::LDLT<Eigen::MatrixXd> denseLdlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> denseLu_;
  bool analyzed_ = false, luAnalyzed_ = false;
  std::unique_ptr<Cholmod> cholmod_;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

/// The version of CHOLMOD this was compiled against ("3.0.14"), for `ancf bench`.
std::string cholmodVersion();

}  // namespace ancf
