// The scene loader: every documented error message is pinned here (JSON path, what was
// expected, "did you mean"), the generated format reference matches docs/scene-format.md,
// and the shipped scenes load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "SceneProblems.hpp"
#include "Assembly.hpp"
#include "Eval.hpp"
#include "Scene.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using ancf::test::readFile;

namespace {

Json minimal() {
  return Json::parse(R"({
    "version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 1, "Ly": 0.5, "thickness": 0.01},
    "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
    "constraints": [{"where": {"x": 0}, "type": "clamp"}],
    "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}],
    "analysis": {"kind": "implicit", "t_end": 0.1, "dt": 0.01},
    "output": {"points": [{"name": "P", "element": 1, "xi": 1, "eta": 1}]}
  })");
}

using ancf::test::problems;

}  // namespace

TEST(Scene, MinimalSceneLoadsWithDefaults) {
  const Scene sc = sceneFromJson(minimal());
  EXPECT_EQ(sc.model.mesh.elementCount(), 2);
  EXPECT_EQ(sc.model.quadrature.inPlane, 5);
  EXPECT_EQ(sc.model.quadrature.thickness, 3);
  EXPECT_EQ(sc.analysis.scheme, AnalysisSettings::Scheme::GeneralizedAlpha);
  EXPECT_DOUBLE_EQ(sc.analysis.rhoInf, 0.8);
  EXPECT_EQ(sc.model.prescribed.size(), 2u * 9u);  // 2 nodes at x = 0, r r_x r_y
  EXPECT_DOUBLE_EQ(sc.output.interval, 0.01);      // t_end/200 raised to dt
}

TEST(Scene, UnknownKeyGetsDidYouMean) {
  Json j = minimal();
  j["analysis"]["tend"] = 1;
  j["loads"][0]["gg"] = 1;
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "analysis.tend: unknown key; did you mean \"t_end\"?");
  EXPECT_EQ(p[1], "loads[0].gg: unknown key; did you mean \"g\"?");
}

TEST(Scene, UnknownKeyFarFromAnyGetsNoSuggestion) {
  Json j = minimal();
  j["material"]["colour"] = "red";
  EXPECT_EQ(problems(j), std::vector<std::string>{"material.colour: unknown key"});
}

TEST(Scene, WrongTypesAndRangesSayWhatWasExpected) {
  Json j = minimal();
  j["mesh"]["nx"] = 0.5;
  j["material"]["nu"] = 0.5;
  j["analysis"]["dt"] = -1;
  j["loads"][0]["g"] = Json::array({0, 0});
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "analysis.dt: expected a number > 0, got -1");
  EXPECT_EQ(p[1], "loads[0].g: expected 3 numbers, got [0,0]");
  EXPECT_EQ(p[2], "material.nu: expected a number in [0, 0.5), got 0.5");
  EXPECT_EQ(p[3], "mesh.nx: expected an integer ≥ 1, got 0.5");
}

TEST(Scene, BadChoiceSuggestsTheNearestValue) {
  Json j = minimal();
  j["analysis"]["kind"] = "implict";
  j["constraints"][0]["type"] = "clmp";
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].find("analysis.kind: expected one of \"kinematic\", \"static\", \"explicit\""), 0u);
  EXPECT_NE(p[0].find("did you mean \"implicit\"?"), std::string::npos);
  EXPECT_EQ(p[1],
            "constraints[0].type: expected one of \"spherical\", \"clamp\", \"clamp_normal\", got \"clmp\"; did you "
            "mean \"clamp\"?");
}

TEST(Scene, MissingRequiredKeys) {
  Json j = minimal();
  j["mesh"].erase("Lx");
  j.erase("version");
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "mesh.Lx: required key is missing (Plate length along x [m].)");
  EXPECT_EQ(p[1], "version: required key is missing (Scene format version; must be 1.)");
}

TEST(Scene, KeyOfAnotherKindIsRejected) {
  Json j = minimal();
  j["analysis"]["steps"] = 5;
  EXPECT_EQ(problems(j), std::vector<std::string>{
                             "analysis.steps: applies only when analysis.kind is \"static\", not \"implicit\""});
}

