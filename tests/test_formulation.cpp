// element.formulation = "ans" (core/element/AssumedStrain.hpp) against independent truth: central
// finite differences of U and Q_k on flat, distorted and curved references and both laws; zero
// force under rigid motion of a curved element; exactly six zero eigenvalues of the free element's
// stiffness (no spurious zero-energy modes); a membrane patch test on a distorted 2 × 2 patch
// solved by Newton's method; "paper" unchanged; the scene key and the eval request.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cstdio>

#include "AnsReference.hpp"
#include "SceneProblems.hpp"
#include "AssumedStrain.hpp"
#include "Element.hpp"
#include "ElementChecks.hpp"
#include "Eval.hpp"
#include "Scene.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::test;

namespace {

const Material kSvk{2.0e7, 0.3, 7810.0};
const Material kDecoupled{2.0e7, 0.3, 7810.0, MaterialLaw::SvkDecoupledThickness};

/// A flat quadrilateral patch of the plane z = 0 over the element coordinates (x, y) ∈ [0, Lx] ×
/// [0, Ly]: bilinear between irregular corners plus a bubble, so that its elements are
/// irregular with curved edges; nodal gradients are the map's exact derivatives.
struct DistortedMap {
  double Lx = 0.6, Ly = 0.4;
  std::array<Vec3, 4> corner{Vec3(0, 0, 0), Vec3(0.6, 0, 0), Vec3(0.66, 0.38, 0), Vec3(-0.09, 0.33, 0)};
  Vec3 bubble{0.05, -0.04, 0};
  /// r, r_x, r_y, r_z at (x, y).
  Eigen::Matrix<double, 3, 4> at(double x, double y) const {
    const double u = x / Lx, v = y / Ly;
    const Vec3 r = (1 - u) * (1 - v) * corner[0] + u * (1 - v) * corner[1] + u * v * corner[2] +
                   (1 - u) * v * corner[3] + 16 * u * (1 - u) * v * (1 - v) * bubble;
    const Vec3 ru = -(1 - v) * corner[0] + (1 - v) * corner[1] + v * corner[2] - v * corner[3] +
                    16 * (1 - 2 * u) * v * (1 - v) * bubble;
    const Vec3 rv = -(1 - u) * corner[0] - u * corner[1] + u * corner[2] + (1 - u) * corner[3] +
                    16 * u * (1 - u) * (1 - 2 * v) * bubble;
    Eigen::Matrix<double, 3, 4> n;
    n << r, ru / Lx, rv / Ly, Vec3(0, 0, 1);
    return n;
  }
};

/// The element over [x0, x0 + a] × [y0, y0 + b] of the map.
Mat3x16 mappedElement(const DistortedMap& m, double x0, double y0, double a, double b) {
  Mat3x16 E;
  const double xs[4] = {x0, x0 + a, x0 + a, x0}, ys[4] = {y0, y0, y0 + b, y0 + b};
  for (int j = 0; j < 4; ++j) E.middleCols<4>(4 * j) = m.at(xs[j], ys[j]);
  return E;
}

const ElementSize kSize{0.3, 0.2, 0.02};
const DistortedMap kMap;
const ElementSize kDistortedSize{kMap.Lx, kMap.Ly, 0.02};

enum class Shape { Flat, Distorted, Curved };

ElementSize sizeOf(Shape s) { return s == Shape::Distorted ? kDistortedSize : kSize; }
Mat3x16 referenceOf(Shape s) {
  switch (s) {
    case Shape::Flat: return flatElement(kSize);
    case Shape::Distorted: return mappedElement(kMap, 0, 0, kMap.Lx, kMap.Ly);
    case Shape::Curved: return cylindricalPatch(kSize);
  }
  return {};
}
const char* nameOf(Shape s) { return s == Shape::Flat ? "flat" : s == Shape::Distorted ? "distorted" : "curved"; }
const char* nameOf(ElementFormulation f) { return nameOf(kElementFormulations, f); }

ElementReference ansRef(Shape s, const Material& mat, QuadratureOrder q = {},
                        ElementFormulation f = ElementFormulation::Ans) {
  return makeElementReference(sizeOf(s), referenceOf(s), mat, q, nullptr, f);
}

constexpr ElementFormulation kAssumed[] = {ElementFormulation::Ans, ElementFormulation::AnsEas};

}  // namespace

