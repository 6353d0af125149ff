// Checks shared by the element tests: a curved reference, and the derivatives of elasticTerms
// against central differences (Q = ∂U/∂e, K = ∂Q/∂e, K symmetric, tangentTimes = K v).
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "Element.hpp"
#include "TestHelpers.hpp"

namespace ancf::test {

/// A cylindrical patch (radius 0.5 about y) of an element of size s, rotated: a curved
/// reference whose mid-surface normal turns from point to point.
inline Mat3x16 cylindricalPatch(const ElementSize& s) {
  Mat3x16 E0 = flatElement(s);
  const double R = 0.5;
  for (int j = 0; j < 4; ++j) {
    const double x = E0(0, nodalColumn(j, 0)), y = E0(1, nodalColumn(j, 0));
    const double th = x / R;
    E0.col(nodalColumn(j, 0)) = Vec3(R * std::sin(th), y, R * (1 - std::cos(th)));
    E0.col(nodalColumn(j, 1)) = Vec3(std::cos(th), 0, std::sin(th));
    E0.col(nodalColumn(j, 2)) = Vec3(0, 1, 0);
    E0.col(nodalColumn(j, 3)) = Vec3(-std::sin(th), 0, std::cos(th));
  }
  return rotation(0.7, Vec3(1, 2, 3)) * E0;
}

/// Q and K of elasticTerms at E against central differences of U and Q (step 1e-6, to 1e-6),
/// K symmetric to 1e-12, and tangentTimes against K v to 1e-11. Returns ‖Q‖.
inline double expectDerivativesMatchFiniteDifferences(const ElementReference& ref, const Material& mat, const Mat3x16& E) {
  double U;
  Vec48 Q;
  Mat48 K;
  elasticTerms(ref, mat, E, &U, &Q, &K);
  const Vec48 e = asVector(E);
  const double h = 1e-6;
  Vec48 Qfd;
  Mat48 Kfd;
  for (int i = 0; i < 48; ++i) {
    Vec48 ep = e, em = e;
    ep(i) += h;
    em(i) -= h;
    double Up, Um;
    Vec48 Qp, Qm;
    elasticTerms(ref, mat, asNodalMatrix(ep), &Up, &Qp, nullptr);
    elasticTerms(ref, mat, asNodalMatrix(em), &Um, &Qm, nullptr);
    Qfd(i) = (Up - Um) / (2 * h);
    Kfd.col(i) = (Qp - Qm) / (2 * h);
  }
  EXPECT_LT((Q - Qfd).norm(), 1e-6 * Q.norm());
  EXPECT_LT((K - Kfd).norm(), 1e-6 * K.norm());
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  Vec48 v;
  for (int i = 0; i < 48; ++i) v(i) = std::sin(0.7 * i);
  const Vec48 Kv = tangentTimes(ref, mat, E, asNodalMatrix(v));
  EXPECT_LT((Kv - K * v).norm(), 1e-11 * (K * v).norm());
  return Q.norm();
}

}  // namespace ancf::test
