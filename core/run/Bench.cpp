// `ancf bench` (Bench.hpp): the kernels, the solvers and the thread scaling, timed on this machine.
#include "Bench.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>
#include <time.h>

#include "CpuTime.hpp"
#include "Integrators.hpp"
#include "LinearSolver.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef ANCF_BUILD_TYPE
#define ANCF_BUILD_TYPE ""
#endif
#ifndef ANCF_BUILD_FLAGS
#define ANCF_BUILD_FLAGS ""
#endif
#ifndef ANCF_VERSION
#define ANCF_VERSION ""
#endif

namespace ancf {

namespace {

int maxThreads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void setThreads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// The OpenMP thread count as it was, back when this goes out of scope.
struct ThreadsKept {
  int kept = maxThreads();
  ~ThreadsKept() { setThreads(kept); }
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// What a figure is timed by: this thread's CPU time (the one-thread figures: on a busy
/// machine the wall time of one thread is mostly the time it waits for a core), or the wall
/// clock (the thread scaling, where the other threads' time counts).
enum class Clock { ThreadCpu, Wall };

double clockSeconds(Clock c) {
  if (c == Clock::Wall)
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return threadCpuSeconds();
}

/// Seconds of one call of f: loops of reps calls, reps grown until a loop takes a third of the
/// budget, then the best of three such loops.
template <class F>
double secondsPerCall(F&& f, double budget, Clock clock = Clock::ThreadCpu) {
  auto loop = [&](long reps) {
    const double t0 = clockSeconds(clock);
    for (long i = 0; i < reps; ++i) f();
    return clockSeconds(clock) - t0;
  };
  long reps = 1;
  double t = loop(reps);
  while (t < budget / 3 && reps < (1L << 26)) {
    reps = t > 0 ? std::max(2 * reps, static_cast<long>(std::ceil(1.2 * reps * budget / 3 / t))) : 10 * reps;
    reps = std::min(reps, 1L << 26);
    t = loop(reps);
  }
  double best = t / reps;
  for (int r = 0; r < 2; ++r) best = std::min(best, loop(reps) / reps);
  return best;
}

/// The kernels of a model's first element, deformed a little (the figures do not depend on
/// the deformation; it only keeps the kernel off the reference state).
BenchKernel kernelOf(const Model& m, double budget) {
  Mat3x16 E = m.mesh.referenceOf(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 16; ++j) E(i, j) += 1e-3 * std::sin(1.7 * i + 0.9 * j);
  ElasticWorkspace work;  // kept between calls, as the assembly keeps one per thread
  double U = 0;
  Vec48 Q;
  Mat48 K;
  BenchKernel k;
  k.q = m.quadrature;
  volatile double sink = 0;  // the results are used: the calls cannot be dropped
  k.force = secondsPerCall(
      [&] {
        elasticTerms(m.elements[0], m.material, E, work, &U, &Q, nullptr);
        sink = sink + Q[47];
      },
      budget);
  k.tangent = secondsPerCall(
      [&] {
        elasticTerms(m.elements[0], m.material, E, work, &U, &Q, &K);
        sink = sink + K(47, 47);
      },
      budget);
  return k;
}

/// Seconds of one explicit step of m (h = 1e-6: the state hardly moves while timed).
double explicitStepSeconds(const Model& m, double budget, bool fixThreads, Clock clock = Clock::ThreadCpu) {
  ExplicitIntegrator integ(m);
  if (fixThreads) integ.fixThreadCount();
  State s = initialState(m);
  integ.initialize(s);
  return secondsPerCall([&] { integ.step(s, 1e-6); }, budget, clock);
}

BenchGrid gridFigures(int n, double budget) {
  const Model m = benchGridModel(n);
  BenchGrid g;
  g.n = n;
  g.elements = m.mesh.elementCount();
  g.freeCoordinates = m.freeCount();
  g.q = m.quadrature;
  g.kernel = kernelOf(m, budget);
  g.explicitStep = explicitStepSeconds(m, budget, false);
  g.explicitRatio = g.explicitStep / (g.elements * g.kernel.force);
  // One implicit step from the same state per call: full Newton, generalized-α (ρ∞ = 0.8).
  auto integ = GeneralizedAlpha::chungHulbert(m, 0.8, NewtonSettings{});
  State s0 = initialState(m);
  integ->initialize(s0);
  int iterations = 0;
  const double perStep = secondsPerCall(
      [&] {
        State s = s0;
        iterations = std::max(integ->step(s, 1e-3).newtonIterations, 1);
      },
      budget);
  g.newtonIterations = iterations;
  g.newtonIteration = perStep / iterations;
  g.newtonRatio = g.newtonIteration / (g.elements * g.kernel.tangent);
  return g;
}

/// The one-element pendulum of Mikkola & Shabana (2000), Sec. 8 (scenes/pendulum-1element.json:
/// 0.3 × 0.3 × 0.01 m, E = 1e5 Pa, ν = 0.3, ρ = 7810 kg/m³, 4 × 4 × 2 points, a spherical joint
/// at node A, gravity), run for tEnd with dt = 5e-4, explicit or implicit (generalized-α).
Scene pendulumScene(bool implicit, double tEnd) {
  Json j = {{"version", 1},
            {"name", "bench-pendulum-1element"},
            {"mesh", {{"kind", "grid"}, {"nx", 1}, {"ny", 1}, {"Lx", 0.3}, {"Ly", 0.3}, {"thickness", 0.01}}},
            {"material", {{"E", 1e5}, {"nu", 0.3}, {"rho", 7810}}},
            {"quadrature", {{"in_plane", 4}, {"thickness", 2}}},
            {"constraints", {{{"nodes", {0}}, {"type", "spherical"}}}},
            {"loads", {{{"kind", "gravity"}, {"g", {0, 0, -9.81}}}}},
            {"output", {{"interval", tEnd}, {"points", {{{"name", "H"}, {"element", 0}, {"xi", 1}, {"eta", 1}}}}}}};
  if (implicit)
    j["analysis"] = {{"kind", "implicit"}, {"scheme", "generalized_alpha"},
                     {"rho_inf", 0.9},     {"t_end", tEnd},
                     {"dt", 5e-4},         {"inversion", "warn"}};
  else j["analysis"] = {{"kind", "explicit"}, {"t_end", tEnd}, {"dt", 5e-4}, {"inversion", "warn"}};
  return sceneFromJson(j, "<bench>");
}

/// Seconds per step and Newton iterations per step of a whole Simulation of the scene (no
/// observers), the best of three runs.
std::pair<double, double> simulationStep(const Scene& scene) {
  double best = 1e300, iterations = 0;
  for (int r = 0; r < 3; ++r) {
    Simulation sim(scene);
    sim.advance();  // the start: initial accelerations, the row at t = 0
    const double t0 = clockSeconds(Clock::ThreadCpu);
    while (sim.advance()) {}
    const double seconds = clockSeconds(Clock::ThreadCpu) - t0;
    const RunSummary sum = sim.summary();
    best = std::min(best, seconds / std::max(sum.steps, 1L));
    iterations = static_cast<double>(sum.newtonIterations) / std::max(sum.steps, 1L);
  }
  return {best, iterations};
}

BenchOneElement oneElementFigures(double budget, double tEnd) {
  BenchOneElement o;
  const Scene ex = pendulumScene(false, tEnd), im = pendulumScene(true, tEnd);
  const Model& m = ex.model;
  o.kernel = kernelOf(m, budget);
  o.explicitStep = simulationStep(ex).first;
  o.explicitRatio = o.explicitStep / o.kernel.force;
  ExplicitIntegrator integ(m, true);
  State s = initialState(m);
  integ.initialize(s);
  const State s0 = s;
  o.integratorStep = secondsPerCall(
      [&] {
        if (s.t > 0.5) s = s0;  // keep the pendulum in its first swing
        integ.step(s, 5e-4);
      },
      budget);
  const SystemPattern pattern(m, false);
  AssemblyRequest req;
  req.allowInversion = true;
  req.velocity = &s0.v;
  AssemblyResult r;
  o.assembly = secondsPerCall([&] { assemble(m, pattern, s0.e, req, r); }, budget);
  const MassSolver mass(m);
  const VecX b = m.freePart(r.Qe - r.Qk);
  volatile double sink = 0;
  o.massSolve = secondsPerCall([&] { sink = sink + mass.solve(b)[0]; }, budget);
  const auto [perStep, iterations] = simulationStep(im);
  o.newtonIterations = iterations;
  o.newtonIteration = perStep / std::max(iterations, 1.0);
  o.newtonRatio = o.newtonIteration / o.kernel.tangent;
  return o;
}

BenchThreads threadFigures(int n, const std::vector<int>& counts, double budget) {
  const Model m = benchGridModel(n);
  BenchThreads t;
  t.n = n;
  t.elements = m.mesh.elementCount();
  t.threads = counts;
  const ThreadsKept kept;
  for (const int c : counts) {
    setThreads(c);
    t.explicitStep.push_back(explicitStepSeconds(m, budget, true, Clock::Wall));
    t.speedup.push_back(t.explicitStep.front() / t.explicitStep.back());
  }
  setThreads(kept.kept);
  t.governed = explicitStepSeconds(m, budget, false, Clock::Wall);
  return t;
}

std::string firstLineWith(const std::string& path, const std::string& key) {
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "";
}

/// "1.30 µs", "4.96 ms", "0.19 s": three significant digits.
std::string shortTime(double s) {
  const char* unit = s < 0.9995e-3 ? " µs" : s < 0.9995 ? " ms" : " s";
  const double v = s < 0.9995e-3 ? 1e6 * s : s < 0.9995 ? 1e3 * s : s;
  std::ostringstream o;
  o.precision(v < 9.995 ? 2 : v < 99.95 ? 1 : 0);  // three digits as printed (9.996 is "10.0")
  o << std::fixed << v << unit;
  return o.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << std::fixed << v;
  return o.str();
}

std::string quadratureName(const QuadratureOrder& q) {
  return std::to_string(q.inPlane) + " × " + std::to_string(q.inPlane) + " × " + std::to_string(q.thickness);
}

Json kernelJson(const BenchKernel& k) {
  return {{"in_plane", k.q.inPlane},
          {"thickness", k.q.thickness},
          {"points", k.q.inPlane * k.q.inPlane * k.q.thickness},
          {"force_s", k.force},
          {"tangent_s", k.tangent},
          {"force_per_s", 1 / k.force},
          {"tangent_per_s", 1 / k.tangent}};
}

}  // namespace

Model benchGridModel(int n, QuadratureOrder q) {
  ModelSpec spec;
  spec.mesh = gridMesh(n, n, 1.0, 1.0, 0.01);
  spec.material = {2e8, 0.3, 1000};
  spec.quadrature = q;
  for (int j = 0; j <= n; ++j)
    for (int c = 0; c < kCoordinatesPerNode; ++c)
      if (vectorOf(c) == toInt(NodalVector::r) || vectorOf(c) == toInt(NodalVector::r_y))  // r, r_y at x = 0
        spec.prescribed.push_back({nodeStart(j * (n + 1)) + c, {}});
  Load g;
  g.kind = Load::Kind::Gravity;
  g.vector = Vec3(0, 0, -9.81);
  spec.loads.push_back(g);
  return Model::compile(spec);
}

BenchMachine benchMachine() {
  BenchMachine m;
  m.cpu = firstLineWith("/proc/cpuinfo", "model name");
  if (m.cpu.empty()) m.cpu = "unknown";
  m.logicalCores = static_cast<int>(std::thread::hardware_concurrency());
  m.ompMaxThreads = maxThreads();
  std::ifstream load("/proc/loadavg");
  if (!(load >> m.loadAverage)) m.loadAverage = -1;
#if defined(__clang__)
  m.compiler = "Clang " __clang_version__;
#elif defined(__GNUC__)
  m.compiler = "GCC " __VERSION__;
#else
  m.compiler = "unknown";
#endif
  m.buildType = ANCF_BUILD_TYPE;
  m.cxxFlags = ANCF_BUILD_FLAGS;
  m.simd = Eigen::SimdInstructionSetsInUse();
  m.eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
            std::to_string(EIGEN_MINOR_VERSION);
  m.cholmod = cholmodVersion();
  m.nlohmannJson = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                   "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH);
#ifdef _OPENMP
  m.openmp = std::to_string(_OPENMP);
#else
  m.openmp = "none";
#endif
  m.ancf = ANCF_VERSION;
  return m;
}

BenchReport runBench(BenchOptions o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.grids.empty()) o.grids = o.quick ? std::vector<int>{2, 4} : std::vector<int>{8, 16, 32};
  if (o.budgetSeconds <= 0) o.budgetSeconds = o.quick ? 0.01 : 0.3;
  if (o.threads.empty()) {
    for (int t = 1; t < maxThreads(); t *= 2) o.threads.push_back(t);
    o.threads.push_back(maxThreads());
  }
  auto tell = [&](const std::string& what) {
    if (o.progress) o.progress(what);
  };
  BenchReport r;
  r.machine = benchMachine();
  const ThreadsKept kept;
  setThreads(1);  // kernels, solvers: one thread
  for (const QuadratureOrder q : {QuadratureOrder{4, 2}, QuadratureOrder{5, 3}}) {
    tell("kernels at " + quadratureName(q) + " points");
    r.kernels.push_back(kernelOf(benchGridModel(1, q), o.budgetSeconds));
  }
  tell("the one-element pendulum, explicit and implicit");
  r.oneElement = oneElementFigures(o.budgetSeconds, o.quick ? 0.05 : 0.5);
  for (const int n : o.grids) {
    tell("explicit step and Newton iteration, " + std::to_string(n) + " × " + std::to_string(n) + " grid");
    r.grids.push_back(gridFigures(n, o.budgetSeconds));
  }
  setThreads(kept.kept);
  const int largest = *std::max_element(o.grids.begin(), o.grids.end());
  tell("thread scaling, " + std::to_string(largest) + " × " + std::to_string(largest) + " grid");
  r.threads = threadFigures(largest, o.threads, o.budgetSeconds);
  r.options = o;
  r.options.progress = nullptr;
  r.wallSeconds = secondsSince(t0);
  return r;
}

Json BenchReport::toJson() const {
  Json j;
  j["format"] = "ancf-bench-1";
  const BenchMachine& m = machine;
  j["machine"] = {{"cpu", m.cpu},
                  {"logical_cores", m.logicalCores},
                  {"omp_max_threads", m.ompMaxThreads},
                  {"load_average", m.loadAverage},
                  {"compiler", m.compiler},
                  {"build_type", m.buildType},
                  {"cxx_flags", m.cxxFlags},
                  {"simd", m.simd},
                  {"versions",
                   {{"ancf", m.ancf},
                    {"eigen", m.eigen},
                    {"cholmod", m.cholmod},
                    {"nlohmann_json", m.nlohmannJson},
                    {"openmp", m.openmp}}}};
  j["options"] = {{"quick", options.quick},
                  {"grids", options.grids},
                  {"threads", options.threads},
                  {"budget_s", options.budgetSeconds}};
  j["kernels"] = Json::array();
  for (const BenchKernel& k : kernels) j["kernels"].push_back(kernelJson(k));
  const BenchOneElement& e = oneElement;
  j["one_element"] = {{"kernel", kernelJson(e.kernel)},
                      {"explicit_step_s", e.explicitStep},
                      {"explicit_ratio", e.explicitRatio},
                      {"integrator_step_s", e.integratorStep},
                      {"assembly_s", e.assembly},
                      {"mass_solve_s", e.massSolve},
                      {"newton_iteration_s", e.newtonIteration},
                      {"newton_ratio", e.newtonRatio},
                      {"newton_iterations_per_step", e.newtonIterations}};
  j["grids"] = Json::array();
  for (const BenchGrid& g : grids)
    j["grids"].push_back({{"n", g.n},
                          {"elements", g.elements},
                          {"free_coordinates", g.freeCoordinates},
                          {"kernel", kernelJson(g.kernel)},
                          {"explicit_step_s", g.explicitStep},
                          {"explicit_ratio", g.explicitRatio},
                          {"newton_iteration_s", g.newtonIteration},
                          {"newton_ratio", g.newtonRatio},
                          {"newton_iterations_per_step", g.newtonIterations}});
  j["threads"] = {{"n", threads.n},
                  {"elements", threads.elements},
                  {"threads", threads.threads},
                  {"explicit_step_s", threads.explicitStep},
                  {"speedup", threads.speedup},
                  {"governed_explicit_step_s", threads.governed}};
  j["wall_seconds"] = wallSeconds;
  return j;
}

std::string BenchReport::table() const {
  std::ostringstream s;
  const BenchMachine& m = machine;
  s << "Machine: " << m.cpu << ", " << m.logicalCores << " logical cores (OpenMP " << m.ompMaxThreads
    << " threads), load average " << fixed(m.loadAverage, 2) << " at the start\n"
    << "Build: " << m.compiler << ", " << m.buildType << " " << m.cxxFlags << " (" << m.simd << "); Eigen " << m.eigen
    << ", CHOLMOD " << m.cholmod << ", ancf " << m.ancf << "\n\n";
  s << "| element kernels, one thread | force | force + tangent | forces a second | tangents a second |\n"
    << "|---|---|---|---|---|\n";
  for (const BenchKernel& k : kernels)
    s << "| " << quadratureName(k.q) << " points | " << shortTime(k.force) << " | " << shortTime(k.tangent) << " | "
      << fixed(1 / k.force, 0) << " | " << fixed(1 / k.tangent, 0) << " |\n";
  const BenchOneElement& e = oneElement;
  s << "\n| one-element pendulum (4 × 4 × 2, dt = 5e-4), one thread | time | ÷ its kernel |\n|---|---|---|\n"
    << "| explicit step of the Simulation | " << shortTime(e.explicitStep) << " | " << fixed(e.explicitRatio, 2)
    << " (force) |\n"
    << "| — the integrator's step alone | " << shortTime(e.integratorStep) << " | "
    << fixed(e.integratorStep / e.kernel.force, 2) << " |\n"
    << "| — its force assembly | " << shortTime(e.assembly) << " | " << fixed(e.assembly / e.kernel.force, 2) << " |\n"
    << "| — its mass solve | " << shortTime(e.massSolve) << " | " << fixed(e.massSolve / e.kernel.force, 2) << " |\n"
    << "| implicit Newton iteration of the Simulation (" << fixed(e.newtonIterations, 2) << " a step) | "
    << shortTime(e.newtonIteration) << " | " << fixed(e.newtonRatio, 2) << " (force + tangent) |\n";
  s << "\n| N × N grid, one thread | elements | explicit step | ÷ (elements × force kernel) | Newton iteration | ÷ "
       "(elements × force-and-tangent kernel) |\n|---|---|---|---|---|---|\n";
  for (const BenchGrid& g : grids)
    s << "| " << g.n << " × " << g.n << " | " << g.elements << " | " << shortTime(g.explicitStep) << " | "
      << fixed(g.explicitRatio, 2) << " | " << shortTime(g.newtonIteration) << " | " << fixed(g.newtonRatio, 2)
      << " |\n";
  s << "\n| explicit step, " << threads.n << " × " << threads.n << " | time | speed-up |\n|---|---|---|\n";
  for (size_t i = 0; i < threads.threads.size(); ++i)
    s << "| " << threads.threads[i] << (threads.threads[i] == 1 ? " thread" : " threads") << " | "
      << shortTime(threads.explicitStep[i]) << " | " << fixed(threads.speedup[i], 2) << " |\n";
  s << "| " << m.ompMaxThreads << " threads governed (the default) | " << shortTime(threads.governed) << " | "
    << fixed(threads.explicitStep.front() / threads.governed, 2) << " |\n";
  s << "\nMeasured in " << fixed(wallSeconds, 1)
    << " s: each figure the best of three timed loops, this thread's CPU time (the thread scaling: wall time).\n";
  return s.str();
}

}  // namespace ancf