TEST(AnsFormulation, TangentMatchesFiniteDifferencesOfTheForce) {
  for (Shape s : {Shape::Flat, Shape::Distorted, Shape::Curved})
    for (const Material* mat : {&kSvk, &kDecoupled})
      for (ElementFormulation f : kAssumed) {
        SCOPED_TRACE(std::string(nameOf(s)) + " " + Material::lawName(mat->law) + " " + nameOf(f));
        const ElementReference ref = ansRef(s, *mat, {4, 3}, f);
        const Mat3x16 E = perturbed(rigidlyMoved(ref.E0, rotation(0.8, Vec3(1, 1, 0)), Vec3(0.2, 0, 0)), 0.04, 7);
        EXPECT_GT(expectDerivativesMatchFiniteDifferences(ref, *mat, E), 0);
      }
}

// The batched kernel (core/element/AssumedStrain.cpp) against the first, point-by-point
// implementation kept in tests/AnsReference.cpp: U, Q_k and K agree to round-off for every shape,
// law, quadrature and formulation, with the thickness strain tied or not, and the inverted
// points are counted alike.
TEST(AnsFormulation, BatchedKernelEqualsThePointByPointReference) {
  for (Shape s : {Shape::Flat, Shape::Distorted, Shape::Curved})
    for (const Material* mat : {&kSvk, &kDecoupled})
      for (bool eas : {false, true})
        for (bool tie : {true, false})
          for (QuadratureOrder q : {QuadratureOrder{4, 2}, QuadratureOrder{5, 3}, QuadratureOrder{3, 2}}) {
            if (eas && q.inPlane < 4) continue;
            SCOPED_TRACE(std::string(nameOf(s)) + " " + Material::lawName(mat->law) + (eas ? " ans-eas" : " ans") +
                         (tie ? " tied" : " untied") + " " + std::to_string(q.inPlane) + "x" +
                         std::to_string(q.thickness));
            const AnsBasis fast = makeAnsBasis(sizeOf(s), referenceOf(s), *mat, q, tie, eas);
            const ansref::AnsBasis slow = ansref::makeAnsBasis(sizeOf(s), referenceOf(s), *mat, q, tie, eas);
            const Mat3x16 E =
                perturbed(rigidlyMoved(referenceOf(s), rotation(0.7, Vec3(1, 2, 0)), Vec3(0.1, 0, 0)), 0.05, 3);
            ElasticWorkspace work;
            double U1, U2;
            Vec48 Q1, Q2;
            Mat48 K1, K2;
            assumedStrainTerms(fast, E, work, &U1, &Q1, &K1, 0, nullptr);
            ansref::assumedStrainTerms(slow, E, &U2, &Q2, &K2, 0, nullptr);
            EXPECT_GT(std::abs(U2), 0);
            EXPECT_NEAR(U1, U2, 1e-12 * std::abs(U2));
            EXPECT_LT((Q1 - Q2).cwiseAbs().maxCoeff(), 1e-11 * Q2.cwiseAbs().maxCoeff());
            EXPECT_LT((K1 - K2).cwiseAbs().maxCoeff(), 1e-11 * K2.cwiseAbs().maxCoeff());
            // Force alone, energy alone: the same numbers as with the tangent.
            Vec48 Q3;
            double U3;
            assumedStrainTerms(fast, E, work, nullptr, &Q3, nullptr, 0, nullptr);
            assumedStrainTerms(fast, E, work, &U3, nullptr, nullptr, 0, nullptr);
            EXPECT_EQ(Q3, Q1);
            EXPECT_EQ(U3, U1);
            // An inverted element: the same points counted, the first at the same place.
            Mat3x16 folded = E;
            for (int k = 3; k < 16; k += 4) folded.col(k) *= -1;  // r_z reversed: det J < 0
            InversionCount c1, c2;
            assumedStrainTerms(fast, folded, work, &U1, &Q1, nullptr, 0, &c1);
            ansref::assumedStrainTerms(slow, folded, &U2, &Q2, nullptr, 0, &c2);
            EXPECT_GT(c2.points, 0);
            EXPECT_EQ(c1.points, c2.points);
            EXPECT_EQ(c1.xi, c2.xi);
            EXPECT_EQ(c1.zeta, c2.zeta);
          }
}

