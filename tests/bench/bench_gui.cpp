// Frame rate of the GUI's view (needs X: run under xvfb-run): a 10 × 10 plate sampled 8 per edge
// (9800 triangles) in a 1280×720 PlateView, re-sampled and repainted each frame.
// Run: xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_gui
#include <QApplication>
#include <QTest>
#include <chrono>
#include <cmath>
#include <iostream>

#include "Mesh.hpp"
#include "Model.hpp"
#include "PlateView.hpp"

using namespace ancf;

int main(int argc, char** argv) {
  ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  ModelSpec spec;
  spec.mesh = gridMesh(10, 10, 1.0, 1.0, 0.01);
  spec.material = {1e6, 0.3, 1000};
  const Model m = Model::compile(spec);
  render::RenderOptions o;
  o.sampling = 8;
  ui::PlateView view(m, o);
  view.resize(1280, 720);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) return 1;
  auto wave = [&](double phase) {
    VecX e = m.initialPositions;
    for (int n = 0; n < m.mesh.nodeCount(); ++n) {
      const double x = e[12 * n], y = e[12 * n + 1];
      e[12 * n + 2] = 0.1 * std::sin(6 * x + phase) * std::cos(4 * y);
      e[12 * n + 5] = 0.6 * std::cos(6 * x + phase) * std::cos(4 * y);
    }
    return e;
  };
  view.showState(wave(0), 0);
  view.repaint();
  const int frames = 200;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    view.showState(wave(0.05 * k), 0.01 * k);
    view.repaint();  // paintGL now
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "PlateView 1280x720, 9800 triangles: " << frames / s << " frames per second (" << frames << " frames, " << s
            << " s)\n";
  return 0;
}
