// The moment load (core/solve/MomentLoad.hpp) against independent truth: its generalized force
// against finite differences of the work potential ∫ M θ ds0 computed separately (θ by atan2 of
// the bilinearly interpolated fibre r_z, composite Simpson along the edge), its Jacobian against
// finite differences of the force, the work M · (edge length) on a rigid rotation about the
// axis, and a small-load cantilever against beam theory.
#include <gtest/gtest.h>

#include <cmath>

#include "Assembly.hpp"
#include "Errors.hpp"
#include "MomentLoad.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::test;

namespace {
const ElementSize kSize{0.7, 0.4, 0.05};
const Material kMat{1e6, 0.0, 1.0};

ElementReference flatRef() { return makeElementReference(kSize, flatElement(kSize), kMat, {}); }

/// r_z at (ξ, η): bilinear in the nodal r_z (the z-monomials z, xz, yz, xyz of docs/element.md#shape-functions).
Vec3 fibre(const Mat3x16& E, double xi, double eta) {
  const double N[4] = {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
  Vec3 d = Vec3::Zero();
  for (int j = 0; j < 4; ++j) d += N[j] * E.col(nodalColumn(j, 3));
  return d;
}

/// ∫_edge M θ ds0 on a flat reference (ds0 = a du or b du), θ the angle of r_z about m̂ in the
/// plane normal to m̂, from atan2 (continuous for the moderate states used here).
double workPotential(const Mat3x16& E, int edge, const Vec3& m) {
  const double M = m.norm();
  const Vec3 ax = m / M;
  Vec3 b1 = ax.unitOrthogonal();
  const Vec3 b2 = ax.cross(b1);
  const int n = 400;  // Simpson intervals
  const double len = (edge == 0 || edge == 2) ? kSize.a : kSize.b;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = double(i) / n;
    double xi, eta;
    switch (edge) {
      case 0: xi = u, eta = 0; break;
      case 1: xi = 1, eta = u; break;
      case 2: xi = 1 - u, eta = 1; break;
      default: xi = 0, eta = 1 - u; break;
    }
    const Vec3 d = fibre(E, xi, eta);
    const double th = std::atan2(d.dot(b2), d.dot(b1));
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * th;
  }
  return M * len * sum / (3.0 * n);
}

Mat3x16 deformedState(unsigned seed) {
  // A bent, stretched and twisted element: moderate, so that θ stays on one branch.
  Mat3x16 E = rotation(0.4, Vec3(0.3, 1, 0.2)) * flatElement(kSize);
  return perturbed(E, 0.15, seed);
}
}  // namespace

TEST(MomentLoad, ForceIsTheGradientOfAnIndependentWorkPotential) {
  const ElementReference ref = flatRef();
  const Vec3 m(0.3, -2.0, 0.7);
  for (int edge = 0; edge < 4; ++edge) {
    const Mat3x16 E = deformedState(11 + edge);
    Vec48 Q;
    momentLoad(ref, edge, m, E, Q);
    const Vec48 e = asVector(E);
    const double h = 1e-6;
    double worst = 0;
    for (int i = 0; i < 48; ++i) {
      Vec48 ep = e, em = e;
      ep(i) += h;
      em(i) -= h;
      const double fd = (workPotential(asNodalMatrix(ep), edge, m) - workPotential(asNodalMatrix(em), edge, m)) / (2 * h);
      worst = std::max(worst, std::abs(fd - Q(i)));
    }
    EXPECT_LT(worst, 1e-7 * Q.cwiseAbs().maxCoeff()) << "edge " << edge;
    EXPECT_GT(Q.cwiseAbs().maxCoeff(), 0.1);
    // Only the fibres r_z (local vectors 3, 7, 11, 15) are loaded.
    for (int k = 0; k < 16; ++k) {
      if (vectorOfColumn(k) != toInt(NodalVector::r_z)) {
        EXPECT_EQ(Q.segment<3>(columnCoordinate(k)).norm(), 0.0) << k;
      }
    }
  }
}