TEST(AnsFormulation, CurvedElementMovedRigidlyHasNoForce) {
  for (ElementFormulation f : kAssumed)
    for (const Material* mat : {&kSvk, &kDecoupled}) {
      SCOPED_TRACE(nameOf(f));
      const ElementReference ref = ansRef(Shape::Curved, *mat, {}, f);
      for (double angle : {0.3, 4.0, 7 * 2 * M_PI + 0.9}) {
        const Mat3x16 E = rigidlyMoved(ref.E0, rotation(angle, Vec3(0, 1, 1)), Vec3(5, -3, 2));
        double U;
        Vec48 Q;
        elasticTerms(ref, *mat, E, &U, &Q, nullptr);
        EXPECT_LT(std::abs(U), 1e-10 * mat->E * ref.volume) << angle;
        EXPECT_LT(Q.cwiseAbs().maxCoeff(), 1e-9 * mat->E * kSize.b * kSize.t) << angle;
        // A deformation is not free: the check above can fail.
        elasticTerms(ref, *mat, perturbed(E, 1e-3, 3), &U, &Q, nullptr);
        EXPECT_GT(Q.cwiseAbs().maxCoeff(), 1e-3 * mat->E * kSize.b * kSize.t * 1e-3);
      }
    }
}

// Six rigid-body modes and no more: the seventh eigenvalue of the free element's stiffness is
// far above the roundoff of the six (the ANS tying must not open a zero-energy mode).
TEST(AnsFormulation, FreeElementHasExactlySixZeroEigenvalues) {
  for (Shape s : {Shape::Flat, Shape::Distorted, Shape::Curved})
    for (ElementFormulation f : {ElementFormulation::Paper, ElementFormulation::Ans, ElementFormulation::AnsEas})
      for (QuadratureOrder q : {QuadratureOrder{5, 3}, QuadratureOrder{3, 2}}) {
        if (f == ElementFormulation::AnsEas && q.inPlane == 3) q.inPlane = 4;  // its least
        SCOPED_TRACE(std::string(nameOf(s)) + " " + nameOf(f) + " " + std::to_string(q.inPlane));
        const ElementReference ref = makeElementReference(sizeOf(s), referenceOf(s), kSvk, q, nullptr, f);
        Mat48 K;
        elasticTerms(ref, kSvk, ref.E0, nullptr, nullptr, &K);
        const Eigen::SelfAdjointEigenSolver<Mat48> es(K);
        const auto& ev = es.eigenvalues();  // ascending
        const double top = ev.cwiseAbs().maxCoeff();
        for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * top) << i;
        EXPECT_GT(ev(6), 1e-8 * top);
      }
}

