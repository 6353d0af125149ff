// A static equilibrium with one node's position prescribed (the GUI's static drag, issue 19):
// the node's r is eliminated like any fixed coordinate (Model.hpp: constraints are eliminated
// exactly), its value is the drag's target, and the equilibrium Q_k(e) = Q_e(e) of the free
// coordinates (the scene's loads at their full level, τ = 1) is re-solved by the static Newton of
// Statics.hpp warm-started from the last equilibrium. A target farther than maxStep from the
// node's position, or one whose Newton fails, is reached by continuation in the prescribed
// displacement: substeps p_k = p_0 + (k/n)(p − p_0), each halved where it does not converge.
// Each equilibrium is first sought by modified Newton (Crisfield, Non-linear Finite Element
// Analysis of Solids and Structures, vol. 1, §9.2): the factorized tangent of an earlier iterate
// is kept from solve to solve while it halves the residual each iteration and reaches the goal
// within kRefreshBeyond more, and refreshed at the iterate where it does not; where even a fresh
// tangent does not, the full Newton of Statics.hpp with its line search takes over. A small move
// of the mouse then costs a few force assemblies and triangular solves instead of a tangent and
// a factorization per iteration. Modified Newton converges linearly: it stops at kMargin of the
// tolerance (or at the tolerance where it no longer contracts), so that its equilibria are as
// close to the exact one as full Newton's.
// The reaction is the force the prescription exerts on the plate at the node,
//   R = Q_k − Q_e  on the node's three position coordinates  [N, world frame],
// the constraint force of the eliminated coordinates (Lagrange's multiplier of r_node = p).
#pragma once
#include <memory>
#include <vector>

#include "Model.hpp"
#include "State.hpp"
#include "Statics.hpp"

namespace ancf {

/// A node whose position r is held at `position` [m] (a node kept where an earlier drag left it).
struct HeldNode {
  int node = 0;
  Vec3 position = Vec3::Zero();
};

class StaticDrag {
 public:
  /// m: the scene's model (not kept: the drag compiles its own, with the node's r prescribed);
  /// equilibrium: the last equilibrium at the full loads (the start of the drag); node: the node
  /// dragged; held: nodes held where they are too. The components of r that a constraint already
  /// fixes stay fixed (a simply supported node drags in its plane). Throws std::invalid_argument
  /// where the node does not exist or every component of its r is fixed.
  StaticDrag(const Model& m, const VecX& equilibrium, int node, const std::vector<HeldNode>& held = {},
             StaticSettings st = {});
  ~StaticDrag();
  StaticDrag(const StaticDrag&) = delete;
  StaticDrag& operator=(const StaticDrag&) = delete;

  struct Report {
    int substeps = 0;          ///< converged equilibria on the way (1: Newton went there directly)
    int newtonIterations = 0;  ///< over all substeps and failed tries
    int tangents = 0;          ///< tangents assembled and factorized (modified and full Newton)
    int halvings = 0;          ///< substeps halved because Newton did not converge
    int assemblies = 0;        ///< force assemblies (residual evaluations; a tangent's not counted)
    double residual = 0;       ///< relative residual at the equilibrium reached
    /// Add another's counts (the residual: the other's).
    Report& operator+=(const Report& o);
  };
  /// Prescribe the node's position `target` [m] (fixed components keep their values) and
  /// re-solve from the last equilibrium. Throws StopRequested where stop is set (checked before
  /// every Newton iteration, between the tangent's assembly and its factorization, and in the
  /// line search): the equilibrium is then the last converged substep, on the way to target.
  /// Throws NumericalError(NewtonDiverged) where a substep fails after all halvings (the last
  /// equilibrium kept).
  /// tolerance: a relative residual looser than the scene's to stop at (while the mouse moves;
  /// 0 or anything tighter: the scene's, st.newton.tolerance).
  /// redirect: checked after each converged substep short of the target; where set,
  /// StopRequested with that substep as the equilibrium (no converged work is lost: a newer
  /// target of the mouse goes on from there).
  Report moveTo(const Vec3& target, StopFlag stop = nullptr, double tolerance = 0, StopFlag redirect = nullptr);

  /// The last converged equilibrium (all coordinates).
  const VecX& equilibrium() const { return state_.e; }
  int node() const { return node_; }
  /// The node's r at the last equilibrium.
  Vec3 position() const;
  /// R = Q_k − Q_e on the node's r at the last equilibrium [N]: the force that holds the node
  /// there (zero where the node sits where the loads alone would put it).
  Vec3 reaction() const;
  /// The counts of every moveTo so far, also of those stopped or failed (their work spent).
  const Report& totals() const { return totals_; }
  /// The model with the node's (and the held nodes') r prescribed.
  const Model& model() const { return *model_; }
  /// Largest distance [m] the prescribed point moves in one substep: half the largest element side.
  double maxStep() const { return maxStep_; }
  /// Off: every equilibrium by full Newton (a tangent and a factorization per iteration), for
  /// comparisons (bench_solve).
  void setModifiedNewton(bool on) { modified_ = on; }
  /// Where Newton starts from for a new position of the node.
  enum class Predictor {
    Node,     ///< the last equilibrium with the node alone moved there (a spike in the plate)
    Tangent,  ///< the last equilibrium plus its linear response to the move (Euler predictor)
  };
  void setPredictor(Predictor p) { predictor_ = p; }
  /// Modified Newton contracts the residual at least this much per iteration with a kept tangent.
  static constexpr double kContraction = 0.5;
  /// It stops at this fraction of the tolerance (or at the tolerance where it stops contracting).
  static constexpr double kMargin = 0.01;
  /// A fresh tangent where the kept one's rate puts the goal more than this many iterations away
  /// (a tangent and its factorization cost about 20 force assemblies on a 16 × 16 plate).
  static constexpr double kRefreshBeyond = 12;

 private:
  bool solveAt(const Vec3& p, Report& rep, double tol);
  /// The start of Newton for the node at p (its prescribed coordinates set to p): the last
  /// equilibrium, and with Predictor::Tangent its linear response to the move.
  State predict(const Vec3& p, Report& rep);
  /// Modified Newton from trial to the relative residual tol (forces: those at its end); false
  /// where it fails.
  bool modifiedNewton(State& trial, AssemblyResult& forces, Report& rep, double tol);
  /// The forces of a static equilibrium at the full load (τ = 1) as this drag assembles them.
  AssemblyRequest equilibriumRequest() const;
  /// Assemble and factorize the tangent at e; false where it is singular.
  bool factorizeAt(const VecX& e, Report& rep);
  std::unique_ptr<const Model> model_;
  int node_;
  std::array<bool, 3> free_{};  ///< components of r the scene leaves free (the ones the drag prescribes)
  StaticSettings st_;
  double maxStep_;
  State state_;
  std::unique_ptr<SystemPattern> pattern_;
  std::unique_ptr<LinearSolver> solver_;
  std::unique_ptr<StaticResidual> residual_;
  Report totals_;
  bool modified_ = true;
  Predictor predictor_ = Predictor::Tangent;
  bool factorized_ = false;  ///< solver_ holds the factors of a tangent of this model
  AssemblyResult tangent_;   ///< the last tangent's assembly (its matrix kept between solves)
  AssemblyResult forces_;    ///< at the last equilibrium
  AssemblyResult iterate_;   ///< at the iterates of a solve (swapped with forces_ where it converges)
};

}  // namespace ancf
