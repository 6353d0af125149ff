// A second, independent implementation of the element's elastic terms inside the tests:
// U(e) = ∫ (½ λ tr(ε)² + μ ε:ε) dV0 written once, generically, over hyper-dual numbers
// (a + b ε₁ + c ε₂ + d ε₁ε₂, ε₁² = ε₂² = 0), so that one evaluation gives U, a directional
// derivative ∂U/∂e_i (the force Q_i) and a second derivative ∂²U/∂e_i∂e_j (the tangent K_ij)
// exactly to roundoff, with no hand-written derivative. Its own Gauss–Legendre rule (Newton on
// the Legendre polynomials), its own J0, F = J J0⁻¹ and strain; only the shape functions are
// shared (checked symbolically and by tests/test_shape_functions.cpp). Compared with
// elasticTerms on random states, several quadrature orders, flat and curved references.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Element.hpp"
#include "ShapeFunctions.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::test;

namespace {

struct HD {  // hyper-dual number
  double a = 0, b = 0, c = 0, d = 0;
  HD() = default;
  HD(double x) : a(x) {}  // NOLINT: constants promote
  HD(double a_, double b_, double c_, double d_) : a(a_), b(b_), c(c_), d(d_) {}
};
HD operator+(const HD& x, const HD& y) { return {x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d}; }
HD operator-(const HD& x, const HD& y) { return {x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d}; }
HD operator*(const HD& x, const HD& y) {
  return {x.a * y.a, x.a * y.b + x.b * y.a, x.a * y.c + x.c * y.a, x.a * y.d + x.b * y.c + x.c * y.b + x.d * y.a};
}
HD& operator+=(HD& x, const HD& y) { return x = x + y; }

/// Gauss–Legendre nodes and weights on [0, 1], n points (Newton on P_n).
void gaussLegendre01(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0);
  w.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1, p1 = t;
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = 0.5 * (1 - t);
    w[i] = 1.0 / ((1 - t * t) * dp * dp);  // 2/((1−t²)P'²) on [−1, 1], halved for [0, 1]
  }
}

/// U at e (48 hyper-dual coordinates, the local layout 12 j + 3 q + c) for reference E0.
HD strainEnergy(const ElementSize& size, const Mat3x16& E0, const Material& mat, int nPlane, int nThick,
                const std::vector<HD>& e) {
  std::vector<double> xp, wp, xz, wz;
  gaussLegendre01(nPlane, xp, wp);
  gaussLegendre01(nThick, xz, wz);
  const double lam = mat.E * mat.nu / ((1 + mat.nu) * (1 - 2 * mat.nu)), mu = mat.E / (2 * (1 + mat.nu));
  HD U = 0.0;
  for (int i = 0; i < nPlane; ++i)
    for (int j = 0; j < nPlane; ++j)
      for (int k = 0; k < nThick; ++k) {
        const ShapeValues sv = shapeFunctions(size, xp[i], xp[j], xz[k] - 0.5);
        Mat3 J0 = Mat3::Zero();
        for (int s = 0; s < 16; ++s) J0 += E0.col(s) * sv.dS.row(s);
        const Mat3 J0inv = J0.inverse();
        const double dV = wp[i] * wp[j] * wz[k] * size.a * size.b * size.t * J0.determinant();
        HD J[3][3], F[3][3];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            HD v = 0.0;
            for (int s = 0; s < 16; ++s) v += e[columnCoordinate(s, r)] * HD(sv.dS(s, c));
            J[r][c] = v;
          }
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            HD v = 0.0;
            for (int m = 0; m < 3; ++m) v += J[r][m] * HD(J0inv(m, c));
            F[r][c] = v;
          }
        HD eps[3][3];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            HD v = 0.0;
            for (int m = 0; m < 3; ++m) v += F[m][r] * F[m][c];
            eps[r][c] = HD(0.5) * (v - HD(r == c ? 1.0 : 0.0));
          }
        const HD tr = eps[0][0] + eps[1][1] + eps[2][2];
        HD ee = 0.0;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) ee += eps[r][c] * eps[r][c];
        U += HD(dV) * (HD(0.5 * lam) * tr * tr + HD(mu) * ee);
      }
  return U;
}

