// Mikkola & Shabana 2000, Eq. 11–13: M = M̄ ⊗ I₃ assembled per component (see MassSolver.hpp).
#include "MassSolver.hpp"

// GCC 12 sees a null dereference inside Eigen's sparse wrappers once inlined here (a false
// positive, as in LinearSolver.cpp).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <algorithm>
#include <optional>

#include "BlasThreads.hpp"
#include "Errors.hpp"

namespace ancf {

struct MassSolver::Factor {
  /// A small component's dense Cholesky factor L (M̄_c = L Lᵀ, dense() true) and the reciprocals
  /// of its diagonal (a product where a division would be a chain of 20-cycle latencies); its
  /// solve is the two triangular solves in b, by columns of L (solveDense).
  Eigen::MatrixXd L;
  VecX inverseDiagonal;
  bool dense() const { return L.rows() > 0; }
  void solveDense() {
    const int n = static_cast<int>(L.rows());
    double* y = b.data();
    for (int j = 0; j < n; ++j) {  // L y = b, column by column
      const double* col = L.col(j).data();
      y[j] *= inverseDiagonal[j];
      for (int i = j + 1; i < n; ++i) y[i] -= col[i] * y[j];
    }
    for (int i = n - 1; i >= 0; --i) {  // Lᵀ x = y, row i of Lᵀ being column i of L
      const double* col = L.col(i).data();
      double s = y[i];
      for (int j = i + 1; j < n; ++j) s -= col[j] * y[j];
      y[i] = s * inverseDiagonal[i];
    }
  }
  /// CHOLMOD's supernodal LLᵀ, its factor reachable for cholmod_solve2.
  struct Llt : Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
    cholmod_factor* factor() const { return m_cholmodFactor; }
  } llt;
  // cholmod_solve2's result and workspaces, kept between solves: a solve allocates nothing
  // (the arithmetic is cholmod_solve's, which calls cholmod_solve2 with fresh ones).
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
  VecX b;  ///< this component's right-hand side
  Factor() = default;
  Factor(const Factor&) = delete;
  Factor& operator=(const Factor&) = delete;
  ~Factor() {
    for (cholmod_dense** d : {&X, &Y, &E})
      if (*d) cholmod_free_dense(d, &llt.cholmod());
  }
};

MassSolver::~MassSolver() = default;

MassSolver::MassSolver(const Model& m) {
  const Mesh& mesh = m.mesh;
  // Scalar unknown (node, vector q) of component c is coordinate coordinateIndex(node, q, c).
  std::array<std::vector<int>, 3> local;  // per component: scalar slot nodalColumn(node, q) → unknown, −1
  for (int c = 0; c < 3; ++c) {
    local[c].assign(4 * mesh.nodeCount(), -1);
    for (int s = 0; s < 4 * mesh.nodeCount(); ++s) {
      const int fi = m.freeIndex[coordinateIndex(nodeOfColumn(s), vectorOfColumn(s), c)];
      if (fi < 0) continue;
      local[c][s] = static_cast<int>(comp_[c].free.size());
      comp_[c].free.push_back(fi);
      comp_[c].dof.push_back(coordinateIndex(nodeOfColumn(s), vectorOfColumn(s), c));
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::vector<Eigen::Triplet<double, int>> t;
    t.reserve(256 * mesh.elements.size());
    for (int el = 0; el < mesh.elementCount(); ++el) {
      const Mat16& Mb = *m.elements[el].scalarMass;
      const auto& nodes = mesh.elements[el].nodes;
      for (int j = 0; j < 16; ++j) {
        const int cj = local[c][nodalColumn(nodes[nodeOfColumn(j)], vectorOfColumn(j))];
        if (cj < 0) continue;
        for (int i = 0; i < 16; ++i) {
          const int ci = local[c][nodalColumn(nodes[nodeOfColumn(i)], vectorOfColumn(i))];
          if (ci >= 0) t.emplace_back(ci, cj, Mb(i, j));
        }
      }
    }
    const int n = static_cast<int>(comp_[c].free.size());
    comp_[c].Mbar.resize(n, n);
    comp_[c].Mbar.setFromTriplets(t.begin(), t.end());
    if (n == 0) continue;
    comp_[c].factor = std::make_unique<Factor>();
    Factor& f = *comp_[c].factor;
    const bool ok = [&] {
      if (n <= kDenseUnknowns) {
        const Eigen::MatrixXd dense = comp_[c].Mbar;
        const Eigen::LLT<Eigen::MatrixXd> llt(dense);
        if (llt.info() != Eigen::Success) return false;
        f.L = llt.matrixL();
        f.inverseDiagonal = f.L.diagonal().cwiseInverse();
        return true;
      }
      f.llt.cholmod().print = 0;
      const BlasThreads serial;
      return f.llt.compute(comp_[c].Mbar).info() == Eigen::Success;
    }();
    if (!ok)  // not positive definite: singular
      throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
  }
}

void MassSolver::solveComponent(const Component& k) const {
  Factor& f = *k.factor;
  if (f.dense()) return f.solveDense();
  cholmod_dense B{};
  B.nrow = B.nzmax = B.d = static_cast<size_t>(f.b.size());
  B.ncol = 1;
  B.x = f.b.data();
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, f.llt.factor(), &B, nullptr, &f.X, nullptr, &f.Y, &f.E, &f.llt.cholmod()))
    throw NumericalError(NumericalError::Kind::NotFinite, "the mass solve failed (CHOLMOD)");
}

void MassSolver::solveThrough(const VecX& in, VecX& out, std::vector<int> Component::*index) const {
  const std::optional<BlasThreads> serial =
      std::any_of(comp_.begin(), comp_.end(), [](const Component& k) { return k.factor && !k.factor->dense(); })
          ? std::make_optional<BlasThreads>()
          : std::nullopt;
  for (const Component& k : comp_) {
    if (k.free.empty()) continue;
    const std::vector<int>& idx = k.*index;
    const int n = static_cast<int>(idx.size());
    VecX& kb = k.factor->b;
    kb.resize(n);
    for (int i = 0; i < n; ++i) kb[i] = in[idx[i]];
    solveComponent(k);
    const double* xc = k.factor->dense() ? kb.data() : static_cast<const double*>(k.factor->X->x);
    for (int i = 0; i < n; ++i) out[idx[i]] = xc[i];
  }
}

VecX MassSolver::solve(const VecX& b) const {
  VecX x(b.size());
  solveThrough(b, x, &Component::free);
  return x;
}

void MassSolver::solveFree(const VecX& rhs, VecX& a) const { solveThrough(rhs, a, &Component::dof); }

VecX MassSolver::times(const VecX& x) const {
  VecX y(x.size());
  for (const Component& k : comp_) {
    if (k.free.empty()) continue;
    VecX xc(k.free.size());
    for (size_t i = 0; i < k.free.size(); ++i) xc[i] = x[k.free[i]];
    const VecX yc = k.Mbar * xc;
    for (size_t i = 0; i < k.free.size(); ++i) y[k.free[i]] = yc[i];
  }
  return y;
}

}  // namespace ancf
