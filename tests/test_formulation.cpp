// element.formulation = "ans" (core/element/AssumedStrain.hpp) against independent truth: central
// finite differences of U and Q_k on flat, distorted and curved references and both laws; zero
// force under rigid motion of a curved element; exactly six zero eigenvalues of the free element's
// stiffness (no spurious zero-energy modes); a membrane patch test on a distorted 2 × 2 patch
// solved by Newton's method; "paper" unchanged; the scene key and the eval request.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>

#include "SceneProblems.hpp"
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

ElementReference ansRef(Shape s, const Material& mat, QuadratureOrder q = {}) {
  return makeElementReference(sizeOf(s), referenceOf(s), mat, q, nullptr, ElementFormulation::Ans);
}

}  // namespace

TEST(AnsFormulation, TangentMatchesFiniteDifferencesOfTheForce) {
  for (Shape s : {Shape::Flat, Shape::Distorted, Shape::Curved})
    for (const Material* mat : {&kSvk, &kDecoupled}) {
      SCOPED_TRACE(std::string(nameOf(s)) + " " + Material::lawName(mat->law));
      const ElementReference ref = ansRef(s, *mat, {4, 3});
      const Mat3x16 E = perturbed(rigidlyMoved(ref.E0, rotation(0.8, Vec3(1, 1, 0)), Vec3(0.2, 0, 0)), 0.04, 7);
      EXPECT_GT(expectDerivativesMatchFiniteDifferences(ref, *mat, E), 0);
    }
}

TEST(AnsFormulation, CurvedElementMovedRigidlyHasNoForce) {
  for (const Material* mat : {&kSvk, &kDecoupled}) {
    const ElementReference ref = ansRef(Shape::Curved, *mat);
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
    for (ElementFormulation f : {ElementFormulation::Paper, ElementFormulation::Ans})
      for (const QuadratureOrder q : {QuadratureOrder{5, 3}, QuadratureOrder{3, 2}}) {
        SCOPED_TRACE(std::string(nameOf(s)) + (f == ElementFormulation::Ans ? " ans " : " paper ") +
                     std::to_string(q.inPlane));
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

// Patch test: a homogeneous in-plane deformation (with the thickness stretch that makes S_zz = 0)
// of a distorted 2 × 2 patch, boundary nodes prescribed, is the solution: the interior node's
// force vanishes there and Newton's method from a perturbed interior node returns to it.
TEST(AnsFormulation, DistortedPatchReproducesConstantMembraneStrain) {
  for (const Material* mat : {&kSvk, &kDecoupled})
    for (ElementFormulation f : {ElementFormulation::Paper, ElementFormulation::Ans}) {
      SCOPED_TRACE(std::string(Material::lawName(mat->law)) + (f == ElementFormulation::Ans ? " ans" : " paper"));
      const double a = kMap.Lx / 2, b = kMap.Ly / 2, t = 0.02;
      std::vector<Eigen::Matrix<double, 3, 4>> ref(9), cur(9);
      Mat3 F;
      F << 1.02, 0.015, 0, -0.01, 0.97, 0, 0, 0, 1;
      // S_zz = 0: C(2, 0) ε_xx + C(2, 1) ε_yy + C(2, 3) γ_xy + C(2, 2) ε_zz = 0 (flat: normal z).
      const Mat3 e2 = 0.5 * (F.transpose() * F - Mat3::Identity());
      const Mat6 C = mat->voigtStiffness(Vec3(0, 0, 1));
      const double ezz = -(C(2, 0) * e2(0, 0) + C(2, 1) * e2(1, 1) + C(2, 3) * 2 * e2(0, 1)) / C(2, 2);
      F(2, 2) = std::sqrt(1 + 2 * ezz);
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          ref[i + 3 * j] = kMap.at(i * a, j * b);
          cur[i + 3 * j] = F * ref[i + 3 * j];
        }
      std::vector<ElementReference> elements;
      std::vector<std::array<int, 4>> nodes;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int A = i + 3 * j;
          nodes.push_back({A, A + 1, A + 4, A + 3});
          elements.push_back(
              makeElementReference({a, b, t}, mappedElement(kMap, i * a, j * b, a, b), *mat, {}, nullptr, f));
        }
      // Force and tangent on the interior node 4's twelve coordinates.
      auto interior = [&](Eigen::Matrix<double, 12, 1>& q, Eigen::Matrix<double, 12, 12>& k) {
        q.setZero();
        k.setZero();
        for (size_t el = 0; el < elements.size(); ++el) {
          Mat3x16 E;
          int local = -1;
          for (int n = 0; n < 4; ++n) {
            E.middleCols<4>(4 * n) = cur[nodes[el][n]];
            if (nodes[el][n] == 4) local = n;
          }
          Vec48 Q;
          Mat48 K;
          elasticTerms(elements[el], *mat, E, nullptr, &Q, &K);
          q += Q.segment<12>(12 * local);
          k += K.block<12, 12>(12 * local, 12 * local);
        }
      };
      const double scale = mat->E * t * kMap.Lx;  // force of a unit strain
      Eigen::Matrix<double, 12, 1> q;
      Eigen::Matrix<double, 12, 12> k;
      interior(q, k);
      EXPECT_LT(q.norm(), 1e-12 * scale);
      const Eigen::Matrix<double, 3, 4> exact = cur[4];
      cur[4] += 0.01 * Eigen::Matrix<double, 3, 4>::Random();
      for (int it = 0; it < 30 && (interior(q, k), q.norm() > 1e-13 * scale); ++it) {
        const Eigen::Matrix<double, 12, 1> dx = k.lu().solve(q);
        cur[4] -= Eigen::Map<const Eigen::Matrix<double, 3, 4>>(dx.data());
      }
      EXPECT_LT(q.norm(), 1e-12 * scale);
      EXPECT_LT((cur[4] - exact).cwiseAbs().maxCoeff(), 1e-10);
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
  EXPECT_EQ(p[0], "element.formulation: expected one of \"paper\", \"ans\", got \"anss\"; did you mean \"ans\"?");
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
