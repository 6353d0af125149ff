// The remedy law for Poisson thickness locking, "svk-decoupled-thickness" (Material.hpp):
// its stress against closed forms in the mid-surface frame (any orientation), equal to "svk"
// at ν = 0, the element's force and tangent against finite differences on flat and curved
// references, and the bending stiffness it exists for: a cantilever strip under an end moment
// rotates by M L / (E I) (Euler–Bernoulli), where "svk" is stiffer by 1 / (1 − ν²) because
// the thickness strain cannot contract with the bending strain.
#include <gtest/gtest.h>

#include <cmath>

#include "Element.hpp"
#include "Model.hpp"
#include "Simulation.hpp"
#include "Scene.hpp"
#include "ElementChecks.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::test;

namespace {

const ElementSize kSize{0.3, 0.2, 0.02};
const Material kRemedy{2.0e7, 0.3, 7810.0, MaterialLaw::SvkDecoupledThickness};

Mat3x16 curvedReference() { return cylindricalPatch(kSize); }

/// ε given in the frame (t₁, t₂, n) expressed in the reference frame.
Mat3 inFrame(const Mat3& R, const Mat3& local) { return R.transpose() * local * R; }

}  // namespace

TEST(MaterialLaw, DecoupledThicknessIsPlaneStressInPlaneAndUncoupledAlongTheNormal) {
  const double E = kRemedy.E, nu = kRemedy.nu, mu = kRemedy.mu();
  for (const Mat3& Rt : {Mat3(Mat3::Identity()), rotation(0.9, Vec3(1, -2, 0.5)), rotation(2.5, Vec3(0, 1, 0))}) {
    const Mat3 R = Rt;  // rows: t₁, t₂, n
    const Vec3 n = R.row(2).transpose();
    auto local = [&](const Mat3& epsLocal) {
      return Mat3(R * kRemedy.secondPiolaKirchhoff(inFrame(R, epsLocal), 3.0 * n) * R.transpose());
    };
    // Uniaxial plane stress: ε = diag(e, −ν e, 0) gives S₁₁ = E e and nothing else.
    const double e = 1e-3;
    Mat3 uni = Mat3::Zero();
    uni(0, 0) = e, uni(1, 1) = -nu * e;
    const Mat3 S1 = local(uni);
    EXPECT_NEAR(S1(0, 0), E * e, 1e-9 * E * e);
    EXPECT_NEAR((S1 - S1(0, 0) * Mat3::Identity().col(0) * Mat3::Identity().row(0)).norm(), 0, 1e-9 * E * e);
    // Equibiaxial: S = E e / (1 − ν) in-plane.
    Mat3 bi = Mat3::Zero();
    bi(0, 0) = bi(1, 1) = e;
    EXPECT_NEAR(local(bi)(1, 1), E * e / (1 - nu), 1e-9 * E * e);
    EXPECT_NEAR(local(bi)(2, 2), 0, 1e-9 * E * e);
    // The normal strain: S_nn = E ε_nn, no in-plane stress from it.
    Mat3 th = Mat3::Zero();
    th(2, 2) = e;
    EXPECT_NEAR(local(th)(2, 2), E * e, 1e-9 * E * e);
    EXPECT_NEAR(local(th)(0, 0), 0, 1e-9 * E * e);
    // Shears: S = 2 μ ε, in-plane and transverse.
    Mat3 sh = Mat3::Zero();
    sh(0, 2) = sh(2, 0) = e;
    sh(0, 1) = sh(1, 0) = 0.5 * e;
    const Mat3 S4 = local(sh);
    EXPECT_NEAR(S4(0, 2), 2 * mu * e, 1e-9 * E * e);
    EXPECT_NEAR(S4(0, 1), mu * e, 1e-9 * E * e);
  }
}

