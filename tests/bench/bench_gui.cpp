// Frame rate and latency of the GUI's 3D view while a gradient's arrow tip is dragged (needs X:
// run under xvfb-run): a MainWindow with a 1280×720 view; synthetic mouse moves every 8 ms (as a
// mouse reports) swing the r_x tip of a free node for 4 s while the event loop runs as in the
// application. Reported per scene: frames drawn per second, recolored surfaces drawn per second,
// the mean and worst time from a mouse move to the buffer swap of the frame that first shows
// its recolored surface (latency), the worker's sampling time while dragging (coarse) and after
// the release (full), the VTK render time at rest (and without handles, edges, arrows), and the
// UI thread's time per mouse move. Then the static drag of the 16 × 16 clamped plate's centre
// (equilibria re-solved per second), and the three-element pendulum playing for 4 s.
// --static-drag N: the static drag alone on the N × N plate; --pull N: the pull of the N × N
// clamped plate during an explicit run (benchPull).
// Run: xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_gui [SCENE ... | --static-drag N | --pull N]
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "CpuTime.hpp"
#include "Format.hpp"
#include "MainWindow.hpp"
#include "PullTool.hpp"
#include "Scene.hpp"
#include "StableStep.hpp"
#include "StaticDragTool.hpp"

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
  const QPointF tip = v->handleScreenPosition(node, 1), centre = v->handleScreenPosition(node, 0);
  const double radius = std::max(15.0, std::hypot(tip.x() - centre.x(), tip.y() - centre.y()));
  // Repaint alone (no new sampling), for reference.
  double repaint = 0;
  for (int k = 0; k < 30; ++k) {
    v->requestRender();
    QApplication::processEvents();
    v->renderNow();
    repaint += v->stats().lastPaintSeconds;
  }
  repaint /= 30;
  // Where a render goes: the same without the handles, then also without the element edges,
  // then also without the gradient arrows, then also without node labels.
  auto renderMs = [&] {
    double sum = 0;
    for (int k = 0; k < 20; ++k) {
      v->renderNow();
      sum += v->stats().lastPaintSeconds;
    }
    return 1e3 * sum / 20;
  };
  double parts[5];
  parts[0] = renderMs();
  v->setHandlesVisible(false);
  parts[1] = renderMs();
  v->setEdgesVisible(false);
  parts[2] = renderMs();
  v->setArrowFactor(1e-9);
  parts[3] = renderMs();
  const bool labels = v->pipeline().marks().nodeLabels();
  v->setNodeLabels(false);
  parts[4] = renderMs();
  v->setNodeLabels(labels);
  v->setHandlesVisible(true);
  v->setEdgesVisible(true);
  v->setArrowFactor(1);
  v->waitForFrame();
  // A whole frame at rest: the render, the buffer swap and the events between frames.
  const auto f0 = Clock::now();
  for (int k = 0; k < 30; ++k) {
    v->requestRender();
    QApplication::processEvents();
  }
  const double frameAtRest = seconds(f0, Clock::now()) / 30;
  const long paints0 = v->stats().paints;
  const double paintTotal0 = v->stats().paintSecondsTotal;

  send(v, QEvent::MouseButtonPress, tip, Qt::LeftButton, Qt::LeftButton);
  // A mouse reports about every 8 ms: moves come from a timer while the event loop runs as in
  // the application (updates coalesce; the worker samples the newest request).
  v->resetLatency();
  const long frames0 = v->stats().framesShown;
  int k = 0;
  double moveSum = 0, sampleSum = 0;
  long samples = 0, lastFrame = frames0;
  QTimer mouse;
  QObject::connect(&mouse, &QTimer::timeout, [&] {
    const double a = 2 * M_PI * (++k) / 250.0;  // the tip circles the node on screen
    const QPointF p = centre + radius * QPointF(std::cos(a) * 0.8, std::sin(a) * 0.8);
    const auto m0 = Clock::now();
    send(v, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton);
    moveSum += seconds(m0, Clock::now());
    if (v->stats().framesShown != lastFrame) {
      lastFrame = v->stats().framesShown;
      sampleSum += v->stats().lastSampleSeconds;
      ++samples;
    }
  });
  const auto t0 = Clock::now();
  mouse.start(8);
  QTest::qWait(4000);
  mouse.stop();
  const double s = seconds(t0, Clock::now());
  const long paints = v->stats().paints - paints0, frames = v->stats().framesShown - frames0;
  const double dragRender = (v->stats().paintSecondsTotal - paintTotal0) / std::max(1L, paints);
  const ui::PlateView::Latency lat = v->stats().latency;
  const int coarse = v->stats().lastSampling;
  send(v, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
  v->waitForFrame();
  std::cout << w.windowTitle().toStdString() << " (" << w.editor()->rowCount()
            << " nodes), view 1280x720, dragging r_x of node " << node << " for " << s << " s, " << k
            << " mouse moves:\n  " << paints / s << " frames per second, " << frames / s
            << " of them recolored surfaces; latency mouse move -> recolored surface on screen: mean "
            << (lat.frames ? 1e3 * lat.sum / lat.frames : 0) << " ms, worst " << 1e3 * lat.max
            << " ms\n  sampling on the worker: " << (samples ? 1e3 * sampleSum / samples : 0) << " ms while dragging ("
            << coarse << " per element edge), " << 1e3 * v->stats().lastSampleSeconds << " ms in full after release ("
            << v->stats().lastSampling << " per edge)\n  VTK render (llvmpipe) while dragging: " << 1e3 * dragRender
            << " ms; at rest: " << 1e3 * repaint << " ms (without handles " << parts[1] << ", also without edges "
            << parts[2] << ", also without arrows " << parts[3] << ", also without node labels " << parts[4]
            << "), a whole frame at rest (render, buffer swap, events) " << 1e3 * frameAtRest
            << " ms; UI thread per mouse move (handles, arrows, table row): " << 1e3 * moveSum / std::max(1, k)
            << " ms\n";
  return 0;
}

