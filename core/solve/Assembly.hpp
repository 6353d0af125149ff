// Global assembly of the equations of motion M ë + Q_k(e) + Q_d(e, ė) = Q_e(e, t)
// (Mikkola & Shabana 2000, Eq. 20–22) over all coordinates, and of the combined matrix
// A = k_K (K − ∂Q_e/∂e) + k_M M on the free coordinates only (constraints eliminated), the
// way Chrono's elements return K, R and M already weighted by the integrator's factors.
#pragma once
#include <vector>

#include "Model.hpp"
#include "Pull.hpp"
#include "SparseMatrix.hpp"
#include "ThreadGovernor.hpp"

namespace ancf {

/// What to assemble. Forces are always computed; the matrix only when wantMatrix.
struct AssemblyRequest {
  double time = 0;                 ///< t (dynamics) or pseudo-time τ ∈ [0, 1] (statics)
  bool statics = false;            ///< loads without a scale function grow as τ
  const VecX* velocity = nullptr;  ///< ė, for the damping force; null: no damping force
  bool wantMatrix = false;
  double kK = 1;  ///< factor on K − ∂Q_e/∂e
  double kM = 0;  ///< factor on M
  /// det F ≤ 0 at a quadrature point: counted in AssemblyResult::inversions (true) or
  /// InvertedElementError (false).
  bool allowInversion = false;
  /// A pull acting now (Pull.hpp; null: none): its force joins Q_e, and with wantMatrix
  /// kE k SᵀS + kV c SᵀS joins A (its −∂Q_e/∂e and −∂Q_e/∂ė weighted as the integrator
  /// weighs positions and velocities, ∂e/∂ë and ∂ė/∂ë).
  const PullLoad* pull = nullptr;
  double kE = 0;  ///< factor on the pull's −∂Q_e/∂e = k SᵀS
  double kV = 0;  ///< factor on the pull's −∂Q_e/∂ė = c SᵀS
};

struct AssemblyResult {
  double strainEnergy = 0;      ///< U [J]
  VecX Qk;                      ///< elastic force +∂U/∂e, all coordinates
  VecX Qd;                      ///< damping force α M ė + β K ė
  VecX Qe;                      ///< external generalized force
  double gravityPotential = 0;  ///< −Σ scale g · ∫ρ r dV [J]
  SparseMatrix A;               ///< free × free, when requested
  InversionCount inversions;    ///< quadrature points with det F ≤ 0 (only with allowInversion)
  /// Scratch of the element kernels, one per OpenMP thread, kept between assemblies into this
  /// result so that they allocate nothing (no results in it).
  std::vector<ElasticWorkspace> workspaces;
  /// How many threads the element loops of the next assembly into this result use
  /// (ThreadGovernor.hpp); the bits do not depend on it.
  ThreadGovernor governor;
};

/// Exchange the results of a and b (energies, forces, matrix, inversions); each keeps its own
/// kernel scratch and thread governor. An implicit step assembles its iterates into a result
/// kept from step to step and swaps them into the integrator's forces where the step succeeds:
/// no copy of the matrix pattern per step (about 1 GB at 128 × 128) and a governor whose
/// measurements last.
void swapResults(AssemblyResult& a, AssemblyResult& b);

/// Sparsity pattern of the free × free system and where each element entry goes.
class SystemPattern {
 public:
  /// withMatrix false: only the coloring (an explicit run assembles no matrix, and the
  /// pattern of a 128 × 128 grid would take 0.6 GB).
  explicit SystemPattern(const Model& m, bool withMatrix = true);
  bool hasMatrix = true;
  SparseMatrix matrix;                       ///< pattern with zero values
  std::vector<std::vector<int>> valueIndex;  ///< per element: where each of its 48×48 entries goes in the values, −1 =
                                             ///< constrained (not "slots": a Qt macro)
  std::vector<double> massValues;  ///< the free mass M_ff in this pattern's value order
  /// Elements in groups that share no node (greedy coloring, element order): the elements of
  /// one group add into disjoint entries, so a group assembles in parallel without locks, and
  /// every entry receives its terms in the same order whatever the threads.
  std::vector<std::vector<int>> colors;
  /// Add s × an element matrix into the values of a matrix with this pattern (constrained rows
  /// and columns dropped).
  void scatter(int element, const Mat48& local, SparseMatrix& into, double s = 1.0) const;
};

/// Assemble forces (and optionally the matrix into pattern's copy). Elements run in
/// parallel (OpenMP) when available. Throws InvertedElementError, NumericalError(NotFinite).
void assemble(const Model& m, const SystemPattern& pattern, const VecX& e, const AssemblyRequest& req,
              AssemblyResult& out);

/// Load multiplier of load l at time / pseudo-time t.
double loadScale(const Load& l, double t, bool statics);

/// Generalized force of a uniform body acceleration g at unit scale: Q_g,i = m_i g with
/// m_i = ∫ ρ S_i dV0 (exact). Its potential is V_g = −Q_g · e.
VecX gravityForce(const Model& m, const Vec3& g);

/// External force of all loads at (e, t), and optionally each element's ∂Q_e/∂e.
VecX externalForce(const Model& m, const VecX& e, double t, bool statics, std::vector<Mat48>* dQde = nullptr,
                   double* gravityPotential = nullptr);

}  // namespace ancf
