// Cost of the solvers on flat N × N grids (clamped along x = 0, under gravity), as ratios to the
// element kernels measured in the same run: an explicit step against N² force kernels, the
// explicit set-up (mass factorization and stable-step check) against the same, an implicit
// Newton iteration against N² force-and-tangent kernels (docs/performance.md). The one-element
// pendulum's Newton iteration likewise. Run: build/tests/bench/bench_solve
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <string>

#include "Assembly.hpp"
#include "Bench.hpp"
#include "CpuTime.hpp"
#include "Element.hpp"
#include "Integrators.hpp"
#include "MassSolver.hpp"
#include "Mesh.hpp"
#include "Model.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"
#include "StaticDrag.hpp"
#include "Statics.hpp"

using namespace ancf;

namespace {

/// The grid of `ancf bench` (core/run/Bench.hpp).
Model gridModel(int n) { return benchGridModel(n); }

Model pendulumModel() {
  ModelSpec spec;
  spec.mesh = gridMesh(1, 1, 0.3, 0.3, 0.01);
  spec.material = {1e5, 0.3, 7810};
  for (int c = 0; c < 3; ++c) spec.prescribed.push_back({c, {}});
  Load g;
  g.kind = Load::Kind::Gravity;
  g.vector = Vec3(0, 0, -9.81);
  spec.loads.push_back(g);
  return Model::compile(spec);
}

/// Resident memory of this process [MB] (VmRSS), 0 where unknown.
double residentMegabytes() {
  std::ifstream f("/proc/self/status");
  std::string key;
  while (f >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      f >> kb;
      return kb / 1024;
    }
    std::getline(f, key);
  }
  return 0;
}

/// Process CPU seconds of one call of f, best of a few repetitions of a loop.
template <class F>
double cpuSecondsPer(F&& f, int reps) {
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const double c0 = processCpuSeconds();
    for (int i = 0; i < reps; ++i) f();
    best = std::min(best, (processCpuSeconds() - c0) / reps);
  }
  return best;
}

/// Seconds of one call of f, best of a few repetitions of a timed loop.
template <class F>
double secondsPer(F&& f, int reps) {
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps);
  }
  return best;
}

/// The model's own kernels on its first element, deformed a little: force, force + tangent [s].
std::pair<double, double> kernelSeconds(const Model& m) {
  Mat3x16 E = m.mesh.referenceOf(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 16; ++j) E(i, j) += 1e-3 * std::sin(1.7 * i + 0.9 * j);
  double U;
  Vec48 Q;
  Mat48 K;
  const double f = secondsPer(
      [&] {
        elasticTerms(m.elements[0], m.material, E, &U, &Q, nullptr);
        benchmark::DoNotOptimize(Q.data());
      },
      2000);
  const double k = secondsPer(
      [&] {
        elasticTerms(m.elements[0], m.material, E, &U, &Q, &K);
        benchmark::DoNotOptimize(K.data());
      },
      200);
  return {f, k};
}

void explicitStep(benchmark::State& st) {
  const double before = residentMegabytes();
  const Model m = gridModel(static_cast<int>(st.range(0)));
  ExplicitIntegrator integ(m);
  State s = initialState(m);
  integ.initialize(s);
  st.counters["model_and_solver_mb"] = residentMegabytes() - before;
  const double h = 1e-6;
  for (auto _ : st) integ.step(s, h);
  const double perStep = secondsPer([&] { integ.step(s, h); }, 3);
  const auto [kf, kk] = kernelSeconds(m);
  st.counters["elements"] = m.mesh.elementCount();
  st.counters["x_force_kernels"] = perStep / (m.mesh.elementCount() * kf);
  st.counters["us_per_element"] = 1e6 * perStep / m.mesh.elementCount();
}

/// The explicit set-up: the mass factorization and the stable step, by the element bound
/// (range(1) = 0, the default) or by the global power iteration (range(1) = 1).
void explicitSetup(benchmark::State& st) {
  const Model m = gridModel(static_cast<int>(st.range(0)));
  const bool power = st.range(1) != 0;
  const auto [kf, kk] = kernelSeconds(m);
  double seconds = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    ExplicitIntegrator integ(m);
    benchmark::DoNotOptimize(power ? maxEigenFrequencySquared(m, m.initialPositions, 0.0)
                                   : elementFrequencyBound(m, m.initialPositions));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  st.counters["elements"] = m.mesh.elementCount();
  st.counters["x_force_kernels"] = seconds / (m.mesh.elementCount() * kf);
}