TEST(Scene, MaterialIsRequiredExceptForKinematic) {
  Json j = minimal();
  j.erase("material");
  EXPECT_EQ(problems(j),
            std::vector<std::string>{"material: required key is missing (a implicit analysis needs E, nu and rho)"});
}

TEST(Scene, IdsOutOfRangeNameTheirPath) {
  Json j = minimal();
  j["output"]["points"][0]["element"] = 7;
  j["loads"].push_back({{"kind", "point"}, {"element", 3}, {"xi", 0.5}, {"eta", 0.5}, {"force", {0, 0, 1}}});
  j["constraints"].push_back({{"nodes", {99}}, {"type", "spherical"}});
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "constraints[1].nodes[0]: node 99 does not exist (there are 6 nodes)");
  EXPECT_EQ(p[1], "loads[1].element: element 3 does not exist (there are 2 elements)");
  EXPECT_EQ(p[2], "output.points[0].element: element 7 does not exist (there are 2 elements)");
}

TEST(Scene, PointLoadAtANodeOrAtAMaterialPoint) {
  Json j = minimal();
  j["loads"].push_back({{"kind", "point"}, {"node", 5}, {"force", {0, 0, -2}}});
  j["loads"].push_back({{"kind", "point"}, {"element", 0}, {"xi", 0.5}, {"eta", 0.5}, {"force", {1, 0, 0}}});
  const Scene sc = sceneFromJson(j);
  // Node 5 is corner C of element 1 (grid 2 × 1): the whole force lands on r of node 5.
  ModelSpec onlySpec = sc.model.spec();
  onlySpec.loads = {sc.model.loads[1]};
  const Model only = Model::compile(onlySpec);
  const VecX Qn = externalForce(only, only.initialPositions, 0.0, false);
  EXPECT_NEAR(Qn[12 * 5 + 2], -2.0, 1e-15);
  EXPECT_NEAR(Qn.norm(), 2.0, 1e-14);
  Json bad = minimal();
  bad["loads"].push_back({{"kind", "point"}, {"node", 5}, {"element", 0}, {"force", {0, 0, 1}}});
  bad["loads"].push_back({{"kind", "point"}, {"force", {0, 0, 1}}});
  const auto p = problems(bad);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "loads[1]: give either \"node\" or \"element\", \"xi\" and \"eta\", not both");
  EXPECT_EQ(p[1],
            "loads[2].element: required key is missing (give \"element\", \"xi\" and \"eta\", \"node\", or \"at\")");
}

TEST(Scene, PointLoadPlacedByPosition) {
  // On a 4 × 2 grid of 0.25 × 0.25 elements, a point load `at` a reference position acts where
  // the same load given by element, xi and eta (or by node, at a node) acts.
  auto forceOf = [](const Json& scene) {
    const Scene sc = sceneFromJson(scene);
    ModelSpec spec = sc.model.spec();
    spec.loads = {sc.model.loads.back()};
    const Model only = Model::compile(spec);
    return VecX(externalForce(only, only.initialPositions, 0.0, false));
  };
  Json j = minimal();
  j["mesh"]["nx"] = 4;
  j["mesh"]["ny"] = 2;
  Json byIndex = j, byNode = j, atNode = j;
  j["loads"].push_back(Json::parse(R"({"kind": "point", "at": [0.6, 0.3, 0], "force": [0, 1, -2]})"));
  byIndex["loads"].push_back(
      Json::parse(R"({"kind": "point", "element": 6, "xi": 0.4, "eta": 0.2, "force": [0, 1, -2]})"));
  const Scene sc = sceneFromJson(j);
  EXPECT_EQ(sc.model.loads.back().element, 2 + 4 * 1);  // i = 2, j = 1
  EXPECT_NEAR(sc.model.loads.back().xi, 0.4, 1e-12);
  EXPECT_NEAR(sc.model.loads.back().eta, 0.2, 1e-12);
  const VecX Q = forceOf(j);
  EXPECT_GT(Q.norm(), 0.5);
  EXPECT_LT((Q - forceOf(byIndex)).norm(), 1e-12);
  atNode["loads"].push_back(Json::parse(R"({"kind": "point", "at": [1, 0.5, 0], "force": [0, 0, 3]})"));
  byNode["loads"].push_back(Json::parse(R"({"kind": "point", "node": 14, "force": [0, 0, 3]})"));  // the far corner
  const VecX Qn = forceOf(atNode);
  EXPECT_NEAR(Qn[12 * 14 + 2], 3.0, 1e-12);
  EXPECT_LT((Qn - forceOf(byNode)).norm(), 1e-12);
  // Off the plate, and given twice.
  j["loads"].back()["at"] = Json::array({0.6, 0.3, 0.1});
  j["loads"].push_back(Json::parse(R"({"kind": "point", "at": [0.6, 0.3, 0], "node": 3, "force": [0, 0, 1]})"));
  const std::vector<std::string> pr = problems(j);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[0], "loads[1].at: no element's reference mid-surface passes through [0.6,0.3,0.1]");
  EXPECT_EQ(pr[1], "loads[2]: give either \"at\", \"node\" or \"element\", \"xi\" and \"eta\", not two of them");
}