TEST(MomentLoad, JacobianMatchesFiniteDifferencesAndIsSymmetric) {
  const ElementReference ref = flatRef();
  const Vec3 m(-1.2, 0.4, 2.5);
  for (int edge = 0; edge < 4; ++edge) {
    const Mat3x16 E = deformedState(31 + edge);
    Vec48 Q;
    Mat48 K;
    momentLoad(ref, edge, m, E, Q, &K);
    const Vec48 e = asVector(E);
    Mat48 fd;
    const double h = 1e-6;
    for (int j = 0; j < 48; ++j) {
      Vec48 ep = e, em = e, Qp, Qm;
      ep(j) += h;
      em(j) -= h;
      momentLoad(ref, edge, m, asNodalMatrix(ep), Qp);
      momentLoad(ref, edge, m, asNodalMatrix(em), Qm);
      fd.col(j) = (Qp - Qm) / (2 * h);
    }
    EXPECT_LT((fd - K).cwiseAbs().maxCoeff(), 1e-7 * K.cwiseAbs().maxCoeff()) << "edge " << edge;
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
    EXPECT_GT(K.cwiseAbs().maxCoeff(), 0.1);
  }
}

TEST(MomentLoad, DoesTheWorkOfTheMomentOnARigidRotationAboutItsAxis) {
  // δe = δφ m̂ × (each nodal vector): the work is M · (edge length) · δφ exactly, in any state,
  // including a state rolled by a full turn (the force is single-valued).
  const ElementReference ref = flatRef();
  const Vec3 m(0, -3.0, 0);
  const Vec3 ax = m.normalized();
  for (double turn : {0.0, 1.3, 2 * M_PI}) {
    const Mat3x16 E = rotation(turn, ax) * deformedState(77);
    for (int edge = 0; edge < 4; ++edge) {
      Vec48 Q;
      momentLoad(ref, edge, m, E, Q);
      Mat3x16 dE;
      for (int c = 0; c < 16; ++c) dE.col(c) = ax.cross(E.col(c));
      const double len = (edge == 0 || edge == 2) ? kSize.a : kSize.b;
      EXPECT_NEAR(Q.dot(asVector(dE)), 3.0 * len, 1e-12) << "edge " << edge << " turn " << turn;
    }
  }
  // A fibre along the axis has no angle: refused with a sentence.
  Mat3x16 E = flatElement(kSize);
  for (int j = 0; j < 4; ++j) E.col(nodalColumn(j, 3)) = Vec3(0, 1, 0);
  Vec48 Q;
  EXPECT_THROW(momentLoad(ref, 1, m, E, Q), NumericalError);
}

TEST(MomentLoad, SmallEndMomentBendsACantileverAsBeamTheory) {
  // M = 1e-4 M_max on the shipped Sze 3.2 scene: tip W = M L² / (2 E I) and −U of second order.
  const Scene sc =
      loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-moment.json", {"analysis.steps=1"});
  Json j = sc.json;
  const double M = j["loads"][0]["moment"][1].get<double>() * 1e-4;
  j["loads"][0]["moment"][1] = M;
  const Scene small = sceneFromJson(j, "sze-moment-small");
  const TrackedPoint& p = small.output.points.at(0);
  Vec3 r = Vec3::Zero();
  RunOptions o;
  o.onOutput = [&](const State& s, const EnergyRow&) {
    r = materialPosition(small.model, s.e, p.element, p.xi, p.eta, 0);
  };
  const RunSummary sum = runScene(small, o);
  ASSERT_TRUE(sum.ok()) << sum.message;
  const double EI = 1.2e6 * 1.0 * 1e-3 / 12, L = 12;
  const double W = -M * L * L / (2 * EI);  // the moment is along −y per unit length, b = 1
  EXPECT_NEAR(r.z(), W, 0.005 * std::abs(W));
  EXPECT_LT(std::abs(r.x() - L), 1e-3 * std::abs(W));
}