/// The three-element pendulum playing (as fast as it computes) for 4 s: paints and snapshots
/// shown per second, and how far the run got.
int benchPlayback(const std::string& path) {
  ui::MainWindow w(loadSceneFile(path, {"analysis.t_end=100"}));
  w.resize(1280, 720 + 260);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return 1;
  ui::PlateView* v = w.view();
  v->setMinimumSize(1280, 720);
  v->waitForFrame();
  const long paints0 = v->stats().paints, frames0 = v->stats().framesShown;
  v->resetLatency();
  const auto t0 = Clock::now();
  w.play();
  QTest::qWait(4000);
  const double s = seconds(t0, Clock::now());
  w.pause();
  w.poll();
  const ui::PlateView::Latency lat = v->stats().latency;
  std::cout << w.windowTitle().toStdString() << " playing for " << s
            << " s (view 1280x720): " << (v->stats().paints - paints0) / s << " frames per second, "
            << (v->stats().framesShown - frames0) / s << " snapshots shown per second, " << w.history().size()
            << " stored, t reached " << (w.history().empty() ? 0.0 : w.history().back()->t)
            << " s; latency snapshot request -> painted mean " << (lat.frames ? 1e3 * lat.sum / lat.frames : 0)
            << " ms\n";
  w.stopAnalysis();
  return 0;
}