/// One implicit step (generalized-α, full Newton) per benchmark iteration; the counter is the
/// cost of one Newton iteration as a multiple of the model's force-and-tangent kernels.
void newtonIteration(benchmark::State& st, const Model& m, double h, LinearSolverKind kind = LinearSolverKind::Cholmod) {
  NewtonSettings ns;
  ns.linearSolver = kind;
  auto integ = GeneralizedAlpha::chungHulbert(m, 0.8, ns);
  State s0 = initialState(m);
  integ->initialize(s0);
  long iterations = 0;
  double seconds = 0;
  for (auto _ : st) {
    State s = s0;
    const auto t0 = std::chrono::steady_clock::now();
    const StepReport r = integ->step(s, h);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    iterations += std::max(r.newtonIterations, 1);
  }
  const auto [kf, kk] = kernelSeconds(m);
  st.counters["elements"] = m.mesh.elementCount();
  st.counters["newton_iterations"] = static_cast<double>(iterations) / st.iterations();
  st.counters["us_per_iteration"] = 1e6 * seconds / iterations;
  st.counters["x_tangent_kernels"] = seconds / iterations / (m.mesh.elementCount() * kk);
}

/// range(1): 0 CHOLMOD (the default), 1 Eigen's SimplicialLDLT.
void implicitIteration(benchmark::State& st) {
  newtonIteration(st, gridModel(static_cast<int>(st.range(0))), 1e-3,
                  st.range(1) ? LinearSolverKind::Eigen : LinearSolverKind::Cholmod);
}
void pendulumIteration(benchmark::State& st) { newtonIteration(st, pendulumModel(), 1e-3); }

/// The one-element pendulum scene (4 × 4 × 2 points, dt = 5e-4), explicit (range(0) = 0) or
/// implicit (1), run for 1 s in memory with no observers: the cost of one accepted step of the
/// whole Simulation (integrator, energy account, output bookkeeping), as a multiple of the
/// force kernel (explicit) or of the force-and-tangent kernel per Newton iteration (implicit).
void pendulumRun(benchmark::State& st) {
  const bool implicit = st.range(0) != 0;
  std::ifstream file(ANCF_SOURCE_DIR "/scenes/pendulum-1element.json");
  Json j = Json::parse(file);
  // ANCF_BENCH_T_END: a longer run, for a profiler (the set-up then weighs less).
  const double tEnd = std::getenv("ANCF_BENCH_T_END") ? std::atof(std::getenv("ANCF_BENCH_T_END")) : 1.0;
  j["analysis"]["t_end"] = tEnd;
  if (!implicit) j["analysis"] = {{"kind", "explicit"}, {"t_end", tEnd}, {"dt", 5e-4}, {"inversion", "warn"}};
  const Scene scene = sceneFromJson(j);
  long steps = 0, iterations = 0;
  double seconds = 0, cpu = 0;
  for (auto _ : st) {
    Simulation sim(scene);
    sim.advance();  // the start: initial accelerations, the row at t = 0
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuSeconds();
    while (sim.advance()) {}
    cpu += threadCpuSeconds() - c0;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const RunSummary sum = sim.summary();
    steps += sum.steps;
    iterations += sum.newtonIterations;
  }
  // The kernels and the bare explicit integrator in this thread's CPU time too (a busy machine's
  // wall time is noise).
  const Model& m = scene.model;
  const Mat3x16 E = m.mesh.referenceOf(0);
  double U;
  Vec48 Q;
  Mat48 K;
  double c0 = threadCpuSeconds();
  for (int k = 0; k < 4000; ++k)
    elasticTerms(m.elements[0], m.material, E, &U, &Q, nullptr), benchmark::DoNotOptimize(Q.data());
  const double kfCpu = (threadCpuSeconds() - c0) / 4000;
  c0 = threadCpuSeconds();
  for (int k = 0; k < 400; ++k)
    elasticTerms(m.elements[0], m.material, E, &U, &Q, &K), benchmark::DoNotOptimize(K.data());
  const double kkCpu = (threadCpuSeconds() - c0) / 400;
  st.counters["force_kernel_cpu_us"] = 1e6 * kfCpu;
  st.counters["tangent_kernel_cpu_us"] = 1e6 * kkCpu;
  st.counters["us_per_step"] = 1e6 * seconds / steps;
  st.counters["cpu_us_per_step"] = 1e6 * cpu / steps;
  st.counters["x_force_kernel"] = cpu / steps / kfCpu;
  if (implicit) {
    st.counters["x_tangent_kernel_per_iteration"] = cpu / iterations / kkCpu;
  } else {
    ExplicitIntegrator integ(scene.model, true);
    State s = initialState(scene.model);
    integ.initialize(s);
    const double c1 = threadCpuSeconds();
    for (int k = 0; k < 2000; ++k) integ.step(s, 5e-4);
    st.counters["integrator_cpu_us_per_step"] = 1e6 * (threadCpuSeconds() - c1) / 2000;
    // Its two parts: the assembly (force kernel, external forces, bookkeeping) and the mass solve.
    const SystemPattern pattern(scene.model, false);
    AssemblyRequest req;
    req.allowInversion = true;
    req.velocity = &s.v;
    AssemblyResult r;
    const double c2 = threadCpuSeconds();
    for (int k = 0; k < 2000; ++k) assemble(scene.model, pattern, s.e, req, r);
    st.counters["assembly_cpu_us"] = 1e6 * (threadCpuSeconds() - c2) / 2000;
    const MassSolver mass(scene.model);
    const VecX b = scene.model.freePart(r.Qe - r.Qk);
    const double c3 = threadCpuSeconds();
    for (int k = 0; k < 2000; ++k) benchmark::DoNotOptimize(mass.solve(b).data());
    st.counters["mass_solve_cpu_us"] = 1e6 * (threadCpuSeconds() - c3) / 2000;
  }
}

