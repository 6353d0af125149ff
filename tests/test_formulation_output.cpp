// The strain that is shown (stressAt, the sampled fields: core/sample/MidSurface.hpp) is the strain
// of the element's formulation (docs/element.md#formulations), against independent truth: the
// strain energy ∫ ½ S : ε dV0 of the shown strain and stress at the quadrature points equals the
// element's energy U that the force differentiates, for "paper", "ans" and "ans-eas" on flat,
// distorted and curved meshes (and differs from the paper strain's energy, so the check can
// fail); at the tying points of "ans" the shown transverse shear is the compatible one and between
// them its Lagrange interpolation; a homogeneous deformation gives ½(FᵀF − I) in every
// formulation; the sampled fields and `ancf eval`'s "stress" are stressAt's.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "Element.hpp"
#include "Eval.hpp"
#include "MidSurface.hpp"
#include "Scene.hpp"

using namespace ancf;

namespace {

const char* kFormulations[] = {"paper", "ans", "ans-eas"};

/// Small scenes of the three kinds of reference: a flat grid, a flat annulus sector (distorted
/// elements with curved edges) and a spherical cap up to 72° latitude (curved and distorted).
Json meshScene(const std::string& kind, const char* formulation, const char* law = "svk") {
  Json j = {{"version", 1},
            {"material", {{"E", 2e7}, {"nu", 0.3}, {"rho", 1000}, {"law", law}}},
            {"element", {{"formulation", formulation}}},
            {"analysis", {{"kind", "kinematic"}}}};
  if (kind == "flat")
    j["mesh"] = {{"kind", "grid"}, {"nx", 3}, {"ny", 2}, {"Lx", 0.6}, {"Ly", 0.4}, {"thickness", 0.02}};
  else if (kind == "distorted")
    j["mesh"] = {{"kind", "annulus"}, {"inner_radius", 0.3}, {"outer_radius", 0.6}, {"angle", 90}, {"nx", 2},
                 {"ny", 3},           {"thickness", 0.02}};
  else
    j["mesh"] = {{"kind", "sphere"}, {"radius", 1.0}, {"longitude", {0, 90}}, {"latitude", {0, 72}},
                 {"nx", 3},          {"ny", 3},       {"thickness", 0.03}};
  return j;
}

/// A smooth deformation of the reference: bending, stretching and transverse shear together.
VecX deformed(const Model& m, double amp) {
  VecX e = m.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += amp * std::sin(0.37 * i + 0.5) + 0.3 * amp * std::cos(1.3 * i);
  return e;
}

/// Σ over elements and quadrature points of w ½ S : ε, S and ε from stressAt.
double shownStrainEnergy(const Model& m, const VecX& e) {
  double u = 0;
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const PointBasis& pb = *m.elements[el].basis;
    for (int p = 0; p < pb.n; ++p) {
      const MaterialPointStress s = stressAt(m, e, el, pb.at[p].x(), pb.at[p].y(), pb.at[p].z());
      u += 0.5 * pb.weight[p] * (s.pk2.array() * s.greenStrain.array()).sum();
    }
  }
  return u;
}

double elementEnergy(const Model& m, const VecX& e) {
  double u = 0;
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    double ue = 0;
    elasticTerms(m.elements[el], m.material, m.mesh.gather(el, e), &ue, nullptr, nullptr, el);
    u += ue;
  }
  return u;
}

}  // namespace

TEST(FormulationOutput, EnergyOfTheShownStrainIsTheElementEnergy) {
  for (const std::string kind : {"flat", "distorted", "curved"})
    for (const char* law : {"svk", "svk-decoupled-thickness"}) {
      const Scene paper = sceneFromJson(meshScene(kind, "paper", law));
      const VecX e = deformed(paper.model, 4e-3);
      const double uPaper = elementEnergy(paper.model, e);
      for (const char* f : kFormulations) {
        SCOPED_TRACE(kind + " " + law + " " + f);
        const Scene sc = sceneFromJson(meshScene(kind, f, law));
        const double u = elementEnergy(sc.model, e);
        EXPECT_NEAR(shownStrainEnergy(sc.model, e), u, 1e-11 * u);
        // The formulations differ at this state, so the paper strain would fail the check above.
        if (std::string(f) != "paper") { EXPECT_GT(std::abs(u - uPaper), 1e-3 * uPaper); }
      }
    }
}