TEST(Scene, EmptySelectionAndMissingFix) {
  Json j = minimal();
  j["constraints"][0]["where"]["x"] = 5.0;
  j["constraints"].push_back({{"nodes", {0}}});
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "constraints[0]: selects no node");
  EXPECT_EQ(p[1], "constraints[1]: say what to fix: give \"type\" or \"fix\"");
}

TEST(Scene, EveryOtherSemanticMessage) {
  auto one = [](Json j) {
    const auto p = problems(j);
    return p.size() == 1 ? p[0] : "(" + std::to_string(p.size()) + " problems)";
  };
  Json j = minimal();
  j["mesh"] = Json::parse(R"({"kind": "nodes", "thickness": 0.01, "nodes": [[0,0,0, 1,0,0, 0,1,0, 0,0,1]],
                              "elements": [{"nodes": [0, 1, 2, 3], "a": 1, "b": 1}]})");
  j["constraints"] = Json::array();
  j["output"]["points"] = Json::array();
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "mesh.elements[0].nodes[1]: node 1 does not exist (there are 1 nodes)");

  j = minimal();
  j["initial"]["nodes"] = {{{"node", 40}, {"e", std::vector<double>(12, 0.0)}}};
  EXPECT_EQ(one(j), "initial.nodes[0].node: node 40 does not exist (there are 6 nodes)");
  j = minimal();
  j["constraints"][0]["where"] = Json::object();
  EXPECT_EQ(problems(j).at(0), "constraints[0].where: give at least one of x, y, z");
  j = minimal();
  j["constraints"][0].erase("where");
  EXPECT_EQ(one(j), "constraints[0]: say which nodes: give \"nodes\" or \"where\"");
  j = minimal();
  j["loads"].push_back({{"kind", "point"}, {"element", 0}, {"xi", 0.5}, {"force", {0, 0, 1}}});
  EXPECT_EQ(one(j), "loads[1]: a point load in an element needs \"xi\" and \"eta\"");
  j = minimal();
  j["loads"].push_back({{"kind", "pressure"}, {"pressure", 1}, {"elements", {0, 9}}});
  EXPECT_EQ(one(j), "loads[1].elements[1]: element 9 does not exist (there are 2 elements)");
  j = minimal();
  j["analysis"]["dt"] = 1.0;
  EXPECT_EQ(one(j), "analysis.dt: the step 1.0 s is longer than t_end = 0.1 s");
  j = minimal();
  j["output"]["profile"] = {{"element", 0}, {"elements", {0, 1}}};
  EXPECT_EQ(one(j), "output.profile: give one of \"element\" or \"elements\"");
  j = minimal();
  j["output"]["profile"] = {{"elements", {0, 5}}};
  EXPECT_EQ(one(j), "output.profile: element 5 does not exist (there are 2 elements)");
  j = minimal();
  j["output"]["points"].push_back(j["output"]["points"][0]);
  EXPECT_EQ(one(j), "output.points[1].name: the name \"P\" is used twice");
  j = minimal();
  j["constraints"] = {{{"where", {{"z", 0}}}, {"type", "clamp_normal"}}};
  EXPECT_EQ(one(j), "constraints: every coordinate is constrained: nothing to solve");
}

