// Cost of one element evaluation (force only; force and tangent) for the quadrature orders a
// user can choose, batched and point by point, of a global assembly, and of sampling the
// mid-surface for a picture. Run: build/tests/bench/bench_element
#include <benchmark/benchmark.h>

#include "Assembly.hpp"
#include "Element.hpp"
#include "Mesh.hpp"
#include "MidSurface.hpp"
#include "Model.hpp"

using namespace ancf;

namespace {

Mat3x16 deformed(const Mat3x16& E0) {
  Mat3x16 E = E0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 16; ++j) E(i, j) += 0.03 * std::sin(1.7 * i + 0.9 * j);
  return E;
}

/// One element of the paper's pendulum, deformed, for the quadrature order in the arguments;
/// with a tangent where withTangent.
void elementTerms(benchmark::State& st, bool withTangent, bool byBlocks = false, MaterialLaw law = MaterialLaw::Svk,
                  ElementFormulation formulation = ElementFormulation::Paper) {
  const ElementSize s{0.3, 0.3, 0.01};
  const Material mat{1e5, 0.3, 7810, law};
  const QuadratureOrder q{static_cast<int>(st.range(0)), static_cast<int>(st.range(1))};
  const Mat3x16 E0 = gridMesh(1, 1, s.a, s.b, s.t).referenceOf(0);
  const ElementReference ref = makeElementReference(s, E0, mat, q, nullptr, formulation);
  const Mat3x16 E = deformed(E0);
  double U;
  Vec48 Q;
  Mat48 K;
  ElasticWorkspace work;  // kept between evaluations, as the assembly keeps one per thread
  for (auto _ : st) {
    if (byBlocks) elasticTermsByBlocks(ref, mat, E, &U, &Q, withTangent ? &K : nullptr);
    else elasticTerms(ref, mat, E, work, &U, &Q, withTangent ? &K : nullptr);
    benchmark::DoNotOptimize(Q.data());
    benchmark::DoNotOptimize(K.data());
  }
}

void elementForce(benchmark::State& st) { elementTerms(st, false); }
void elementForceAndTangent(benchmark::State& st) { elementTerms(st, true); }
// The point-by-point loop the batched kernel replaced (the tests' reference).
void elementForceByBlocks(benchmark::State& st) { elementTerms(st, false, true); }
void elementForceAndTangentByBlocks(benchmark::State& st) { elementTerms(st, true, true); }

// The remedy law for Poisson thickness locking (a Voigt stiffness per point, Material.hpp).
void elementForceDecoupledThickness(benchmark::State& st) {
  elementTerms(st, false, false, MaterialLaw::SvkDecoupledThickness);
}
void elementForceAndTangentDecoupledThickness(benchmark::State& st) {
  elementTerms(st, true, false, MaterialLaw::SvkDecoupledThickness);
}

// The formulations of docs/element.md#formulations (their ratios to elementForce and
// elementForceAndTangent, same run, are the figures of issue 20).
void elementForceAns(benchmark::State& st) {
  elementTerms(st, false, false, MaterialLaw::Svk, ElementFormulation::Ans);
}
void elementForceAndTangentAns(benchmark::State& st) {
  elementTerms(st, true, false, MaterialLaw::Svk, ElementFormulation::Ans);
}
void elementForceAnsEas(benchmark::State& st) {
  elementTerms(st, false, false, MaterialLaw::Svk, ElementFormulation::AnsEas);
}
void elementForceAndTangentAnsEas(benchmark::State& st) {
  elementTerms(st, true, false, MaterialLaw::Svk, ElementFormulation::AnsEas);
}

void assembly(benchmark::State& st) {
  ModelSpec spec;
  const int n = static_cast<int>(st.range(0));
  spec.mesh = gridMesh(n, n, 1.0, 1.0, 0.01);
  spec.material = {1e6, 0.3, 1000};
  for (int c = 0; c < 9; ++c) spec.prescribed.push_back({c, {}});
  const Model m = Model::compile(spec);
  SystemPattern p(m);
  VecX e = m.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 1e-3 * std::sin(0.3 * i);
  AssemblyRequest req;
  req.wantMatrix = st.range(1) != 0;
  AssemblyResult out;
  for (auto _ : st) {
    assemble(m, p, e, req, out);
    benchmark::DoNotOptimize(out.Qk.data());
  }
  st.counters["elements"] = n * n;
}

/// Sampling the mid-surface with every field (what the GUI's worker does per frame) of an
/// n × n plate, deformed, at s points per element edge: 3 is the GUI's drag sampling on 32 × 32.
void sampleSurface(benchmark::State& st) {
  ModelSpec spec;
  const int n = static_cast<int>(st.range(0)), s = static_cast<int>(st.range(1));
  spec.mesh = gridMesh(n, n, 1.0, 1.0, 0.01);
  spec.material = {1e6, 0.3, 1000};
  const Model m = Model::compile(spec);
  VecX e = m.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 1e-3 * std::sin(0.3 * i);
  for (auto _ : st) {
    const SampledSurface out = sampleMidSurface(m, e, s);
    benchmark::DoNotOptimize(out.points.data());
  }
  st.counters["points"] = benchmark::Counter(double(n * n * s * s), benchmark::Counter::kIsIterationInvariantRate);
}

/// The same in formulation "ans" (range(1) = 1) or "ans-eas" (2) on 32 × 32, s = range(0): the
/// tied strains (and α) once per element, then the assumed strain at every sample point.
void sampleSurfaceAssumed(benchmark::State& st) {
  ModelSpec spec;
  const int n = 32, s = static_cast<int>(st.range(0));
  spec.mesh = gridMesh(n, n, 1.0, 1.0, 0.01);
  spec.material = {1e6, 0.3, 1000};
  spec.formulation = st.range(1) == 1 ? ElementFormulation::Ans : ElementFormulation::AnsEas;
  const Model m = Model::compile(spec);
  VecX e = m.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 1e-3 * std::sin(0.3 * i);
  for (auto _ : st) {
    const SampledSurface out = sampleMidSurface(m, e, s);
    benchmark::DoNotOptimize(out.points.data());
  }
  st.counters["points"] = benchmark::Counter(double(n * n * s * s), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(sampleSurfaceAssumed)->Args({3, 1})->Args({3, 2})->Args({9, 1})->Args({9, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(sampleSurface)->Args({1, 33})->Args({32, 3})->Args({32, 9})->Unit(benchmark::kMillisecond);
BENCHMARK(elementForce)->Args({4, 2})->Args({5, 3})->Args({10, 5})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAndTangent)->Args({4, 2})->Args({5, 3})->Args({10, 5})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceByBlocks)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAndTangentByBlocks)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceDecoupledThickness)->Args({4, 2})->Args({5, 3})->Args({10, 5})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAndTangentDecoupledThickness)->Args({4, 2})->Args({5, 3})->Args({10, 5})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAns)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAndTangentAns)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAnsEas)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(elementForceAndTangentAnsEas)->Args({4, 2})->Args({5, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(assembly)->Args({16, 0})->Args({16, 1})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
