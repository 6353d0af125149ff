// `ancf bench`: what this machine does with the plate element (issue 21, part 4). Per-element
// rates of the force and force-and-tangent kernels (Mikkola & Shabana 2000, Eq. 16–19, batched
// as docs/performance.md describes) at the quadratures the shipped scenes use; the cost of an
// explicit step and of an implicit Newton iteration on flat N × N grids clamped along one side
// under gravity, one thread, each as a time and as a multiple of its kernels measured in the
// same run; the whole Simulation step of the one-element pendulum of Mikkola & Shabana (2000,
// Sec. 8); and the thread scaling of the explicit step on the largest grid. A time is the best
// of three timed loops, each at least a third of the budget long, in this thread's CPU time
// (on a busy machine the wall time of one thread is mostly its wait for a core), the thread
// scaling in wall time. No benchmark library: the measuring is here, for the tests and the
// command.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "Element.hpp"
#include "SceneSpec.hpp"  // Json
#include "Model.hpp"

namespace ancf {

struct BenchOptions {
  /// A run for CI and the tests (well under 5 s): small grids, short loops.
  bool quick = false;
  /// N of the N × N grids (empty: 8, 16, 32; quick: 2, 4). The thread scaling runs on the largest.
  std::vector<int> grids;
  /// Thread counts of the scaling (empty: 1, 2, 4, … and the OpenMP maximum).
  std::vector<int> threads;
  /// Seconds of timed loops per figure (0: 0.3, quick 0.01).
  double budgetSeconds = 0;
  /// Told what is measured next (a progress line); may be empty.
  std::function<void(const std::string&)> progress;
};

/// Where the figures were taken.
struct BenchMachine {
  std::string cpu;          ///< /proc/cpuinfo's model name
  int logicalCores = 0;     ///< std::thread::hardware_concurrency()
  int ompMaxThreads = 1;    ///< omp_get_max_threads() (1 without OpenMP)
  double loadAverage = -1;  ///< the 1-minute load average at the start (/proc/loadavg; −1 unknown)
  std::string compiler;     ///< "GCC 12.2.0"
  std::string buildType;    ///< CMAKE_BUILD_TYPE
  std::string cxxFlags;     ///< the flags of that build type, -march=native included when set
  std::string simd;         ///< Eigen's instruction sets in use ("SSE, SSE2")
  std::string eigen, cholmod, nlohmannJson, openmp, ancf;  ///< library versions
};

/// One element's kernels at one quadrature (seconds per call, one thread).
struct BenchKernel {
  QuadratureOrder q;
  double force = 0, tangent = 0;
};

/// A model's explicit step and Newton iteration against its own kernels (one thread).
struct BenchGrid {
  int n = 0;  ///< an n × n grid
  int elements = 0, freeCoordinates = 0;
  QuadratureOrder q;
  BenchKernel kernel;           ///< the model's first element
  double explicitStep = 0;      ///< [s]
  double explicitRatio = 0;     ///< explicitStep / (elements × kernel.force)
  double newtonIteration = 0;   ///< [s]
  double newtonRatio = 0;       ///< newtonIteration / (elements × kernel.tangent)
  double newtonIterations = 0;  ///< per step (full Newton, generalized-α, dt = 1e-3)
};

/// The one-element pendulum run by a whole Simulation (integrator, energy account, bookkeeping;
/// no observers), dt = 5e-4, 4 × 4 × 2 points.
struct BenchOneElement {
  BenchKernel kernel;
  double explicitStep = 0;      ///< one Simulation step, explicit (central difference) [s]
  double explicitRatio = 0;     ///< explicitStep / kernel.force
  double integratorStep = 0;    ///< ExplicitIntegrator::step alone [s]
  double assembly = 0;          ///< its force assembly [s]
  double massSolve = 0;         ///< its mass solve [s]
  double newtonIteration = 0;   ///< one Newton iteration of an implicit Simulation step [s]
  double newtonRatio = 0;       ///< newtonIteration / kernel.tangent
  double newtonIterations = 0;  ///< per step
};

/// The explicit step of the largest grid at each thread count (the thread count fixed: the
/// assembly's ThreadGovernor off), and at the OpenMP maximum with the governor (the default);
/// wall time.
struct BenchThreads {
  int n = 0, elements = 0;
  std::vector<int> threads;
  std::vector<double> explicitStep;  ///< [s], one per thread count
  std::vector<double> speedup;       ///< explicitStep at one thread (the first count) / explicitStep
  double governed = 0;               ///< [s], the default: the governor chooses
};

struct BenchReport {
  BenchMachine machine;
  BenchOptions options;  ///< as run (defaults filled in)
  std::vector<BenchKernel> kernels;
  BenchOneElement oneElement;
  std::vector<BenchGrid> grids;
  BenchThreads threads;
  double wallSeconds = 0;  ///< the whole measurement
  /// The report as data (the keys are listed in `ancf bench --help`).
  Json toJson() const;
  /// The report as markdown tables (what `ancf bench` prints, docs/performance.md quotes).
  std::string table() const;
};

/// The machine this runs on (no timing).
BenchMachine benchMachine();

/// A flat n × n grid of 1 m × 1 m × 0.01 m (E = 2e8 Pa, ν = 0.3, ρ = 1000 kg/m³) clamped (r and
/// r_y) along x = 0, under gravity: the model of the solver figures (also tests/bench/bench_solve).
Model benchGridModel(int n, QuadratureOrder q = {});

/// Measure (minutes by default, well under 5 s with quick). Leaves the OpenMP thread count as
/// it found it.
BenchReport runBench(BenchOptions options);

}  // namespace ancf