// linear_solver "pcg" needs a symmetric Newton matrix: with a follower pressure (an unsymmetric
// load stiffness) the scene is refused with the key's path, before a run; with a fixed-direction
// pressure, or in an explicit run (no Newton matrix), it loads.
TEST(Scene, PcgIsRefusedWithFollowerLoads) {
  Json j = minimal();
  j["analysis"]["linear_solver"] = "pcg";
  j["loads"] = Json::parse(R"([{"kind": "pressure", "pressure": 10, "follower": true}])");
  try {
    (void)sceneFromJson(j);
    FAIL() << "pcg with a follower load was accepted";
  } catch (const SceneLoadError& e) {
    ASSERT_EQ(e.issues.size(), 1u);
    EXPECT_EQ(e.issues[0].path, "analysis.linear_solver");
    EXPECT_NE(e.issues[0].message.find("symmetric"), std::string::npos) << e.issues[0].message;
  }
  j["loads"][0]["follower"] = false;
  EXPECT_EQ(sceneFromJson(j).analysis.linearSolver, LinearSolverKind::Pcg);
}

TEST(Scene, InvalidJsonGivesLineAndColumn) {
  try {
    parseJsonText("{\n  \"version\": 1,\n  \"mesh\": {,\n}", "bad.json");
    FAIL();
  } catch (const SceneLoadError& e) {
    ASSERT_EQ(e.issues.size(), 1u);
    EXPECT_EQ(e.issues[0].message.substr(0, 34), "invalid JSON at line 3, column 12:");
  }
}

TEST(Scene, InvertedReferenceMeshIsReported) {
  Json j = minimal();
  j["mesh"] = Json::parse(R"({"kind": "nodes", "thickness": 0.01,
    "nodes": [[0,0,0, 1,0,0, 0,1,0, 0,0,-1], [1,0,0, 1,0,0, 0,1,0, 0,0,-1],
              [1,1,0, 1,0,0, 0,1,0, 0,0,-1], [0,1,0, 1,0,0, 0,1,0, 0,0,-1]],
    "elements": [{"nodes": [0,1,2,3], "a": 1, "b": 1}]})");
  j["constraints"] = Json::array();
  j["output"]["points"][0]["element"] = 0;
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].substr(0, 59), "mesh: the reference mesh is invalid: element 0 is inverted:");
}

// A rigid translation changes nothing, but far enough out double precision loses the element:
// at 1e100 its nodes round onto one point and det F = 0, which is not an inversion. Refused
// as lost precision with the distance and the resolution; 1e6 from the origin still runs.
TEST(Scene, AMeshTooFarFromTheOriginIsLostPrecisionNotInversion) {
  for (const double shift : {1e100, 1e10}) {
    Json j = minimal();
    j["mesh"]["origin"] = {shift, -shift, 0.0};
    j["constraints"][0] = Json::parse(R"({"nodes": [0, 3], "type": "clamp"})");
    const auto p = problems(j);
    ASSERT_EQ(p.size(), 1u) << shift;
    EXPECT_EQ(p[0].substr(0, 59), "mesh: the reference mesh is invalid: element 0's nodes lie ") << p[0];
    EXPECT_NE(p[0].find("double precision resolves only"), std::string::npos) << p[0];
    EXPECT_EQ(p[0].find("inverted"), std::string::npos) << p[0];
  }
  Json near = minimal();
  near["mesh"]["origin"] = {1e6, -1e6, 0.0};
  near["constraints"][0]["where"]["x"] = 1e6;
  EXPECT_TRUE(problems(near).empty());
  const Scene far = sceneFromJson(near, "test.json");
  const Scene home = sceneFromJson(minimal(), "test.json");
  // The mass and elastic reference do not depend on where the element is.
  EXPECT_NEAR(far.model.elements[0].volume, home.model.elements[0].volume,
              1e-9 * home.model.elements[0].volume);  // rounding eps R / a = 4e-10
}