// "ans" on a flat rectangular element (J0 = I: covariant and Cartesian strains coincide): ε_xz is
// tied at ξ ∈ {½ ∓ ½√0.6, ½} (the Gauss points), η ∈ {0, 1}, and ε_yz likewise transposed. At a
// tying point the shown strain is the paper's (compatible) one; elsewhere the quadratic × linear
// Lagrange interpolation of the tying values, which here is not the compatible value.
TEST(FormulationOutput, AnsShowsTheTiedTransverseShear) {
  const Scene paper = sceneFromJson(meshScene("flat", "paper"));
  const Scene ans = sceneFromJson(meshScene("flat", "ans"));
  const VecX e = deformed(paper.model, 4e-3);
  const double g = std::sqrt(0.6) / 2, xs[3] = {0.5 - g, 0.5, 0.5 + g};
  const int el = 4;
  for (double zeta : {-0.5, 0.0, 0.3}) {
    SCOPED_TRACE(zeta);
    double tied[3][2], tiedYz[3][2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 2; ++j) {
        const MaterialPointStress a = stressAt(ans.model, e, el, xs[i], j, zeta);
        const MaterialPointStress p = stressAt(paper.model, e, el, xs[i], j, zeta);
        tied[i][j] = p.greenStrain(0, 2);
        EXPECT_NEAR(a.greenStrain(0, 2), tied[i][j], 1e-15);
        const MaterialPointStress at = stressAt(ans.model, e, el, j, xs[i], zeta);
        tiedYz[i][j] = stressAt(paper.model, e, el, j, xs[i], zeta).greenStrain(1, 2);
        EXPECT_NEAR(at.greenStrain(1, 2), tiedYz[i][j], 1e-15);
        // The membrane strains are never tied.
        EXPECT_NEAR(a.greenStrain(0, 0), p.greenStrain(0, 0), 1e-15);
        EXPECT_NEAR(a.greenStrain(0, 1), p.greenStrain(0, 1), 1e-15);
      }
    double maxDiff = 0;
    for (double xi : {0.1, 0.45, 0.9})
      for (double eta : {0.2, 0.5, 0.75}) {
        auto lagrange3 = [&](int i, double x) {
          double v = 1;
          for (int k = 0; k < 3; ++k)
            if (k != i) v *= (x - xs[k]) / (xs[i] - xs[k]);
          return v;
        };
        double xz = 0, yz = 0;
        for (int i = 0; i < 3; ++i) {
          xz += lagrange3(i, xi) * ((1 - eta) * tied[i][0] + eta * tied[i][1]);
          yz += lagrange3(i, eta) * ((1 - xi) * tiedYz[i][0] + xi * tiedYz[i][1]);
        }
        const MaterialPointStress a = stressAt(ans.model, e, el, xi, eta, zeta);
        EXPECT_NEAR(a.greenStrain(0, 2), xz, 1e-14);
        EXPECT_NEAR(a.greenStrain(2, 0), xz, 1e-14);
        EXPECT_NEAR(a.greenStrain(1, 2), yz, 1e-14);
        maxDiff = std::max(maxDiff, std::abs(xz - stressAt(paper.model, e, el, xi, eta, zeta).greenStrain(0, 2)));
      }
    EXPECT_GT(maxDiff, 1e-2 * std::abs(tied[1][0]) + 1e-6);  // not the compatible strain
  }
}

// x ↦ F X with F constant: every formulation's strain is ½(FᵀF − I) and S = λ tr(ε) I + 2 μ ε:
// on the flat rectangular grid for any F (J0 = I: the tied components of a constant strain
// interpolate to the constant, and α = 0: the enhanced modes do no work on a constant stress),
// on the distorted flat mesh for an in-plane F (the membrane patch test: the tied covariant
// components are 0 there).
TEST(FormulationOutput, HomogeneousDeformationGivesTheClosedFormInEveryFormulation) {
  Mat3 general, inPlane;
  general << 1.1, 0.05, 0.02, -0.03, 0.95, 0.04, 0.01, -0.02, 1.03;
  inPlane << 1.1, 0.05, 0, -0.03, 0.95, 0, 0, 0, 1;
  for (const std::string kind : {"flat", "distorted"})
    for (const char* f : kFormulations) {
      SCOPED_TRACE(kind + " " + f);
      const Mat3& F = kind == "flat" ? general : inPlane;
      const Mat3 eps = 0.5 * (F.transpose() * F - Mat3::Identity());
      const Scene sc = sceneFromJson(meshScene(kind, f));
      VecX e = sc.model.initialPositions;
      for (int i = 0; i < e.size(); i += 3) e.segment<3>(i) = F * e.segment<3>(i);  // every nodal vector
      const double lambda = sc.model.material.lambda(), mu = sc.model.material.mu();
      const Mat3 S = lambda * eps.trace() * Mat3::Identity() + 2 * mu * eps;
      for (int el : {0, sc.model.mesh.elementCount() - 1})
        for (double xi : {0.0, 0.3, 1.0})
          for (double zeta : {-0.5, 0.1}) {
            const MaterialPointStress s = stressAt(sc.model, e, el, xi, 0.7, zeta);
            EXPECT_LT((s.greenStrain - eps).cwiseAbs().maxCoeff(), 1e-12);
            EXPECT_LT((s.pk2 - S).cwiseAbs().maxCoeff(), 1e-12 * S.norm());
          }
    }
}