TEST(MaterialLaw, DecoupledThicknessIsSvkAtNuZero) {
  const Material svk{2e7, 0.0, 7810};
  Material remedy = svk;
  remedy.law = MaterialLaw::SvkDecoupledThickness;
  const Vec3 n = rotation(1.1, Vec3(1, 1, 1)) * Vec3::UnitZ();
  EXPECT_LT((remedy.voigtStiffness(n) - svk.voigtStiffness(n)).norm(), 1e-9 * svk.E);
  const Mat3x16 E0 = curvedReference();
  const ElementReference a = makeElementReference(kSize, E0, svk, {5, 3});
  const ElementReference b = makeElementReference(kSize, E0, remedy, {5, 3});
  const Mat3x16 E = perturbed(E0, 0.03, 5);
  double Ua, Ub;
  Vec48 Qa, Qb;
  Mat48 Ka, Kb;
  elasticTerms(a, svk, E, &Ua, &Qa, &Ka);
  elasticTerms(b, remedy, E, &Ub, &Qb, &Kb);
  EXPECT_NEAR(Ub, Ua, 1e-11 * Ua);
  EXPECT_LT((Qb - Qa).norm(), 1e-11 * Qa.norm());
  EXPECT_LT((Kb - Ka).norm(), 1e-11 * Ka.norm());
}

class DecoupledThicknessDerivatives : public ::testing::TestWithParam<bool> {};

TEST_P(DecoupledThicknessDerivatives, ForceIsGradientOfEnergyAndTangentIsGradientOfForce) {
  const Mat3x16 E0 = GetParam() ? curvedReference() : flatElement(kSize);
  const ElementReference ref = makeElementReference(kSize, E0, kRemedy, {4, 3});
  const Mat3x16 E = perturbed(rigidlyMoved(E0, rotation(0.8, Vec3(1, 1, 0)), Vec3(0.2, 0, 0)), 0.04, 11);
  const double Qnorm = expectDerivativesMatchFiniteDifferences(ref, kRemedy, E);
  // Rigid motions of the reference stay stress free.
  double U0;
  Vec48 Q0;
  elasticTerms(ref, kRemedy, rigidlyMoved(E0, rotation(2.0, Vec3(0, 1, 1)), Vec3(1, 2, 3)), &U0, &Q0, nullptr);
  EXPECT_LT(std::abs(U0), 1e-18 * kRemedy.E * ref.volume);
  EXPECT_LT(Q0.norm(), 1e-8 * Qnorm);
}

INSTANTIATE_TEST_SUITE_P(FlatAndCurved, DecoupledThicknessDerivatives, ::testing::Values(false, true));

// Sze's strip (L = 12, b = 1, h = 0.1, E = 1.2e6, 64 elements) at ν = 0.3 under an end moment
// of 1 % of the full-circle moment: the tip lift against the elastica W = (1 − cos κL)/κ with
// κ = M / (E I). At ν = 0 both laws are the elastica to 1e-6. At ν = 0.3 the remedy is within
// 1.5 % (0.988: the clamped root cannot contract sideways, a plate effect over about one
// width b, not locking); "svk" is 11 % stiff (0.889: 1 − ν² = 0.91 from the locked
// thickness strain, and the root).
TEST(MaterialLaw, CantileverStripBendsAtEulerBernoulliStiffness) {
  const double L = 12, EI = 1.2e6 * 1 * 1e-3 / 12, M = 0.01 * 2 * M_PI * EI / L, kappa = M / EI;
  const double W = (1 - std::cos(kappa * L)) / kappa;
  auto tipLift = [&](const char* law, const char* nu) {
    const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-moment.json",
                                   {std::string("material.nu=") + nu, std::string("material.law=") + law,
                                    "analysis.steps=2", "loads[0].moment=[0," + std::to_string(-M) + ",0]"});
    Simulation sim(sc);
    sim.run();
    EXPECT_EQ(sim.summary().status, RunStatus::Completed) << sim.summary().message;
    const TrackedPoint& tip = sc.output.points[0];
    return materialPosition(sc.model, sim.state().solver.e, tip.element, tip.xi, tip.eta, 0.0).z();
  };
  EXPECT_NEAR(tipLift("svk-decoupled-thickness", "0") / W, 1, 1e-5);
  EXPECT_NEAR(tipLift("svk", "0") / W, 1, 1e-5);
  const double remedy = tipLift("svk-decoupled-thickness", "0.3") / W, plain = tipLift("svk", "0.3") / W;
  EXPECT_NEAR(remedy, 1, 0.015);
  EXPECT_LT(plain, 0.9);
  EXPECT_GT(plain, 0.87);
}
