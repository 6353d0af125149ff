// Element mass, gravity, elastic force and tangent against independent truth: the closed
// forms of docs/element.md#closed-forms, rigid-body invariance, finite differences of U and Q_k, and the paper's
// one-element pendulum at t = 0.
#include <gtest/gtest.h>

#include <limits>

#include "Assembly.hpp"
#include "Element.hpp"
#include "Errors.hpp"
#include "Integrators.hpp"
#include "Model.hpp"
#include "ShapeFunctions.hpp"
#include "ElementChecks.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::test;

namespace {
const ElementSize kSize{0.3, 0.2, 0.02};
const Material kMat{2.0e7, 0.3, 7810.0};

ElementReference flatRef(QuadratureOrder q = {}) { return makeElementReference(kSize, flatElement(kSize), kMat, q); }

/// A curved, rotated reference: a cylindrical patch placed at an angle.
Mat3x16 curvedReference() { return cylindricalPatch(kSize); }
}  // namespace

TEST(MassMatrix, MatchesClosedFormOfElementDoc) {
  const ElementSize s{0.3, 0.2, 0.02};
  const double rho = 7810, m = rho * s.a * s.b * s.t;
  const Mat16 M = *scalarMassMatrix(s, flatElement(s), rho) / m;
  const double a = s.a, b = s.b, t = s.t;
  EXPECT_NEAR(M(0, 0), 1727.0 / 12600, 1e-14);
  EXPECT_NEAR(M(0, 1), 461 * a / 25200, 1e-14);
  EXPECT_NEAR(M(0, 2), 461 * b / 25200, 1e-14);
  EXPECT_NEAR(M(1, 1), a * a / 315, 1e-15);
  EXPECT_NEAR(M(2, 2), b * b / 315, 1e-15);
  EXPECT_NEAR(M(1, 2), a * b / 400, 1e-15);
  EXPECT_NEAR(M(3, 3), t * t / 108, 1e-16);
  EXPECT_NEAR(M(0, 4), 613.0 / 12600, 1e-14);
  EXPECT_NEAR(M(0, 12), 613.0 / 12600, 1e-14);
  EXPECT_NEAR(M(0, 8), 197.0 / 12600, 1e-14);
  const int rz[4] = {3, 7, 11, 15};
  const double block[4][4] = {{4, 2, 1, 2}, {2, 4, 2, 1}, {1, 2, 4, 2}, {2, 1, 2, 4}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(M(rz[i], rz[j]), t * t / 432 * block[i][j], 1e-16);
    for (int k = 0; k < 16; ++k)
      if (k % 4 != 3) { EXPECT_NEAR(M(rz[i], k), 0.0, 1e-16) << "r_z couples to " << k; }
  }
  double sumRR = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) sumRR += M(nodalColumn(i, 0), nodalColumn(j, 0));
  EXPECT_NEAR(sumRR, 1.0, 1e-13);  // total mass
  EXPECT_NEAR((M - M.transpose()).norm(), 0.0, 1e-16);
}

