// Sparse solution of the free × free Newton systems A = k_K (K − ∂Q_e/∂e) + k_M M:
//  - symmetric A: CHOLMOD's supernodal Cholesky LLᵀ (SuiteSparse; Chen, Davis, Hager &
//    Rajamanickam 2008) by default, or Eigen's SimplicialLDLT; where LLᵀ finds A not positive
//    definite (statics past a limit point), SimplicialLDLT, then LU. CHOLMOD's fill-reducing
//    ordering: its own strategy (AMD, METIS where AMD fills much), or AMD, or METIS nested
//    dissection (Karypis & Kumar 1998) on request (SparseOrdering);
//  - symmetric positive definite A, on request (LinearSolverKind::Pcg): preconditioned
//    conjugate gradients (Hestenes & Stiefel 1952) with a block-Jacobi preconditioner (the
//    inverses of A's nodal diagonal blocks, 12 × 12 where no coordinate of the node is
//    prescribed), to a relative residual |b − A x| / |b| ≤ tolerance; a NumericalError where it
//    does not get there within the iteration cap (an indefinite or ill-conditioned A);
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
#include <vector>

#include "SparseMatrix.hpp"
#include "Types.hpp"

namespace ancf {

/// The factorization of symmetric Newton matrices (analysis.linear_solver).
enum class LinearSolverKind { Cholmod, Eigen, Pcg };

/// analysis.linear_solver.
inline constexpr std::array<EnumName<LinearSolverKind>, 3> kLinearSolvers{
    {{LinearSolverKind::Cholmod, "cholmod"}, {LinearSolverKind::Eigen, "eigen"}, {LinearSolverKind::Pcg, "pcg"}}};

/// CHOLMOD's fill-reducing ordering (analysis.ordering): CHOLMOD's own strategy (AMD, then
/// METIS too where AMD's factor is large, the smaller kept), AMD alone, METIS alone (nested
/// dissection of A's graph), or CHOLMOD's own nested dissection (NESDIS: METIS bisection and
/// constrained minimum degree).
enum class SparseOrdering { Cholmod, Amd, Metis, Nesdis };

/// analysis.ordering.
inline constexpr std::array<EnumName<SparseOrdering>, 4> kSparseOrderings{{{SparseOrdering::Cholmod, "cholmod"},
                                                                           {SparseOrdering::Amd, "amd"},
                                                                           {SparseOrdering::Metis, "metis"},
                                                                           {SparseOrdering::Nesdis, "nesdis"}}};

class LinearSolver {
 public:
  /// Below this many rows the dense factorizations are faster (bench_solve, factorize/N/…:
  /// dense 0.2 ms against CHOLMOD 0.16 ms at 168 rows, 0.8 against 0.3 ms at 270).
  static constexpr int kDenseBelow = 200;
  /// The iteration cap of PCG (LinearSolverKind::Pcg).
  static constexpr int kPcgMaxIterations = 5000;
  /// Throws std::invalid_argument for PCG on an unsymmetric system (follower loads): conjugate
  /// gradients need a symmetric matrix.
  explicit LinearSolver(bool symmetric, LinearSolverKind kind = LinearSolverKind::Cholmod, int denseBelow = kDenseBelow);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;
  /// CHOLMOD's ordering (before the first factorize; CHOLMOD's own strategy unless set).
  void setOrdering(SparseOrdering o) { ordering_ = o; }
  /// PCG's relative residual |b − A x| / |b| (the Newton tolerance where the Newton solvers set it).
  void setTolerance(double tol) { tolerance_ = tol; }
  /// PCG's preconditioner blocks: rows [starts[k], starts[k+1]) (before the first factorize;
  /// none: one a row, plain Jacobi).
  void setBlocks(std::vector<int> starts) { blocks_ = std::move(starts); }
  /// Factorize A (PCG: its preconditioner, and a copy of A); false where the matrix is singular.
  bool factorize(const SparseMatrix& A);
  /// A⁻¹ b. PCG: throws NumericalError (NewtonDiverged) where it does not converge.
  VecX solve(const VecX& b) const;
  /// What the last successful factorization used: "dense-ldlt", "dense-lu", "cholmod-llt",
  /// "eigen-ldlt", "eigen-lu" or "pcg-block-jacobi".
  const char* method() const;
  /// The ordering CHOLMOD used ("amd", "metis", "nesdis", "natural", …; "" before its analysis).
  std::string orderingUsed() const;
  /// PCG: the iterations of all solves so far.
  long pcgIterations() const { return pcgIterations_; }

 private:
  struct Cholmod;  // CHOLMOD's state, kept out of this header
  struct Pcg;      // PCG's state
  VecX pcgSolve(const VecX& b) const;
  bool symmetric_;
  LinearSolverKind kind_;
  int denseBelow_;
  SparseOrdering ordering_ = SparseOrdering::Cholmod;
  double tolerance_ = 1e-8;
  std::vector<int> blocks_;
  mutable long pcgIterations_ = 0;
  enum class Used { None, DenseLdlt, DenseLu, Cholmod, Ldlt, Lu, Pcg } used_ = Used::None;
  Eigen::LDLT<Eigen::MatrixXd> denseLdlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> denseLu_;
  bool analyzed_ = false, luAnalyzed_ = false;
  std::unique_ptr<Cholmod> cholmod_;
  std::unique_ptr<Pcg> pcg_;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

/// The version of CHOLMOD this was compiled against ("3.0.14"), for `ancf bench`.
std::string cholmodVersion();

}  // namespace ancf
