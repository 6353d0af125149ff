// `ancf bench` (core/run/Bench.hpp, app/BenchCommand.cpp): a quick run through the command line
// gives the documented JSON with sane values, each ratio the time divided by the kernels of the
// same run; the table shows what the JSON holds; bad arguments are refused. No timing is
// asserted (a timing is not a test): only that the figures are positive and ordered where the
// work is (a tangent costs more than a force, a Newton iteration more than an explicit step).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "Bench.hpp"
#include "BenchCommand.hpp"
#include "CliHelpers.hpp"
#include "Options.hpp"

using namespace ancf;

namespace {

/// Every key of j and of the objects within it (arrays: of their first object).
void collectKeys(const Json& j, std::set<std::string>& keys) {
  if (j.is_array() && !j.empty()) return collectKeys(j[0], keys);
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    keys.insert(it.key());
    collectKeys(it.value(), keys);
  }
}

void expectKernel(const Json& k) {
  EXPECT_GT(k["force_s"].get<double>(), 0);
  EXPECT_LT(k["force_s"].get<double>(), 1e-2);  // a few microseconds
  EXPECT_GT(k["tangent_s"].get<double>(), k["force_s"].get<double>());
  EXPECT_DOUBLE_EQ(k["force_per_s"].get<double>(), 1 / k["force_s"].get<double>());
  EXPECT_EQ(k["points"].get<int>(), k["in_plane"].get<int>() * k["in_plane"].get<int>() * k["thickness"].get<int>());
}

}  // namespace

