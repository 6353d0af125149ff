// The free mass matrix M_ff of Mikkola & Shabana 2000 (Eq. 11–13) solved as three scalar
// systems. M = M̄ ⊗ I₃ (each nodal vector's x, y and z components see the same scalar mass
// M̄ over the 4 vectors of every node), and every constraint fixes single components, so M_ff
// splits into the scalar matrices M̄_c (c = x, y, z) on the free coordinates of component c:
// three factorizations of a third of the size (about a ninth of the fill each), by CHOLMOD's
// supernodal Cholesky (M̄_c is positive definite). A component of at most kDenseUnknowns
// unknowns (a model of a few elements) is factorized densely instead (Eigen's LLᵀ): CHOLMOD's
// solve costs about 0.35 µs of calls and BLAS buffers whatever the size, three times a 1-element
// step's 15-unknown triangular solves (docs/performance.md, "Where a one-element step goes").
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "Model.hpp"
#include "SparseMatrix.hpp"

namespace ancf {

class MassSolver {
 public:
  /// The largest component solved by a dense LLᵀ (up to 16 nodes' 64 scalar slots).
  static constexpr int kDenseUnknowns = 64;
  /// Assembles and factorizes M̄_c for c = x, y, z; throws NumericalError where one is singular.
  explicit MassSolver(const Model& m);
  /// x = M_ff⁻¹ b on the free coordinates (free order).
  VecX solve(const VecX& b) const;
  /// The same on vectors of all coordinates: a_f = M_ff⁻¹ rhs_f, reading rhs at the free
  /// coordinates and writing a there (a's prescribed entries are left as they are); the numbers
  /// of solve(), with no vector allocated.
  void solveFree(const VecX& rhs, VecX& a) const;
  /// y = M_ff x on the free coordinates.
  VecX times(const VecX& x) const;
  ~MassSolver();
  MassSolver(const MassSolver&) = delete;
  MassSolver& operator=(const MassSolver&) = delete;

 private:
  struct Factor;  // CHOLMOD's, kept out of this header
  struct Component {
    std::vector<int> free;           ///< free index of each scalar unknown of this component
    std::vector<int> dof;            ///< its coordinate (Model::freeDofs of free)
    SparseMatrix Mbar;               ///< M̄_c
    std::unique_ptr<Factor> factor;  ///< CHOLMOD's, or the dense LLᵀ (at most kDenseUnknowns)
  };
  /// Solve component k for the right-hand side in its Factor's b; the solution in its Factor's X (a
  /// dense factor's: in b).
  void solveComponent(const Component& k) const;
  /// out[index[i]] = (M̄_c⁻¹ in[index])_i for every component c, with index its `free` (free
  /// vectors) or its `dof` (full coordinate vectors).
  void solveThrough(const VecX& in, VecX& out, std::vector<int> Component::*index) const;
  std::array<Component, 3> comp_;
};

}  // namespace ancf