namespace {

using NodalMatrix = Eigen::Matrix<double, 3, 4>;  // r, r_x, r_y, r_z of a node

/// A 2 × 2 patch: nine nodes (row by row), four elements of size (a, b, t) over them.
struct Patch {
  std::vector<NodalMatrix> ref = std::vector<NodalMatrix>(9);
  double a = 0, b = 0, t = 0.02;
  static constexpr std::array<std::array<int, 4>, 4> kNodes{{{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}}};
  std::vector<ElementReference> elements(const Material& mat, ElementFormulation f) const {
    std::vector<ElementReference> out;
    for (const auto& n : kNodes) out.push_back(makeElementReference({a, b, t}, nodal(ref, n), mat, {}, nullptr, f));
    return out;
  }
  static Mat3x16 nodal(const std::vector<NodalMatrix>& at, const std::array<int, 4>& n) {
    Mat3x16 E;
    for (int j = 0; j < 4; ++j) E.middleCols<4>(4 * j) = at[n[j]];
    return E;
  }
  /// The interior node 4's force (twelve coordinates) and its block of the tangent at `cur`.
  static void interior(const std::vector<ElementReference>& els, const Material& mat, const std::vector<NodalMatrix>& cur,
                       Eigen::Matrix<double, 12, 1>& q, Eigen::Matrix<double, 12, 12>& k) {
    q.setZero();
    k.setZero();
    for (size_t el = 0; el < els.size(); ++el) {
      const int local = static_cast<int>(std::find(kNodes[el].begin(), kNodes[el].end(), 4) - kNodes[el].begin());
      Vec48 Q;
      Mat48 K;
      elasticTerms(els[el], mat, nodal(cur, kNodes[el]), nullptr, &Q, &K);
      q += Q.segment<12>(12 * local);
      k += K.block<12, 12>(12 * local, 12 * local);
    }
  }
};

/// The patch test: with the boundary nodes at `cur` (a homogeneous state of the continuum), the
/// interior node's force vanishes at its own `cur` and Newton's method from a perturbed interior
/// node returns to it (to 1e-10).
void expectPatchReproduces(const Patch& patch, const std::vector<NodalMatrix>& exact, const Material& mat,
                           ElementFormulation f) {
  const std::vector<ElementReference> elements = patch.elements(mat, f);
  std::vector<NodalMatrix> cur = exact;
  const double scale = mat.E * patch.t * 2 * patch.a;  // force of a unit strain
  Eigen::Matrix<double, 12, 1> q;
  Eigen::Matrix<double, 12, 12> k;
  Patch::interior(elements, mat, cur, q, k);
  EXPECT_LT(q.norm(), 1e-12 * scale);
  cur[4] += 0.01 * NodalMatrix::Random();
  for (int it = 0; it < 30 && (Patch::interior(elements, mat, cur, q, k), q.norm() > 1e-13 * scale); ++it) {
    const Eigen::Matrix<double, 12, 1> dx = k.lu().solve(q);
    cur[4] -= Eigen::Map<const NodalMatrix>(dx.data());
  }
  EXPECT_LT(q.norm(), 1e-12 * scale);
  EXPECT_LT((cur[4] - exact[4]).cwiseAbs().maxCoeff(), 1e-10);
}

/// The interior node's force at the homogeneous state `exact`, relative to the force of a unit strain.
double patchResidual(const Patch& patch, const std::vector<NodalMatrix>& exact, const Material& mat,
                     ElementFormulation f) {
  Eigen::Matrix<double, 12, 1> q;
  Eigen::Matrix<double, 12, 12> k;
  Patch::interior(patch.elements(mat, f), mat, exact, q, k);
  return q.norm() / (mat.E * patch.t * 2 * patch.a);
}

constexpr ElementFormulation kAll[] = {ElementFormulation::Paper, ElementFormulation::Ans, ElementFormulation::AnsEas};

}  // namespace