TEST(MassMatrix, RigidlyPlacedReferenceHasTheSameMass) {
  const Mat3x16 E0 = rigidlyMoved(flatElement(kSize), rotation(1.1, Vec3(0.3, -1, 2)), Vec3(1, 2, 3));
  const Mat16 M1 = *scalarMassMatrix(kSize, flatElement(kSize), 1000);
  const Mat16 M2 = *scalarMassMatrix(kSize, E0, 1000);
  EXPECT_LT((M1 - M2).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Gravity, MatchesClosedFormOfElementDoc) {
  const ElementReference ref = flatRef();
  const double m = kMat.rho * kSize.a * kSize.b * kSize.t, a = kSize.a, b = kSize.b;
  const double expect[16] = {0.25, a / 24,  b / 24,  0, 0.25, -a / 24, b / 24,  0,
                             0.25, -a / 24, -b / 24, 0, 0.25, a / 24,  -b / 24, 0};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(ref.massMoments(i) / m, expect[i], 1e-14) << i;
}

TEST(ElasticForce, ZeroUnderRigidMotionIncludingManyTurns) {
  const ElementReference ref = flatRef();
  for (double angle : {0.3, 2 * M_PI, 7 * 2 * M_PI + 0.9, 1000 * 2 * M_PI + 2.5}) {
    const Mat3x16 E = rigidlyMoved(ref.E0, rotation(angle, Vec3(1, -2, 0.5)), Vec3(5, -3, 2));
    double U;
    Vec48 Q;
    elasticTerms(ref, kMat, E, &U, &Q, nullptr);
    const double Qscale = kMat.E * kSize.b * kSize.t;  // force per unit strain
    EXPECT_LT(std::abs(U), 1e-12 * kMat.E * ref.volume) << angle;
    EXPECT_LT(Q.cwiseAbs().maxCoeff(), 1e-10 * Qscale) << angle;
  }
}

TEST(ElasticForce, ZeroForCurvedReferenceMovedRigidly) {
  const Mat3x16 E0 = curvedReference();
  const ElementReference ref = makeElementReference(kSize, E0, kMat, {});
  const Mat3x16 E = rigidlyMoved(E0, rotation(4.0, Vec3(0, 1, 1)), Vec3(0.1, 0.2, 0.3));
  double U;
  Vec48 Q;
  elasticTerms(ref, kMat, E, &U, &Q, nullptr);
  EXPECT_LT(std::abs(U), 1e-10 * kMat.E * ref.volume);
  EXPECT_LT(Q.cwiseAbs().maxCoeff(), 1e-9 * kMat.E * kSize.b * kSize.t);
}

TEST(ElasticForce, UniaxialStretchEnergyMatchesClosedForm) {
  // r = (λ x, y, z) with the other gradients unchanged: ε_xx = (λ² − 1)/2, others 0,
  // so U = ½ (λ_L + 2μ) ε_xx² V exactly for any quadrature.
  const ElementReference ref = flatRef({2, 2});
  Mat3x16 E = ref.E0;
  const double s = 1.2;
  for (int j = 0; j < 4; ++j) {
    E(0, nodalColumn(j, 0)) *= s;
    E(0, nodalColumn(j, 1)) = s;
  }
  double U;
  elasticTerms(ref, kMat, E, &U, nullptr, nullptr);
  const double exx = 0.5 * (s * s - 1);
  EXPECT_NEAR(U, 0.5 * (kMat.lambda() + 2 * kMat.mu()) * exx * exx * ref.volume, 1e-9 * U);
}

class ElementDerivatives : public ::testing::TestWithParam<bool> {};

TEST_P(ElementDerivatives, ForceIsGradientOfEnergyAndTangentIsGradientOfForce) {
  const bool curved = GetParam();
  const Mat3x16 E0 = curved ? curvedReference() : flatElement(kSize);
  const ElementReference ref = makeElementReference(kSize, E0, kMat, {5, 3});
  const Mat3x16 E = perturbed(rigidlyMoved(E0, rotation(0.8, Vec3(1, 1, 0)), Vec3(0.2, 0, 0)), 0.04, 7);
  expectDerivativesMatchFiniteDifferences(ref, kMat, E);
}

INSTANTIATE_TEST_SUITE_P(FlatAndCurved, ElementDerivatives, ::testing::Values(false, true));

/// The batched kernel against the point-by-point loop: energy, force and tangent to rounding,
/// on flat and curved references, every quadrature order a scene may pick, and large strains.
TEST(ElasticKernel, BatchedEqualsPointByPointLoop) {
  int cases = 0;
  for (bool curved : {false, true})
    for (QuadratureOrder q : {QuadratureOrder{2, 2}, QuadratureOrder{4, 2}, QuadratureOrder{5, 3},
                              QuadratureOrder{7, 4}, QuadratureOrder{10, 5}})
      for (double amplitude : {0.0, 0.05, 0.3}) {
        const Mat3x16 E0 = curved ? curvedReference() : flatElement(kSize);
        const ElementReference ref = makeElementReference(kSize, E0, kMat, q);
        const Mat3x16 E = perturbed(rigidlyMoved(E0, rotation(0.4, Vec3(0, 1, 1)), Vec3(1, 2, 3)), amplitude, 11 + cases);
        double U1, U2;
        Vec48 Q1, Q2;
        Mat48 K1, K2;
        InversionCount inv1, inv2;  // large perturbations invert some points: both go on and count
        elasticTerms(ref, kMat, E, &U1, &Q1, &K1, 0, &inv1);
        elasticTermsByBlocks(ref, kMat, E, &U2, &Q2, &K2, 0, &inv2);
        EXPECT_EQ(inv1.points, inv2.points) << cases;
        const double Kscale = K2.norm();
        EXPECT_NEAR(U1, U2, 1e-12 * std::max(std::abs(U2), kMat.E * ref.volume * 1e-6)) << cases;
        EXPECT_LT((Q1 - Q2).norm(), 1e-11 * std::max(Q2.norm(), kMat.E * kSize.t * kSize.a * 1e-6)) << cases;
        EXPECT_LT((K1 - K2).norm(), 1e-12 * Kscale) << cases;
        EXPECT_EQ(K1, K1.transpose()) << cases;  // exactly symmetric
        ++cases;
      }
  EXPECT_EQ(cases, 30);
}

TEST(ElasticKernel, InversionsCountedAsByThePointLoop) {
  const ElementReference ref = flatRef({5, 3});
  Mat3x16 E = ref.E0;
  E.col(nodalColumn(ElementNode::B, NodalVector::r_z)) *=
      -1;  // r_z flipped at node B only: det F < 0 near B, > 0 near D
  E.col(nodalColumn(ElementNode::C, NodalVector::r_z)) *= -0.2;
  InversionCount a, b;
  double Ua, Ub;
  elasticTerms(ref, kMat, E, &Ua, nullptr, nullptr, 3, &a);
  elasticTermsByBlocks(ref, kMat, E, &Ub, nullptr, nullptr, 3, &b);
  EXPECT_GT(a.points, 0);
  EXPECT_LT(a.points, ref.basis->n);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.xi, b.xi);
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.zeta, b.zeta);
  EXPECT_NEAR(a.detF, b.detF, 1e-14);
  try {
    elasticTerms(ref, kMat, E, &Ua, nullptr, nullptr, 3);
    ADD_FAILURE() << "no InvertedElementError";
  } catch (const InvertedElementError& err) {
    EXPECT_EQ(err.xi, b.xi);
    EXPECT_EQ(err.eta, b.eta);
  }
}

