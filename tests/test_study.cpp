// `ancf study`'s parts against hand-made truth: the sweep syntax, the cartesian product and
// its validation, the automatic reference's refinement, the interpolated errors (exact for
// trajectories linear in t), and the Pareto front.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "Scene.hpp"
#include "Study.hpp"

using namespace ancf;

namespace {
const std::string kPendulum = std::string(ANCF_SOURCE_DIR) + "/scenes/pendulum-1element.json";
const std::string kSze = std::string(ANCF_SOURCE_DIR) + "/scenes/sze-cantilever-strip.json";
}  // namespace

TEST(Study, SweepValuesSplitOutsideBrackets) {
  const StudySweep s = parseSweep("loads[0].g=[0,0,-9.81],[0,0,-1.62]");
  EXPECT_EQ(s.key, "loads[0].g");
  ASSERT_EQ(s.values.size(), 2u);
  EXPECT_EQ(s.values[1], "[0,0,-1.62]");
  EXPECT_THROW(parseSweep("analysis.dt"), SceneError);
  EXPECT_THROW(parseSweep("analysis.dt=1e-3,,2e-3"), SceneError);
  EXPECT_THROW(parseSweep("analysis.dt=1e-3,1e-3"), SceneError);
}

TEST(Study, CasesAreTheCartesianProductEachValidated) {
  StudyPlan plan;
  plan.scenePath = kPendulum;
  plan.sweeps = {parseSweep("quadrature.in_plane=2,3,5"), parseSweep("analysis.jacobian=fresh,reuse")};
  const std::vector<StudyCase> cases = studyCases(plan);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[3].values, (std::vector<std::string>{"3", "reuse"}));  // the first sweep varies slowest
  EXPECT_EQ(cases[3].overrides.back(), "analysis.jacobian=reuse");
  plan.sweeps = {parseSweep("quadrature.in_plane=2,11")};  // 11 is out of range
  try {
    studyCases(plan);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("study case 1 (quadrature.in_plane=11)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("quadrature.in_plane"), std::string::npos);
  }
}

TEST(Study, AutomaticReferenceRefinesTheFinestSetting) {
  StudyPlan plan;
  plan.scenePath = kPendulum;
  plan.sets = {"analysis.t_end=0.1"};
  plan.sweeps = {parseSweep("analysis.dt=2e-3,1e-3,4e-3"), parseSweep("quadrature.in_plane=2,10"),
                 parseSweep("quadrature.thickness=2,3"), parseSweep("analysis.jacobian=reuse,fresh")};
  const std::vector<std::string> ref = autoReferenceOverrides(plan);
  ASSERT_EQ(ref.size(), 5u);
  EXPECT_EQ(ref[0], "analysis.t_end=0.1");
  EXPECT_EQ(ref[1], "analysis.dt=0.0005");
  EXPECT_EQ(ref[2], "quadrature.in_plane=10");  // at its largest already
  EXPECT_EQ(ref[3], "quadrature.thickness=4");
  EXPECT_EQ(ref[4], "analysis.jacobian=reuse");  // no order: the first value
  // A mesh sweep of a scene whose points and loads are placed by element index is refused.
  StudyPlan mesh;
  mesh.scenePath = std::string(ANCF_SOURCE_DIR) + "/scenes/clamped-plate-pressure.json";  // point C by element
  mesh.sweeps = {parseSweep("mesh.nx=8,16")};
  EXPECT_THROW(autoReferenceOverrides(mesh), SceneError);
  EXPECT_THROW(studyCases(mesh), SceneError);  // with a given reference file too
  mesh.scenePath = kSze;                       // TIP and the tip load placed by position
  EXPECT_EQ(autoReferenceOverrides(mesh).back(), "mesh.nx=32");
}

TEST(Study, ErrorsAreExactForLinearTrajectories) {
  // Reference: point P moves as (t, 2t, 0) sampled at t = 0, 0.5, 1; the case is off by
  // (0, 0, 0.1 t) at t = 0, 0.25, …, 1: the interpolated reference is exact.
  const PointHistory ref = parsePointHistory("t,P_x,P_y,P_z\n0,0,0,0\n0.5,0.5,1,0\n1,1,2,0\n", "ref");
  std::string run = "t,P_x,P_y,P_z\n";
  double sumSq = 0;
  for (int i = 0; i <= 4; ++i) {
    const double t = 0.25 * i;
    run +=
        std::to_string(t) + "," + std::to_string(t) + "," + std::to_string(2 * t) + "," + std::to_string(0.1 * t) + "\n";
    sumSq += 0.01 * t * t;
  }
  StudyCase c;
  compareWithReference(c, parsePointHistory(run, "run"), ref);
  EXPECT_NEAR(c.errorMax, 0.1, 1e-12);
  EXPECT_NEAR(c.errorFinal, 0.1, 1e-12);
  EXPECT_NEAR(c.errorRms, std::sqrt(sumSq / 5), 1e-12);
  EXPECT_THROW(parsePointHistory("t,P_x\n0,abc\n", "bad"), SceneError);
  // A one-row reference (a kinematic or one-level run): compared at its time only.
  StudyCase one;
  compareWithReference(one, parsePointHistory("t,P_x,P_y,P_z\n1,1,2,0.5\n", "run"),
                       parsePointHistory("t,P_x,P_y,P_z\n1,1,2,0\n", "ref"));
  EXPECT_NEAR(one.errorMax, 0.5, 1e-15);
}

