// `ancf bench [--quick] [--grid N,…] [--threads T,…] [--json] [--out FILE]`: runBench
// (core/run/Bench.hpp), printed as markdown tables or as JSON.
#include "BenchCommand.hpp"

#include <iostream>

#include "ArgParse.hpp"
#include "AtomicFile.hpp"
#include "Bench.hpp"
#include "Cli.hpp"
#include "HelpText.hpp"
#include "ProgressLine.hpp"

namespace ancf::cli {

const CommandSpec& benchSpec() {
  static const CommandSpec spec{
      "ancf bench",
      "",
      "time the element kernels, the solvers and the thread scaling on this machine",
      {{"--quick", "", "A short run (2 x 2 and 4 x 4 grids, short loops; well under 5 s): for CI and the tests."},
       {"--grid", "N[,N...]",
        "The N x N grids of the solver figures (default 8,16,32; N from 1 to 256); the thread scaling runs on the "
        "largest."},
       {"--threads", "T[,T...]",
        "The thread counts of the scaling (default 1, 2, 4, ... and the OpenMP maximum, OMP_NUM_THREADS)."},
       {"--json", "", "Print the figures as one JSON object instead of the tables."},
       {"--out", "FILE", "Also write the JSON object to FILE."},
       {"--quiet", "", "No progress line on stderr (without it, one is shown when stderr is a terminal)."}},
      "Measures this machine and build: the per-element rates of the force and the force-and-tangent kernels at the "
      "quadratures the shipped scenes use (4 x 4 x 2 and 5 x 5 x 3 points); the whole Simulation step of the "
      "one-element pendulum (explicit, with the integrator's step, its force assembly and its mass solve alone; "
      "implicit, per Newton iteration); the explicit step and the implicit Newton iteration (generalized-alpha, full "
      "Newton, dt = 1e-3) on flat N x N grids clamped along one side under gravity, on one thread; and the explicit "
      "step of the largest grid on each thread count. Each figure is a time and its ratio to the kernels of the same "
      "model measured in the same run: explicit ratio = step / (elements x force kernel), Newton ratio = iteration / "
      "(elements x force-and-tangent kernel). A time is the best of three timed loops, in this thread's CPU time (on a "
      "busy machine the wall time of one thread is mostly its wait for a core), the thread scaling in wall time; "
      "compare ratios of one run rather than times of runs on a busy machine. docs/performance.md quotes it "
      "(scripts/performance.sh).",
      "The JSON object: \"format\" (\"ancf-bench-1\"); \"machine\" {cpu, logical_cores, omp_max_threads, "
      "load_average, compiler, build_type, cxx_flags, simd, versions {ancf, eigen, cholmod, nlohmann_json, openmp}}; "
      "\"options\" {quick, grids, threads, budget_s}; \"kernels\" [{in_plane, thickness, points, force_s, tangent_s, "
      "force_per_s, tangent_per_s}]; \"one_element\" {kernel, explicit_step_s, explicit_ratio, integrator_step_s, "
      "assembly_s, mass_solve_s, newton_iteration_s, newton_ratio, newton_iterations_per_step}; \"grids\" [{n, "
      "elements, free_coordinates, kernel, explicit_step_s, explicit_ratio, newton_iteration_s, newton_ratio, "
      "newton_iterations_per_step}]; \"threads\" {n, elements, threads, explicit_step_s, speedup, "
      "governed_explicit_step_s}; \"wall_seconds\". Times in seconds."};
  return spec;
}

namespace {

/// "8,16,32" as integers in [lo, hi]; false where any is not.
bool parseIntList(const std::string& s, long lo, long hi, std::vector<int>& out) {
  out.clear();
  size_t start = 0;
  for (;;) {
    const size_t p = s.find(',', start);
    int v = 0;
    if (!parseInt(s.substr(start, p == std::string::npos ? std::string::npos : p - start), lo, hi, v)) return false;
    out.push_back(v);
    if (p == std::string::npos) return true;
    start = p + 1;
  }
}

}  // namespace

int benchCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(benchSpec(), a, 1, p, err)) return Usage;
  BenchOptions o;
  o.quick = p.has("--quick");
  if (p.has("--grid") && !parseIntList(p.value("--grid"), 1, 256, o.grids)) {
    err << "ancf bench: --grid takes grid sizes from 1 to 256 separated by commas (8,16,32), not \""
        << p.value("--grid") << "\"\n";
    return Usage;
  }
  if (p.has("--threads") && !parseIntList(p.value("--threads"), 1, 1024, o.threads)) {
    err << "ancf bench: --threads takes thread counts from 1 to 1024 separated by commas (1,2), not \""
        << p.value("--threads") << "\"\n";
    return Usage;
  }
  ProgressLine progress(!p.has("--quiet"));
  o.progress = [&](const std::string& what) { progress.show("bench: " + what + " ..."); };
  const BenchReport r = runBench(o);
  progress.done();
  const Json j = r.toJson();
  if (p.has("--out")) writeFileAtomically(p.value("--out"), j.dump(2) + "\n");
  out << (p.has("--json") ? j.dump(2) + "\n" : r.table());
  return Ok;
}

}  // namespace ancf::cli