TEST(Scene, OverridesByJsonPath) {
  const Scene sc = sceneFromJson(minimal(), "t", {"analysis.dt=0.005", "loads[0].g=[0,0,-1.62]", "name=moon"});
  EXPECT_DOUBLE_EQ(sc.analysis.dt, 0.005);
  EXPECT_DOUBLE_EQ(sc.model.loads[0].vector.z(), -1.62);
  EXPECT_EQ(sc.name, "moon");
  // null removes a key, so another analysis kind can be chosen from the command line.
  const Scene st = sceneFromJson(minimal(), "t", {"analysis.kind=static", "analysis.t_end=null", "analysis.dt=null"});
  EXPECT_EQ(st.analysis.kind, AnalysisSettings::Kind::Static);
  EXPECT_EQ(problems(minimal(), {"loads[3].g=1"}),
            std::vector<std::string>{"(scene): --set loads[3].g: loads has 1 items, so index 3 does not exist"});
  EXPECT_EQ(problems(minimal(), {"analysis.dt"}),
            std::vector<std::string>{"(scene): --set expects path=value, got \"analysis.dt\""});
}

TEST(Scene, FormatReferenceMatchesDocs) {
  const std::string doc = readFile(std::string(ANCF_SOURCE_DIR) + "/docs/scene-format.md");
  if (doc != sceneFormatMarkdown()) {
    const std::string fresh = std::string(ANCF_BINARY_DIR) + "/scene-format.md";
    std::ofstream(fresh) << sceneFormatMarkdown();
    FAIL() << "docs/scene-format.md is out of date; the current text is in " << fresh
           << " (regenerate with: build/app/ancf schema > docs/scene-format.md)";
  }
}

TEST(Scene, EveryRuleIsDocumented) {
  for (const SpecRule& r : sceneRules()) EXPECT_FALSE(r.doc.empty()) << r.path;
}

TEST(Scene, ConstraintFieldsAreTheNodalCoordinateNames) {
  for (const SpecRule& r : sceneRules()) {
    if (r.path == "constraints[].fix") { EXPECT_EQ(r.choices, coordinateFieldNames()); }
  }
}