// Patch test: a homogeneous in-plane deformation (with the thickness stretch that makes S_zz = 0)
// of a distorted 2 × 2 patch (irregular, curved edges), boundary nodes prescribed, is the solution.
TEST(AnsFormulation, DistortedPatchReproducesConstantMembraneStrain) {
  for (const Material* mat : {&kSvk, &kDecoupled})
    for (ElementFormulation f : kAll) {
      SCOPED_TRACE(std::string(Material::lawName(mat->law)) + " " + nameOf(f));
      Patch patch;
      patch.a = kMap.Lx / 2, patch.b = kMap.Ly / 2;
      Mat3 F;
      F << 1.02, 0.015, 0, -0.01, 0.97, 0, 0, 0, 1;
      // S_zz = 0: C(2, 0) ε_xx + C(2, 1) ε_yy + C(2, 3) γ_xy + C(2, 2) ε_zz = 0 (flat: normal z).
      const Mat3 e2 = 0.5 * (F.transpose() * F - Mat3::Identity());
      const Mat6 C = mat->voigtStiffness(Vec3(0, 0, 1));
      const double ezz = -(C(2, 0) * e2(0, 0) + C(2, 1) * e2(1, 1) + C(2, 3) * 2 * e2(0, 1)) / C(2, 2);
      F(2, 2) = std::sqrt(1 + 2 * ezz);
      std::vector<NodalMatrix> cur(9);
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          patch.ref[i + 3 * j] = kMap.at(i * patch.a, j * patch.b);
          cur[i + 3 * j] = F * patch.ref[i + 3 * j];
        }
      expectPatchReproduces(patch, cur, *mat, f);
    }
}

// The same on a curved reference: a cylindrical 2 × 2 patch (radius 0.5, axis y, rotated in
// space) under uniaxial stress along its axis, F = Q diag(λ, μ, λ) Qᵀ with μ² = 1 + 2e,
// λ² = 1 − 2νe (St. Venant–Kirchhoff: ε = diag(−νe, e, −νe), S = E e along the axis only, so the
// free faces, whose normals lie across the axis, carry no traction). "paper" reproduces it
// exactly. The tied covariant components of "ans" (and "ans-eas") do not: Ē = J0ᵀ ε J0 follows
// the reference metric, which on the interpolated cylinder is not in the tying's interpolation
// space (r0_x · r0_z cubic, |r0_z|² quadratic in ξ against quadratic and bilinear tying), so the
// homogeneous state leaves a force of the metric's interpolation error; it vanishes as the patch
// is refined (halving the arc: 8 × smaller), and the enhanced strains add nothing.
TEST(AnsFormulation, CurvedPatchReproducesConstantMembraneStrain) {
  const double R = 0.5, e = 0.02;
  const Mat3 Qr = rotation(0.7, Vec3(1, 2, 3));
  auto patchOf = [&](double a, double b) {
    Patch patch;
    patch.a = a, patch.b = b;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const double th = i * a / R;
        NodalMatrix n;
        n << Vec3(R * std::sin(th), j * b, R * (1 - std::cos(th))), Vec3(std::cos(th), 0, std::sin(th)), Vec3(0, 1, 0),
            Vec3(-std::sin(th), 0, std::cos(th));
        n.col(0) += Vec3(0.1, -0.2, 0.3);
        patch.ref[i + 3 * j] = Qr * n;
      }
    return patch;
  };
  const double lam = std::sqrt(1 - 2 * kSvk.nu * e), mu = std::sqrt(1 + 2 * e);
  const Mat3 F = Qr * Vec3(lam, mu, lam).asDiagonal() * Qr.transpose();
  auto deformed = [&](const Patch& patch) {
    std::vector<NodalMatrix> cur(9);
    for (int n = 0; n < 9; ++n) cur[n] = F * patch.ref[n];
    return cur;
  };
  const Patch coarse = patchOf(0.3, 0.2), fine = patchOf(0.15, 0.1);
  expectPatchReproduces(coarse, deformed(coarse), kSvk, ElementFormulation::Paper);
  const double ans = patchResidual(coarse, deformed(coarse), kSvk, ElementFormulation::Ans);
  const double ansFine = patchResidual(fine, deformed(fine), kSvk, ElementFormulation::Ans);
  const double eas = patchResidual(coarse, deformed(coarse), kSvk, ElementFormulation::AnsEas);
  std::printf("curved patch residual / unit-strain force: ans %.3e (half the arc: %.3e), ans-eas %.3e\n", ans, ansFine,
              eas);
  EXPECT_LT(ans, 1e-2 * e);     // measured 3.6e-3 e
  EXPECT_LT(ansFine, ans / 6);  // measured 8.2: third order
  EXPECT_NEAR(eas, ans, 0.01 * ans);
}