// sampleMidSurface writes stressAt's strain and von Mises (one element: no welding), on the
// mid-surface and on a layer.
TEST(FormulationOutput, SampledFieldsAreTheQueriedStrain) {
  for (const char* f : kFormulations)
    for (double zeta : {0.0, 0.4}) {
      SCOPED_TRACE(std::string(f) + " " + std::to_string(zeta));
      Json j = meshScene("curved", f);
      j["mesh"]["nx"] = 1;
      j["mesh"]["ny"] = 1;
      const Scene sc = sceneFromJson(j);
      const VecX e = deformed(sc.model, 4e-3);
      const SampledSurface s = sampleMidSurface(sc.model, e, 4, zeta);
      ASSERT_EQ(s.pointCount(), 16);
      const char* names[6] = {"strain_xx", "strain_yy", "strain_zz", "strain_xy", "strain_yz", "strain_xz"};
      const int rows[6] = {0, 1, 2, 0, 1, 0}, cols[6] = {0, 1, 2, 1, 2, 2};
      for (int p = 0; p < s.pointCount(); ++p) {
        const MaterialPointStress st = stressAt(sc.model, e, 0, s.sourceXi[p], s.sourceEta[p], zeta);
        for (int k = 0; k < 6; ++k)
          EXPECT_NEAR(s.field(names[k])[p], st.greenStrain(rows[k], cols[k]), 1e-15) << names[k];
        EXPECT_NEAR(s.field("von_mises")[p], st.vonMises, 1e-9 * st.vonMises);
      }
    }
}

// `ancf eval` "stress": stressAt of the request's element in its formulation, on the layer zeta
// (default 0); the answer of "ans-eas" is not the paper's.
TEST(FormulationOutput, EvalStressIsStressAtInTheRequestedFormulation) {
  const ElementSize size{0.3, 0.2, 0.02};
  const Material mat{2e7, 0.3, 7810};
  const Mat3x16 E0 = gridMesh(1, 1, size.a, size.b, size.t).referenceOf(0);
  Mat3x16 E = E0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 16; ++k) E(i, k) += 4e-3 * std::sin(1.7 * i + 0.9 * k);
  Json req = {{"element", {{"a", size.a}, {"b", size.b}, {"t", size.t}, {"formulation", "ans-eas"}}},
              {"material", {{"E", mat.E}, {"nu", mat.nu}, {"rho", mat.rho}}},
              {"e", std::vector<double>(E.data(), E.data() + 48)},
              {"compute", {"stress"}},
              {"points", {{0.2, 0.7}, {1.0, 0.0}}}};
  Json out = evaluateElementRequest(req);
  const ElementReference ref = makeElementReference(size, E0, mat, {}, nullptr, ElementFormulation::AnsEas);
  ASSERT_EQ(out["stress"].size(), 2u);
  for (double zeta : {0.0, -0.4}) {
    if (zeta != 0.0) {
      req["zeta"] = zeta;
      out = evaluateElementRequest(req);
    }
    for (int p = 0; p < 2; ++p) {
      const Json& a = out["stress"][p];
      const MaterialPointStress s = stressAt(ref, mat, E, a["xi"], a["eta"], zeta);
      EXPECT_EQ(a["zeta"].get<double>(), zeta);
      const int rows[6] = {0, 1, 2, 0, 1, 0}, cols[6] = {0, 1, 2, 1, 2, 2};
      for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(a["green_strain"][k].get<double>(), s.greenStrain(rows[k], cols[k])) << k;
        EXPECT_EQ(a["pk2"][k].get<double>(), s.pk2(rows[k], cols[k])) << k;
      }
      EXPECT_EQ(a["von_mises"].get<double>(), s.vonMises);
    }
  }
  req["element"]["formulation"] = "paper";
  const Json paper = evaluateElementRequest(req);
  EXPECT_NE(paper["stress"][0]["green_strain"], out["stress"][0]["green_strain"]);
  req.erase("points");
  EXPECT_THROW(evaluateElementRequest(req), SceneLoadError);
}
