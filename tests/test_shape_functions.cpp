// Shape functions S1..S16 (Mikkola & Shabana 2000, Eq. 5): Kronecker property at the nodes,
// reproduction of the spanned monomials, derivatives against central differences.
#include <gtest/gtest.h>

#include "ShapeFunctions.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {
const ElementSize kSize{0.7, 0.4, 0.05};
const double kNodeXi[4] = {0, 1, 1, 0};
const double kNodeEta[4] = {0, 0, 1, 1};
}  // namespace

TEST(ShapeFunctions, KroneckerPropertyAtNodes) {
  // Nodal coordinate q of node j: value (q = 0) or x/y/z derivative (q = 1, 2, 3) of S_i.
  for (int j = 0; j < 4; ++j) {
    const ShapeValues sv = shapeFunctions(kSize, kNodeXi[j], kNodeEta[j], 0.0);
    for (int i = 0; i < 16; ++i) {
      const int own = 4 * j;
      EXPECT_NEAR(sv.S(i), i == own ? 1.0 : 0.0, 1e-14) << "S" << i + 1 << " at node " << j;
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(sv.dS(i, d), i == own + d + 1 ? 1.0 : 0.0, 1e-13)
            << "dS" << i + 1 << "/d" << "xyz"[d] << " at node " << j;
    }
  }
}

TEST(ShapeFunctions, ReproduceSpannedMonomials) {
  // r = S e reproduces any field in span{1,x,y,z,xy,xz,yz} when e holds its nodal values and
  // gradients. Check f = 1 + 2x − y + 3z + 0.5xy − 4xz + 2yz.
  auto f = [](double x, double y, double z) { return 1 + 2 * x - y + 3 * z + 0.5 * x * y - 4 * x * z + 2 * y * z; };
  auto grad = [](double x, double y, double z) {
    return Vec3(2 + 0.5 * y - 4 * z, -1 + 0.5 * x + 2 * z, 3 - 4 * x + 2 * y);
  };
  Vec16 e;
  for (int j = 0; j < 4; ++j) {
    const double x = kNodeXi[j] * kSize.a, y = kNodeEta[j] * kSize.b;
    e(4 * j) = f(x, y, 0);
    e.segment<3>(4 * j + 1) = grad(x, y, 0);
  }
  for (double xi : {0.1, 0.45, 0.9})
    for (double eta : {0.2, 0.77})
      for (double zeta : {-0.5, 0.0, 0.3}) {
        const ShapeValues sv = shapeFunctions(kSize, xi, eta, zeta);
        const double x = xi * kSize.a, y = eta * kSize.b, z = zeta * kSize.t;
        EXPECT_NEAR(sv.S.dot(e), f(x, y, z), 1e-13);
        EXPECT_NEAR((sv.dS.transpose() * e - grad(x, y, z)).norm(), 0.0, 1e-12);
      }
}

TEST(ShapeFunctions, DerivativesMatchCentralDifferences) {
  const double h = 1e-6;
  for (double xi : {0.13, 0.5, 0.81})
    for (double eta : {0.07, 0.66})
      for (double zeta : {-0.4, 0.25}) {
        const ShapeValues sv = shapeFunctions(kSize, xi, eta, zeta);
        const Vec16 dx = (shapeFunctions(kSize, xi + h, eta, zeta).S - shapeFunctions(kSize, xi - h, eta, zeta).S) / (2 * h * kSize.a);
        const Vec16 dy = (shapeFunctions(kSize, xi, eta + h, zeta).S - shapeFunctions(kSize, xi, eta - h, zeta).S) / (2 * h * kSize.b);
        const Vec16 dz = (shapeFunctions(kSize, xi, eta, zeta + h).S - shapeFunctions(kSize, xi, eta, zeta - h).S) / (2 * h * kSize.t);
        EXPECT_LT((sv.dS.col(0) - dx).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_LT((sv.dS.col(1) - dy).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_LT((sv.dS.col(2) - dz).cwiseAbs().maxCoeff(), 1e-8);
      }
}

TEST(ShapeFunctions, EdgePositionDependsOnlyOnEdgeNodes) {
  // Along edge AB (η = 0) the functions of nodes C and D vanish: positions are conforming.
  for (double xi : {0.2, 0.6}) {
    const ShapeValues sv = shapeFunctions(kSize, xi, 0.0, 0.0);
    for (int i = 8; i < 16; ++i) EXPECT_NEAR(sv.S(i), 0.0, 1e-15);
  }
}
