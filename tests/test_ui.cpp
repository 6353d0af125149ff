// The GUI under Xvfb (CTest runs it through xvfb-run): the solver worker publishes snapshots
// and stops on request; the window shows the colored plate, follows edits of nodal coordinates,
// and runs an analysis on the worker thread while the UI takes the newest snapshot.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QTest>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "MainWindow.hpp"
#include "Scene.hpp"
#include "SolverWorker.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }

int distinctColors(const QImage& img) {
  std::set<QRgb> colors;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) colors.insert(img.pixel(x, y));
  return static_cast<int>(colors.size());
}

QImage shot(ui::MainWindow& w, const std::string& name) {
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  QImage img = w.view()->grabFramebuffer();
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui";
  std::filesystem::create_directories(dir);
  img.save(QString::fromStdString(dir + "/" + name + ".png"));
  w.grab().save(QString::fromStdString(dir + "/" + name + "-window.png"));
  return img;
}

}  // namespace

TEST(SolverWorker, PublishesSnapshotsInOrderAndStopsOnRequest) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=100", "analysis.dt=2e-5"});
  ui::SolverWorker w;
  w.start(sc);
  long last = 0;
  double lastT = -1;
  const auto start = std::chrono::steady_clock::now();
  // Until six snapshots have come (no fixed time: sanitizer builds are slow).
  while (last < 6 && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    const auto s = w.newest();
    if (s) {
      EXPECT_GE(s->serial, last);
      EXPECT_GE(s->t, lastT);
      last = s->serial;
      lastT = s->t;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(w.running());
  EXPECT_GT(last, 5);
  const auto t0 = std::chrono::steady_clock::now();
  w.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(500));  // one step, not one output
  EXPECT_FALSE(w.running());
  EXPECT_EQ(w.lastStatus(), "stopped");
  ASSERT_NE(w.newest(), nullptr);
  EXPECT_NEAR(w.newest()->t, 0.005 * (w.newest()->serial - 1), 1e-9);  // one per output step
}

TEST(Gui, ShowsTheColoredPlateAndFollowsEdits) {
  ui::MainWindow w(loadSceneFile(scenePath("fig2a-reconstruction")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QImage before = shot(w, "fig2a");
  EXPECT_GT(distinctColors(before), 100) << "the view looks blank";
  w.editor()->edit(0, 2, 0.4);  // r.z of node A up from −0.2
  EXPECT_DOUBLE_EQ(w.shape()[2], 0.4);
  const QImage after = shot(w, "fig2a-edited");
  EXPECT_NE(before, after);
  // Drag a gradient component: middle button on the cell of node 2's r_x.z, 50 px to the right.
  QWidget* vp = w.editor()->viewport();
  const QRect cell = w.editor()->visualRect(w.editor()->model()->index(2, 5));
  const QPointF p0 = cell.center(), p1 = p0 + QPointF(50, 0);
  QMouseEvent press(QEvent::MouseButtonPress, p0, vp->mapToGlobal(p0), Qt::MiddleButton, Qt::MiddleButton, Qt::NoModifier);
  QMouseEvent move(QEvent::MouseMove, p1, vp->mapToGlobal(p1), Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
  QMouseEvent release(QEvent::MouseButtonRelease, p1, vp->mapToGlobal(p1), Qt::MiddleButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(vp, &press);
  QApplication::sendEvent(vp, &move);
  QApplication::sendEvent(vp, &release);
  EXPECT_NEAR(w.shape()[12 * 2 + 5], -1.0 + 0.5, 1e-12);  // r_x.z of node C was −1
  w.setField("G");
  EXPECT_NE(shot(w, "fig2a-G"), after);
  w.resetShape();
  EXPECT_DOUBLE_EQ(w.shape()[2], -0.2);
}

TEST(Gui, RunsTheAnalysisOnAWorkerThread) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.3"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QImage start = shot(w, "pendulum-start");
  w.runAnalysis();
  const auto t0 = std::chrono::steady_clock::now();
  while (w.worker().running() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) QTest::qWait(20);
  w.poll();
  ASSERT_FALSE(w.worker().running());
  ASSERT_NE(w.worker().newest(), nullptr);
  EXPECT_NEAR(w.worker().newest()->t, 0.3, 1e-9);
  EXPECT_NE(w.statusText().toStdString().find("completed"), std::string::npos) << w.statusText().toStdString();
  EXPECT_NE(shot(w, "pendulum-0.3s"), start);
}

TEST(Gui, OpensAnotherSceneInANewWindow) {
  ui::MainWindow w(loadSceneFile(scenePath("fig2a-reconstruction")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.openScene(QString::fromStdString(scenePath("pendulum-3element")));
  QApplication::processEvents();
  EXPECT_FALSE(w.isVisible());
  ui::MainWindow* opened = nullptr;
  for (QWidget* tl : QApplication::topLevelWidgets())
    if (auto* mw = qobject_cast<ui::MainWindow*>(tl); mw && mw != &w && mw->isVisible()) opened = mw;
  ASSERT_NE(opened, nullptr);
  EXPECT_EQ(opened->editor()->rowCount(), 8);  // the three-element pendulum has 8 nodes
  EXPECT_EQ(opened->windowTitle(), "ancf: pendulum-3element");
  opened->close();  // deletes itself
  QApplication::processEvents();
}

int main(int argc, char** argv) {
  ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
