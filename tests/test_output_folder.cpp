// One run or study per folder (core/run/OutputFolder, docs/reliability.md): a new run into a
// used folder removes exactly the previous run's files (a stale checkpoint, plots/, VTK steps
// beyond the new series, a bigger study's cases); files that no manifest names are not mixed
// with; a resume onto another run's files is refused; two studies cannot share a folder; no
// command writes over its input; a signal during a study leaves complete tables; an error on
// rank 0 alone ends every MPI rank. Through the command line, as a user meets them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "Cli.hpp"
#include "OutputLock.hpp"
#include "SceneSpec.hpp"
#include "CliHelpers.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using ancf::test::readFile;
namespace fs = std::filesystem;

namespace {

using Result = ancf::test::CliResult;
using ancf::test::ancfCli;

std::string scene(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }
/// A fresh folder of this test's own.
std::string freshDir(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/folder/" + t->name() + "/" + name;
  fs::remove_all(d);
  return d;
}

int lines(const std::string& path) {
  std::istringstream in(readFile(path));
  int n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

int filesNamed(const std::string& dir, const std::string& prefix) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  return n;
}

}  // namespace

// Issue 23, items 1 and 13: a run without --checkpoint-every, --plots or the longer VTK series
// into a used folder keeps nothing of the earlier run, so `run --resume` finds no stale
// checkpoint to mix into the new files.
TEST(OutputFolder, ANewRunRemovesThePreviousRunsFiles) {
  const std::string d = freshDir("out"), v = freshDir("vtk");
  const Result first = ancfCli({"run", scene("pendulum-1element"), "--out", d, "--vtk", v, "--plots", "--quiet",
                                "--checkpoint-every", "0.02", "--set", "analysis.t_end=0.05"});
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_TRUE(fs::exists(d + "/checkpoint.json"));
  ASSERT_TRUE(fs::exists(d + "/plots/energy.png"));
  ASSERT_EQ(filesNamed(v, "surface_"), 11);
  const Result second = ancfCli({"run", scene("pendulum-1element"), "--out", d, "--vtk", v, "--quiet", "--set",
                                 "analysis.t_end=0.02", "--set", "material.E=2e7"});
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_FALSE(fs::exists(d + "/checkpoint.json"));
  EXPECT_FALSE(fs::exists(d + "/plots"));
  EXPECT_EQ(filesNamed(v, "surface_"), 5);  // t = 0, 0.005, …, 0.02
  EXPECT_EQ(filesNamed(v, "nodes_"), 5);
  EXPECT_EQ(lines(d + "/points.csv"), 6);
  const Result resumed = ancfCli({"run", "--resume", d, "--quiet"});
  EXPECT_EQ(resumed.code, cli::BadScene);
  EXPECT_NE(resumed.err.find("no checkpoint there"), std::string::npos) << resumed.err;
  EXPECT_EQ(lines(d + "/points.csv"), 6);  // the new run's files untouched
  const std::string manifest = readFile(d + "/.ancf-manifest");
  EXPECT_EQ(manifest.rfind("# ancf manifest 1\n# run ", 0), 0u) << manifest;
  EXPECT_NE(manifest.find("\npoints.csv\n"), std::string::npos) << manifest;
  EXPECT_NE(readFile(v + "/.ancf-manifest").find("\nsurface_00004.vtp\n"), std::string::npos);
}