void checkAgainstElasticTerms(const ElementSize& size, const Mat3x16& E0, const Mat3x16& E, const Material& mat,
                              QuadratureOrder q, const char* what) {
  const ElementReference ref = makeElementReference(size, E0, mat, q);
  double U;
  Vec48 Q;
  Mat48 K;
  elasticTerms(ref, mat, E, &U, &Q, &K);
  const Vec48 e = asVector(E);
  std::vector<HD> x(48);
  for (int i = 0; i < 48; ++i) x[i] = e(i);
  const double Uad = strainEnergy(size, E0, mat, q.inPlane, q.thickness, x).a;
  EXPECT_NEAR(Uad, U, 1e-12 * std::abs(U)) << what;
  Vec48 Qad;
  Mat48 Kad;
  for (int i = 0; i < 48; ++i)
    for (int j = i; j < 48; ++j) {
      for (int k = 0; k < 48; ++k) x[k] = HD(e(k), k == i ? 1 : 0, k == j ? 1 : 0, 0);
      const HD u = strainEnergy(size, E0, mat, q.inPlane, q.thickness, x);
      if (j == i) Qad(i) = u.b;
      Kad(i, j) = Kad(j, i) = u.d;
    }
  EXPECT_LT((Qad - Q).cwiseAbs().maxCoeff(), 1e-10 * Q.cwiseAbs().maxCoeff()) << what;
  EXPECT_LT((Kad - K).cwiseAbs().maxCoeff(), 1e-10 * K.cwiseAbs().maxCoeff()) << what;
  EXPECT_GT(Q.cwiseAbs().maxCoeff(), 0.0) << what;
}

/// A cylindrical patch of radius R, rotated: a curved reference with det J0 ≠ 1.
Mat3x16 curvedReference(const ElementSize& s) {
  Mat3x16 E0 = flatElement(s);
  const double R = 0.5;
  for (int j = 0; j < 4; ++j) {
    const double x = E0(0, nodalColumn(j, 0)), y = E0(1, nodalColumn(j, 0)), th = x / R;
    E0.col(nodalColumn(j, 0)) = Vec3(R * std::sin(th), y, R * (1 - std::cos(th)));
    E0.col(nodalColumn(j, 1)) =
        Vec3(1.2 * std::cos(th), 0, 1.2 * std::sin(th));  // not unit: a stretched parametrization
    E0.col(nodalColumn(j, 2)) = Vec3(0.1, 0.9, 0);
    E0.col(nodalColumn(j, 3)) = Vec3(-std::sin(th), 0, std::cos(th));
  }
  return rotation(0.7, Vec3(1, 2, 3)) * E0;
}

}  // namespace

TEST(ElementAutodiff, GaussRuleIsRight) {
  std::vector<double> x, w;
  for (int n = 1; n <= 8; ++n) {
    gaussLegendre01(n, x, w);
    for (int p = 0; p < 2 * n; ++p) {  // exact for degree 2n − 1
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], p);
      EXPECT_NEAR(s, 1.0 / (p + 1), 1e-14) << n << " " << p;
    }
  }
}

TEST(ElementAutodiff, FlatReferenceAgreesWithElasticTerms) {
  const ElementSize s{0.3, 0.2, 0.02};
  const Material mat{2e7, 0.3, 7810};
  const Mat3x16 E0 = flatElement(s);
  checkAgainstElasticTerms(s, E0, perturbed(E0, 0.05, 1), mat, {5, 3}, "flat 5x3");
  checkAgainstElasticTerms(s, E0, perturbed(rotation(1.0, Vec3(0, 1, 1)) * E0, 0.2, 2), mat, {3, 2}, "flat 3x2, large");
  checkAgainstElasticTerms(s, E0, perturbed(E0, 0.1, 3), Material{1e6, 0.0, 1}, {4, 2}, "flat nu = 0");
}

TEST(ElementAutodiff, CurvedReferenceAgreesWithElasticTerms) {
  const ElementSize s{0.3, 0.2, 0.02};
  const Material mat{2e7, 0.45, 7810};
  const Mat3x16 E0 = curvedReference(s);
  checkAgainstElasticTerms(s, E0, perturbed(E0, 0.05, 4), mat, {5, 3}, "curved 5x3");
  checkAgainstElasticTerms(s, E0, perturbed(E0, 0.1, 5), mat, {7, 4}, "curved 7x4");
}
