// The command line's messages and exit codes where the first ones misled (issue 23, item 17;
// VTK's log lines, item 18): what is wrong is said in a sentence that names it, a malformed
// option is a usage error (exit 1), and a FIFO is never waited on. Runs the real binary where
// the process boundary matters (a FIFO that would block, VTK writing on the process's stderr).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "AtomicFile.hpp"
#include "Cli.hpp"
#include "Scene.hpp"
#include "Study.hpp"
#include "CliHelpers.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using ancf::test::readFile;
namespace fs = std::filesystem;

namespace {

using Result = ancf::test::CliResult;
using ancf::test::ancfCli;

/// The binary run by the shell: its exit status (124 where `timeout` ended it) and its stderr.
Result ancfBinary(const std::string& args, const std::string& dir) {
  const std::string log = dir + "/binary.log";
  const std::string cmd = "timeout 20 env -u DISPLAY " + std::string(ANCF_BINARY_DIR) + "/app/ancf " + args + " > " +
                          dir + "/binary.out 2> " + log;
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(dir + "/binary.out"), readFile(log)};
}

std::string scene(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

std::string freshDir(const std::string& name) {
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/messages-" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::vector<std::string> kShort = {"--set", "analysis.t_end=0.01", "--quiet"};

std::vector<std::string> runArgs(const std::string& out, std::vector<std::string> more = {}) {
  std::vector<std::string> a = {"run", scene("pendulum-1element"), "--out", out};
  a.insert(a.end(), kShort.begin(), kShort.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

// A points.csv or checkpoint.json that is a folder is called a folder; a dangling --out link is
// called a link to nothing (before: "cannot write into DIR", "has 0 complete rows", "File exists").
TEST(CliMessages, FoldersAndDanglingLinksWhereFilesBelongAreSaidSo) {
  const std::string d = freshDir("folders");
  ASSERT_EQ(ancfCli(runArgs(d + "/a")).code, 0);
  fs::remove(d + "/a/points.csv");
  fs::create_directories(d + "/a/points.csv/x");
  const Result r = ancfCli(runArgs(d + "/a"));
  EXPECT_EQ(r.code, cli::Internal) << r.err;
  EXPECT_NE(r.err.find(d + "/a/points.csv: it is a folder, not a file"), std::string::npos) << r.err;

  ASSERT_EQ(ancfCli(runArgs(d + "/b", {"--checkpoint-every", "0.005"})).code, 0);
  fs::remove(d + "/b/points.csv");
  fs::create_directories(d + "/b/points.csv");
  const Result p = ancfCli({"run", "--resume", d + "/b"});
  EXPECT_NE(p.code, 0);
  EXPECT_NE(p.err.find("points.csv is a folder, not the CSV file"), std::string::npos) << p.err;
  EXPECT_EQ(p.err.find("complete rows"), std::string::npos) << p.err;

  ASSERT_EQ(ancfCli(runArgs(d + "/c", {"--checkpoint-every", "0.005"})).code, 0);
  fs::remove(d + "/c/checkpoint.json");
  fs::create_directories(d + "/c/checkpoint.json");
  const Result c = ancfCli({"run", "--resume", d + "/c"});
  EXPECT_EQ(c.code, cli::BadScene);
  EXPECT_NE(c.err.find("checkpoint.json: not a checkpoint: it is a folder"), std::string::npos) << c.err;

  fs::create_symlink(d + "/nowhere/run", d + "/dangling");
  const Result l = ancfCli(runArgs(d + "/dangling"));
  EXPECT_EQ(l.code, cli::Internal);
  EXPECT_NE(l.err.find("dangling: it is a link to " + d + "/nowhere/run, which does not exist"), std::string::npos)
      << l.err;
  EXPECT_EQ(l.err.find("File exists"), std::string::npos) << l.err;
  fs::remove_all(d);
}

// A malformed option is a usage error (exit 1), said before anything runs: a movie that is not
// .mp4 or .ogv (before: exit 4 after the whole run), a --sweep without KEY=VALUES (before: exit 2).
TEST(CliMessages, MalformedMoviesAndSweepsAreUsageErrors) {
  const std::string d = freshDir("usage");
  const Result avi =
      ancfCli({"render", scene("pendulum-1element"), "--movie", d + "/x.avi", "--set", "analysis.t_end=0.01"});
  EXPECT_EQ(avi.code, cli::Usage) << avi.err;
  EXPECT_NE(avi.err.find("--movie writes FILE.mp4 or FILE.ogv, not \".avi\""), std::string::npos) << avi.err;
  const Result odd = ancfCli({"render", scene("pendulum-1element"), "--movie", d + "/x.mp4", "--size", "321x200"});
  EXPECT_EQ(odd.code, cli::Usage) << odd.err;
  for (const std::string& sweep : {std::string("analysis.dt"), std::string("=1,2"), std::string("analysis.dt=1,,2"),
                                   std::string("analysis.dt=1,1")}) {
    const Result s = ancfCli({"study", scene("pendulum-1element"), "--sweep", sweep, "--out", d + "/s", "--quiet"});
    EXPECT_EQ(s.code, cli::Usage) << sweep << ": " << s.err;
    EXPECT_NE(s.err.find("ancf study: --sweep"), std::string::npos) << s.err;
  }
  const Result twice = ancfCli({"study", scene("pendulum-1element"), "--sweep", "analysis.dt=1e-3,2e-3", "--sweep",
                                "analysis.dt=5e-4", "--out", d + "/s", "--quiet"});
  EXPECT_EQ(twice.code, cli::Usage) << twice.err;
  EXPECT_NE(twice.err.find("--sweep analysis.dt is given twice"), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(d + "/s"));
  fs::remove_all(d);
}

// An eval request's problem of the whole document is the request's, not "(scene)".
TEST(CliMessages, AnEvalRequestIsCalledARequest) {
  for (const std::string& text : {std::string("[1, 2]"), std::string("{\"element\": "), std::string("7")}) {
    const Result r = ancfCli({"eval", "-"}, text);
    EXPECT_EQ(r.code, cli::BadScene) << text;
    EXPECT_NE(r.err.find("(request): "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("(scene)"), std::string::npos) << r.err;
  }
}

// CRLF line ends and subnormal numbers are numbers, in `ancf plot` and in a study's reference
// (before: "expected N finite numbers" and "not a number").
TEST(CliMessages, CrlfLineEndsAndSubnormalNumbersAreNumbers) {
  const std::string d = freshDir("crlf");
  {
    std::ofstream f(d + "/data.csv", std::ios::binary);
    f << "t,a,b\r\n0,1,4.9e-324\r\n0.5,2,2.2e-310\r\n1,3,-1e-320\r\n";
  }
  const Result r = ancfCli({"plot", d + "/data.csv", "--png", d + "/data.png"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d + "/data.png"));
  {
    std::ofstream f(d + "/bad.csv", std::ios::binary);
    f << "t,a\n0,1\n1,x\n";
  }
  const Result bad = ancfCli({"plot", d + "/bad.csv", "--png", d + "/bad.png"});
  EXPECT_EQ(bad.code, cli::BadScene);
  EXPECT_NE(bad.err.find("line 3, column a: \"x\" is not a finite number"), std::string::npos) << bad.err;
  const PointHistory h = parsePointHistory("t,P_x,P_y,P_z\r\n0,1,2,4.9e-324\r\n0.1,1,2,3\r\n", "ref");
  ASSERT_EQ(h.columns.size(), 3u);
  EXPECT_EQ(h.columns[2], "P_z");
  ASSERT_EQ(h.rows.size(), 2u);
  EXPECT_EQ(h.rows[0][2], 4.9e-324);
  EXPECT_THROW(parsePointHistory("t,P_x\n0,1e400\n", "ref"), SceneError);  // overflow stays refused
  fs::remove_all(d);
}

// A moment load about the plate's normal (its axis along the fibre r_z at t = 0) is a bad scene
// said by validate with its JSON path (before: validate said "fine", the run failed at t = 0).
TEST(CliMessages, AMomentAboutTheNormalIsABadScene) {
  const Result v = ancfCli({"validate", scene("sze-cantilever-moment"), "--set", "loads[0].moment=[0,0,5]"});
  EXPECT_EQ(v.code, cli::BadScene) << v.out << v.err;
  EXPECT_NE(v.err.find("loads[0].moment: lies along the fibre r_z of element 63's edge at t = 0"), std::string::npos)
      << v.err;
  // Tilted 45 degrees out of the plane it is a moment load (its in-plane part bends), and valid.
  EXPECT_EQ(ancfCli({"validate", scene("sze-cantilever-moment"), "--set", "loads[0].moment=[0,-5,5]"}).code, 0);
  EXPECT_EQ(ancfCli({"validate", scene("sze-cantilever-moment")}).code, 0);
}

// A FIFO without a writer is refused at once (before: std::ifstream waited for a writer forever);
// one with a writer (a shell's <(...)) is read.
TEST(CliMessages, AFifoIsReadOrRefusedButNeverWaitedOn) {
  const std::string d = freshDir("fifo");
  ASSERT_EQ(mkfifo((d + "/scene.json").c_str(), 0644), 0);
  for (const std::string& cmd : {std::string("validate"), std::string("eval"), std::string("run")}) {
    const Result r = ancfBinary(cmd + " " + d + "/scene.json" + (cmd == "run" ? " --quiet" : ""), d);
    EXPECT_EQ(r.code, cli::BadScene) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("is a FIFO that nothing writes into"), std::string::npos) << cmd << ": " << r.err;
  }
  const Result piped = ancfBinary("validate <(cat " + scene("pendulum-1element") + ")", d);
  EXPECT_EQ(piped.code, 0) << piped.err;
  EXPECT_NE(piped.out.find("the scene is fine"), std::string::npos) << piped.out;
  fs::create_directories(d + "/run");
  ASSERT_EQ(mkfifo((d + "/run/checkpoint.json").c_str(), 0644), 0);
  const Result c = ancfBinary("run --resume " + d + "/run", d);
  EXPECT_EQ(c.code, cli::BadScene) << c.err;
  EXPECT_NE(c.err.find("not a regular file: a FIFO"), std::string::npos) << c.err;
  fs::remove_all(d);
}

// VTK's log lines never reach our stderr, and data a chart cannot show is refused with a
// sentence and a non-zero exit (before: "WARN| vtkMath::Jacobi" and an empty chart with exit 0
// for +-1e308; "ERR| vtkContext2D ... <2 points" on the plot of a one-case study).
TEST(CliMessages, VtkLogLinesDoNotLeakAndUnplottableDataIsRefused) {
  const std::string d = freshDir("chartlog");
  {
    std::ofstream f(d + "/huge.csv");
    f << "t,a\n0,1e308\n1,-1e308\n2,0\n";
  }
  const Result huge = ancfBinary("plot " + d + "/huge.csv --png " + d + "/huge.png", d);
  EXPECT_EQ(huge.code, cli::BadScene) << huge.err;
  EXPECT_NE(huge.err.find("more than a chart can show"), std::string::npos) << huge.err;
  EXPECT_EQ(huge.err.find("vtk"), std::string::npos) << huge.err;
  EXPECT_FALSE(fs::exists(d + "/huge.png"));
  const Result one = ancfBinary("study " + scene("pendulum-1element") +
                                    " --sweep analysis.dt=1e-3 --set analysis.t_end=0.01 --quiet --out " + d + "/study",
                                d);
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_TRUE(fs::exists(d + "/study/study.png"));
  EXPECT_EQ(one.err.find("vtk"), std::string::npos) << one.err;
  EXPECT_EQ(one.err.find("ERR|"), std::string::npos) << one.err;
  fs::remove_all(d);
}

// A write that fails names the file asked for, not its temporary name (the GUI's save errors
// said "cannot write x.json.tmp").
TEST(CliMessages, AFailedWriteNamesTheFileAskedFor) {
  const std::string d = freshDir("write");
  const std::string target = d + "/missing-folder/scene.json";
  try {
    writeFileAtomically(target, "{}\n");
    ADD_FAILURE() << "written";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + target + ": No such file or directory");
  }
  fs::remove_all(d);
}