/// Factorization and one solve of the Newton matrix of an N × N grid (range(0)), dense
/// (range(1) = 1) or sparse by CHOLMOD (0): where the dense one stops paying (kDenseBelow).
void factorize(benchmark::State& st) {
  const Model m = gridModel(static_cast<int>(st.range(0)));
  SystemPattern p(m);
  AssemblyRequest req;
  req.wantMatrix = true;
  req.kM = 1e6;
  AssemblyResult r;
  assemble(m, p, m.initialPositions, req, r);
  LinearSolver s(true, LinearSolverKind::Cholmod, st.range(1) ? 1 << 30 : 0);
  const VecX b = VecX::Ones(m.freeCount());
  for (auto _ : st) {
    s.factorize(r.A);
    benchmark::DoNotOptimize(s.solve(b).data());
  }
  st.counters["rows"] = m.freeCount();
}

/// Model::compile of an N × N grid (every element's constant data), what a kinematic scene
/// and every GUI edit pays.
void compileModel(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(gridModel(n).elements.data());
  st.counters["elements"] = n * n;
}

/// The clamped plate of scenes/clamped-plate-pressure.json on an N × N mesh at the bench_gui
/// pressure (0.5 Pa), and its equilibrium by the static solver.
Scene dragScene(int n) {
  return loadSceneFile(
      ANCF_SOURCE_DIR "/scenes/clamped-plate-pressure.json",
      {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n), "output.points=[]", "loads[0].pressure=0.5"});
}

VecX staticEquilibrium(const Scene& sc) {
  StaticSolver statics(sc.model, {});
  State s = initialState(sc.model);
  statics.initialize(s);
  while (!statics.finished(s)) statics.step(s);
  return s.e;
}