TEST(ElasticKernel, ElementsOfOneShapeShareTheirBasis) {
  ModelSpec spec;
  spec.mesh = gridMesh(3, 2, 0.9, 0.4, 0.01);
  spec.material = kMat;
  const Model m = Model::compile(spec);
  for (const ElementReference& r : m.elements) EXPECT_EQ(r.basis.get(), m.elements[0].basis.get());
  // A bent mesh: its elements differ by more than a translation and keep their own.
  ModelSpec bent = spec;
  bent.mesh.nodes[5].segment<3>(3) = Vec3(0.8, 0, 0.6);  // r_x of node 5
  const Model mb = Model::compile(bent);
  int distinct = 0;
  for (const ElementReference& r : mb.elements) distinct += r.basis.get() != mb.elements[0].basis.get();
  EXPECT_GT(distinct, 0);
}

TEST(ElasticForce, InvertedElementIsReported) {
  const ElementReference ref = flatRef();
  Mat3x16 E = ref.E0;
  for (int j = 0; j < 4; ++j) E.col(nodalColumn(j, 3)) *= -1;  // r_z flipped: det F < 0 everywhere
  try {
    elasticTerms(ref, kMat, E, nullptr, nullptr, nullptr, 5);
    FAIL() << "no exception";
  } catch (const InvertedElementError& err) {
    EXPECT_EQ(err.element, 5);
    EXPECT_LT(err.detF, 0);
    EXPECT_NE(std::string(err.what()).find("element 5 is inverted"), std::string::npos);
  }
}