TEST(Scene, ShippedScenesLoad) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ANCF_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadSceneFile(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(Scene, PendulumScenesTrackCornerH) {
  for (const char* name : {"pendulum-1element", "pendulum-3element"}) {
    const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json");
    ASSERT_EQ(sc.output.points.size(), 1u);
    const TrackedPoint& h = sc.output.points[0];
    EXPECT_EQ(h.name, "H");
    // H is the corner opposite the joint at the origin.
    const Vec3 r = materialPosition(sc.model, sc.model.initialPositions, h.element, h.xi, h.eta, 0);
    EXPECT_NEAR((r - Vec3(0.3, name[9] == '1' ? 0.3 : 0.6, 0)).norm(), 0.0, 1e-14) << name;
  }
}

namespace {

/// A valid `ancf eval` request for the flat reference element.
Json evalRequest() {
  const Vec48 e = asVector(gridMesh(1, 1, 0.3, 0.3, 0.01).referenceOf(0));
  Json j = {{"element", {{"a", 0.3}, {"b", 0.3}, {"t", 0.01}}},
            {"material", {{"E", 1e5}, {"nu", 0.3}, {"rho", 7810}}},
            {"e", std::vector<double>(e.data(), e.data() + 48)},
            {"compute", {"energy"}}};
  return j;
}

std::vector<std::string> evalProblems(const Json& request) {
  try {
    evaluateElementRequest(request);
  } catch (const SceneLoadError& e) {
    std::vector<std::string> out;
    for (const SceneIssue& i : e.issues) out.push_back(i.str());
    return out;
  }
  return {};
}

}  // namespace

TEST(EvalRules, MaterialAndQuadratureAreTheScenesRules) {
  // Same path, type, range, default and doc as the scene's material.* and quadrature.*.
  int shared = 0;
  for (const SpecRule& r : evalRules()) {
    if (r.path.rfind("material.", 0) != 0 && r.path.rfind("quadrature", 0) != 0) continue;
    const SpecRule* s = nullptr;
    for (const SpecRule& q : sceneRules())
      if (q.path == r.path) s = &q;
    ASSERT_NE(s, nullptr) << r.path;
    EXPECT_EQ(r.type, s->type) << r.path;
    EXPECT_EQ(r.required, s->required) << r.path;
    EXPECT_EQ(r.defaultValue, s->defaultValue) << r.path;
    EXPECT_EQ(r.min, s->min) << r.path;
    EXPECT_EQ(r.max, s->max) << r.path;
    EXPECT_EQ(r.minExclusive, s->minExclusive) << r.path;
    EXPECT_EQ(r.doc, s->doc) << r.path;
    ++shared;
  }
  EXPECT_EQ(shared, 7);  // material.E, .nu, .rho, .law; quadrature, .in_plane, .thickness
}

TEST(EvalRules, PoissonRatioOfOneHalfIsRefusedWithTheScenesSentence) {
  Json req = evalRequest();
  req["material"]["nu"] = 0.5;
  Json sc = minimal();
  sc["material"]["nu"] = 0.5;
  const auto pe = evalProblems(req), ps = problems(sc);
  ASSERT_EQ(pe.size(), 1u);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(pe[0], "material.nu: expected a number in [0, 0.5), got 0.5");
  EXPECT_EQ(pe[0], ps[0]);
}

TEST(EvalRules, QuadratureOutOfRangeAndMissingMaterialKeyAsInScenes) {
  Json req = evalRequest();
  req["quadrature"] = {{"in_plane", 11}};
  req["material"].erase("rho");
  Json sc = minimal();
  sc["quadrature"] = {{"in_plane", 11}};
  sc["material"].erase("rho");
  const auto pe = evalProblems(req), ps = problems(sc);
  ASSERT_EQ(pe.size(), 2u);
  EXPECT_EQ(pe, ps);
  EXPECT_EQ(pe[0], "material.rho: required key is missing (Mass density [kg/m³].)");
  EXPECT_EQ(pe[1], "quadrature.in_plane: expected an integer in [2, 10], got 11");
}

TEST(EvalRules, QuadratureDefaultsAreTheScenes) {
  // No quadrature given: the scene's defaults (5 × 5 × 3), so the energy equals the one
  // with those orders spelled out.
  Json stretched = evalRequest();
  stretched["e"][3] = 1.1;  // r_x of node A stretched: non-zero energy
  Json stretchedSpelled = stretched;
  stretchedSpelled["quadrature"] = {{"in_plane", 5}, {"thickness", 3}};
  const double U = evaluateElementRequest(stretched)["energy"];
  EXPECT_GT(U, 0);
  EXPECT_EQ(U, evaluateElementRequest(stretchedSpelled)["energy"].get<double>());
  // QuadratureOrder's own defaults (for models built without a scene) are the rules'.
  const Scene sc = sceneFromJson(minimal());
  EXPECT_EQ(sc.model.quadrature.inPlane, QuadratureOrder{}.inPlane);
  EXPECT_EQ(sc.model.quadrature.thickness, QuadratureOrder{}.thickness);
}

TEST(Scene, ModelCompilesFromItsOwnSpecAndEditsRecompile) {
  const Scene sc = loadSceneFile(std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json");
  const Model again = Model::compile(sc.model.spec());
  EXPECT_EQ(again.freeDofs, sc.model.freeDofs);
  EXPECT_EQ(again.prescribedOffset0, sc.model.prescribedOffset0);
  ASSERT_EQ(again.elements.size(), sc.model.elements.size());
  EXPECT_EQ(again.elements[0].basis->n, sc.model.elements[0].basis->n);
  const VecX x = VecX::LinSpaced(sc.model.dofCount(), -1, 1);
  EXPECT_EQ(massTimes(again, x), massTimes(sc.model, x));
  // An edited initial shape is a new compile; a spec that does not fit is refused.
  ModelSpec spec = sc.model.spec();
  spec.initialPositions[2] += 0.01;
  const Scene edited = withModel(sc, spec);
  EXPECT_DOUBLE_EQ(edited.model.initialPositions[2], sc.model.initialPositions[2] + 0.01);
  EXPECT_EQ(edited.analysis.tEnd, sc.analysis.tEnd);
  spec.initialPositions.resize(5);
  EXPECT_THROW(withModel(sc, spec), SceneLoadError);
}

// Ids and counts are ints: nothing wraps modulo 2^32 (a constraint on node 2^32 + 3 fixed node
// 3), nothing is undefined behaviour (1e300 as an id); overflowing numbers get a path or a line.
TEST(Scene, IdsAndCountsDoNotWrapAndOverflowIsASceneError) {
  Json j = minimal();
  j["mesh"]["nx"] = 4294967297LL;
  j["constraints"][0]["nodes"] = {4294967299LL, 1e300};
  const auto p = problems(j);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "constraints[0].nodes[0]: expected an integer from -2147483648 to 2147483647, got 4294967299");
  EXPECT_EQ(p[1], "constraints[0].nodes[1]: expected an integer from -2147483648 to 2147483647, got 1e+300");
  EXPECT_EQ(p[2], "mesh.nx: expected an integer from -2147483648 to 2147483647, got 4294967297");
  try {
    parseJsonText("{\n  \"version\": 1,\n  \"x\": 1e400\n}", "big.json");
    FAIL();
  } catch (const SceneLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid JSON at line 3: the number 1e400 is too large for a double"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(sceneFromJson(minimal(), "x", {"analysis.dt=1e400"}), SceneLoadError);
  try {
    sceneFromJson(minimal(), "x", {"loads[99999999999999999999].g=[0,0,1]"});
    FAIL();
  } catch (const SceneLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("index 99999999999999999999 does not exist"), std::string::npos) << e.what();
  }
}

// Accepted although wrong, before: each is now refused with its path.
TEST(Scene, WrongButWellFormedScenesAreRefused) {
  // An explicit mesh with an orphan node and a repeated element.
  Json j = minimal();
  Json nodes = Json::array();
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) nodes.push_back({x, y, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  nodes.push_back({5, 5, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});  // node 4: in no element
  j["mesh"] = {
      {"kind", "nodes"},
      {"thickness", 0.01},
      {"nodes", nodes},
      {"elements", {{{"nodes", {0, 2, 3, 1}}, {"a", 1}, {"b", 1}}, {{"nodes", {2, 3, 1, 0}}, {"a", 1}, {"b", 1}}}}};
  j["output"]["points"][0]["element"] = 0;
  auto p = problems(j);
  ASSERT_EQ(p.size(), 2u) << (p.empty() ? "" : p[0]);
  EXPECT_EQ(p[0], "mesh.elements[1].nodes: element 1 has the same four nodes as element 0");
  EXPECT_EQ(p[1], "mesh.nodes[4]: node 4 is in no element (it would have no mass); remove it or use it");
  // Two constraints that disagree on a coordinate; the same node given twice as initial state;
  // a point name that would break the CSV header.
  j = minimal();
  j["constraints"].push_back({{"nodes", {0}}, {"fix", {"r.z"}}, {"motion", {{"kind", "linear"}, {"rate", 1}}}});
  j["initial"] = {
      {"nodes", {{{"node", 1}, {"v", std::vector<double>(12, 0.0)}}, {{"node", 1}, {"v", std::vector<double>(12, 1.0)}}}}};
  j["output"]["points"][0]["name"] = "P,Q";
  p = problems(j);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "initial.nodes[1].node: node 1 is given twice (also in initial.nodes[0])");
  EXPECT_EQ(p[1],
            "constraints[1]: coordinate r.z of node 0 is also constrained by constraints[0], with another motion");
  EXPECT_EQ(
      p[2],
      "output.points[0].name: the name starts the columns of points.csv: use letters, digits, _, - or ., not \"P,Q\"");
  j["output"]["points"][0]["name"] = "";
  EXPECT_EQ(problems(j).size(), 3u);
  // The same fixed coordinate twice is fine (both say "fixed").
  j = minimal();
  j["constraints"].push_back({{"nodes", {0}}, {"fix", {"r"}}});
  EXPECT_TRUE(problems(j).empty());
  // Duplicate keys, a NUL byte, malformed --set paths.
  EXPECT_THROW(parseJsonText(R"({"version": 1, "version": 2})", "dup.json"), SceneLoadError);
  try {
    parseJsonText(std::string("{\"version\": 1}\n\0 trailing", 26), "nul.json");
    FAIL();
  } catch (const SceneLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: a NUL byte"), std::string::npos) << e.what();
  }
  for (const char* bad : {"loads]0[.g=1", "analysis..dt=1", "loads[0=1", "loads[x].g=1", ".analysis=1"}) {
    const auto q = problems(minimal(), {bad});
    ASSERT_EQ(q.size(), 1u) << bad;
    EXPECT_NE(q[0].find("not a path"), std::string::npos) << q[0];
  }
  EXPECT_TRUE(problems(minimal(), {"loads.0.g=[0,0,-1]"}).empty());
}

// A grid whose coordinates an int cannot index is invalid on every machine; a valid grid that
// this machine cannot hold is refused when loaded, saying how much it would need (it ran out
// of memory after a minute before), but its validity does not depend on the host.
TEST(Scene, AGridTooBigForTheMachineIsRefusedUpFront) {
  const auto p = problems(minimal(), {"mesh.nx=1000000000", "mesh.ny=1000000000"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("mesh: a grid of 1e+18 elements has 1.2e+19 coordinates, more than the 2147483647"), std::string::npos)
      << p[0];
  Json big = minimal();
  applyOverride(big, "mesh.nx=13000");
  applyOverride(big, "mesh.ny=13000");
  EXPECT_TRUE(validateScene(big).empty());
  try {
    sceneFromJson(big, "big.json");
    ADD_FAILURE() << "a grid of 1.69e8 elements (about 17 TB) loaded";
  } catch (const HostMemoryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("big.json: a grid of 1.69e+08 elements needs about"), std::string::npos) << what;
    EXPECT_NE(what.find("GB to run; this machine has"), std::string::npos) << what;
  }
  EXPECT_TRUE(problems(minimal(), {"mesh.nx=64", "mesh.ny=64"}).empty());
}

TEST(Scene, PointsAndLineLoadsPlacedByPosition) {
  Json j = minimal();
  j["mesh"]["nx"] = 4;
  j["mesh"]["ny"] = 2;  // elements 0.25 × 0.25
  j["output"]["points"] = Json::parse(R"([{"name": "P", "at": [0.6, 0.3, 0]}, {"name": "Q", "at": [1, 0.5, 0]}])");
  j["loads"] = Json::parse(R"([{"kind": "line", "where": {"x": 1}, "force": [0, 0, 1]},
                               {"kind": "line", "where": {"y": 0.25}, "force": [0, 0, 2]}])");
  const Scene sc = sceneFromJson(j);
  const TrackedPoint& p = sc.output.points[0];
  EXPECT_EQ(p.element, 2 + 4 * 1);  // i = 2, j = 1
  EXPECT_NEAR(p.xi, 0.4, 1e-12);
  EXPECT_NEAR(p.eta, 0.2, 1e-12);
  const TrackedPoint& q = sc.output.points[1];  // the far corner: element 7, corner C
  EXPECT_EQ(q.element, 7);
  EXPECT_NEAR(q.xi, 1, 1e-12);
  EXPECT_NEAR(q.eta, 1, 1e-12);
  // x = 1: the BC edges of elements 3 and 7; y = 0.25: the edges between the rows, once each.
  int tip = 0, middle = 0;
  for (const Load& l : sc.model.loads) {
    if (l.vector.z() == 1) {
      ++tip;
      EXPECT_EQ(l.edge, 1);
    }
    if (l.vector.z() == 2) {
      ++middle;
      EXPECT_EQ(l.edge, 2);  // CD of the first row's elements
    }
  }
  EXPECT_EQ(tip, 2);
  EXPECT_EQ(middle, 4);
  // Off the plate, and a line with no edge on it.
  j["output"]["points"][0]["at"] = Json::array({0.6, 0.3, 0.1});
  j["loads"][0]["where"] = Json::parse(R"({"x": 0.6})");
  const std::vector<std::string> pr = problems(j);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_NE(pr[0].find("loads[0].where"), std::string::npos) << pr[0];
  EXPECT_NE(pr[1].find("output.points[0].at"), std::string::npos) << pr[1];
}
