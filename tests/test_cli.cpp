// The `ancf` command line: eval against the closed forms of docs/element.md, run's files and exit
// codes, validate and help. Runs the real binary where the process boundary matters.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Cli.hpp"
#include "GuiOptions.hpp"
#include "ModesCommand.hpp"
#include "Options.hpp"
#include "PlotCommand.hpp"
#include "RenderCommands.hpp"
#include "StudyCommand.hpp"
#include "PaceWarning.hpp"
#include "Eval.hpp"
#include "SceneSpec.hpp"
#include "CliHelpers.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using ancf::test::readFile;

namespace {

using Result = ancf::test::CliResult;
using ancf::test::ancfCli;

std::string scene(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }
std::string outDir(const std::string& name) { return std::string(ANCF_BINARY_DIR) + "/test-out/" + name; }

Json flatRequest(const std::vector<std::string>& compute) {
  Json e = Json::array();
  const double a = 0.3, b = 0.2;
  const double pos[4][2] = {{0, 0}, {a, 0}, {a, b}, {0, b}};
  for (auto& p : pos)
    for (double v : {p[0], p[1], 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) e.push_back(v);
  return {{"element", {{"a", a}, {"b", b}, {"t", 0.02}}},
          {"material", {{"E", 1e6}, {"nu", 0.3}, {"rho", 7810}}},
          {"e", e},
          {"compute", compute},
          {"points", {{0.5, 0.5}}}};
}

}  // namespace

TEST(Cli, EvalMassMatchesClosedFormAndReferenceIsStressFree) {
  const Result r =
      ancfCli({"eval", "-"}, flatRequest({"mass", "force", "energy", "stiffness", "fundamental_form"}).dump());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  const double m = 7810 * 0.3 * 0.2 * 0.02;
  EXPECT_NEAR(j["mass"][0][0].get<double>() / m, 1727.0 / 12600, 1e-14);
  EXPECT_NEAR(j["mass"][0][3].get<double>() / m, 461 * 0.3 / 25200, 1e-14);  // r_A – r_x,A
  EXPECT_NEAR(j["mass"][0][24].get<double>() / m, 197.0 / 12600, 1e-14);     // r_A – r_C
  EXPECT_NEAR(j["mass"][9][9].get<double>() / m, 0.02 * 0.02 / 108, 1e-16);  // r_z – r_z
  EXPECT_EQ(j["mass"].size(), 48u);
  EXPECT_EQ(j["stiffness"][47].size(), 48u);
  EXPECT_NEAR(j["energy"].get<double>(), 0.0, 1e-20);
  for (const Json& q : j["force"]) EXPECT_NEAR(q.get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["fundamental_form"][0]["E"].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(j["fundamental_form"][0]["F"].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(j["stiffness"][3][7].get<double>(), j["stiffness"][7][3].get<double>(), 1e-9);
}

TEST(Cli, EvalPrintsFullPrecisionAndStretchEnergy) {
  Json req = flatRequest({"energy"});
  for (int n = 0; n < 4; ++n) {  // r = (1.2 x, y, z)
    req["e"][positionIndex(n)] = req["e"][positionIndex(n)].get<double>() * 1.2;
    req["e"][coordinateIndex(n, NodalVector::r_x)] = 1.2;
  }
  const Result r = ancfCli({"eval", "-"}, req.dump());
  ASSERT_EQ(r.code, 0) << r.err;
  const double U = Json::parse(r.out)["energy"];
  const double lam = 1e6 * 0.3 / (1.3 * 0.4), mu = 1e6 / 2.6, exx = 0.5 * (1.44 - 1);
  EXPECT_NEAR(U, 0.5 * (lam + 2 * mu) * exx * exx * 0.3 * 0.2 * 0.02, 1e-12 * U);
  // Printed with full precision: the text parses back to the in-process double, bit for bit.
  EXPECT_EQ(U, evaluateElementRequest(req)["energy"].get<double>());
}

TEST(Cli, EvalReportsBadRequestsWithPaths) {
  Json req = flatRequest({"mass", "forces"});
  req["e"].erase(0);
  req["materal"] = req["material"];
  req.erase("material");
  const Result r = ancfCli({"eval", "-"}, req.dump());
  EXPECT_EQ(r.code, cli::BadScene);
  EXPECT_NE(r.err.find("compute[1]: expected one of"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean \"force\"?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("e: expected 48 numbers"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("materal: unknown key; did you mean \"material\"?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("material: required key is missing"), std::string::npos) << r.err;
  const Result np = ancfCli({"eval", "-"}, [] {
    Json q = flatRequest({"fundamental_form"});
    q.erase("points");
    return q.dump();
  }());
  EXPECT_NE(np.err.find("points: required when compute has \"fundamental_form\""), std::string::npos) << np.err;
}

TEST(Cli, RunWritesPointsEnergyAndSummary) {
  const std::string dir = outDir("pendulum-short");
  std::filesystem::remove_all(dir);
  const Result r = ancfCli({"run", scene("pendulum-1element"), "--out", dir, "--set", "analysis.t_end=0.05", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream points(readFile(dir + "/points.csv"));
  std::string line;
  std::getline(points, line);
  EXPECT_EQ(line, "t,H_x,H_y,H_z");
  int rows = 0;
  while (std::getline(points, line)) ++rows;
  EXPECT_EQ(rows, 11);  // t = 0, 0.005, …, 0.05
  std::istringstream energy(readFile(dir + "/energy.csv"));
  std::getline(energy, line);
  EXPECT_EQ(line, "t,kinetic,strain,gravity,external_work,constraint_work,dissipated,total,error,inverted_points");
  const Json s = Json::parse(readFile(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["steps"], 100);
  EXPECT_GE(s["newton_iterations"].get<int>(), 100);
  EXPECT_GT(s["wall_seconds"].get<double>(), 0.0);
  EXPECT_LT(s["energy_error_max"].get<double>(), 1e-4);
}

TEST(Cli, ExitCodesAreDistinct) {
  EXPECT_EQ(ancfCli({}).code, cli::Usage);
  const Result unknown = ancfCli({"rnu"});
  EXPECT_EQ(unknown.code, cli::Usage);
  EXPECT_NE(unknown.err.find("did you mean \"run\"?"), std::string::npos);
  const Result bad = ancfCli({"validate", scene("pendulum-1element"), "--set", "material.E=-1"});
  EXPECT_EQ(bad.code, cli::BadScene);
  EXPECT_NE(bad.err.find("material.E: expected a number > 0, got -1"), std::string::npos) << bad.err;
  const Result failed = ancfCli({"run", scene("pendulum-3element"), "--out", outDir("p3-fails"), "--set",
                                 "analysis.t_end=0.6", "--set", "analysis.inversion=\"stop\"", "--quiet"});
  EXPECT_EQ(failed.code, cli::AnalysisFailed);
  EXPECT_NE(failed.err.find("is inverted"), std::string::npos) << failed.err;
  EXPECT_EQ(ancfCli({"validate", "/nonexistent.json"}).code, cli::BadScene);
  EXPECT_EQ(ancfCli({"run", scene("pendulum-1element"), "--frobnicate"}).code, cli::Usage);
}

TEST(Cli, ValidateAndHelpAndSchema) {
  const Result ok = ancfCli({"validate", scene("pendulum-3element")});
  EXPECT_EQ(ok.code, 0);
  EXPECT_NE(ok.out.find("the scene is fine (3 elements, 96 coordinates, 93 free"), std::string::npos) << ok.out;
  for (const char* c : {"run", "render", "eval", "validate", "schema"}) {
    const Result h = ancfCli({c, "--help"});
    EXPECT_EQ(h.code, 0) << c;
    EXPECT_EQ(h.out.find(std::string("usage: ancf ") + c), 0u) << c;
  }
  EXPECT_EQ(ancfCli({"schema"}).out, sceneFormatMarkdown());
}

TEST(Cli, RenderAndExportHeadless) {
  const std::string png = outDir("fig2a.png"), vtk = outDir("fig2a-vtk"), out = outDir("fig2a-run");
  std::filesystem::remove_all(out);
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string cmd = "env -u DISPLAY " + bin + " render " + scene("fig2a-reconstruction") + " --png " + png +
                          " --size 320x200 --field G > " + outDir("render.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(outDir("render.log"));
  EXPECT_TRUE(std::filesystem::exists(png));
  const Result r = ancfCli({"run", scene("fig2a-reconstruction"), "--out", out, "--vtk", vtk, "--plots", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(vtk + "/run.pvd"));
  EXPECT_TRUE(std::filesystem::exists(vtk + "/surface_00000.vtp"));
  for (const char* f : {"profile_fundamental_form.png", "profile_fundamental_form.csv", "profile_gradients.png",
                        "profile_norms_dots.png", "profile_norms.png", "profile_dots.csv", "profile_rx.png",
                        "profile_ry.csv", "profile_rz.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/plots/" + f)) << f;
  // One row (a kinematic run): no curves against time, which would be single points.
  EXPECT_FALSE(std::filesystem::exists(out + "/plots/point_centre.png"));
  EXPECT_FALSE(std::filesystem::exists(out + "/plots/energy.png"));
  EXPECT_EQ(readFile(out + "/plots/profile_rx.csv").substr(0, 16), "s,r_x_x,r_x_y,r_");
  // A strobe picture of a motion: several configurations in one image.
  const std::string strobe = outDir("strobe.png");
  const Result st = ancfCli({"render", scene("pendulum-1element"), "--png", strobe, "--strobe", "5", "--size",
                             "160x120", "--set", "analysis.t_end=0.2"});
  ASSERT_EQ(st.code, 0) << st.err;
  EXPECT_NE(st.out.find("5 configurations from t = 0 to 0.2 s"), std::string::npos) << st.out;
  EXPECT_EQ(ancfCli({"render", scene("pendulum-1element"), "--movie", outDir("x.mp4"), "--strobe", "5"}).code,
            cli::Usage);
  EXPECT_EQ(ancfCli({"render", scene("pendulum-1element"), "--png", strobe, "--strobe", "1"}).code, cli::Usage);
  // A streamed movie: solver thread and renderer at once, one frame per output step.
  const std::string mp4 = outDir("stream.mp4");
  const Result m = ancfCli({"render", scene("pendulum-1element"), "--movie", mp4, "--size", "160x120", "--range", "0,3",
                            "--view", "-0.7,0.7,-0.7,0.7,-0.8,0.2", "--set", "analysis.t_end=0.1"});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("wrote " + mp4 + " (21 frames at 30 fps, 160x120, field E, streamed"), std::string::npos) << m.out;
  EXPECT_EQ(ancfCli({"render", scene("fig2a-reconstruction")}).code, cli::Usage);
  const Result field = ancfCli({"render", scene("fig2a-reconstruction"), "--png", png, "--field", "curvature"});
  EXPECT_EQ(field.code, cli::Usage);
  EXPECT_NE(field.err.find("unknown field \"curvature\"; the fields are E, F, G"), std::string::npos) << field.err;
  EXPECT_EQ(ancfCli({"render", scene("fig2a-reconstruction"), "--png", png, "--camera", "below"}).code, cli::Usage);
}

TEST(Cli, RenderColorMapAndViewOptions) {
  const std::string viridis = outDir("map-viridis.png"), gray = outDir("map-gray.png"), marked = outDir("marked.png");
  const std::string sc = scene("clamped-plate-pressure");
  for (const auto& [map, png] : {std::pair{"viridis", viridis}, std::pair{"gray", gray}}) {
    const Result r = ancfCli({"render", sc, "--png", png, "--size", "160x120", "--colormap", map});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_NE(readFile(viridis), readFile(gray));
  const Result m = ancfCli({"render", sc, "--png", marked, "--size", "160x120", "--labels", "--constraints", "--loads",
                            "--deformation-scale", "1e4", "--camera", "bottom", "--field", "strain_xx"});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(readFile(marked), readFile(viridis));
  const Result bad = ancfCli({"render", sc, "--png", gray, "--colormap", "jet"});
  EXPECT_EQ(bad.code, cli::Usage);
  EXPECT_NE(bad.err.find("unknown color map \"jet\"; the color maps are auto, viridis, cool-warm"), std::string::npos)
      << bad.err;
  EXPECT_EQ(ancfCli({"render", sc, "--png", gray, "--deformation-scale", "0"}).code, cli::Usage);
}

TEST(Cli, BinaryRunsWithoutATerminalOrDisplay) {
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string req = outDir("req.json");
  std::filesystem::create_directories(outDir(""));
  std::ofstream(req) << flatRequest({"energy"}).dump();
  const std::string cmd = "env -u DISPLAY " + bin + " eval " + req + " > " + outDir("reply.json") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_NEAR(Json::parse(readFile(outDir("reply.json")))["energy"].get<double>(), 0.0, 1e-20);
}

TEST(Cli, CheckpointAndResumeOptions) {
  const std::string d = outDir("resume-cli");
  std::filesystem::remove_all(d);
  const std::vector<std::string> explicitRun = {"--set", "analysis.kind=\"explicit\"", "--set", "analysis.scheme=null",
                                                "--set", "analysis.rho_inf=null",      "--set", "analysis.dt=2e-4"};
  std::vector<std::string> first = {
      "run",   scene("pendulum-1element"), "--out", d, "--quiet", "--checkpoint-every", "0.25",
      "--set", "analysis.t_end=0.5"};
  first.insert(first.end(), explicitRun.begin(), explicitRun.end());
  const Result r1 = ancfCli(first);
  ASSERT_EQ(r1.code, 0) << r1.err;
  const Result r2 = ancfCli({"run", "--resume", d, "--set", "analysis.t_end=1", "--quiet"});
  ASSERT_EQ(r2.code, 0) << r2.err;
  const Json sum = Json::parse(readFile(d + "/summary.json"));
  EXPECT_EQ(sum["resumes"], 1);
  EXPECT_EQ(sum["steps"], 5000);
  EXPECT_DOUBLE_EQ(sum["t_reached"].get<double>(), 1.0);

  EXPECT_EQ(ancfCli({"run", "--resume", d, "--set", "analysis.dt=1e-4"}).code, cli::BadScene);
  const Result other = ancfCli({"run", "--resume", d, "--set", "analysis.dt=1e-4"});
  EXPECT_NE(other.err.find("only analysis.t_end can change"), std::string::npos) << other.err;
  EXPECT_EQ(ancfCli({"run", "--resume", outDir("no-such-run")}).code, cli::BadScene);
  EXPECT_EQ(ancfCli({"run", scene("pendulum-1element"), "--resume", d}).code, cli::Usage);
  EXPECT_EQ(ancfCli({"run", "--resume", d, "--vtk", d + "/vtk"}).code, cli::Usage);
  EXPECT_EQ(ancfCli({"run", scene("pendulum-1element"), "--checkpoint-every", "-1"}).code, cli::Usage);
  EXPECT_EQ(ancfCli({"run", scene("pendulum-1element"), "--checkpoint-every", "soon"}).code, cli::Usage);
}

// SIGTERM stops the real binary before its next step: exit 143, files complete, a checkpoint
// from which the run continues to the same files as a run that was never stopped.
TEST(Cli, SigtermStopsARunThatThenResumesBitForBit) {
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string d = outDir("sigterm"), straight = outDir("sigterm-straight");
  std::filesystem::remove_all(d);
  std::filesystem::remove_all(straight);
  std::filesystem::create_directories(d);
  const std::string sets =
      " --set analysis.kind='\"explicit\"' --set analysis.scheme=null --set analysis.rho_inf=null --set "
      "analysis.dt=1e-5";
  const std::string cmd = bin + " run " + scene("pendulum-1element") + " --out " + d +
                          " --quiet --checkpoint-every 0.05" + sets + " > " + d + "/../sigterm.log 2>&1 & echo $! > " +
                          d + "/../sigterm.pid";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string pid = readFile(d + "/../sigterm.pid");
  // Wait for the first periodic checkpoint, then ask the run to stop.
  for (int i = 0; i < 600 && !std::filesystem::exists(d + "/checkpoint.json"); ++i) std::system("sleep 0.05");
  ASSERT_TRUE(std::filesystem::exists(d + "/checkpoint.json"));
  const std::string kill = "kill -TERM " + pid.substr(0, pid.find('\n'));
  ASSERT_EQ(std::system(kill.c_str()), 0) << "the run ended before it could be stopped";
  const std::string wait = "while kill -0 " + pid.substr(0, pid.find('\n')) + " 2>/dev/null; do sleep 0.05; done";
  std::system(wait.c_str());
  const std::string log = readFile(d + "/../sigterm.log");
  EXPECT_NE(log.find("stopped by signal 15"), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: ancf run --resume"), std::string::npos) << log;
  const Json stopped = Json::parse(readFile(d + "/summary.json"));
  EXPECT_EQ(stopped["status"], "stopped");
  EXPECT_LT(stopped["t_reached"].get<double>(), 2.0);

  const Result resumed = ancfCli({"run", "--resume", d, "--quiet"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const Result whole =
      ancfCli({"run", scene("pendulum-1element"), "--out", straight, "--quiet", "--set", "analysis.kind=\"explicit\"",
               "--set", "analysis.scheme=null", "--set", "analysis.rho_inf=null", "--set", "analysis.dt=1e-5"});
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_EQ(readFile(straight + "/points.csv"), readFile(d + "/points.csv"));
  EXPECT_EQ(readFile(straight + "/energy.csv"), readFile(d + "/energy.csv"));
}

// A multibody run (plate on a swinging arm: body coordinates, multipliers and the reactions'
// memory in the checkpoint) stopped at t = 0.07 s and resumed twice, to 0.14 s and 0.2 s, writes
// the same points.csv, bodies.csv, joints.csv and energy.csv as the run that never stopped.
TEST(Cli, MultibodyRunResumesToTheSameFilesBitForBit) {
  const std::string d = outDir("resume-multibody"), straight = outDir("resume-multibody-straight");
  std::filesystem::remove_all(d);
  std::filesystem::remove_all(straight);
  const Result first = ancfCli({"run", scene("plate-on-swinging-arm"), "--out", d, "--quiet", "--checkpoint-every",
                                "0.05", "--set", "analysis.t_end=0.07"});
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_TRUE(Json::parse(readFile(d + "/checkpoint.json"))["state"]["solver"].contains("bodies"));
  const Result second = ancfCli({"run", "--resume", d, "--quiet", "--set", "analysis.t_end=0.14"});
  ASSERT_EQ(second.code, 0) << second.err;
  const Result third = ancfCli({"run", "--resume", d, "--quiet", "--set", "analysis.t_end=0.2"});
  ASSERT_EQ(third.code, 0) << third.err;
  EXPECT_EQ(Json::parse(readFile(d + "/summary.json"))["resumes"], 2);
  const Result whole =
      ancfCli({"run", scene("plate-on-swinging-arm"), "--out", straight, "--quiet", "--set", "analysis.t_end=0.2"});
  ASSERT_EQ(whole.code, 0) << whole.err;
  for (const char* f : {"points.csv", "bodies.csv", "joints.csv", "energy.csv"}) {
    const std::string a = readFile(straight + "/" + f), b = readFile(d + "/" + f);
    EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 42) << f;  // the header and t = 0, 0.005, ..., 0.2
    EXPECT_EQ(a, b) << f;
  }
  EXPECT_NE(readFile(d + "/bodies.csv").find("arm_qw"), std::string::npos);
  EXPECT_NE(readFile(d + "/joints.csv").find("shoulder_fx"), std::string::npos);
}

// Output that cannot be written is a failure, not exit 0 (issue: `ancf eval … > /dev/full`).
TEST(Cli, AFullStandardOutputIsAnError) {
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string req = outDir("req-full.json");
  std::filesystem::create_directories(outDir(""));
  std::ofstream(req) << flatRequest({"mass"}).dump();
  for (const std::string& args : {std::string(" schema"), " eval " + req}) {
    const std::string cmd = bin + args + " > /dev/full 2> " + outDir("full.err");
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), cli::Internal) << args;
    EXPECT_NE(readFile(outDir("full.err")).find("cannot write the output"), std::string::npos) << args;
  }
}

namespace {

/// What a run that ran out of disk must leave: exit 4, summary.json "output failed: …" with the
/// reason, no temporary or reserve file, every CSV row whole, every VTK file complete and the
/// collection naming only complete files.
void expectCleanOutputFailure(int status, const std::string& d, const std::string& reason) {
  namespace fs = std::filesystem;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), cli::Internal);
  const Json s = Json::parse(readFile(d + "/summary.json"));
  EXPECT_EQ(s["status"], "failed");
  EXPECT_EQ(s["failure"], "output");
  const std::string msg = s["message"];
  EXPECT_EQ(msg.rfind("output failed: cannot write ", 0), 0u) << msg;
  EXPECT_NE(msg.find(reason), std::string::npos) << msg;
  for (const fs::directory_entry& f : fs::recursive_directory_iterator(d)) {
    const std::string name = f.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    EXPECT_NE(name, ".ancf-reserve");
    if (f.path().extension() == ".vtp") {
      const std::string text = readFile(f.path().string());
      EXPECT_GT(text.size(), 100u) << name;
      EXPECT_EQ(text.substr(text.size() - 11), "</VTKFile>\n") << name << " is truncated";
    }
  }
  for (const char* csv : {"/points.csv", "/energy.csv"}) {
    const std::string text = readFile(d + csv);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << csv << " ends in a partial row";
    std::istringstream rows(text);
    std::string header, row;
    std::getline(rows, header);
    const auto commas = std::count(header.begin(), header.end(), ',');
    while (std::getline(rows, row)) EXPECT_EQ(std::count(row.begin(), row.end(), ','), commas) << csv << ": " << row;
  }
  if (fs::exists(d + "/vtk/run.pvd")) {
    std::istringstream pvd(readFile(d + "/vtk/run.pvd"));
    for (std::string line; std::getline(pvd, line);) {
      const size_t at = line.find("file=\"");
      if (at == std::string::npos) continue;
      EXPECT_TRUE(fs::exists(d + "/vtk/" + line.substr(at + 6, line.find('"', at + 6) - at - 6))) << line;
    }
  }
}

}  // namespace

// A disk that fills during a run (issue 11, defect 4), two ways. (1) A real full file system:
// a 256 KiB tmpfs, where this machine allows mounting one (root in CI); the VTK series fills
// it. (2) Everywhere: a per-file size limit (RLIMIT_FSIZE, SIGXFSZ at its default) that a growing
// energy.csv runs into: the writes fail with "File too large" and the row is cut back.
TEST(Cli, ADiskThatFillsDuringARunLeavesCompleteFilesAndASummary) {
  namespace fs = std::filesystem;
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string tiny = outDir("tiny-disk");
  fs::create_directories(tiny);
  std::system(("umount " + tiny + " 2>/dev/null").c_str());
  if (std::system(("mount -t tmpfs -o size=256k tmpfs " + tiny + " 2>/dev/null").c_str()) == 0) {
    const std::string d = tiny + "/run";
    const int status = std::system((bin + " run " + scene("pendulum-1element") + " --out " + d + " --vtk " + d +
                                    "/vtk --quiet 2> " + outDir("tiny-disk.err"))
                                       .c_str());
    expectCleanOutputFailure(status, d, "No space left on device");
    const std::string err = readFile(outDir("tiny-disk.err"));
    EXPECT_EQ(err.find("vtkExecutive"), std::string::npos) << "VTK's own log lines: " << err;
    EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
    // A disk already full: refused up front, before any file, since not even the summary fits.
    fs::remove_all(d);
    std::ofstream(tiny + "/ballast") << std::string(240 * 1024, 'x');
    const int full = std::system(
        (bin + " run " + scene("pendulum-1element") + " --out " + tiny + "/again --quiet 2> " + outDir("tiny-disk.err"))
            .c_str());
    ASSERT_TRUE(WIFEXITED(full));
    EXPECT_EQ(WEXITSTATUS(full), cli::Internal);
    EXPECT_NE(readFile(outDir("tiny-disk.err")).find("not even 32 KiB can be written there"), std::string::npos)
        << readFile(outDir("tiny-disk.err"));
    EXPECT_FALSE(fs::exists(tiny + "/again/points.csv"));
    // A picture onto the full disk: our one line with the reason, no libpng lines, no file.
    const int png = std::system(
        (bin + " render " + scene("fig2a-reconstruction") + " --png " + tiny + "/a.png 2> " + outDir("tiny-disk.err"))
            .c_str());
    ASSERT_TRUE(WIFEXITED(png));
    EXPECT_EQ(WEXITSTATUS(png), cli::Internal);
    const std::string pngErr = readFile(outDir("tiny-disk.err"));
    EXPECT_NE(pngErr.find("No space left on device"), std::string::npos) << pngErr;
    EXPECT_EQ(pngErr.find("libpng"), std::string::npos) << pngErr;
    EXPECT_FALSE(fs::exists(tiny + "/a.png"));
    EXPECT_FALSE(fs::exists(tiny + "/a.png.tmp"));
    std::system(("umount " + tiny).c_str());
  } else {
    std::cerr << "no tmpfs could be mounted here (not root?): the real full-disk half is skipped\n";
  }
  // Under the limit as a shell sets it, SIGXFSZ at its default (issue 23, item 16): ancf itself
  // ignores the signal, so that the write fails with EFBIG rather than the program dying by it
  // (exit 153). A trap in the shell, or an ignored signal inherited from here, would hide that:
  // neither is set.
  std::signal(SIGXFSZ, SIG_DFL);
  const std::string d = outDir("file-size-limit");
  fs::remove_all(d);
  const int status = std::system(("bash -c 'ulimit -f 48; exec " + bin + " run " + scene("pendulum-1element") +
                                  " --out " + d + " --quiet' 2> " + outDir("file-size-limit.err"))
                                     .c_str());
  expectCleanOutputFailure(status, d, "File too large");
  EXPECT_LE(fs::file_size(d + "/energy.csv"), 48u * 1024);
  // Another command: a picture past the limit (a 1 KiB limit, a PNG of tens of KiB).
  const std::string png = outDir("file-size-limit.png");
  const int render = std::system(("bash -c 'ulimit -f 1; exec " + bin + " render " + scene("fig2a-reconstruction") +
                                  " --png " + png + "' 2> " + outDir("file-size-limit.err"))
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(render)) << "killed by signal " << WTERMSIG(render);
  EXPECT_EQ(WEXITSTATUS(render), cli::Internal);
  EXPECT_NE(readFile(outDir("file-size-limit.err")).find("File too large"), std::string::npos)
      << readFile(outDir("file-size-limit.err"));
  EXPECT_FALSE(fs::exists(png));
}

// Numeric options are the whole text, finite, in range: "abc" is not 0, "64x64junk" not 64x64.
TEST(Cli, RenderRefusesNumbersThatAreNotNumbers) {
  const std::string png = outDir("never.png");
  for (const std::vector<std::string>& opt : {std::vector<std::string>{"--time", "abc"},
                                              {"--time", "-1"},
                                              {"--zeta", "abc"},
                                              {"--zeta", "0.25x"},
                                              {"--size", "64x64junk"},
                                              {"--size", "x64"},
                                              {"--range", "0,x"},
                                              {"--range", "0,1,2"},
                                              {"--fps", "30fps"},
                                              {"--thickness", "nan"},
                                              {"--sampling", "8.5"},
                                              {"--view", "0,1,0,1,0"},
                                              {"--strobe", "1e1"}}) {
    std::vector<std::string> args = {"render", scene("fig2a-reconstruction"), "--png", png};
    args.insert(args.end(), opt.begin(), opt.end());
    const Result r = ancfCli(args);
    EXPECT_EQ(r.code, cli::Usage) << opt[0] << " " << opt[1] << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_EQ(ancfCli({"run", scene("pendulum-1element"), "--checkpoint-every", "1e400"}).code, cli::Usage);
}

// Never write over the input: a scene named summary.json run into its own folder is refused.
TEST(Cli, TheOutputNeverOverwritesTheScene) {
  const std::string d = outDir("self");
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  std::filesystem::copy_file(scene("fig2a-reconstruction"), d + "/summary.json");
  const std::string before = readFile(d + "/summary.json");
  const Result r = ancfCli({"run", d + "/summary.json", "--out", d, "--quiet"});
  EXPECT_EQ(r.code, cli::Usage);
  EXPECT_NE(r.err.find("would overwrite the scene"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(d + "/summary.json"), before);
}

// Nothing non-finite leaves with exit 0: an element of 1e-300 m overflows, and says so.
TEST(Cli, EvalThatOverflowsFailsInsteadOfPrintingNull) {
  Json req = flatRequest({"energy", "force"});
  req["element"]["a"] = 1e-300;
  req["element"]["b"] = 1e-300;
  Json e = Json::array();
  for (int j = 0; j < 4; ++j)
    for (double v :
         {j == 1 || j == 2 ? 1e-300 : 0.0, j >= 2 ? 1e-300 : 0.0, 0.0, 1.1, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0})
      e.push_back(v);
  req["e"] = e;
  const Result r = ancfCli({"eval", "-"}, req.dump());
  EXPECT_EQ(r.code, cli::AnalysisFailed) << r.out;
  EXPECT_EQ(r.out.find("null"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("overflowed to Inf or NaN"), std::string::npos) << r.err;
}

// Messages that said the wrong thing: a folder given as the scene, an option without its value.
TEST(Cli, MessagesSayWhatIsWrong) {
  const Result folder = ancfCli({"validate", std::string(ANCF_SOURCE_DIR) + "/scenes"});
  EXPECT_EQ(folder.code, cli::BadScene);
  EXPECT_NE(folder.err.find("is a folder, not a scene file"), std::string::npos) << folder.err;
  const Result out = ancfCli({"run", scene("pendulum-1element"), "--out"});
  EXPECT_EQ(out.code, cli::Usage);
  EXPECT_NE(out.err.find("--out needs a value"), std::string::npos) << out.err;
  // The next option is not a value: `--vtk --quiet` once wrote a folder named "--quiet".
  const Result vtk = ancfCli({"run", scene("pendulum-1element"), "--vtk", "--quiet"});
  EXPECT_EQ(vtk.code, cli::Usage);
  EXPECT_NE(vtk.err.find("--vtk needs a value"), std::string::npos) << vtk.err;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"study", scene("pendulum-1element"), "--out", "--sweep", "analysis.dt=1e-3"},
        std::vector<std::string>{"modes", scene("cantilever-plate-modes"), "--out", "--count", "2"},
        std::vector<std::string>{"render", scene("fig2a-reconstruction"), "--png", "--quiet"}}) {
    const Result r = ancfCli(args);
    EXPECT_EQ(r.code, cli::Usage) << args[0] << ": " << r.err;
  }
  const Result nu = ancfCli({"validate", scene("pendulum-1element"), "--set", "material.nu=0.5"});
  EXPECT_NE(nu.err.find("expected a number in [0, 0.5), got 0.5"), std::string::npos) << nu.err;
}

// A multibody scene's bodies in a strobe picture and in the VTK series (bodies_NNNNN.vtp, each
// listed in the folder's manifest and in run.pvd as part 2; a plate-only series has none).
TEST(Cli, MultibodyStrobeAndVtkSeriesCarryTheBodies) {
  namespace fs = std::filesystem;
  const std::string png = outDir("rigid-pendulum-strobe.png");
  const Result st = ancfCli({"render", scene("rigid-pendulum"), "--png", png, "--strobe", "3", "--size", "160x120",
                             "--camera", "front", "--set", "analysis.t_end=0.6"});
  ASSERT_EQ(st.code, 0) << st.err;
  EXPECT_NE(st.out.find("3 configurations from t = 0 to 0.6 s"), std::string::npos) << st.out;
  EXPECT_TRUE(fs::exists(png));
  const std::string out = outDir("rigid-pendulum-vtk"), vtk = out + "/vtk";
  fs::remove_all(out);
  const Result r =
      ancfCli({"run", scene("rigid-pendulum"), "--out", out, "--vtk", vtk, "--quiet", "--set", "analysis.t_end=0.02"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string manifest = readFile(vtk + "/.ancf-manifest"), pvd = readFile(vtk + "/run.pvd");
  for (const char* f : {"bodies_00000.vtp", "bodies_00001.vtp", "bodies_00002.vtp"}) {
    EXPECT_TRUE(fs::exists(vtk + "/" + f)) << f;
    EXPECT_NE(manifest.find(f), std::string::npos) << f << " not in the manifest:\n" << manifest;
    EXPECT_NE(pvd.find(std::string("part=\"2\" file=\"") + f), std::string::npos) << f;
  }
  EXPECT_FALSE(fs::exists(vtk + "/bodies_00003.vtp"));
  const std::string plain = outDir("pendulum-vtk-plain");
  fs::remove_all(plain);
  ASSERT_EQ(
      ancfCli({"run", scene("pendulum-1element"), "--vtk", plain, "--quiet", "--set", "analysis.t_end=0.01"}).code, 0);
  EXPECT_FALSE(fs::exists(plain + "/bodies_00000.vtp"));
  EXPECT_TRUE(fs::exists(plain + "/surface_00000.vtp"));
}

// Files read without bound (issue 23, item 15): a scene, a checkpoint or an eval request that is
// /dev/zero (or a link to it, as the GUI's File > Open meets it: the same loadSceneFile) or a
// file of gigabytes is refused with a sentence, reading at most 256 MiB, instead of growing
// until std::bad_alloc.
TEST(Cli, EndlessOrHugeFilesAreRefusedWithASentence) {
  namespace fs = std::filesystem;
  const std::string d = outDir("endless");
  fs::remove_all(d);
  fs::create_directories(d + "/run");
  fs::create_symlink("/dev/zero", d + "/zero.json");
  { std::ofstream huge(d + "/huge.json"); }
  fs::resize_file(d + "/huge.json", std::uintmax_t(5) << 30);  // sparse: no disk used
  for (const std::string& f : {std::string("/dev/zero"), d + "/zero.json", d + "/huge.json"}) {
    try {
      loadSceneFile(f);
      ADD_FAILURE() << f << " was read";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("is larger than 256 MiB, more than a scene can be"), std::string::npos)
          << e.what();
    }
    const Result v = ancfCli({"validate", f});
    EXPECT_EQ(v.code, cli::BadScene) << v.err;
    EXPECT_NE(v.err.find("larger than 256 MiB"), std::string::npos) << v.err;
    const Result e = ancfCli({"eval", f});
    EXPECT_EQ(e.code, cli::BadScene) << e.err;
    EXPECT_NE(e.err.find("larger than 256 MiB, more than a request can be"), std::string::npos) << e.err;
  }
  // A checkpoint is a file ancf wrote: a device is refused before a byte is read, a regular file
  // past 4 GiB before it is read.
  fs::create_symlink("/dev/zero", d + "/run/checkpoint.json");
  const Result r = ancfCli({"run", "--resume", d + "/run"});
  EXPECT_EQ(r.code, cli::BadScene) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  fs::remove(d + "/run/checkpoint.json");
  fs::rename(d + "/huge.json", d + "/run/checkpoint.json");
  const Result h = ancfCli({"run", "--resume", d + "/run"});
  EXPECT_EQ(h.code, cli::BadScene) << h.err;
  EXPECT_NE(h.err.find("is larger than 4096 MiB, more than a checkpoint can be"), std::string::npos) << h.err;
  fs::remove_all(d);
}

// Absurd step counts are said up front, and a slow pace once, terminal or not.
TEST(Cli, AbsurdRunsAreWarnedAbout) {
  const Scene sc = loadSceneFile(scene("pendulum-1element"), {"analysis.dt=1e-9", "analysis.t_end=100"});
  std::ostringstream err;
  cli::PaceWarning pace(err, 0.0, 0.0);  // every projection is "too long" here
  Simulation sim(sc);
  sim.addObserver(pace);
  for (int i = 0; i < 8; ++i) sim.advance();
  const std::string w = err.str();
  EXPECT_NE(w.find("warning: t_end/dt asks for 1e+11 steps (dt = 1e-09 s)"), std::string::npos) << w;
  EXPECT_NE(w.find("warning: at its pace so far"), std::string::npos) << w;
  EXPECT_EQ(w.find("at its pace so far", w.find("at its pace so far") + 1), std::string::npos) << "warned twice: " << w;
  std::ostringstream quiet;
  cli::PaceWarning normal(quiet);
  const Scene ok = loadSceneFile(scene("pendulum-1element"), {"analysis.t_end=0.01"});
  Simulation s2(ok);
  s2.addObserver(normal);
  s2.run();
  EXPECT_EQ(quiet.str(), "");
  // An adaptive run (issue 23, item 20): the count from its initial step (2 s / 5e-4 s = 4000),
  // not from dt_min (dt / 1e4: "asks for 4e+07 steps" on every adaptive run before).
  std::ostringstream adaptive;
  cli::PaceWarning upFront(adaptive);
  const Scene adaptiveScene = loadSceneFile(scene("pendulum-1element"), {"analysis.adaptive=true"});
  Simulation s3(adaptiveScene);
  upFront.started(s3);
  EXPECT_EQ(adaptive.str(), "");
  std::ostringstream tiny;
  cli::PaceWarning tinyStart(tiny);
  const Scene tinyScene = loadSceneFile(scene("pendulum-1element"), {"analysis.adaptive=true", "analysis.dt=1e-9"});
  Simulation s4(tinyScene);
  tinyStart.started(s4);
  EXPECT_NE(tiny.str().find("asks for 2e+09 steps (dt = 1e-09 s, the initial adaptive step)"), std::string::npos)
      << tiny.str();
}

// docs/cli.md is generated from the option tables (`ancf help --markdown`) and kept identical.
TEST(Cli, CommandReferenceMatchesDocs) {
  const Result r = ancfCli({"help", "--markdown"});
  ASSERT_EQ(r.code, cli::Ok) << r.err;
  const std::string doc = readFile(std::string(ANCF_SOURCE_DIR) + "/docs/cli.md");
  if (doc != r.out) {
    const std::string fresh = std::string(ANCF_BINARY_DIR) + "/cli.md";
    std::ofstream(fresh) << r.out;
    FAIL() << "docs/cli.md is out of date; the current text is in " << fresh
           << " (regenerate with: build/app/ancf help --markdown > docs/cli.md)";
  }
  // Each command's --help names every option of its table.
  for (const cli::CommandSpec* spec :
       {&cli::renderSpec(), &cli::modesSpec(), &cli::plotSpec(), &cli::studySpec(), &cli::guiSpec()})
    for (const cli::OptionSpec& o : spec->options)
      EXPECT_NE(cli::commandHelp(*spec).find(o.name), std::string::npos) << spec->program << " " << o.name;
  for (const char* c : {"run", "validate"}) {
    const std::string help = ancfCli({c, "--help"}).out;
    EXPECT_NE(help.find("--set"), std::string::npos) << c;
  }
}

// The tables drive the parsing: an unknown option is refused with the nearest name, in every
// command and in ancf-gui (which took `--foo` for a scene path before).
TEST(Cli, UnknownOptionsAreRefusedWithDidYouMean) {
  const Result run = ancfCli({"run", scene("pendulum-1element"), "--plot"});
  EXPECT_EQ(run.code, cli::Usage);
  EXPECT_NE(run.err.find("ancf run: unknown option --plot; did you mean --plots?"), std::string::npos) << run.err;
  const Result render = ancfCli({"render", scene("fig2a-reconstruction"), "--png", "x.png", "--feild", "G"});
  EXPECT_EQ(render.code, cli::Usage);
  EXPECT_NE(render.err.find("did you mean --field?"), std::string::npos) << render.err;
  const Result eq = ancfCli({"validate", scene("pendulum-1element"), "--set=material.E=-1"});
  EXPECT_EQ(eq.code, cli::BadScene) << eq.err;
  cli::ParsedArgs p;
  std::ostringstream err;
  EXPECT_FALSE(cli::parseArgs(cli::guiSpec(), {"--foo", "scene.json"}, 0, p, err));
  EXPECT_NE(err.str().find("ancf-gui: unknown option --foo"), std::string::npos) << err.str();
  cli::ParsedArgs q;
  EXPECT_TRUE(cli::parseArgs(cli::guiSpec(), {"scene.json", "--set", "analysis.dt=1e-3"}, 0, q, err));
  EXPECT_EQ(q.positionals, std::vector<std::string>{"scene.json"});
  EXPECT_EQ(q.all("--set"), std::vector<std::string>{"analysis.dt=1e-3"});
}

// Issue 23, items 10, 11 and 21 through the command: a folder as --reference is refused (exit 2)
// before any case runs; a study of more cases than kStudyCaseLimit says its count and is refused
// without --yes; a sweep of a material gets no guessed reference: stderr and study.md say so,
// exit 3.
TEST(Cli, StudiesSayTheirCountAndRefuseAnUnsoundReference) {
  const std::string d = outDir("study-sound");
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d + "/folder");
  Result r = ancfCli({"study", scene("pendulum-1element"), "--out", d + "/a", "--quiet", "--sweep",
                      "analysis.dt=1e-3,2e-3", "--reference", d + "/folder"});
  EXPECT_EQ(r.code, cli::BadScene) << r.err;
  EXPECT_NE(r.err.find("not a file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/a/cases"));
  std::string dts = "analysis.dt=", nus = "material.nu=";
  for (int i = 1; i <= 101; ++i) dts += (i > 1 ? "," : "") + std::to_string(i) + "e-5";
  for (int i = 1; i <= 100; ++i) nus += (i > 1 ? "," : "") + std::to_string(i) + "e-3";
  r = ancfCli({"study", scene("pendulum-1element"), "--out", d + "/b", "--sweep", dts, "--sweep", nus});
  EXPECT_EQ(r.code, cli::Usage) << r.err;
  EXPECT_NE(r.err.find("10100 cases (101 x 100), more than 10000: give --yes"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/b"));
  r = ancfCli({"study", scene("pendulum-1element"), "--out", d + "/c", "--set", "analysis.t_end=0.01", "--sweep",
               "material.E=1e5,2e5"});
  EXPECT_EQ(r.code, cli::AnalysisFailed) << r.err;
  EXPECT_NE(r.err.find("study: 2 cases (2); validating them"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no automatic reference: --sweep material.E changes the problem"), std::string::npos) << r.err;
  EXPECT_NE(readFile(d + "/c/study.md").find("none, no errors computed"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(d + "/c/reference"));
}