/// The static drag (issue 19) on the clamped plate refined to n × n: its static run finished,
/// the centre node's dot dragged up and down along z (Z held) for 4 s by mouse moves every 8 ms:
/// equilibria re-solved per second (each at the newest mouse position, superseded solves not
/// counted), equilibria shown per second, Newton iterations per equilibrium.
int benchStaticDrag(const std::string& path, int n) {
  ui::MainWindow w(loadSceneFile(path, {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n),
                                        "output.points=[]", "loads[0].pressure=0.5"}));
  w.resize(1280, 720 + 260);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return 1;
  ui::PlateView* v = w.view();
  v->setMinimumSize(1280, 720);
  w.runAnalysis();
  while (w.worker().running()) QTest::qWait(20);
  w.poll();
  v->waitForFrame();
  ui::StaticDragTool* tool = w.staticDragTool();
  if (!tool->available()) {
    std::cerr << "static drag: the equilibrium is not shown (" << w.statusText().toStdString() << ")\n";
    return 1;
  }
  const int node = (n + 1) * (n + 1) / 2;  // the centre
  const QPointF centre = v->handleScreenPosition(node, 0);
  const Vec3 anchor = v->state().segment<3>(positionIndex(node));
  QTest::keyPress(v, Qt::Key_Z);
  send(v, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  int k = 0;
  long iterations = 0, tangents = 0, lastSerial = 0;
  QTimer mouse;
  QObject::connect(&mouse, &QTimer::timeout, [&] {
    const double a = 2 * M_PI * (++k) / 250.0;  // up and down, 2 s a period
    send(v, QEvent::MouseMove, centre + QPointF(0, -60 * std::sin(a)), Qt::NoButton, Qt::LeftButton);
    if (const auto s = tool->worker().newest(); s && s->serial != lastSerial && s->reached) {
      lastSerial = s->serial;
      iterations += s->report.newtonIterations;
      tangents += s->report.tangents;
    }
  });
  const long shown0 = tool->equilibriaShown();
  const ui::PlateView::Stats view0 = v->stats();
  const double ui0 = threadCpuSeconds(), process0 = processCpuSeconds();
  const auto t0 = Clock::now();
  mouse.start(8);
  QTest::qWait(4000);
  mouse.stop();
  const double s = seconds(t0, Clock::now());
  const double uiCpu = threadCpuSeconds() - ui0, processCpu = processCpuSeconds() - process0;
  const ui::PlateView::Stats view1 = v->stats();
  const ui::StaticDragWorker::Stats work = tool->worker().stats();
  const long reached = tool->worker().reached(), superseded = tool->worker().superseded();
  const long shown = tool->equilibriaShown() - shown0;
  send(v, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
  QTest::keyRelease(v, Qt::Key_Z);
  while (tool->dragging()) QTest::qWait(10);
  std::cout << "static drag of the centre of the " << n << "x" << n << " clamped plate (" << w.editor()->rowCount()
            << " nodes) for " << s << " s, " << k << " mouse moves: " << reached / s
            << " equilibria re-solved per second (" << superseded << " solves superseded by a newer move), "
            << shown / s << " shown per second, " << (lastSerial ? double(iterations) / std::max(1L, reached) : 0)
            << " Newton iterations and " << (lastSerial ? double(tangents) / std::max(1L, reached) : 0)
            << " tangents per equilibrium\n";
  // Where the time goes, in CPU time (what a loaded machine does not change much).
  const double solves = std::max(1L, work.solves);
  const long paints = view1.paints - view0.paints, frames = view1.framesShown - view0.framesShown;
  std::cout << "  solver thread: " << work.solves << " solves, " << 1e3 * work.cpuSeconds / solves
            << " ms CPU per solve; per solve " << work.work.substeps / solves << " substeps, "
            << work.work.newtonIterations / solves << " Newton iterations, " << work.work.tangents / solves
            << " tangents, " << work.work.assemblies / solves << " force assemblies, " << work.work.halvings / solves
            << " halvings; the mouse's 60 pixels move the node by "
            << (ui::dragAlongAxis(v->viewProjection(), anchor, 2, centre.x(), centre.y(), centre.x(), centre.y() - 60) -
                anchor)
                   .norm()
            << " m\n  UI thread: " << 1e3 * uiCpu / s << " ms CPU per second, " << (shown ? 1e3 * uiCpu / shown : 0)
            << " ms per equilibrium shown; VTK render "
            << 1e3 * (view1.paintSecondsTotal - view0.paintSecondsTotal) / std::max(1L, paints) << " ms per frame ("
            << paints / s << " frames per second); sampling (its thread) "
            << 1e3 * (view1.sampleSecondsTotal - view0.sampleSecondsTotal) / std::max(1L, frames) << " ms per surface ("
            << view1.lastSampling << " per element edge); the process " << processCpu / s << " CPU seconds per second\n";
  return 0;
}

/// The pull (issue 19) on the clamped plate refined to n × n, run explicitly (dt half the stable
/// step by the element bound, a frame every 20 steps): 3 s of the run alone, then 4 s with its
/// centre pulled by Ctrl+drag (PullTool) up and down on screen by mouse moves every 8 ms.
/// Reported: frames drawn per second while pulling, the mouse-to-screen latency (from a mouse
/// move to the first frame shown whose snapshot's pull has that move's target; ±8 ms, the
/// timer's period), and the run's steps per second while pulling against before.
int benchPull(const std::string& path, int n) {
  const std::vector<std::string> mesh = {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n),
                                         "output.points=[]"};
  const Scene plain = loadSceneFile(path, mesh);
  const double dt = 0.5 * 2 / std::sqrt(elementFrequencyBound(plain.model, plain.model.initialPositions));
  std::vector<std::string> sets = mesh;
  for (const std::string& a : {"analysis={\"kind\": \"explicit\", \"t_end\": 1e6, \"dt\": " + formatNumber(dt, 17) + "}",
                               "output.interval=" + formatNumber(20 * dt, 17)})
    sets.push_back(a);
  ui::MainWindow w(loadSceneFile(path, sets));
  w.resize(1280, 720 + 260);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return 1;
  ui::PlateView* v = w.view();
  v->setMinimumSize(1280, 720);
  v->waitForFrame();
  const int node = (n + 1) * (n + 1) / 2;                                   // the centre
  const QPointF centre = v->handleScreenPosition(node, 0) + QPointF(3, 3);  // on the plate, off the dot
  w.runAnalysis();
  auto steps = [&] {
    const auto s = w.worker().newest();
    return s ? s->record.steps : 0L;
  };
  QTest::qWait(500);  // the run's start
  const long s0 = steps();
  const auto a0 = Clock::now();
  QTest::qWait(3000);
  const double alone = (steps() - s0) / seconds(a0, Clock::now());
  ui::PullTool* tool = w.pullTool();
  if (!tool->mouse(0, centre.x(), centre.y(), true, true)) {
    std::cerr << "pull: nothing grabbed at the centre\n";
    return 1;
  }
  std::vector<std::pair<Vec3, Clock::time_point>> moves;  // each move's target and when it was given
  std::vector<bool> seen;
  double latencySum = 0, latencyMax = 0;
  long latencies = 0, lastFrame = v->stats().framesShown;
  int k = 0;
  QTimer mouse;
  QObject::connect(&mouse, &QTimer::timeout, [&] {
    const auto now = Clock::now();
    if (v->stats().framesShown != lastFrame) {  // a frame was shown: which move does it show?
      lastFrame = v->stats().framesShown;
      const auto s = w.worker().newest();
      for (size_t i = moves.size(); s && s->pull && i-- > 0;)
        if (moves[i].first == s->pull->target) {
          if (!seen[i]) {
            const double l = seconds(moves[i].second, now);
            latencySum += l, latencyMax = std::max(latencyMax, l), ++latencies;
            std::fill(seen.begin(), seen.begin() + static_cast<long>(i) + 1, true);
          }
          break;
        }
    }
    const double a = 2 * M_PI * (++k) / 250.0;  // up and down, 2 s a period
    tool->mouse(1, centre.x(), centre.y() - 60 * std::sin(a), true, true);
    moves.emplace_back(tool->gesture()->pull().target, now);
    seen.push_back(false);
  });
  const long paints0 = v->stats().paints, frames0 = v->stats().framesShown, p0 = steps();
  const ui::PlateView::Stats view0 = v->stats();
  const double ui0 = threadCpuSeconds(), process0 = processCpuSeconds();
  const auto t0 = Clock::now();
  mouse.start(8);
  QTest::qWait(4000);
  mouse.stop();
  const double s = seconds(t0, Clock::now());
  const double uiCpu = threadCpuSeconds() - ui0, processCpu = processCpuSeconds() - process0;
  const ui::PlateView::Stats view1 = v->stats();
  const double pulled = (steps() - p0) / s;
  const long paints = v->stats().paints - paints0, frames = v->stats().framesShown - frames0;
  tool->mouse(2, centre.x(), centre.y(), true, true);
  w.stopAnalysis();
  std::cout << "pull of the centre of the " << n << "x" << n << " clamped plate, explicit (dt " << dt << " s), for "
            << s << " s, " << k << " mouse moves: " << paints / s << " frames per second (" << frames / s
            << " new states), latency mouse move -> first frame with its target: mean "
            << (latencies ? 1e3 * latencySum / latencies : 0) << " ms, worst " << 1e3 * latencyMax << " ms ("
            << latencies << " moves seen); steps per second " << pulled << " pulling, " << alone << " before (ratio "
            << (alone > 0 ? pulled / alone : 0) << ")\n";
  // Where the time goes, in CPU time (what a loaded machine does not change much).
  std::cout << "  UI thread: " << 1e3 * uiCpu / s << " ms CPU per second, " << 1e3 * uiCpu / std::max(1L, paints)
            << " ms per frame; VTK render "
            << 1e3 * (view1.paintSecondsTotal - view0.paintSecondsTotal) / std::max(1L, paints)
            << " ms per frame; sampling (its thread) "
            << 1e3 * (view1.sampleSecondsTotal - view0.sampleSecondsTotal) / std::max(1L, frames) << " ms per surface ("
            << view1.lastSampling << " per element edge); the process " << processCpu / s << " CPU seconds per second\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  std::string here = __FILE__;  // …/tests/bench/bench_gui.cpp (CMake passes absolute paths)
  const std::string scenes = here.substr(0, here.rfind("/tests/bench/")) + "/scenes/";
  if (argc > 2 && std::string(argv[1]) == "--pull")
    return benchPull(scenes + "clamped-plate-pressure.json", std::stoi(argv[2]));
  if (argc > 2 && std::string(argv[1]) == "--static-drag")
    return benchStaticDrag(scenes + "clamped-plate-pressure.json", std::stoi(argv[2]));
  if (argc > 1) {
    for (int i = 1; i < argc; ++i)
      if (bench(argv[i], -1)) return 1;
    return 0;
  }
  if (bench(scenes + "fig2a-reconstruction.json", 1)) return 1;
  if (bench(scenes + "clamped-plate-pressure.json", -1)) return 1;
  if (benchStaticDrag(scenes + "clamped-plate-pressure.json", 16)) return 1;
  return benchPlayback(scenes + "pendulum-3element.json");
}