TEST(Bench, AQuickRunGivesTheDocumentedKeysSaneValuesAndTheRatiosOfItsOwnKernels) {
  const std::string file = (std::filesystem::temp_directory_path() / "ancf-test-bench.json").string();
  const test::CliResult r =
      test::ancfCli({"bench", "--quick", "--json", "--quiet", "--grid", "3,2", "--threads", "1,2", "--out", file});
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  std::ifstream in(file);
  EXPECT_EQ(Json::parse(in), j);  // --out writes the same object
  EXPECT_EQ(j["format"], "ancf-bench-1");

  // Every key is documented in `ancf bench --help`, and the documented sections are there.
  std::set<std::string> keys;
  collectKeys(j, keys);
  const std::string& doc = cli::benchSpec().notes;
  for (const std::string& k : keys) EXPECT_NE(doc.find(k), std::string::npos) << k << " is not in the help";
  for (const char* k : {"machine", "options", "kernels", "one_element", "grids", "threads", "wall_seconds"})
    EXPECT_TRUE(j.contains(k)) << k;

  const Json& m = j["machine"];
  EXPECT_FALSE(m["cpu"].get<std::string>().empty());
  EXPECT_GE(m["logical_cores"].get<int>(), 1);
  EXPECT_NE(m["compiler"].get<std::string>().find_first_of("0123456789"), std::string::npos);
  EXPECT_EQ(m["versions"]["eigen"].get<std::string>().rfind("3.", 0), 0u);
  const std::string cholmod = m["versions"]["cholmod"];
  EXPECT_EQ(std::count(cholmod.begin(), cholmod.end(), '.'), 2) << cholmod;
  EXPECT_TRUE(j["options"]["quick"].get<bool>());

  // The kernels at the scenes' quadratures: 4 x 4 x 2 and 5 x 5 x 3.
  ASSERT_EQ(j["kernels"].size(), 2u);
  EXPECT_EQ(j["kernels"][0]["points"], 32);
  EXPECT_EQ(j["kernels"][1]["points"], 75);
  for (const Json& k : j["kernels"]) expectKernel(k);

  const Json& e = j["one_element"];
  expectKernel(e["kernel"]);
  EXPECT_EQ(e["kernel"]["points"], 32);
  EXPECT_DOUBLE_EQ(e["explicit_ratio"].get<double>(),
                   e["explicit_step_s"].get<double>() / e["kernel"]["force_s"].get<double>());
  EXPECT_DOUBLE_EQ(e["newton_ratio"].get<double>(),
                   e["newton_iteration_s"].get<double>() / e["kernel"]["tangent_s"].get<double>());
  // A step does at least its kernel's work; the Newton iterations of the pendulum converge.
  EXPECT_GT(e["explicit_step_s"].get<double>(), e["assembly_s"].get<double>() / 10);
  EXPECT_GT(e["mass_solve_s"].get<double>(), 0);
  EXPECT_GE(e["newton_iterations_per_step"].get<double>(), 1);
  EXPECT_LE(e["newton_iterations_per_step"].get<double>(), 20);

  // The grids in the order given, each against its own kernels.
  ASSERT_EQ(j["grids"].size(), 2u);
  EXPECT_EQ(j["grids"][0]["n"], 3);
  EXPECT_EQ(j["grids"][1]["n"], 2);
  for (const Json& g : j["grids"]) {
    const int n = g["n"].get<int>();
    EXPECT_EQ(g["elements"].get<int>(), n * n);
    // 4 nodal vectors of 3 components at (n + 1)² nodes, r and r_y fixed at the n + 1 nodes of x = 0.
    EXPECT_EQ(g["free_coordinates"].get<int>(), 12 * (n + 1) * (n + 1) - 6 * (n + 1));
    expectKernel(g["kernel"]);
    EXPECT_EQ(g["kernel"]["points"], 75);  // the default quadrature
    const double elements = n * n;
    EXPECT_DOUBLE_EQ(g["explicit_ratio"].get<double>(),
                     g["explicit_step_s"].get<double>() / (elements * g["kernel"]["force_s"].get<double>()));
    EXPECT_DOUBLE_EQ(g["newton_ratio"].get<double>(),
                     g["newton_iteration_s"].get<double>() / (elements * g["kernel"]["tangent_s"].get<double>()));
    EXPECT_GT(g["newton_iteration_s"].get<double>(), g["explicit_step_s"].get<double>());
    EXPECT_GE(g["newton_iterations_per_step"].get<double>(), 1);
  }

  // The thread scaling on the largest grid, at the counts given; the first is its own unit.
  const Json& t = j["threads"];
  EXPECT_EQ(t["n"], 3);
  EXPECT_EQ(t["threads"], (Json{1, 2}));
  ASSERT_EQ(t["explicit_step_s"].size(), 2u);
  EXPECT_DOUBLE_EQ(t["speedup"][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(t["speedup"][1].get<double>(),
                   t["explicit_step_s"][0].get<double>() / t["explicit_step_s"][1].get<double>());
  EXPECT_GT(t["governed_explicit_step_s"].get<double>(), 0);
  EXPECT_GT(j["wall_seconds"].get<double>(), 0);
  std::filesystem::remove(file);
}

TEST(Bench, TheTableShowsTheFiguresOfTheReport) {
  BenchReport r;
  r.machine.cpu = "Test CPU";
  r.machine.logicalCores = 2;
  r.kernels = {{{4, 2}, 1.3e-6, 18.2e-6}};
  r.oneElement.kernel = r.kernels[0];
  r.oneElement.explicitStep = 3.25e-6;
  r.oneElement.explicitRatio = 2.5;
  BenchGrid g;
  g.n = 32;
  g.elements = 1024;
  g.explicitStep = 4.96e-3;
  g.explicitRatio = 1.46;
  g.newtonIteration = 0.19;
  g.newtonRatio = 4.7;
  r.grids = {g};
  r.threads.n = 32;
  r.threads.threads = {1, 2};
  r.threads.explicitStep = {5e-3, 2.5e-3};
  r.threads.speedup = {1, 2};
  r.threads.governed = 2.5e-3;
  const std::string t = r.table();
  for (const char* row : {"Test CPU, 2 logical cores", "| 4 × 4 × 2 points | 1.30 µs | 18.2 µs | 769231 | 54945 |",
                          "| explicit step of the Simulation | 3.25 µs | 2.50 (force) |",
                          "| 32 × 32 | 1024 | 4.96 ms | 1.46 | 190 ms | 4.70 |", "| 2 threads | 2.50 ms | 2.00 |"})
    EXPECT_NE(t.find(row), std::string::npos) << row << "\nnot in\n" << t;
}

TEST(Bench, BadArgumentsAreRefusedWithASentence) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"bench", "--grid", "0"},
                                                                                    {"bench", "--grid", "8,x"},
                                                                                    {"bench", "--grid", "8,"},
                                                                                    {"bench", "--threads", "0"},
                                                                                    {"bench", "--quick=1"},
                                                                                    {"bench", "extra"}}) {
    const test::CliResult r = test::ancfCli(args);
    EXPECT_EQ(r.code, 1) << args.back();
    EXPECT_NE(r.err.find("ancf bench"), std::string::npos) << r.err;
  }
}

TEST(Bench, HelpNamesEveryOptionAndTheCommandIsListed) {
  const test::CliResult r = test::ancfCli({"bench", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const cli::OptionSpec& o : cli::benchSpec().options) EXPECT_NE(r.out.find(o.name), std::string::npos) << o.name;
  EXPECT_NE(test::ancfCli({"--help"}).out.find("bench"), std::string::npos);
  EXPECT_NE(test::ancfCli({"bnech"}).err.find("did you mean \"bench\"?"), std::string::npos);
}