// Item 1, the resume side: a checkpoint that is not the folder's run (copied from another run's
// folder, taken after fewer rows than the folder's files hold, so that the row check passes and
// the files were cut back and continued with the other run's rows) is refused with a sentence,
// and the folder's files stay as they were.
TEST(OutputFolder, AResumeOntoAnotherRunsFilesIsRefused) {
  const std::string a = freshDir("a"), b = freshDir("b");
  for (const std::string& d : {a, b}) {
    const Result r = ancfCli({"run", scene("pendulum-1element"), "--out", d, "--quiet", "--checkpoint-every", "0.02",
                              "--set", "analysis.t_end=" + std::string(d == a ? "0.02" : "0.04")});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  fs::copy_file(a + "/checkpoint.json", b + "/checkpoint.json", fs::copy_options::overwrite_existing);
  const std::string before = readFile(b + "/points.csv");
  const Result r = ancfCli({"run", "--resume", b, "--set", "analysis.t_end=0.06", "--quiet"});
  EXPECT_EQ(r.code, cli::BadScene) << r.err;
  EXPECT_NE(r.err.find("a stale checkpoint of another run"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(b + "/points.csv"), before);
  // Its own checkpoint resumes.
  EXPECT_EQ(ancfCli({"run", "--resume", a, "--set", "analysis.t_end=0.06", "--quiet"}).code, 0);
  EXPECT_EQ(lines(a + "/points.csv"), 14);
}

// Files of the kinds a run writes that no manifest names (an older ancf's run, or put there by
// hand) are not mixed with: the run is refused and they stay.
TEST(OutputFolder, FilesThatNoManifestNamesAreNotMixedWith) {
  const std::string d = freshDir("old");
  fs::create_directories(d);
  std::ofstream(d + "/checkpoint.json") << "{}";
  std::ofstream(d + "/points.csv") << "t,H_x,H_y,H_z\n0,1,2,3\n";
  std::ofstream(d + "/notes.txt") << "mine";
  const Result r = ancfCli({"run", scene("fig2a-reconstruction"), "--out", d, "--quiet"});
  EXPECT_EQ(r.code, cli::Internal);
  EXPECT_NE(r.err.find("holds points.csv, checkpoint.json, which no manifest of an ancf run there names"), std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(d + "/checkpoint.json"), "{}");
  EXPECT_FALSE(fs::exists(d + "/summary.json"));
  fs::remove(d + "/checkpoint.json");
  fs::remove(d + "/points.csv");
  ASSERT_EQ(ancfCli({"run", scene("fig2a-reconstruction"), "--out", d, "--quiet"}).code, 0);
  EXPECT_EQ(readFile(d + "/notes.txt"), "mine");  // not of a run's kinds: left alone
}

// Item 13 for `ancf modes --out`: fewer modes into the same folder leave no shape of the earlier.
TEST(OutputFolder, FewerModesIntoAUsedFolderLeaveNoEarlierShape) {
  const std::string d = freshDir("modes");
  ASSERT_EQ(ancfCli({"modes", scene("cantilever-plate-modes"), "--count", "4", "--out", d}).code, 0);
  ASSERT_EQ(filesNamed(d, "surface_"), 4);
  ASSERT_EQ(ancfCli({"modes", scene("cantilever-plate-modes"), "--count", "2", "--out", d}).code, 0);
  EXPECT_EQ(filesNamed(d, "surface_"), 2);
  EXPECT_FALSE(fs::exists(d + "/surface_00003.vtp"));
}

// Items 2 and 12: a study into a folder another run holds is refused; a smaller study into a
// used folder keeps none of the bigger one's cases.
TEST(OutputFolder, StudiesOwnTheirFolder) {
  const std::string d = freshDir("study");
  const std::vector<std::string> common = {"study", scene("pendulum-1element"), "--out",       d,     "--quiet",
                                           "--set", "analysis.t_end=0.02",      "--reference", "auto"};
  std::vector<std::string> three = common, two = common;
  three.insert(three.end(), {"--sweep", "analysis.dt=2e-3,1e-3,5e-4"});
  two.insert(two.end(), {"--sweep", "analysis.dt=2e-3,1e-3"});
  {
    OutputLock other(d, "study of another scene");  // a study in progress
    const Result r = ancfCli(three);
    EXPECT_EQ(r.code, cli::Internal) << r.err;
    EXPECT_NE(r.err.find("is in use by another run"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d + "/cases"));
  }
  ASSERT_EQ(ancfCli(three).code, 0);
  ASSERT_TRUE(fs::exists(d + "/cases/002/points.csv"));
  const Result r = ancfCli(two);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d + "/cases/001/points.csv"));
  EXPECT_FALSE(fs::exists(d + "/cases/002"));
  EXPECT_EQ(lines(d + "/study.csv"), 3);
}

