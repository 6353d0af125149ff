// The saddle-point matrix of SaddlePoint.hpp, assembled with the same pattern at every call (a
// zero is stored where a coefficient vanishes), so that the LU's symbolic analysis is kept.
#include "SaddlePoint.hpp"

namespace ancf {

SparseMatrix saddleMatrix(const Model& m, const Multibody& mb, const SparseMatrix& plateA, const SparseMatrix& G,
                          double t, double kM, double kH, const VecX& mu) {
  const int nf = m.freeCount(), N = nf + mb.coordinateCount(), nc = mb.constraintCount();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(plateA.nonZeros() + 2 * G.nonZeros() + 144 * mb.bodyCount()));
  for (int c = 0; c < plateA.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(plateA, c); it; ++it) trip.emplace_back(it.row(), it.col(), it.value());
  for (int b = 0; b < mb.bodyCount(); ++b) {
    const int o = nf + 12 * b;
    const double mass = mb.spec().bodies[static_cast<size_t>(b)].mass;
    for (int c = 0; c < 3; ++c) trip.emplace_back(o + c, o + c, kM * mass);
    const Mat3& J = mb.eulerTensor(b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 3; ++c) trip.emplace_back(o + 3 + 3 * i + c, o + 3 + 3 * j + c, kM * J(i, j));
  }
  for (int k = 0; k < nc; ++k)
    mb.constraints()[static_cast<size_t>(k)].hessian(t, mb.drivers(), [&](int r, int s, double h) {
      for (int c = 0; c < 3; ++c) {
        const int i = mb.column(m, r + c), j = mb.column(m, s + c);
        if (i >= 0 && j >= 0) trip.emplace_back(i, j, kH * mu[k] * h);
      }
    });
  for (int c = 0; c < G.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(G, c); it; ++it) {
      trip.emplace_back(N + it.row(), it.col(), it.value());
      trip.emplace_back(it.col(), N + it.row(), it.value());
    }
  SparseMatrix S(N + nc, N + nc);
  S.setFromTriplets(trip.begin(), trip.end());
  S.makeCompressed();
  return S;
}

VecX stacked(const Model& m, const VecX& plate, const VecX& body) {
  VecX x(m.freeCount() + body.size());
  x << m.freePart(plate), body;
  return x;
}

}  // namespace ancf
