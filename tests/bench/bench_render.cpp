// Headless rendering speed at 1280×720 for a plate of about 10k triangles (10 × 10 elements,
// 8 samples per edge: 9800 triangles), with element edges: frames per second of rendering and
// reading back the image, with and without re-sampling the surface each frame.
// Run: build/tests/bench/bench_render
#include <benchmark/benchmark.h>

#include "Mesh.hpp"
#include "Model.hpp"
#include "Offscreen.hpp"

using namespace ancf;

namespace {

Model plate() {
  ModelSpec spec;
  spec.mesh = gridMesh(10, 10, 1.0, 1.0, 0.01);
  spec.material = {1e6, 0.3, 1000};
  const Model m = Model::compile(spec);
  return m;
}

VecX wave(const Model& m, double phase) {
  VecX e = m.initialPositions;
  for (int n = 0; n < m.mesh.nodeCount(); ++n) {
    const double x = e[positionIndex(n, 0)], y = e[positionIndex(n, 1)];
    e[positionIndex(n, 2)] = 0.1 * std::sin(6 * x + phase) * std::cos(4 * y);
    e[coordinateIndex(n, NodalVector::r_x, 2)] = 0.6 * std::cos(6 * x + phase) * std::cos(4 * y);
    e[coordinateIndex(n, NodalVector::r_y, 2)] = -0.4 * std::sin(6 * x + phase) * std::sin(4 * y);
  }
  return e;
}

void renderFrames(benchmark::State& st) {
  const Model m = plate();
  render::RenderOptions o;
  o.width = 1280;
  o.height = 720;
  o.sampling = 8;
  o.edges = st.range(0) != 0;
  render::OffscreenRenderer r(m, o);
  std::vector<VecX> states;
  for (int k = 0; k < 16; ++k) states.push_back(wave(m, 0.4 * k));
  r.fitCamera(states);
  r.setRange(0.5, 1.5);
  size_t k = 0;
  for (auto _ : st) {
    const render::Frame& f = r.render(states[k++ % states.size()], 0.0);
    benchmark::DoNotOptimize(f.rgb.data());
  }
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["triangles"] = 10 * 10 * 2 * 7 * 7;
}

}  // namespace

BENCHMARK(renderFrames)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_MAIN();