// Item 5: no command writes over its input (`run` refused this already; now every command).
TEST(OutputFolder, NoOutputOverwritesAnInput) {
  const std::string d = freshDir("inputs");
  fs::create_directories(d + "/plots");
  const std::string s = d + "/scene.json";
  fs::copy_file(scene("fig2a-reconstruction"), s);
  const std::string text = readFile(s);
  auto refused = [&](const std::vector<std::string>& args, const std::string& victim) {
    const Result r = ancfCli(args);
    EXPECT_EQ(r.code, cli::Usage) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("would overwrite the"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(victim), text) << victim;
  };
  refused({"render", s, "--png", s, "--size", "64x64"}, s);
  for (const char* name : {"points.csv", "summary.json", "plots/energy.csv", "run.pvd", "surface_00000.vtp"}) {
    const std::string copy = d + "/" + name;
    fs::copy_file(s, copy, fs::copy_options::overwrite_existing);
    if (std::string(name).find(".vtp") == std::string::npos && std::string(name) != "run.pvd") {
      refused({"render", copy, "--png", d + "/x.png", "--size", "64x64", "--out", d}, copy);
      refused({"run", copy, "--out", d, "--plots", "--quiet"}, copy);
    } else {
      refused({"run", copy, "--out", d + "/run", "--vtk", d, "--quiet"}, copy);
      refused({"modes", copy, "--count", "1", "--out", d}, copy);
    }
    fs::remove(copy);
  }
  std::ofstream(d + "/data.csv") << "x,y\n0,1\n1,2\n";
  const std::string data = readFile(d + "/data.csv");
  const Result plot = ancfCli({"plot", d + "/data.csv", "--png", d + "/data.csv"});
  EXPECT_EQ(plot.code, cli::Usage) << plot.err;
  EXPECT_EQ(readFile(d + "/data.csv"), data);
}

// Item 6: SIGTERM during `ancf study` stops the running case (its summary says "stopped"), runs
// no further case, and leaves study.csv and study.md complete, no .ancf-reserve; exit 143.
TEST(OutputFolder, SigtermDuringAStudyLeavesCompleteTables) {
  const std::string bin = std::string(ANCF_BINARY_DIR) + "/app/ancf";
  const std::string d = freshDir("study"), log = freshDir("log");
  fs::create_directories(log);
  const std::string ref = d + "-ref.csv";
  std::ofstream(ref) << "t,H_x,H_y,H_z\n0,0,0,0\n";
  const std::string run = "bash -c '" + bin + " study " + scene("pendulum-1element") + " --out " + d +
                          " --quiet --reference " + ref +
                          " --sweep analysis.dt=1e-4,2e-4,4e-4 --set analysis.t_end=20 > " + log +
                          "/out 2>&1 & echo $! > " + log + "/pid; wait $!; echo $? > " + log + "/rc' &";
  ASSERT_EQ(std::system(run.c_str()), 0);
  for (int i = 0; i < 600 && !fs::exists(d + "/cases/000/points.csv"); ++i) std::system("sleep 0.05");
  ASSERT_TRUE(fs::exists(d + "/cases/000/points.csv")) << readFile(log + "/out");
  std::system("sleep 0.3");
  const std::string pid = readFile(log + "/pid");
  ASSERT_EQ(std::system(("kill -TERM " + pid.substr(0, pid.find('\n'))).c_str()), 0) << "the study ended first";
  for (int i = 0; i < 600 && !fs::exists(log + "/rc"); ++i) std::system("sleep 0.05");
  std::system("sleep 0.1");
  EXPECT_EQ(readFile(log + "/rc"), "143\n") << readFile(log + "/out");
  EXPECT_NE(readFile(log + "/out").find("stopped by signal 15"), std::string::npos) << readFile(log + "/out");
  EXPECT_EQ(lines(d + "/study.csv"), 4);
  EXPECT_NE(readFile(d + "/study.csv").find(",stopped,"), std::string::npos) << readFile(d + "/study.csv");
  EXPECT_NE(readFile(d + "/study.md").find("not run: the study was stopped first"), std::string::npos);
  EXPECT_EQ(Json::parse(readFile(d + "/cases/000/summary.json"))["status"], "stopped");
  EXPECT_EQ(filesNamed(d, ".ancf-reserve"), 0);
}