// Constant bending curvature: the plate's exact linear solution of pure bending, u = (−κ x z,
// ν κ y z, ½ κ (x² − ν y²)), σ_xx = −E κ z the only stress, for the decoupled-thickness law (plane
// stress in-plane, ε_zz = 0; the plain law's Poisson thickness locking keeps it from being
// exact there), on a skewed patch (a parallelogram: the fields are quadratic in the element
// coordinates, within its incomplete bicubic; a general quadrilateral's map would make them
// quartic). The linear stiffness at the reference times the nodal displacements has no
// interior-node force, and it does have boundary forces (so the check can fail).
TEST(AnsFormulation, SkewedPatchReproducesConstantBendingCurvature) {
  const double kappa = 0.05, nu = kDecoupled.nu;
  Patch patch;
  patch.a = 0.3, patch.b = 0.2;
  const Vec3 ex(1, 0, 0), ey(0.25 / 0.4, 1, 0);  // X = x ex + y ey (element coordinates x, y)
  auto gradU = [&](const Vec3& X, double z) {    // ∇u at (X, z)
    Mat3 G;
    G << -kappa * z, 0, -kappa * X.x(), 0, nu * kappa * z, nu * kappa * X.y(), kappa * X.x(), -nu * kappa * X.y(), 0;
    return G;
  };
  std::vector<NodalMatrix> disp(9);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const Vec3 X = i * patch.a * ex + j * patch.b * ey;
      patch.ref[i + 3 * j] << X, ex, ey, Vec3(0, 0, 1);
      const Mat3 G = gradU(X, 0);
      const Vec3 u(0, 0, 0.5 * kappa * (X.x() * X.x() - nu * X.y() * X.y()));
      disp[i + 3 * j] << u, G * ex, G * ey, G.col(2);
    }
  for (ElementFormulation f : kAll) {
    SCOPED_TRACE(nameOf(f));
    const std::vector<ElementReference> els = patch.elements(kDecoupled, f);
    Eigen::Matrix<double, 12, 1> inner = Eigen::Matrix<double, 12, 1>::Zero();
    double boundary = 0;
    for (size_t el = 0; el < els.size(); ++el) {
      Mat48 K;
      elasticTerms(els[el], kDecoupled, els[el].E0, nullptr, nullptr, &K);
      const Vec48 q = K * asVector(Patch::nodal(disp, Patch::kNodes[el]));
      for (int n = 0; n < 4; ++n) {
        if (Patch::kNodes[el][n] == 4) inner += q.segment<12>(12 * n);
        else boundary = std::max(boundary, q.segment<12>(12 * n).norm());
      }
    }
    EXPECT_GT(boundary, 1e-3 * kDecoupled.E * patch.t * patch.t * patch.t * kappa);
    EXPECT_LT(inner.norm(), 1e-10 * boundary);
  }
}

