// The bounds of StableStep.hpp: element eigenproblems (K_e, M̄ ⊗ I₃) reduced to standard form
// with the Cholesky factor of M̄, and the global power iteration on M⁻¹K.
#include "StableStep.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "Assembly.hpp"
#include "Errors.hpp"
#include "MassSolver.hpp"

namespace ancf {

namespace {

/// Largest eigenvalue of K φ = λ (M̄ ⊗ I₃) φ: with M̄ = L Lᵀ, of (L⁻¹ ⊗ I) K (L⁻ᵀ ⊗ I).
double elementLargestEigenvalue(const Mat48& K, const Mat16& Mbar) {
  const Eigen::LLT<Mat16> llt(Mbar);
  if (llt.info() != Eigen::Success)
    throw NumericalError(NumericalError::Kind::NotFinite, "an element mass matrix is singular");
  const Mat16 Linv = llt.matrixL().solve(Mat16::Identity());
  Mat48 T = Mat48::Zero();
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j <= i; ++j)
      for (int c = 0; c < 3; ++c) T(3 * i + c, 3 * j + c) = Linv(i, j);
  const Mat48 C = T * K * T.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat48> eig(0.5 * (C + C.transpose()), Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff();
}

/// Element el's coordinates relative to its node A (a translation changes neither K_e nor M_e).
Mat3x16 relativeCoordinates(const Model& m, int el, const VecX& e) {
  Mat3x16 E = m.mesh.gather(el, e);
  const Vec3 rA = E.col(0);
  for (int j = 0; j < 4; ++j) E.col(nodalColumn(j, 0)) -= rA;
  return E;
}

}  // namespace

double elementFrequencyBound(const Model& m, const VecX& e, StopFlag stop) {
  double bound = 0;
  int previous = -1;  // the last element computed: its neighbour is often the same element again
  double previousValue = 0;
  Mat3x16 previousE = Mat3x16::Zero();
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    throwIfStopRequested(stop);
    const ElementReference& ref = m.elements[el];
    const Mat3x16 E = relativeCoordinates(m, el, e);
    if (previous >= 0) {
      const ElementReference& pr = m.elements[previous];
      if (pr.basis == ref.basis && pr.assumed == ref.assumed && pr.scalarMass == ref.scalarMass &&
          (previousE - E).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, E.cwiseAbs().maxCoeff())) {
        bound = std::max(bound, previousValue);
        continue;
      }
    }
    Mat48 K;
    elasticTerms(ref, m.material, m.mesh.gather(el, e), nullptr, nullptr, &K, el, nullptr);
    previousValue = elementLargestEigenvalue(K, *ref.scalarMass);
    previous = el;
    previousE = E;
    bound = std::max(bound, previousValue);
  }
  return std::max(bound, 0.0);
}

double maxEigenFrequencySquared(const Model& m, const VecX& e, double t, StopFlag stop) {
  if (m.freeCount() == 0) return 0;
  SystemPattern p(m);
  const MassSolver ms(m);
  AssemblyResult r;
  AssemblyRequest req;
  req.time = t;
  req.wantMatrix = true;
  assemble(m, p, e, req, r);
  VecX x(m.freeCount());
  for (int i = 0; i < x.size(); ++i) x[i] = 1.0 + 0.37 * std::sin(1.3 * i + 0.2);
  double lambda = 0;
  for (int it = 0; it < 1000; ++it) {
    throwIfStopRequested(stop);
    const VecX Kx = r.A * x;
    const double next = x.dot(Kx) / x.dot(ms.times(x));  // Rayleigh quotient
    const VecX y = ms.solve(Kx);
    const double nrm = y.norm();
    if (!(nrm > 0)) return std::max(next, 0.0);
    x = y / nrm;
    if (it > 10 && std::abs(next - lambda) <= 1e-7 * std::abs(next)) return std::max(next, 0.0);
    lambda = next;
  }
  return std::max(lambda, 0.0);
}

}  // namespace ancf