/// The GUI's static drag (issue 19) without the GUI: the clamped plate of
/// scenes/clamped-plate-pressure.json on an N × N mesh (range(0)) at the bench_gui pressure
/// (0.5 Pa), its equilibrium by the static solver, then the centre node moved along z on
/// 2 cm · sin(2π k / 20), one move per benchmark iteration (consecutive targets up to 6 mm
/// apart, as bench_gui's mouse gives them), by StaticDrag.hpp at the scene's tolerance. Counters: the time of
/// one drag solve, its Newton iterations and tangents, and the parts of one iteration measured apart on the
/// drag's model: the forces-only assembly, the assembly with the tangent, the factorization
/// (numeric, its pattern analyzed once) and one solve.
void staticDragSolve(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const double tolerance = st.range(1) == 2 ? 1e-6 : 0.0;
  const Scene sc = dragScene(n);
  const int node = (n + 1) * (n + 1) / 2;
  StaticDrag drag(sc.model, staticEquilibrium(sc), node);
  drag.setModifiedNewton(st.range(1) != 0);
  const Vec3 p0 = drag.position();
  long solves = 0, iterations = 0, tangents = 0;
  double seconds = 0, cpu = 0;
  for (auto _ : st) {
    const Vec3 target = p0 + Vec3(0, 0, 0.02 * std::sin(2 * M_PI * (solves + 1) / 20.0));
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = processCpuSeconds();
    const StaticDrag::Report r = drag.moveTo(target, nullptr, tolerance);
    cpu += processCpuSeconds() - c0;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    iterations += r.newtonIterations;
    tangents += r.tangents;
    ++solves;
  }
  const Model& m = drag.model();
  const SystemPattern pattern(m);
  AssemblyRequest req;
  req.time = 1;
  req.statics = true;
  AssemblyResult r;
  const double forces = cpuSecondsPer([&] { assemble(m, pattern, drag.equilibrium(), req, r); }, 5);
  req.wantMatrix = true;
  const double tangent = cpuSecondsPer([&] { assemble(m, pattern, drag.equilibrium(), req, r); }, 3);
  LinearSolver solver(!m.hasFollowerLoads());
  solver.factorize(r.A);
  const double factor = cpuSecondsPer([&] { solver.factorize(r.A); }, 3);
  const VecX b = VecX::Ones(m.freeCount());
  const double solve = cpuSecondsPer([&] { benchmark::DoNotOptimize(solver.solve(b).data()); }, 5);
  st.counters["ms_per_drag_solve"] = 1e3 * seconds / std::max(1L, solves);
  st.counters["cpu_ms_per_drag_solve"] = 1e3 * cpu / std::max(1L, solves);
  st.counters["newton_iterations"] = static_cast<double>(iterations) / std::max(1L, solves);
  st.counters["tangents"] = static_cast<double>(tangents) / std::max(1L, solves);
  st.counters["cpu_ms_forces"] = 1e3 * forces;
  st.counters["cpu_ms_forces_and_tangent"] = 1e3 * tangent;
  st.counters["cpu_ms_factorize"] = 1e3 * factor;
  st.counters["cpu_ms_solve"] = 1e3 * solve;
  st.counters["rows"] = m.freeCount();
}

/// The static drag as bench_gui's mouse asks for it at a given rate: the centre of the N × N
/// plate (range(0)) moved along z on 0.148 m · sin(2π k / K) (bench_gui's 60 pixels, up and down
/// in 2 s), K = range(1) solves a period (30: what 15 equilibria a second see; consecutive
/// targets up to 31 mm apart), each to the worker's moving tolerance (StaticDragWorker,
/// 1e-6), two periods; range(2): the predictor (StaticDrag::Predictor: 0 the node alone moved,
/// 1 the tangent's linear response). Counters per solve: the CPU time of this thread, Newton iterations,
/// tangents, force assemblies, substeps.
void staticDragMouse(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0)), perPeriod = static_cast<int>(st.range(1));
  const Scene sc = dragScene(n);
  StaticDrag drag(sc.model, staticEquilibrium(sc), (n + 1) * (n + 1) / 2);
  drag.setPredictor(static_cast<StaticDrag::Predictor>(st.range(2)));
  const Vec3 p0 = drag.position();
  long solves = 0;
  double cpu = 0;
  StaticDrag::Report work;
  for (auto _ : st) {
    const Vec3 target = p0 + Vec3(0, 0, 0.148 * std::sin(2 * M_PI * static_cast<double>(++solves) / perPeriod));
    const double c0 = threadCpuSeconds();
    work += drag.moveTo(target, nullptr, 1e-6);
    cpu += threadCpuSeconds() - c0;
  }
  const double k = static_cast<double>(std::max(1L, solves));
  st.counters["cpu_ms_per_solve"] = 1e3 * cpu / k;
  st.counters["newton_iterations"] = work.newtonIterations / k;
  st.counters["tangents"] = work.tangents / k;
  st.counters["assemblies"] = work.assemblies / k;
  st.counters["substeps"] = work.substeps / k;
  st.counters["halvings"] = work.halvings / k;
}

}  // namespace

BENCHMARK(compileModel)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(factorize)->ArgsProduct({{1, 2, 3, 4, 5, 6}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(explicitStep)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(explicitSetup)->ArgsProduct({{8, 16, 32, 64, 128}, {0}})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(explicitSetup)->ArgsProduct({{8, 16, 32, 64}, {1}})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(implicitIteration)->ArgsProduct({{8, 16, 32, 64}, {0}})->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(implicitIteration)->ArgsProduct({{8, 16, 32}, {1}})->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(pendulumIteration)->Unit(benchmark::kMicrosecond);
BENCHMARK(pendulumRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(staticDragSolve)->ArgsProduct({{16}, {0, 1, 2}})->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK(staticDragMouse)->ArgsProduct({{16}, {10, 30, 60}, {0, 1}})->Iterations(60)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
