// The implicit Newton iteration on the N × N grids of `ancf bench` (clamped along x = 0, under
// gravity; core/run/Bench.hpp) split into its parts (issue 21): the force assembly, the assembly
// with the Newton matrix A = (1−α_f) β h² K + (1−α_m) M of generalized-α (ρ∞ = 0.8), the
// symbolic analysis (ordering, once per run), the numeric factorization, the solve; and whole
// generalized-α steps from rest, per Newton iteration, against assembly + factorization + solve.
// One thread (omp_set_num_threads(1)); the times are this process's CPU time, each the best of
// --repeat tries. Peak memory: run under /usr/bin/time -v, one grid a process. Not a test.
// Run: build/tests/bench/bench_newton --grid 32,64 [--solver cholmod|eigen|pcg]
//      [--ordering cholmod|amd|metis|nesdis] [--dt 1e-3] [--steps 3] [--repeat 2]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "Assembly.hpp"
#include "Bench.hpp"
#include "Integrators.hpp"
#include "LinearSolver.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace ancf;

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peakMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024;
}

/// The best of `repeat` CPU times of f.
double best(int repeat, const std::function<void()>& f) {
  double b = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = cpuSeconds();
    f();
    b = std::min(b, cpuSeconds() - t0);
  }
  return b;
}

template <class Table>
auto pick(const Table& table, const std::string& name) {
  for (const auto& e : table)
    if (name == e.name) return e.value;
  std::fprintf(stderr, "unknown name %s\n", name.c_str());
  std::exit(2);
}

struct Options {
  std::vector<int> grids{8, 16, 32};
  LinearSolverKind solver = LinearSolverKind::Cholmod;
  SparseOrdering ordering = SparseOrdering::Cholmod;
  double dt = 1e-3;
  int steps = 2, repeat = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--grid") {
      o.grids.clear();
      std::stringstream s(v);
      std::string n;
      while (std::getline(s, n, ',')) o.grids.push_back(std::stoi(n));
    } else if (k == "--solver") o.solver = pick(kLinearSolvers, v);
    else if (k == "--ordering") o.ordering = pick(kSparseOrderings, v);
    else if (k == "--dt") o.dt = std::stod(v);
    else if (k == "--steps") o.steps = std::stoi(v);
    else if (k == "--repeat") o.repeat = std::stoi(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return o;
}

void grid(int n, const Options& o) {
  const Model m = benchGridModel(n);
  const SystemPattern pattern(m);
  NewtonSettings ns;
  ns.linearSolver = o.solver;
  ns.ordering = o.ordering;
  const double rho = 0.8, am = (2 * rho - 1) / (rho + 1), af = rho / (rho + 1);
  const double beta = 0.25 * (1 - am + af) * (1 - am + af);
  State s = initialState(m);
  AssemblyRequest req;
  req.velocity = &s.v;
  AssemblyResult forces, withMatrix;
  const double tForces = best(o.repeat, [&] { assemble(m, pattern, s.e, req, forces); });
  req.wantMatrix = true;
  req.kK = (1 - af) * beta * o.dt * o.dt;
  req.kM = 1 - am;
  const double tAssembly = best(o.repeat, [&] { assemble(m, pattern, s.e, req, withMatrix); });
  const VecX b = m.freePart(forces.Qe - forces.Qk);
  double tFirst = 0, tNumeric = 0, tSolve = 0;
  std::string method, ordering;
  long pcg = 0;
  {
    LinearSolver solver(true, o.solver);
    configureSolver(solver, ns, m);
    double t0 = cpuSeconds();
    solver.factorize(withMatrix.A);
    tFirst = cpuSeconds() - t0;
    tNumeric = best(o.repeat, [&] { solver.factorize(withMatrix.A); });
    VecX x;
    const long p0 = solver.pcgIterations();
    tSolve = best(o.repeat, [&] { x = solver.solve(b); });
    pcg = (solver.pcgIterations() - p0) / o.repeat;
    method = solver.method();
    ordering = solver.orderingUsed();
  }
  // Whole steps from rest (a fresh integrator: its analysis is done in initialize(), on the
  // mass matrix of the same pattern, before the timed steps).
  auto integ = GeneralizedAlpha::chungHulbert(m, rho, ns);
  State x = initialState(m);
  integ->initialize(x);
  int iterations = 0;
  const double t0 = cpuSeconds();
  for (int k = 0; k < o.steps; ++k) iterations += integ->step(x, o.dt).newtonIterations;
  const double tSteps = cpuSeconds() - t0;
  const double tSymbolic = std::max(tFirst - tNumeric, 0.0);
  const double perIteration = tSteps / std::max(iterations, 1);
  const double parts = tAssembly + tNumeric + tSolve;
  std::printf("| %d × %d | %d | %s %s | %.3f | %.3f | %.3f | %.3f | %.4f | %s | %.3f | %.2f | %.2f | %.0f |\n", n, n,
              m.freeCount(), method.c_str(), ordering.c_str(), tForces, tAssembly, tSymbolic, tNumeric, tSolve,
              pcg ? std::to_string(pcg).c_str() : "–", perIteration, perIteration / parts,
              static_cast<double>(iterations) / o.steps, peakMegabytes());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  std::printf("dt = %g, %d steps, best of %d, one thread, CPU seconds\n\n", o.dt, o.steps, o.repeat);
  std::printf(
      "| grid | free | solver, ordering | forces | assembly with A | symbolic | numeric | solve | PCG its | Newton "
      "iteration | ÷ (assembly + numeric + solve) | iterations a step | peak MB |\n|---|---|---|---|---|---|---|---|"
      "---|---|---|---|---|\n");
  for (const int n : o.grids) grid(n, o);
  return 0;
}