TEST(ElasticForce, InversionsAreCountedWhereTheRunGoesOn) {
  const ElementReference ref = flatRef();
  Mat3x16 E = ref.E0;
  for (int j = 0; j < 4; ++j) E.col(nodalColumn(j, 3)) *= -1;  // r_z flipped: det F = -1 at every point
  InversionCount inv;
  double U = -1;
  Vec48 Q;
  elasticTerms(ref, kMat, E, &U, &Q, nullptr, 7, &inv);
  EXPECT_EQ(inv.points, ref.basis->n);
  EXPECT_EQ(inv.element, 7);
  EXPECT_NEAR(inv.detF, -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(inv.xi, ref.basis->at[0].x());
  // St. Venant–Kirchhoff is even in F: the mirrored shape has the reference's zero strain.
  EXPECT_NEAR(U, 0.0, 1e-12);
  EXPECT_LT(Q.norm(), 1e-9);
  // A non-finite det F is never counted as an inversion.
  E(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(elasticTerms(ref, kMat, E, &U, &Q, nullptr, 7, &inv), NumericalError);
  try {
    elasticTerms(ref, kMat, E, &U, &Q, nullptr, 7);
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.kind(), NumericalError::Kind::NotFinite);  // overflow is not reported as inversion
  }
}

TEST(ElasticForce, InvertedElementMessageHasSignificantDigits) {
  // std::to_string would print det F = -1e-8 as "-0.000000".
  const InvertedElementError err(3, 0.5, 0.25, -0.5, -1e-8);
  EXPECT_EQ(std::string(err.what()), "element 3 is inverted: det F = -1e-08 at (xi, eta, zeta) = (0.5, 0.25, -0.5)");
}

TEST(Mesh, LengthScaleIsTheLargestElementSide) {
  EXPECT_DOUBLE_EQ(gridMesh(4, 2, 1.0, 3.0, 0.01).lengthScale(), 1.5);  // b = 3/2 > a = 1/4
  EXPECT_DOUBLE_EQ(gridMesh(2, 5, 3.0, 1.0, 0.5).lengthScale(), 1.5);   // a = 3/2; t is no side
  EXPECT_EQ(Mesh{}.lengthScale(), 0.0);
}

TEST(Pendulum, InitialAccelerationsOfTheCorners) {
  // docs/element.md#pendulum-at-rest: r_A fixed, released flat at rest under gravity along −z: corner C accelerates at
  // −(25/28) g, corners B and D at −(19/14) g, whatever E.
  for (double E : {1e5, 2e11}) {
    ModelSpec spec;
    spec.mesh = gridMesh(1, 1, 0.3, 0.3, 0.01);
    spec.material = {E, 0.3, 7810};
    for (int c = 0; c < 3; ++c) spec.prescribed.push_back({c, {}});
    Load g;
    g.kind = Load::Kind::Gravity;
    g.vector = Vec3(0, 0, -9.81);
    spec.loads.push_back(g);
    const Model m = Model::compile(spec);
    State s = initialState(m);
    ExplicitIntegrator integ(m);
    integ.initialize(s);
    const auto& nodes = m.mesh.elements[0].nodes;                                     // grid ids: A 0, B 1, C 3, D 2
    auto rz = [&](ElementNode j) { return s.a[positionIndex(nodes[toInt(j)], 2)]; };  // r.z of node j
    EXPECT_NEAR(rz(ElementNode::C), -25.0 / 28.0 * 9.81, 1e-10);
    EXPECT_NEAR(rz(ElementNode::B), -19.0 / 14.0 * 9.81, 1e-10);
    EXPECT_NEAR(rz(ElementNode::D), -19.0 / 14.0 * 9.81, 1e-10);
    EXPECT_NEAR(s.a.head(3).norm(), 0.0, 1e-15);
  }
}