TEST(Study, ParetoFrontHasNoCaseBeatenInBothTimeAndError) {
  std::vector<StudyCase> cs(5);
  const double wall[5] = {1, 2, 3, 2, 4}, err[5] = {1e-2, 1e-3, 1e-4, 5e-3, 1e-4};
  for (int i = 0; i < 5; ++i)
    cs[i].summary.wallSeconds = wall[i], cs[i].errorMax = err[i], cs[i].index = i,
    cs[i].summary.status = RunStatus::Completed;
  cs[4].summary.status = RunStatus::Failed;
  markPareto(cs);
  EXPECT_TRUE(cs[0].pareto);
  EXPECT_TRUE(cs[1].pareto);
  EXPECT_TRUE(cs[2].pareto);
  EXPECT_FALSE(cs[3].pareto);  // case 1 is as fast and more accurate
  EXPECT_FALSE(cs[4].pareto);  // failed
  const StudyCase back = StudyCase::fromJson(cs[2].toJson());
  EXPECT_EQ(back.errorMax, cs[2].errorMax);
  EXPECT_EQ(back.summary.wallSeconds, cs[2].summary.wallSeconds);
}

// Issue 23, item 10: a --reference that cannot give errors (a folder, an empty file, other
// columns, times that do not overlap the run, values near the largest double) is refused with a
// sentence naming it; a good one is read.
TEST(Study, AnUnusableReferenceIsRefusedWithASentence) {
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/study-reference";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d + "/folder.csv");
  StudyPlan plan;
  plan.scenePath = kPendulum;
  const std::vector<std::string> sets = {"analysis.t_end=0.1"};
  auto expectRefused = [&](const std::string& name, const std::string& text, const std::string& words) {
    plan.reference = d + "/" + name;
    if (name != "folder.csv") std::ofstream(plan.reference, std::ios::trunc) << text;
    std::string read;
    try {
      (void)readReference(plan, sets, read);
      FAIL() << "accepted " << name;
    } catch (const SceneError& e) { EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what(); }
  };
  expectRefused("folder.csv", "", "not a file");
  expectRefused("empty.csv", "", "an empty file");
  expectRefused("other.csv", "t,a,b,c\n0,1,2,3\n", "none of the scene's tracked points (H");
  expectRefused("late.csv", "t,H_x,H_y,H_z\n5,0,0,0\n6,0,0,0\n", "do not overlap the cases' 0 to 0.1");
  expectRefused("huge.csv", "t,H_x,H_y,H_z\n0,1e308,0,0\n0.1,-1e308,0,0\n", "a value beyond");
  expectRefused("backwards.csv", "t,H_x,H_y,H_z\n0.1,0,0,0\n0,0,0,0\n", "does not come after");
  expectRefused("header.csv", "t,H_x,H_y,H_z\n", "no rows");
  plan.reference = d + "/good.csv";
  std::ofstream(plan.reference, std::ios::trunc) << "t,H_x,H_y,H_z\n0,0.3,0.3,0\n0.1,0.3,0.3,-0.05\n";
  std::string read;
  EXPECT_EQ(readReference(plan, sets, read).t.size(), 2u);
}

// Issue 23, item 21: the automatic reference follows a rule per setting (newton_max_iter: its
// largest, not its first value 1, which fails); a setting with no finer value (a material, a
// load) gets no guessed reference but a sentence; a choice of method keeps its first value.
TEST(Study, TheAutomaticReferenceFollowsARuleOrIsNotGuessed) {
  StudyPlan plan;
  plan.scenePath = kPendulum;
  plan.sweeps = {parseSweep("analysis.newton_max_iter=1,20,5")};
  EXPECT_EQ(autoReferenceOverrides(plan).back(), "analysis.newton_max_iter=20");
  EXPECT_EQ(autoReferenceRefusal(plan), "");
  plan.sweeps = {parseSweep("analysis.jacobian=reuse,fresh"), parseSweep("analysis.dt=1e-3,2e-3")};
  EXPECT_EQ(autoReferenceRefusal(plan), "");
  plan.sweeps = {parseSweep("analysis.dt=1e-3,2e-3"), parseSweep("material.E=1e5,2e5")};
  EXPECT_NE(autoReferenceRefusal(plan).find("--sweep material.E changes the problem"), std::string::npos)
      << autoReferenceRefusal(plan);
  plan.sweeps = {parseSweep("material.E=1e5")};  // one value: nothing to choose
  EXPECT_EQ(autoReferenceRefusal(plan), "");
}

