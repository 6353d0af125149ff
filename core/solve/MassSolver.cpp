// Mikkola & Shabana 2000, Eq. 11–13: M = M̄ ⊗ I₃ assembled per component (see MassSolver.hpp).
#include "MassSolver.hpp"

#include "Errors.hpp"

namespace ancf {

MassSolver::MassSolver(const Model& m) {
  const Mesh& mesh = m.mesh;
  // Scalar unknown (node, vector q) of component c is coordinate 12 node + 3 q + c.
  std::array<std::vector<int>, 3> local;  // per component: scalar slot 4 node + q → unknown, −1
  for (int c = 0; c < 3; ++c) {
    local[c].assign(4 * mesh.nodeCount(), -1);
    for (int s = 0; s < 4 * mesh.nodeCount(); ++s) {
      const int fi = m.freeIndex[12 * (s / 4) + 3 * (s % 4) + c];
      if (fi < 0) continue;
      local[c][s] = static_cast<int>(comp_[c].free.size());
      comp_[c].free.push_back(fi);
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::vector<Eigen::Triplet<double, int>> t;
    t.reserve(256 * mesh.elements.size());
    for (int el = 0; el < mesh.elementCount(); ++el) {
      const Mat16& Mb = *m.elements[el].scalarMass;
      const auto& nodes = mesh.elements[el].nodes;
      for (int j = 0; j < 16; ++j) {
        const int cj = local[c][4 * nodes[j / 4] + j % 4];
        if (cj < 0) continue;
        for (int i = 0; i < 16; ++i) {
          const int ci = local[c][4 * nodes[i / 4] + i % 4];
          if (ci >= 0) t.emplace_back(ci, cj, Mb(i, j));
        }
      }
    }
    const int n = static_cast<int>(comp_[c].free.size());
    comp_[c].Mbar.resize(n, n);
    comp_[c].Mbar.setFromTriplets(t.begin(), t.end());
    if (n == 0) continue;
    comp_[c].ldlt.compute(comp_[c].Mbar);
    bool positive = comp_[c].ldlt.info() == Eigen::Success;
    const VecX d = comp_[c].ldlt.vectorD();
    for (int i = 0; i < d.size(); ++i) positive = positive && d[i] > 0;
    if (!positive)
      throw NumericalError(NumericalError::Kind::NotFinite, "the mass matrix is singular");
  }
}

VecX MassSolver::solve(const VecX& b) const {
  VecX x(b.size());
  for (const Component& k : comp_) {
    if (k.free.empty()) continue;
    VecX bc(k.free.size());
    for (size_t i = 0; i < k.free.size(); ++i) bc[i] = b[k.free[i]];
    const VecX xc = k.ldlt.solve(bc);
    for (size_t i = 0; i < k.free.size(); ++i) x[k.free[i]] = xc[i];
  }
  return x;
}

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

long MassSolver::factorNonZeros() const {
  long nz = 0;
  for (const Component& k : comp_) nz += k.free.empty() ? 0 : static_cast<long>(k.ldlt.matrixL().nestedExpression().nonZeros());
  return nz;
}

}  // namespace ancf