// "paper" is the element as before (the same code path, to the bit), and "ans" agrees with it
// where the tied strains are exact (a uniform in-plane stretch of a rectangle: no transverse shear,
// no thickness strain) and differs where they are not (bending with shear).
TEST(AnsFormulation, PaperUnchangedAndAnsAgreesWhereTheTiedStrainsAreExact) {
  const ElementReference plain = makeElementReference(kSize, flatElement(kSize), kSvk, {});
  const ElementReference paper =
      makeElementReference(kSize, flatElement(kSize), kSvk, {}, nullptr, ElementFormulation::Paper);
  const ElementReference ans = ansRef(Shape::Flat, kSvk);
  EXPECT_EQ(paper.assumed, nullptr);
  const Mat3x16 bent = perturbed(flatElement(kSize), 0.01, 11);
  Vec48 Q1, Q2, Q3;
  Mat48 K1, K2;
  elasticTerms(plain, kSvk, bent, nullptr, &Q1, &K1);
  elasticTerms(paper, kSvk, bent, nullptr, &Q2, &K2);
  EXPECT_TRUE(Q1 == Q2);
  EXPECT_TRUE(K1 == K2);
  elasticTerms(ans, kSvk, bent, nullptr, &Q3, nullptr);
  EXPECT_GT((Q3 - Q1).norm(), 1e-3 * Q1.norm());
  Mat3x16 stretched = flatElement(kSize);
  for (int j = 0; j < 4; ++j) {
    stretched.col(nodalColumn(j, 0)).head<2>() =
        Eigen::Vector2d(1.1, 0.95).cwiseProduct(stretched.col(nodalColumn(j, 0)).head<2>());
    stretched(0, nodalColumn(j, 1)) = 1.1;
    stretched(1, nodalColumn(j, 2)) = 0.95;
  }
  double U1, U3;
  elasticTerms(plain, kSvk, stretched, &U1, &Q1, nullptr);
  elasticTerms(ans, kSvk, stretched, &U3, &Q3, nullptr);
  EXPECT_NEAR(U3, U1, 1e-12 * U1);
  EXPECT_LT((Q3 - Q1).norm(), 1e-12 * Q1.norm());
}

namespace {
Json plateScene() {
  return Json::parse(R"({
    "version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 1, "Ly": 0.5, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "constraints": [{"where": {"x": 0}, "type": "clamp"}],
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "analysis": {"kind": "static", "steps": 1}
  })");
}
using ancf::test::problems;
}  // namespace

TEST(AnsFormulation, SceneKeyIsValidatedAndCarriedToTheModel) {
  EXPECT_EQ(sceneFromJson(plateScene()).model.formulation, ElementFormulation::Paper);
  Json j = plateScene();
  j["element"]["formulation"] = "ans";
  const Scene sc = sceneFromJson(j);
  EXPECT_EQ(sc.model.formulation, ElementFormulation::Ans);
  EXPECT_EQ(sc.model.elements[1].formulation, ElementFormulation::Ans);
  EXPECT_NE(sc.model.elements[1].assumed, nullptr);
  EXPECT_EQ(sc.model.spec().formulation, ElementFormulation::Ans);
  j["element"]["formulation"] = "anss";
  std::vector<std::string> p = problems(j);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(
      p[0],
      "element.formulation: expected one of \"paper\", \"ans\", \"ans-eas\", got \"anss\"; did you mean \"ans\"?");
  j["element"] = Json{{"formulaton", "ans"}};
  p = problems(j);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "element.formulaton: unknown key; did you mean \"formulation\"?");
}

TEST(AnsFormulation, EvalRequestPicksTheFormulation) {
  const Mat3x16 bent = perturbed(flatElement(kSize), 0.01, 5);
  Json req = {{"element", {{"a", kSize.a}, {"b", kSize.b}, {"t", kSize.t}, {"formulation", "ans"}}},
              {"material", {{"E", kSvk.E}, {"nu", kSvk.nu}, {"rho", kSvk.rho}}},
              {"e", std::vector<double>(bent.data(), bent.data() + 48)},
              {"compute", {"force"}}};
  const Json out = evaluateElementRequest(req);
  Vec48 Q;
  elasticTerms(ansRef(Shape::Flat, kSvk), kSvk, bent, nullptr, &Q, nullptr);
  for (int i = 0; i < 48; ++i) EXPECT_DOUBLE_EQ(out["force"][i].get<double>(), Q(i)) << i;
  req["element"]["formulation"] = "paper";
  const Json paper = evaluateElementRequest(req);
  EXPECT_NE(paper["force"], out["force"]);
  req["element"]["formulation"] = "mitc";
  EXPECT_THROW(evaluateElementRequest(req), SceneLoadError);
}