// Issue 23, item 11: the number of cases, before they are made (saturating, no overflow).
TEST(Study, TheCaseCountIsTheProductOfTheSweeps) {
  StudyPlan plan;
  plan.sweeps = {parseSweep("analysis.dt=1,2,3"), parseSweep("quadrature.in_plane=2,3")};
  EXPECT_EQ(studyCaseCount(plan), 6u);
  std::string many = "analysis.dt=";
  for (int i = 1; i <= 1000; ++i) many += (i > 1 ? "," : "") + std::to_string(i);
  plan.sweeps = std::vector<StudySweep>(8, parseSweep(many));  // 1000^8 = 1e24
  EXPECT_EQ(studyCaseCount(plan), 1ULL << 62);
}

TEST(Study, PointLabelsAreTheSweptValuesOrTheCaseNumbers) {
  StudyPlan plan;
  plan.scenePath = kPendulum;
  plan.sweeps = {parseSweep("analysis.dt=2e-3,1e-3"), parseSweep("quadrature.in_plane=3,4")};
  const std::vector<StudyCase> cases = studyCases(plan);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(studyPointLabels(plan, cases), (std::vector<std::string>{"dt=2e-3 in_plane=3", "dt=2e-3 in_plane=4",
                                                                     "dt=1e-3 in_plane=3", "dt=1e-3 in_plane=4"}));
  // More than kStudyValueLabels cases: the case numbers of study.csv.
  plan.sweeps = {parseSweep("analysis.dt=4e-3,2e-3,1e-3,5e-4,2.5e-4"), parseSweep("quadrature.in_plane=3,4,5")};
  const std::vector<StudyCase> many = studyCases(plan);
  ASSERT_GT(many.size(), kStudyValueLabels);
  const std::vector<std::string> labels = studyPointLabels(plan, many);
  ASSERT_EQ(labels.size(), many.size());
  for (size_t i = 0; i < many.size(); ++i) EXPECT_EQ(labels[i], std::to_string(many[i].index));
}

// Paired keys ("mesh.nx+mesh.ny=8,16"): one sweep whose keys take each value together, so that a
// square mesh is refined in step (n cases, not n²); each key refined by its own rule.
TEST(Study, PairedKeysTakeEachValueTogether) {
  const StudySweep s = parseSweep("mesh.nx+mesh.ny=4,8");
  EXPECT_EQ(s.key, "mesh.nx+mesh.ny");
  EXPECT_EQ(s.keys, (std::vector<std::string>{"mesh.nx", "mesh.ny"}));
  EXPECT_EQ(s.values, (std::vector<std::string>{"4", "8"}));
  EXPECT_EQ(parseSweep("analysis.dt=1e-3").keys, std::vector<std::string>{"analysis.dt"});
  EXPECT_THROW(parseSweep("mesh.nx+=4,8"), SceneError);
  EXPECT_THROW(parseSweep("+mesh.ny=4,8"), SceneError);
  StudyPlan plan;
  plan.scenePath = std::string(ANCF_SOURCE_DIR) + "/scenes/sze-hemisphere.json";  // loads and points by position
  plan.sweeps = {parseSweep("element.formulation=paper,ans"), s};
  const std::vector<StudyCase> cases = studyCases(plan);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[3].values, (std::vector<std::string>{"ans", "8"}));
  EXPECT_EQ(cases[3].overrides, (std::vector<std::string>{"element.formulation=ans", "mesh.nx=8", "mesh.ny=8"}));
  EXPECT_EQ(studyPointLabels(plan, cases)[1], "formulation=paper nx+ny=8");
  // The reference: both keys doubled; the formulation, a choice of method, at its first value.
  EXPECT_EQ(autoReferenceOverrides(plan),
            (std::vector<std::string>{"element.formulation=paper", "mesh.nx=16", "mesh.ny=16"}));
  EXPECT_EQ(autoReferenceRefusal(plan), "");
  // A key swept twice, once paired, is refused.
  plan.sweeps = {s, parseSweep("mesh.ny=2,3")};
  try {
    studyCases(plan);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) { EXPECT_EQ(std::string(e.what()), "--sweep mesh.ny is given twice"); }
  // A scene with a load on a node by its id is refused a mesh sweep, as one placed by element.
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/study-paired";
  std::filesystem::create_directories(d);
  Json byNode = Json::parse(readTextFile(kSze));
  byNode["loads"] = Json::parse(R"([{"kind": "point", "node": 1, "force": [0, 0, 1]}])");
  std::ofstream(d + "/by-node.json", std::ios::trunc) << byNode.dump();
  plan.scenePath = d + "/by-node.json";
  plan.sweeps = {parseSweep("mesh.nx=8,16")};
  try {
    studyCases(plan);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("by element or node index"), std::string::npos) << e.what();
  }
}
