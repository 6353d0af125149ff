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
      const int own = nodalColumn(j, 0);
      EXPECT_NEAR(sv.S(i), i == own ? 1.0 : 0.0, 1e-14) << "S" << i + 1 << " at node " << j;
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(sv.dS(i, d), i == own + d + 1 ? 1.0 : 0.0, 1e-13) << "dS" << i + 1 << "/d"
                                                                      << "xyz"[d] << " at node " << j;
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
    e(nodalColumn(j, 0)) = f(x, y, 0);
    e.segment<3>(nodalColumn(j, 1)) = grad(x, y, 0);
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
        const Vec16 dx = (shapeFunctions(kSize, xi + h, eta, zeta).S - shapeFunctions(kSize, xi - h, eta, zeta).S) /
                         (2 * h * kSize.a);
        const Vec16 dy = (shapeFunctions(kSize, xi, eta + h, zeta).S - shapeFunctions(kSize, xi, eta - h, zeta).S) /
                         (2 * h * kSize.b);
        const Vec16 dz = (shapeFunctions(kSize, xi, eta, zeta + h).S - shapeFunctions(kSize, xi, eta, zeta - h).S) /
                         (2 * h * kSize.t);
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

// The layout of NodalCoordinates.hpp against its definition 12 n + 3 q + c, the 3×16 matrix of
// nodal vectors (asNodalMatrix) and the names used in scenes and files.
TEST(NodalCoordinates, IndexIsTwelvePerNodeThenThreePerVector) {
  static_assert(kCoordinatesPerNode == 12 && kCoordinatesPerElement == 48 && kShapeFunctions == 16);
  Vec48 e;
  for (int i = 0; i < 48; ++i) e(i) = i;
  const Mat3x16 E = asNodalMatrix(e);
  int expected = 0;
  for (int n = 0; n < 4; ++n)
    for (int q = 0; q < 4; ++q)
      for (int c = 0; c < 3; ++c, ++expected) {
        const int i = coordinateIndex(n, q, c);
        EXPECT_EQ(i, expected);
        EXPECT_EQ(nodeOf(i), n);
        EXPECT_EQ(vectorOf(i), q);
        EXPECT_EQ(componentOf(i), c);
        EXPECT_EQ(withinNode(i), 3 * q + c);
        EXPECT_EQ(isPosition(i), q == 0);
        EXPECT_EQ(columnCoordinate(nodalColumn(n, q), c), i);
        EXPECT_EQ(E(c, nodalColumn(n, q)), double(i));
        EXPECT_EQ(nodeOfColumn(nodalColumn(n, q)), n);
        EXPECT_EQ(vectorOfColumn(nodalColumn(n, q)), q);
      }
  EXPECT_EQ(coordinateIndex(ElementNode::C, NodalVector::r_y, 2), 12 * 2 + 3 * 2 + 2);
  EXPECT_EQ(positionIndex(5, 1), 61);
  EXPECT_EQ(nodeStart(5), 60);
  EXPECT_EQ(nextNode(0), 1);
  EXPECT_EQ(nextNode(3), 0);
}

TEST(NodalCoordinates, NamesInIndexOrder) {
  EXPECT_STREQ(nodalVectorName(NodalVector::r_z), "r_z");
  EXPECT_STREQ(elementNodeName(ElementNode::D), "D");
  for (int q = 0; q < 4; ++q) EXPECT_EQ(nodalVectorIndex(kNodalVectorNames[q]), q);
  EXPECT_EQ(nodalVectorIndex("r_w"), -1);
  EXPECT_EQ(coordinateName(1, 2), "r_x.z");
  const std::vector<std::string> f = coordinateFieldNames();
  ASSERT_EQ(f.size(), 16u);
  EXPECT_EQ(f[3], "r_z");
  EXPECT_EQ(f[4], "r.x");
  EXPECT_EQ(f[15], "r_z.z");
}
