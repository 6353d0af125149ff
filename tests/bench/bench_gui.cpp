// Frame rate and latency of the GUI's 3D view while a gradient's arrow tip is dragged (needs X:
// run under xvfb-run): a MainWindow with a 1280×720 view, synthetic mouse moves on the tip of a
// free gradient, each move followed by a repaint (the handles and arrows follow at once) and,
// until the worker has sampled the surface for that move, more repaints (what a user sees).
// Reported per scene: moves per second with a fresh colored surface each (fps), the mean and
// worst time from a move to its recolored surface on screen (latency), the worker's sampling
// time while dragging (coarse) and after the release (full), and repaint time alone.
// Run: xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_gui [SCENE ...]
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "MainWindow.hpp"
#include "Scene.hpp"

using namespace ancf;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void send(ui::PlateView* v, QEvent::Type type, QPointF p, Qt::MouseButton b, Qt::MouseButtons bs) {
  QMouseEvent e(type, p, v->mapToGlobal(p), b, bs, Qt::NoModifier);
  QApplication::sendEvent(v, &e);
}

int bench(const std::string& path, int node) {
  ui::MainWindow w(loadSceneFile(path));
  w.resize(1280, 720 + 260);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return 1;
  ui::PlateView* v = w.view();
  v->setMinimumSize(1280, 720);
  v->waitForFrame();
  if (node < 0) node = w.editor()->rowCount() / 2;  // the middle node: free on the clamped plate
  const int moves = 120;
  const QPointF tip = v->handleScreenPosition(node, 1), centre = v->handleScreenPosition(node, 0);
  const double radius = std::max(15.0, std::hypot(tip.x() - centre.x(), tip.y() - centre.y()));
  // Repaint alone (no new sampling), for reference.
  double repaint = 0;
  for (int k = 0; k < 30; ++k) {
    v->update();
    QApplication::processEvents();
    v->repaint();
    repaint += v->lastPaintSeconds();
  }
  repaint /= 30;
  const long paints0 = v->paints();

  send(v, QEvent::MouseButtonPress, tip, Qt::LeftButton, Qt::LeftButton);
  double latencySum = 0, latencyMax = 0, sampleSum = 0, moveSum = 0, repaintSum = 0;
  const auto t0 = Clock::now();
  for (int k = 1; k <= moves; ++k) {  // the tip circles the node on screen
    const double a = 2 * M_PI * k / moves;
    const QPointF p = centre + radius * QPointF(std::cos(a) * 0.8, std::sin(a) * 0.8);
    const auto m0 = Clock::now();
    send(v, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton);
    const auto m1 = Clock::now();
    moveSum += seconds(m0, m1);
    const long want = v->requestedFrame();
    v->repaint();
    repaintSum += seconds(m1, Clock::now());
    while (v->shownFrame() < want) {
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
      v->repaint();
    }
    const double l = seconds(m0, Clock::now());
    latencySum += l;
    latencyMax = std::max(latencyMax, l);
    sampleSum += v->lastSampleSeconds();
  }
  const double s = seconds(t0, Clock::now());
  const long paints = v->paints() - paints0;
  const int coarse = v->lastSampling();
  send(v, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
  v->waitForFrame();
  std::cout << w.windowTitle().toStdString() << " (" << w.editor()->rowCount() << " nodes), 1280x720, dragging r_x of node "
            << node << ":\n  " << moves / s << " fps with a recolored surface each move; latency mouse -> recolored frame mean "
            << 1e3 * latencySum / moves << " ms, worst " << 1e3 * latencyMax << " ms\n  sampling on the worker: "
            << 1e3 * sampleSum / moves << " ms while dragging (" << coarse << " per element edge), "
            << 1e3 * v->lastSampleSeconds() << " ms in full after release (" << v->lastSampling()
            << " per edge)\n  paintGL (VTK render, llvmpipe): " << 1e3 * repaint << " ms at rest; " << paints / s
            << " paints per second while dragging\n  UI thread per move: handling the mouse event " << 1e3 * moveSum / moves
            << " ms (handles, arrows, table row), first repaint " << 1e3 * repaintSum / moves << " ms\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  std::string here = __FILE__;  // …/tests/bench/bench_gui.cpp (CMake passes absolute paths)
  const std::string scenes = here.substr(0, here.rfind("/tests/bench/")) + "/scenes/";
  if (argc > 1) {
    for (int i = 1; i < argc; ++i)
      if (bench(argv[i], -1)) return 1;
    return 0;
  }
  if (bench(scenes + "fig2a-reconstruction.json", 1)) return 1;
  return bench(scenes + "clamped-plate-pressure.json", -1);
}
