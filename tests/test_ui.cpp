// The GUI under Xvfb (CTest runs it through xvfb-run): the solver worker publishes snapshots
// and stops on request; the window shows the colored plate, follows edits of nodal coordinates,
// and runs an analysis on the worker thread while the UI takes the newest snapshot.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QMessageBox>
#include <QMimeData>
#include <QUrl>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <fstream>
#include <iostream>
#include <sstream>
#include <QTest>
#include <QTimer>
#include <functional>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <QValueAxis>
#include <QWheelEvent>
#include <array>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "EditRules.hpp"
#include "ForceArrow.hpp"
#include "Format.hpp"
#include "LiveControls.hpp"
#include "LivePlot.hpp"
#include "MidSurface.hpp"
#include "ModelMarks.hpp"
#include "MainWindow.hpp"
#include "NodeEditor.hpp"
#include "PullTool.hpp"
#include "PullsCsv.hpp"
#include "StaticDrag.hpp"
#include "StaticDragTool.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "SceneWrite.hpp"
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
  EXPECT_TRUE(w.view()->waitForFrame());
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  QImage img = w.view()->grabFramebuffer();
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui";
  std::filesystem::create_directories(dir);
  img.save(QString::fromStdString(dir + "/" + name + ".png"));
  w.windowImage().save(QString::fromStdString(dir + "/" + name + "-window.png"));
  return img;
}

/// A synthetic mouse drag in the view: press at `from`, moves in `steps`, release at `to`.
void dragInView(ui::PlateView* v, QPointF from, QPointF to, Qt::KeyboardModifiers mods = Qt::NoModifier, int steps = 8) {
  QMouseEvent press(QEvent::MouseButtonPress, from, v->mapToGlobal(from), Qt::LeftButton, Qt::LeftButton, mods);
  QApplication::sendEvent(v, &press);
  for (int k = 1; k <= steps; ++k) {
    const QPointF p = from + (to - from) * (double(k) / steps);
    QMouseEvent move(QEvent::MouseMove, p, v->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(v, &move);
    QApplication::processEvents();
  }
  QMouseEvent release(QEvent::MouseButtonRelease, to, v->mapToGlobal(to), Qt::LeftButton, Qt::NoButton, mods);
  QApplication::sendEvent(v, &release);
}

void hoverInView(ui::PlateView* v, QPointF p) {
  QMouseEvent move(QEvent::MouseMove, p, v->mapToGlobal(p), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(v, &move);
}

/// Every coordinate of a and b equal except [from, from + 3).
void expectOnlyChanged(const VecX& before, const VecX& after, int from) {
  ASSERT_EQ(before.size(), after.size());
  for (int i = 0; i < before.size(); ++i) {
    if (i < from || i >= from + 3) { EXPECT_EQ(before[i], after[i]) << "coordinate " << i << " changed"; }
  }
  EXPECT_NE(Vec3(before.segment<3>(from)), Vec3(after.segment<3>(from)));
}

std::unique_ptr<ui::MainWindow> openFig2a() {
  auto w = std::make_unique<ui::MainWindow>(loadSceneFile(scenePath("fig2a-reconstruction")));
  w->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get(), 30000));
  EXPECT_TRUE(w->view()->waitForFrame());
  return w;
}

std::string outPath(const std::string& name) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

QMessageBox* visibleBox(QWidget* w, const QString& name) {
  for (QMessageBox* b : w->findChildren<QMessageBox*>(name))
    if (b->isVisible()) return b;
  return nullptr;
}

std::vector<ui::MainWindow*> otherWindows(QWidget* w) {
  std::vector<ui::MainWindow*> out;
  for (QWidget* tl : QApplication::topLevelWidgets())
    if (auto* mw = qobject_cast<ui::MainWindow*>(tl); mw && mw != w && mw->isVisible()) out.push_back(mw);
  return out;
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
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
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
  QMouseEvent press(QEvent::MouseButtonPress, p0, vp->mapToGlobal(p0), Qt::MiddleButton, Qt::MiddleButton,
                    Qt::NoModifier);
  QMouseEvent move(QEvent::MouseMove, p1, vp->mapToGlobal(p1), Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
  QMouseEvent release(QEvent::MouseButtonRelease, p1, vp->mapToGlobal(p1), Qt::MiddleButton, Qt::NoButton,
                      Qt::NoModifier);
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
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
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
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.openScene(QString::fromStdString(scenePath("pendulum-3element")));
  QApplication::processEvents();
  EXPECT_FALSE(w.isVisible());
  ui::MainWindow* opened = nullptr;
  for (QWidget* tl : QApplication::topLevelWidgets())
    if (auto* mw = qobject_cast<ui::MainWindow*>(tl); mw && mw != &w && mw->isVisible()) opened = mw;
  ASSERT_NE(opened, nullptr);
  EXPECT_EQ(opened->editor()->rowCount(), 8);  // the three-element pendulum has 8 nodes
  EXPECT_EQ(opened->windowTitle().toStdString(), "ancf: pendulum-3element (pendulum-3element.json)[*]");
  opened->close();  // deletes itself
  QApplication::processEvents();
}

TEST(Gui, HoverOverAnArrowTipShowsWhichGradient) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  hoverInView(v, v->handleScreenPosition(1, 1) + QPointF(2, -1));
  EXPECT_EQ(v->hovered().node, 1);
  EXPECT_EQ(v->hovered().vector, 1);
  EXPECT_EQ(v->hoverText().toStdString(), "node B (1), r_x = (1, 0, 1), |r_x| = 1.41421");
  hoverInView(v, v->handleScreenPosition(2, 0));
  EXPECT_EQ(v->hovered().node, 2);
  EXPECT_EQ(v->hovered().vector, 0);
  EXPECT_NE(v->hoverText().indexOf("node C (2), r = (0.7, 0.7, -0.2)"), -1) << v->hoverText().toStdString();
}

TEST(Gui, RealInputOnTheNativeViewWindowReachesTheView) {
  // The scene is drawn in a native window inside the view widget: the window system delivers
  // the mouse and the keys to that window (QTest's QWindow functions go the same way), and they
  // must reach the view's handlers, and the main window's shortcuts must still work.
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  QWindow* win = v->nativeWindow();
  ASSERT_NE(win, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(win, 30000));
  EXPECT_EQ(win->size(), v->size());
  const VecX e0 = w->shape();
  const QPointF tip = v->handleScreenPosition(1, 1), to = tip + QPointF(-25, -35);  // r_x of node B
  QTest::mouseMove(win, tip.toPoint());
  EXPECT_EQ(v->hovered().node, 1);
  EXPECT_EQ(v->hovered().vector, 1);
  QTest::mousePress(win, Qt::LeftButton, Qt::NoModifier, tip.toPoint());
  for (int k = 1; k <= 8; ++k) QTest::mouseMove(win, (tip + (to - tip) * (k / 8.0)).toPoint());
  QTest::mouseRelease(win, Qt::LeftButton, Qt::NoModifier, to.toPoint());
  const VecX e1 = w->shape();
  expectOnlyChanged(e0, e1, 12 * 1 + 3);
  EXPECT_NE(Vec3(e1.segment<3>(15)), Vec3(e0.segment<3>(15)));
  EXPECT_NEAR(Vec3(e1.segment<3>(15)).norm(), std::sqrt(2.0), 1e-12);
  ASSERT_TRUE(v->waitForFrame());
  // Ctrl+Z typed while the native window has the focus undoes the drag.
  w->activateWindow();
  win->requestActivate();
  QTest::qWait(50);
  QTest::keyClick(win, Qt::Key_Z, Qt::ControlModifier);
  QApplication::processEvents();
  EXPECT_EQ(w->shape(), e0);
  // F fits the view (a key the view takes).
  QTest::keyClick(win, Qt::Key_F);
  EXPECT_TRUE(v->waitForFrame());
  // A Shift+drag (length only) of D's r_x tip after B's drag selects D's row alone: the held
  // Shift must not extend the table's selection from B's row.
  const QPointF d = v->handleScreenPosition(3, 1), d1 = d + (d - v->handleScreenPosition(3, 0)) * 0.3;
  QTest::mousePress(win, Qt::LeftButton, Qt::ShiftModifier, d.toPoint());
  QTest::mouseMove(win, d1.toPoint());
  QTest::mouseRelease(win, Qt::LeftButton, Qt::ShiftModifier, d1.toPoint());
  const auto rows = w->editor()->selectionModel()->selectedRows();
  ASSERT_EQ(rows.size(), 1);
  EXPECT_EQ(rows[0].row(), 3);
}

TEST(Gui, DragSamplingAdaptsToTheTimeAFrameTakes) {
  // The 32 × 32 plate starts at 3 samples per element edge while dragging (about 10k points).
  ui::MainWindow w(loadSceneFile(scenePath("clamped-plate-pressure")));
  ui::PlateView* v = w.view();
  ASSERT_EQ(v->dragSampling(), 3);
  for (int k = 0; k < 7; ++k) v->adaptDragSampling(0.1);
  EXPECT_EQ(v->dragSampling(), 3);  // not before 8 frames
  v->adaptDragSampling(0.1);
  EXPECT_EQ(v->dragSampling(), 2);  // slow: fewer
  for (int k = 0; k < 16; ++k) v->adaptDragSampling(0.1);
  EXPECT_EQ(v->dragSampling(), 2);  // never below 2
  for (int k = 0; k < 8; ++k) v->adaptDragSampling(0.030);
  EXPECT_EQ(v->dragSampling(), 2);  // between the bounds: kept
  for (int k = 0; k < 16; ++k) v->adaptDragSampling(0.005);
  EXPECT_EQ(v->dragSampling(), 4);  // fast: more, one step per 8 frames
  // One element (1089 points at 33 per edge) keeps its full sampling however slow a frame is.
  ui::MainWindow one(loadSceneFile(scenePath("fig2a-reconstruction")));
  ASSERT_EQ(one.view()->dragSampling(), 33);
  for (int k = 0; k < 40; ++k) one.view()->adaptDragSampling(0.1);
  EXPECT_EQ(one.view()->dragSampling(), 33);
}

TEST(Gui, ASceneDroppedOnTheNativeViewWindowOpens) {
  // As one dropped anywhere else on the main window: the drop goes on from the view.
  auto w = openFig2a();
  QWindow* win = w->view()->nativeWindow();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(win, 30000));
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(scenePath("pendulum-3element")))});
  const QPointF centre(win->width() / 2.0, win->height() / 2.0);
  QDragEnterEvent enter(centre.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(win, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(win, &drop);
  QApplication::processEvents();
  ui::MainWindow* opened = nullptr;
  for (QWidget* tl : QApplication::topLevelWidgets())
    if (auto* mw = qobject_cast<ui::MainWindow*>(tl); mw && mw != w.get() && mw->isVisible()) opened = mw;
  ASSERT_NE(opened, nullptr);
  EXPECT_EQ(opened->editor()->rowCount(), 8);  // the three-element pendulum
  opened->close();
  QApplication::processEvents();
}

TEST(Gui, DragGradientTipSwingsExactlyThatGradientAndRecolors) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  w->setField("E");
  const QImage before = shot(*w, "drag-before");
  const VecX e0 = w->shape();
  const QPointF tip = v->handleScreenPosition(1, 1), to = tip + QPointF(-25, -35);  // r_x of node B
  dragInView(v, tip, to);
  const VecX e1 = w->shape();
  expectOnlyChanged(e0, e1, 12 * 1 + 3);
  EXPECT_NEAR(Vec3(e1.segment<3>(15)).norm(), std::sqrt(2.0), 1e-12);  // the length stays
  const QPointF now = v->handleScreenPosition(1, 1);                   // the tip is under the mouse
  EXPECT_NEAR(now.x(), to.x(), 1e-6);
  EXPECT_NEAR(now.y(), to.y(), 1e-6);
  EXPECT_EQ(v->state(), e1);
  // The table follows, and selects node B's row.
  EXPECT_EQ(w->editor()->currentRow(), 1);
  for (int k = 3; k < 6; ++k) {
    QTableWidgetItem* cell = w->editor()->item(1, k);
    ASSERT_NE(cell, nullptr);
    EXPECT_EQ(w->editor()->value(1, k), e1[12 + k]);
    EXPECT_EQ(cell->text(), QString::number(e1[12 + k], 'g', 6));
  }
  // The view recolors: E = r_x·r_x changes near B.
  const QImage after = shot(*w, "drag-after");
  EXPECT_NE(before, after);
  EXPECT_EQ(v->stats().lastSampling, 33);  // in full after the release
}

TEST(Gui, ShiftDragChangesTheLengthOnlyAndCtrlSnaps) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const VecX e0 = w->shape();
  const Vec3 g0 = e0.segment<3>(12 * 2 + 6);  // r_y of node C = (0, 1, −1)
  const QPointF tip = v->handleScreenPosition(2, 2);
  const QPointF away = tip + (tip - v->handleScreenPosition(2, 0)) * 0.5;  // out along the arrow
  dragInView(v, tip, away, Qt::ShiftModifier);
  const Vec3 g1 = w->shape().segment<3>(12 * 2 + 6);
  expectOnlyChanged(e0, w->shape(), 12 * 2 + 6);
  EXPECT_NEAR(g1.normalized().dot(g0.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(g1.norm() / g0.norm(), 1.5, 0.1);
  const VecX e1 = w->shape();
  const QPointF tip1 = v->handleScreenPosition(0, 3);  // r_z of node A, Ctrl: snapped
  dragInView(v, tip1, tip1 + QPointF(30, 12), Qt::ControlModifier);
  expectOnlyChanged(e1, w->shape(), 12 * 0 + 9);
  for (int c = 0; c < 3; ++c) {
    const double g = w->shape()[9 + c];
    EXPECT_NEAR(g / 0.05, std::round(g / 0.05), 1e-9) << g;
  }
}

TEST(Gui, DragNodeMovesItInTheViewPlaneOrAlongAnAxis) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const VecX e0 = w->shape();
  const QPointF p0 = v->handleScreenPosition(2, 0), to = p0 + QPointF(40, 20);  // node C
  const QImage before = shot(*w, "node-before");
  dragInView(v, p0, to);
  const VecX e1 = w->shape();
  expectOnlyChanged(e0, e1, 24);
  const QPointF now = v->handleScreenPosition(2, 0);
  EXPECT_NEAR(now.x(), to.x(), 1e-6);
  EXPECT_NEAR(now.y(), to.y(), 1e-6);
  const Vec3 d = e1.segment<3>(24) - e0.segment<3>(24);
  EXPECT_NEAR(d.dot(ui::viewDirection(v->viewProjection())), 0.0, 1e-9 * d.norm());  // in the view plane
  EXPECT_EQ(w->editor()->currentRow(), 2);
  QTableWidgetItem* cell = w->editor()->item(2, 0);
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(w->editor()->value(2, 0), e1[24]);
  EXPECT_NE(shot(*w, "node-after"), before);
  // X held: along x only.
  QTest::keyPress(v, Qt::Key_X);
  dragInView(v, now, now + QPointF(30, -10));
  QTest::keyRelease(v, Qt::Key_X);
  const Vec3 r1 = e1.segment<3>(24), r2 = w->shape().segment<3>(24);
  EXPECT_GT(std::abs(r2.x() - r1.x()), 1e-6);
  EXPECT_EQ(r2.y(), r1.y());
  EXPECT_EQ(r2.z(), r1.z());
}

TEST(Gui, ConstrainedHandlesCannotBeDragged) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  const VecX e0 = w.shape();
  const QPointF p = w.view()->handleScreenPosition(0, 0);  // the spherical joint fixes r of node 0
  dragInView(w.view(), p, p + QPointF(40, 30));
  EXPECT_EQ(w.shape(), e0);
  EXPECT_NE(w.statusText().indexOf("fixed by a constraint"), -1) << w.statusText().toStdString();
  const QPointF tip = w.view()->handleScreenPosition(0, 1);  // its r_x is free
  dragInView(w.view(), tip, tip + QPointF(0, -30));
  EXPECT_NE(w.shape(), e0);
}

TEST(Gui, SelectingATableRowMarksTheNode) {
  auto w = openFig2a();
  const QImage before = shot(*w, "select-none");
  w->editor()->selectRow(3);
  EXPECT_NE(shot(*w, "select-D"), before);
}

TEST(Gui, UndoRedoRestoresExactCoordinatesOneCommandPerDrag) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const VecX e0 = w->shape();
  const QPointF tip = v->handleScreenPosition(1, 1);
  dragInView(v, tip, tip + QPointF(-25, -35));  // 8 moves: one command
  const VecX e1 = w->shape();
  const QPointF node = v->handleScreenPosition(2, 0);
  dragInView(v, node, node + QPointF(30, 10));
  const VecX e2 = w->shape();
  w->editor()->edit(3, 11, 0.75);  // a typed value: one command
  const VecX e3 = w->shape();
  EXPECT_EQ(w->undoStack().count(), 3);
  EXPECT_EQ(e3[12 * 3 + 11], 0.75);
  w->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(w.get(), 30000));
  v->setFocus();
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w->shape(), e2);
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w->shape(), e1);
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w->shape(), e0);
  EXPECT_EQ(v->state(), e0);                    // the view shows it
  EXPECT_EQ(w->editor()->value(1, 3), e0[15]);  // and the table
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w->shape(), e1);
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w->shape(), e3);
  EXPECT_EQ(w->editor()->value(3, 11), 0.75);
  // Reset is an edit too.
  w->resetShape();
  EXPECT_EQ(w->shape(), e0);
  w->undoStack().undo();
  EXPECT_EQ(w->shape(), e3);
}

// After an undo the table shows the restored values without a refused text's error color, and
// the status line says what was undone instead of the last drag's readout (issue 23, item 28).
TEST(Gui, UndoClearsRefusedCellsAndTheDragReadout) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const VecX e0 = w->shape();
  const QPointF tip = v->handleScreenPosition(1, 1);
  dragInView(v, tip, tip + QPointF(-25, -35));
  const QString readout = w->statusText();
  ASSERT_FALSE(readout.isEmpty());
  QTableWidgetItem* cell = w->editor()->item(2, 4);
  cell->setText("abc");  // typed: not a number, shown in the error color
  ASSERT_EQ(cell->background().style(), Qt::SolidPattern);
  w->undoStack().undo();
  EXPECT_EQ(w->shape(), e0);
  EXPECT_EQ(cell->text(), ui::NodeEditor::cellText(e0[nodeStart(2) + 4]));
  EXPECT_EQ(cell->background().style(), Qt::NoBrush);
  EXPECT_NE(w->statusText(), readout);
  EXPECT_TRUE(w->statusText().startsWith("undone: ")) << w->statusText().toStdString();
  w->undoStack().redo();
  EXPECT_TRUE(w->statusText().startsWith("redone: ")) << w->statusText().toStdString();
}

TEST(Gui, SaveAsInitialStateRoundTrip) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const QPointF tip = v->handleScreenPosition(1, 1);
  dragInView(v, tip, tip + QPointF(-25, -35));
  EXPECT_TRUE(w->isWindowModified());
  const std::string path = outPath("fig2a-saved.json");
  ASSERT_TRUE(w->saveScene(QString::fromStdString(path), ShapeAs::Initial));
  EXPECT_FALSE(w->isWindowModified());
  EXPECT_TRUE(w->undoStack().isClean());
  const std::string cmd = std::string(ANCF_BINARY_DIR) + "/app/ancf validate " + path + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ui::MainWindow w2(loadSceneFile(path));
  w2.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w2, 30000));
  EXPECT_EQ(w2.shape(), w->shape());  // bit for bit
  EXPECT_EQ(w2.path().toStdString(), path);
  // The same picture: the same shape, fitted the same way in a window of the same size.
  w2.resize(w->size());
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  w->view()->fitView();
  w2.view()->fitView();
  w->view()->setSelectedNode(-1);  // the drag selected node B; the reopened window selects none
  EXPECT_EQ(shot(w2, "fig2a-reopened"), shot(*w, "fig2a-saved"));
}

TEST(Gui, SaveAsReferenceRoundTrip) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  const QPointF tip = w.view()->handleScreenPosition(2, 3);  // r_z of node C
  dragInView(w.view(), tip, tip + QPointF(12, -8));
  const std::string path = outPath("pendulum-reference.json");
  ASSERT_TRUE(w.saveScene(QString::fromStdString(path), ShapeAs::Reference));
  const Scene sc = loadSceneFile(path);
  EXPECT_EQ(sc.model.mesh.referenceVector(), w.shape());
  EXPECT_EQ(sc.model.initialPositions, w.shape());
  EXPECT_EQ(sc.model.prescribed.size(), 3u);  // the spherical joint stays
}

TEST(Gui, BadSceneShowsTheLoadersMessageAndTheWindowStays) {
  auto w = openFig2a();
  const std::string bad = outPath("bad-scene.json");
  Json j = loadSceneFile(scenePath("pendulum-1element")).json;
  j["analysis"]["kind"] = "implicitt";
  std::ofstream(bad) << j.dump(2);
  w->openScene(QString::fromStdString(bad));
  QApplication::processEvents();
  QMessageBox* box = visibleBox(w.get(), "report");
  ASSERT_NE(box, nullptr) << "no dialog";
  EXPECT_NE(box->text().indexOf("analysis.kind"), -1) << box->text().toStdString();
  EXPECT_NE(box->text().indexOf("did you mean"), -1) << box->text().toStdString();
  EXPECT_TRUE(w->isVisible());
  EXPECT_TRUE(otherWindows(w.get()).empty());
  box->accept();
}

TEST(Gui, UnsavedEditsAreNotDiscardedWithoutAsking) {
  auto w = openFig2a();
  w->editor()->edit(0, 2, 0.1);
  w->openScene(QString::fromStdString(scenePath("pendulum-3element")));
  QApplication::processEvents();
  QMessageBox* box = visibleBox(w.get(), "unsaved");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(otherWindows(w.get()).empty());  // nothing opened yet
  box->button(QMessageBox::Cancel)->click();
  QApplication::processEvents();
  EXPECT_TRUE(otherWindows(w.get()).empty());
  EXPECT_TRUE(w->isVisible());
  w->openScene(QString::fromStdString(scenePath("pendulum-3element")));
  QApplication::processEvents();
  box = visibleBox(w.get(), "unsaved");
  ASSERT_NE(box, nullptr);
  box->button(QMessageBox::Discard)->click();
  QApplication::processEvents();
  const auto opened = otherWindows(w.get());
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_FALSE(w->isVisible());
  ASSERT_FALSE(ui::MainWindow::recentFiles().isEmpty());  // File > Open recent
  EXPECT_EQ(ui::MainWindow::recentFiles().front().toStdString(),
            std::filesystem::absolute(scenePath("pendulum-3element")).string());
  opened[0]->close();
  QApplication::processEvents();
}

namespace {

/// Process events until cond() holds (or 60 s).
template <class F>
bool waitFor(F cond) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!cond()) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(60)) return false;
    QTest::qWait(5);
  }
  return true;
}

/// One Step (the toolbar's): the run goes on to its next output and holds there.
void stepAndHold(ui::MainWindow& w) {
  const size_t n = w.history().size();
  w.stepRun();
  EXPECT_TRUE(waitFor([&] {
    w.poll();
    return w.history().size() > n && w.worker().holding();
  }));
}

/// Pauses a run left to go on as soon as the worker has published its snapshot at t ≥ t0,
/// read on the worker's side without handling the window's events (the window's history lags
/// by the frames it draws, and a short run can end while it draws one).
void pauseOnceAt(ui::MainWindow& w, double t0) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto s = w.worker().newest();
    if ((s && s->t >= t0 - 1e-12) || !w.worker().running()) break;
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(60)) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  w.pause();
}

}  // namespace

TEST(Gui, PauseAndResumeContinueFromThePausedStateBitForBit) {
  // 15 000 steps: long enough that the pause after three snapshots always lands before the end
  // (with 3000 the run could finish first while the window drew a frame).
  const std::vector<std::string> sets = {"analysis.t_end=0.3", "analysis.dt=2e-5"};
  // The same run without a pause, for reference.
  ui::SolverWorker ref;
  ref.start(loadSceneFile(scenePath("pendulum-1element"), sets));
  ASSERT_TRUE(waitFor([&] { return !ref.running(); }));
  const auto want = ref.newest();
  ASSERT_NE(want, nullptr);

  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), sets));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  pauseOnceAt(w, 0.01);  // after three snapshots
  ASSERT_TRUE(waitFor([&] { return w.worker().holding(); }));
  w.poll();
  const size_t n = w.history().size();
  const double tPaused = w.history().back()->t;
  EXPECT_LT(tPaused, 0.3 - 1e-9);
  QTest::qWait(300);
  w.poll();
  EXPECT_EQ(w.history().size(), n) << "the run went on while paused";
  EXPECT_NE(w.panelText().indexOf("paused"), -1) << w.panelText().toStdString();
  w.togglePlay();  // Space's action: resume
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  // Resumed where it paused: one snapshot per output step, t = 0.005 k, none repeated from 0.
  ASSERT_EQ(w.history().size(), 61u);
  for (size_t k = 0; k < w.history().size(); ++k) EXPECT_NEAR(w.history()[k]->t, 0.005 * k, 1e-9);
  EXPECT_EQ(w.history().back()->e, want->e);  // bit for bit the uninterrupted run
  EXPECT_EQ(w.worker().lastStatus(), "completed");
  EXPECT_NE(w.panelText().indexOf("completed"), -1);
}

namespace {

const std::vector<std::string> kPullRun = {"analysis.t_end=0.3", "analysis.dt=2e-5"};

/// A run of the pendulum in the window, pulled by Ctrl+drag at its free corner D. Stepped, so
/// that where the pull starts and ends does not depend on the machine's speed (a run left to
/// go on could end before a pause or a release reaches it): held after three snapshots, grabbed
/// and dragged, ten steps with the pull held, released, then resumed to its end. Returns the
/// last snapshot (the run completed).
std::shared_ptr<const ui::Snapshot> pulledRun(ui::MainWindow& w) {
  w.show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  for (int k = 0; k < 2; ++k) stepAndHold(w);  // the first Step starts the run: t = 0, 0.005, 0.01
  EXPECT_EQ(w.history().size(), 3u);
  ui::PlateView* v = w.view();
  const QPointF from = v->handleScreenPosition(2, 0);  // node 2 (D): free, the joint is at A
  const QPointF to = from + QPointF(-40, -60);
  const auto mods = Qt::ControlModifier;
  QMouseEvent press(QEvent::MouseButtonPress, from, v->mapToGlobal(from), Qt::LeftButton, Qt::LeftButton, mods);
  QApplication::sendEvent(v, &press);
  EXPECT_TRUE(w.pullTool()->active()) << "Ctrl+press on the plate during a run grabs it";
  for (int k = 1; k <= 6; ++k) {
    const QPointF p = from + (to - from) * (k / 6.0);
    QMouseEvent move(QEvent::MouseMove, p, v->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(v, &move);
  }
  for (int k = 0; k < 10; ++k) stepAndHold(w);  // the pull held
  EXPECT_TRUE(w.worker().running());
  EXPECT_GT(w.pullTool()->shownForce().norm(), 0);
  QMouseEvent release(QEvent::MouseButtonRelease, to, v->mapToGlobal(to), Qt::LeftButton, Qt::NoButton, mods);
  QApplication::sendEvent(v, &release);
  EXPECT_FALSE(w.pullTool()->active());
  w.togglePlay();  // resume, released
  EXPECT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  return w.worker().newest();
}

std::string readFileText(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Vec3 cornerC(const Model& m, const VecX& e) { return pullPoint(m, {0, 1, 1, Vec3::Zero(), 0, 0}, e); }

}  // namespace

TEST(Gui, PullDuringARunMovesThePlateAndEntersTheEnergyBalance) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), kPullRun);
  ui::SolverWorker ref;  // the same run, not pulled
  ref.start(sc);
  ASSERT_TRUE(waitFor([&] { return !ref.running(); }));
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  const auto last = pulledRun(w);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(w.worker().lastStatus(), "completed");
  EXPECT_NEAR(last->t, 0.3, 1e-9);
  const std::vector<PullEvent> pulls = w.worker().recordedPulls();
  ASSERT_GE(pulls.size(), 3u);
  EXPECT_EQ(pulls.front().kind, PullEvent::Kind::Start);
  EXPECT_EQ(pulls.back().kind, PullEvent::Kind::Release);
  EXPECT_GT(pulls.front().pull.stiffness, 0);
  // The plate went elsewhere than the unpulled one, and the pull's work is in the balance: the
  // balance T + U + V_g − W_ext − W_c + D stays within a thousandth of the largest |W_ext| the
  // pull reached (the net work at release can be near 0 as the pendulum swings through).
  EXPECT_GT((cornerC(sc.model, last->e) - cornerC(sc.model, ref.newest()->e)).norm(), 0.01);
  EXPECT_EQ(ref.newest()->energy.externalWork, 0) << "the pendulum has no loads but gravity";
  double pullWork = 0, drift = 0;
  for (const auto& s : w.history()) {
    pullWork = std::max(pullWork, std::abs(s->energy.externalWork));
    drift = std::max(drift, std::abs(s->energy.total - w.history().front()->energy.total));
  }
  EXPECT_GT(pullWork, 1000 * drift) << "W_ext up to " << pullWork << " J, balance drift up to " << drift << " J";
  EXPECT_LT(std::abs(last->energy.error), 0.01);
  // The live plots carry the pull: its force while it acted (0 before and after) and W_ext.
  const QLineSeries* force = w.livePlot()->series("pull force |F| [N]");
  ASSERT_NE(force, nullptr);
  double most = 0;
  for (const QPointF& p : force->points()) most = std::max(most, p.y());
  EXPECT_GT(most, 0);
  EXPECT_EQ(force->points().front().y(), 0);
  EXPECT_EQ(force->points().back().y(), 0);
  const QLineSeries* work = w.livePlot()->series("work in W_ext (pull, loads, edits) [J]");
  ASSERT_NE(work, nullptr);
  EXPECT_EQ(work->points().back().y(), last->energy.externalWork);
  EXPECT_NE(w.panelText().indexOf("external work W_ext"), -1) << w.panelText().toStdString();
}

TEST(Gui, LegendsNameEveryCurveInFullTheTableNamesTheNodesAsTheViewAndRunsFollowThePlate) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {});
  ui::MainWindow w(sc);
  // The live plots' legends: every name in full (Qt's own legend cut them to "kin…").
  const QLabel* legend = w.livePlot()->findChild<QLabel*>("legend energy");
  ASSERT_NE(legend, nullptr);
  for (const char* name : {"kinetic T", "strain U", "gravity V_g", "balance"})
    EXPECT_NE(legend->text().indexOf(name), -1) << name;
  EXPECT_TRUE(legend->wordWrap());
  // The table's rows carry the view's node labels: A–D for one element.
  QStringList rows;
  for (int n = 0; n < 4; ++n) {
    rows << w.editor()->verticalHeaderItem(n)->text();
    EXPECT_EQ(rows.back(), "node " + QString::fromStdString(render::nodeLabel(sc.model, n)));
  }
  rows.sort();
  EXPECT_EQ(rows, QStringList({"node A", "node B", "node C", "node D"}));
  // The handles' legend and the grey squares' note sit under the 3D view, not over the plate, in
  // a small window too.
  w.resize(480, 360);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  const QLabel* handles = w.view()->legend();
  ASSERT_NE(handles, nullptr);
  EXPECT_TRUE(handles->isVisible());
  EXPECT_NE(handles->text().indexOf("grey squares: fixed by a constraint"), -1);  // the joint at A
  EXPECT_NE(handles->text().indexOf("r_z"), -1);
  const QRect view(w.view()->mapTo(&w, QPoint(0, 0)), w.view()->size());
  const QRect legendAt(handles->mapTo(&w, QPoint(0, 0)), handles->size());
  EXPECT_FALSE(legendAt.intersects(view));
  EXPECT_GT(w.view()->height(), 100);
  // A dynamic scene follows the plate by default (the pendulum stays in the frame); a shape does not.
  EXPECT_TRUE(w.view()->follows());
  auto fig = openFig2a();
  EXPECT_FALSE(fig->view()->follows());
  ui::MainWindow plate(sceneFromJson(flatPlateScene(2, 2, 1, 1, 0.01)));
  EXPECT_EQ(plate.editor()->verticalHeaderItem(8)->text(), "node 8");
}

TEST(Gui, PullsAreRecordedAndReplayBitIdentically) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  const auto last = pulledRun(w);
  ASSERT_NE(last, nullptr);
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui/pulls";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  writePullsCsv(dir + "/pulls.csv", w.worker().recordedPulls());
  // Replayed without the window, as `ancf run --replay-pulls pulls.csv` does.
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), kPullRun);
  RunOptions opt;
  opt.outDir = dir + "/replay";
  opt.pulls = readPullsCsv(dir + "/pulls.csv");
  std::optional<State> end;
  opt.onOutput = [&](const State& s, const EnergyRow&) { end = s; };
  ASSERT_TRUE(runScene(sc, opt).ok());
  ASSERT_TRUE(end);
  EXPECT_EQ(end->t, last->t);
  EXPECT_TRUE(end->e == last->e) << "the replay is bit-identical to the run pulled by the mouse";
  EXPECT_EQ(readFileText(dir + "/pulls.csv"), readFileText(dir + "/replay/pulls.csv"));
}

TEST(Gui, StepRunsToTheNextOutputAndHolds) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.05"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.stepRun();  // starts the run and shows its first step: the rows at t = 0 and 0.005 (issue 23, item 28)
  ASSERT_TRUE(waitFor([&] {
    w.poll();
    return w.history().size() >= 2 && w.worker().holding();
  }));
  EXPECT_EQ(w.history().size(), 2u);
  EXPECT_NEAR(w.history()[1]->t, 0.005, 1e-12);
  EXPECT_EQ(w.view()->state(), w.history()[1]->e);
  w.stepRun();
  ASSERT_TRUE(waitFor([&] {
    w.poll();
    return w.history().size() == 3 && w.worker().holding();
  }));
  EXPECT_NEAR(w.history()[2]->t, 0.01, 1e-12);
  QTest::qWait(200);
  w.poll();
  EXPECT_EQ(w.history().size(), 3u);
  EXPECT_EQ(w.view()->state(), w.history()[2]->e);
  w.stopAnalysis();
  EXPECT_FALSE(w.worker().running());
}

TEST(Gui, TheTimeSliderShowsTheStoredSnapshotWhileTheRunGoesOn) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=100", "analysis.dt=2e-5"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 4; }));
  w.timeSlider()->setValue(1);  // as a user scrubs back
  EXPECT_EQ(w.view()->state(), w.history()[1]->e);
  const size_t n = w.history().size();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= n + 2; }));  // the run goes on…
  EXPECT_TRUE(w.worker().running());
  EXPECT_EQ(w.view()->state(), w.history()[1]->e);  // …and the view stays on the scrubbed snapshot
  EXPECT_EQ(w.timeSlider()->maximum(), static_cast<int>(w.history().size()) - 1);
  ASSERT_TRUE(w.view()->waitForFrame());
  const QImage scrubbed = w.view()->grabFramebuffer();
  w.timeSlider()->setValue(w.timeSlider()->maximum());  // back to the live end: follows again
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= n + 4; }));
  EXPECT_EQ(w.view()->state(), w.history().back()->e);
  w.pause();  // so that the newest frame can settle on screen
  ASSERT_TRUE(waitFor([&] { return w.worker().holding(); }));
  w.poll();
  ASSERT_TRUE(w.view()->waitForFrame());
  EXPECT_NE(w.view()->grabFramebuffer(), scrubbed);
  w.stopAnalysis();
}

TEST(Gui, EditsAndResetNeverLeaveAStaleFrame) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=100", "analysis.dt=2e-5"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  const VecX e0 = w.shape();
  w.play();
  // Before the first snapshot is drawn the run is already shown: no edit, in the table or the view.
  w.editor()->edit(2, 2, 0.05);
  EXPECT_EQ(w.shape(), e0);
  EXPECT_EQ(w.statusText(), QString("cannot edit: ") + ui::kRunShownRefusal) << w.statusText().toStdString();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 3; }));
  w.editor()->edit(2, 2, 0.05);  // during the run: refused like a drag, the run goes on
  EXPECT_EQ(w.shape(), e0);
  EXPECT_EQ(w.editor()->value(2, 2), e0[nodeStart(2) + 2]);  // the cell keeps its value
  EXPECT_EQ(w.editor()->item(2, 2)->text(), ui::NodeEditor::cellText(e0[nodeStart(2) + 2]));
  EXPECT_EQ(w.statusText(), QString("cannot edit: ") + ui::kRunShownRefusal) << w.statusText().toStdString();
  EXPECT_TRUE(w.worker().running());
  EXPECT_FALSE(w.history().empty());
  EXPECT_EQ(w.undoStack().count(), 0);
  w.pause();  // a frame held on screen: its free node C refuses a drag with the same sentence
  ASSERT_TRUE(waitFor([&] { return w.worker().holding(); }));
  w.poll();
  ASSERT_TRUE(w.view()->waitForFrame());
  const QPointF c = w.view()->handleScreenPosition(2, 0);
  dragInView(w.view(), c, c + QPointF(20, 10));
  EXPECT_EQ(w.shape(), e0);
  EXPECT_EQ(w.statusText(), QString("cannot drag: ") + ui::kRunShownRefusal) << w.statusText().toStdString();
  w.resetRun();  // Reset run: the edited shape shows, editable again
  w.editor()->edit(2, 2, 0.05);
  EXPECT_EQ(w.shape()[nodeStart(2) + 2], 0.05);
  EXPECT_TRUE(w.history().empty());
  EXPECT_EQ(w.view()->state(), w.shape());
  EXPECT_TRUE(w.view()->editable());
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 3; }));
  w.resetRun();
  QTest::qWait(200);
  w.poll();
  EXPECT_EQ(w.view()->state(), w.shape());
  EXPECT_FALSE(w.timeSlider()->isEnabled());
}

TEST(Gui, ExportsAScreenshotAndAMovieOfTheRecordedRun) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.05"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  ASSERT_EQ(w.history().size(), 11u);
  ASSERT_TRUE(w.view()->waitForFrame());
  const std::string png = outPath("export.png");
  std::filesystem::remove(png);
  ASSERT_TRUE(w.exportPng(QString::fromStdString(png)));
  QImage written(QString::fromStdString(png));
  ASSERT_FALSE(written.isNull());
  const QImage view = w.view()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  EXPECT_EQ(written.width(), view.width() & ~1);
  EXPECT_EQ(written.height(), view.height() & ~1);
  EXPECT_EQ(written.convertToFormat(QImage::Format_RGB888), view.copy(0, 0, written.width(), written.height()));
  EXPECT_GT(distinctColors(written), 100);
  const std::string mp4 = outPath("export.mp4");
  std::filesystem::remove(mp4);
  w.view()->setFollow(false);        // the user's own camera (following would move it to the plate)
  w.timeSlider()->setValue(4);       // the view is on snapshot 4 when the movie is made
  w.view()->setCameraPreset("top");  // a camera of the user's own, not the movie's fit
  const auto cameraBefore = w.view()->pipeline().worldToClip(1.5);
  ASSERT_TRUE(w.exportMovie(QString::fromStdString(mp4), 30));
  const auto cameraAfter = w.view()->pipeline().worldToClip(1.5);
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(cameraAfter[i], cameraBefore[i], 1e-9) << "the movie's camera stayed (" << i << ")";
  ASSERT_TRUE(std::filesystem::exists(mp4));
  // One frame per stored snapshot.
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 " + mp4 +
      " > " + mp4 + ".frames";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(mp4 + ".frames");
  int frames = 0;
  in >> frames;
  EXPECT_EQ(frames, 11);
  EXPECT_EQ(w.view()->state(), w.history()[4]->e);  // the view is back where it was
  // The VTK series: one surface and one node file per snapshot, listed in run.pvd.
  const std::string vtk = outPath("export-vtk");
  std::filesystem::remove_all(vtk);
  ASSERT_TRUE(w.exportVtkSeries(QString::fromStdString(vtk)));
  int surfaces = 0;
  for (const auto& f : std::filesystem::directory_iterator(vtk))
    surfaces += f.path().filename().string().rfind("surface_", 0) == 0;
  EXPECT_EQ(surfaces, 11);
  std::ifstream pvd(vtk + "/run.pvd");
  std::stringstream buf;
  buf << pvd.rdbuf();
  const std::string text = buf.str();
  size_t entries = 0;
  for (size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) ++entries;
  EXPECT_EQ(entries, 22u);  // a surface and the nodes per step
}

TEST(Gui, CameraPresetsFollowAndHelp) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.3"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  w.view()->setCameraPreset("top");
  EXPECT_NEAR(ui::viewDirection(w.view()->viewProjection()).dot(Vec3(0, 0, -1)), 1.0, 1e-9);
  w.view()->setCameraPreset("front");
  EXPECT_NEAR(ui::viewDirection(w.view()->viewProjection()).dot(Vec3(0, 1, 0)), 1.0, 1e-9);
  // Following: the centre of the nodes stays at the centre of the view as the pendulum swings.
  w.view()->setFollow(true);
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  const VecX& e = w.view()->state();
  Vec3 lo = e.head<3>(), hi = lo;
  for (int n = 1; n < 4; ++n) {
    lo = lo.cwiseMin(Vec3(e.segment<3>(positionIndex(n))));
    hi = hi.cwiseMax(Vec3(e.segment<3>(positionIndex(n))));
  }
  const Eigen::Vector3d c = ui::project(w.view()->viewProjection(), 0.5 * (lo + hi));
  EXPECT_NEAR(c.x(), 0.5 * w.view()->width(), 1.0);
  EXPECT_NEAR(c.y(), 0.5 * w.view()->height(), 1.0);
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w, 30000));
  QTest::keyClick(&w, Qt::Key_F1);
  EXPECT_NE(visibleBox(&w, "help"), nullptr);
}

namespace {

/// The screen box of the plate's nodes in the view [px]: {min x, min y, max x, max y}.
std::array<double, 4> nodesOnScreen(ui::PlateView* v) {
  std::array<double, 4> b = {1e300, 1e300, -1e300, -1e300};
  for (int n = 0; n < static_cast<int>(v->state().size() / 12); ++n) {
    const QPointF p = v->handleScreenPosition(n, 0);
    b = {std::min(b[0], p.x()), std::min(b[1], p.y()), std::max(b[2], p.x()), std::max(b[3], p.y())};
  }
  return b;
}

}  // namespace

// Fit view (the toolbar's) during a paused run, after the wheel zoomed far out: the plate fills
// the view again, at its shown (paused) state.
TEST(Gui, FitViewDuringAPausedRunFramesThePlateAgain) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  for (int k = 0; k < 12; ++k) stepAndHold(w);  // paused 0.06 s into the swing
  ASSERT_TRUE(w.worker().running());
  ui::PlateView* v = w.view();
  ASSERT_TRUE(v->waitForFrame());
  const QPointF mid(0.5 * v->width(), 0.5 * v->height());
  for (int k = 0; k < 15; ++k) {
    QWheelEvent out(mid, v->mapToGlobal(mid), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
    QApplication::sendEvent(v, &out);
  }
  ASSERT_TRUE(v->waitForFrame());
  const auto far = nodesOnScreen(v);
  const double farSize = std::max(far[2] - far[0], far[3] - far[1]);
  QAction* fit = nullptr;
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == "Fit view") fit = a;
  ASSERT_NE(fit, nullptr);
  fit->trigger();
  ASSERT_TRUE(v->waitForFrame());
  w.poll();
  const auto near = nodesOnScreen(v);
  const double nearSize = std::max(near[2] - near[0], near[3] - near[1]);
  EXPECT_GT(nearSize, 3 * farSize) << "zoomed out: " << farSize << " px, after Fit view: " << nearSize << " px";
  EXPECT_GT(nearSize, 0.3 * std::min(v->width(), v->height()));
  EXPECT_GE(near[0], 0);
  EXPECT_GE(near[1], 0);
  EXPECT_LE(near[2], v->width());
  EXPECT_LE(near[3], v->height());
  EXPECT_TRUE(w.worker().holding()) << "still paused";
  // The F key in the view does the same.
  for (int k = 0; k < 15; ++k) {
    QWheelEvent out(mid, v->mapToGlobal(mid), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
    QApplication::sendEvent(v, &out);
  }
  ASSERT_TRUE(v->waitForFrame());
  EXPECT_LT(std::max(nodesOnScreen(v)[2] - nodesOnScreen(v)[0], nodesOnScreen(v)[3] - nodesOnScreen(v)[1]),
            0.5 * nearSize);
  QTest::keyClick(v, Qt::Key_F);
  ASSERT_TRUE(v->waitForFrame());
  const auto again = nodesOnScreen(v);
  EXPECT_NEAR(std::max(again[2] - again[0], again[3] - again[1]), nearSize, 1.0);
}

TEST(Gui, AnInvertedElementIsMarkedAndNamed) {
  ui::MainWindow w(
      loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.6", "analysis.inversion=\"stop\""}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  EXPECT_EQ(w.view()->markedElement(), -1);
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  EXPECT_EQ(w.worker().lastStatus().rfind("failed", 0), 0u) << w.worker().lastStatus();
  EXPECT_EQ(w.view()->markedElement(), 0);  // the folding corner's element (test_dynamics)
  EXPECT_NE(w.panelText().indexOf("element 0 inverted"), -1) << w.panelText().toStdString();
  // Scrubbed back to t = 0 (nothing inverted there): no red square; at the last frame again.
  ASSERT_GT(w.history().size(), 2u);
  EXPECT_EQ(w.history()[0]->energy.invertedPoints, 0);
  w.timeSlider()->setValue(0);
  EXPECT_EQ(w.view()->markedElement(), -1);
  w.timeSlider()->setValue(1);
  EXPECT_EQ(w.view()->markedElement(), -1);
  w.timeSlider()->setValue(w.timeSlider()->maximum());
  EXPECT_EQ(w.view()->markedElement(), 0);
  const QLineSeries* kinetic = w.livePlot()->series("kinetic T");
  ASSERT_NE(kinetic, nullptr);
  EXPECT_EQ(kinetic->count(), static_cast<int>(w.history().size()));
  w.resetRun();
  EXPECT_EQ(w.view()->markedElement(), -1);
  // The Run panel and the plots forget the old run: no status, no curve, axes as at the start.
  EXPECT_EQ(w.panelText().indexOf("failed"), -1) << w.panelText().toStdString();
  EXPECT_EQ(w.panelText().indexOf("inverted"), -1) << w.panelText().toStdString();
  EXPECT_NE(w.panelText().indexOf("not started"), -1) << w.panelText().toStdString();
  EXPECT_EQ(kinetic->count(), 0);
  const Scene sc = loadSceneFile(scenePath("pendulum-3element"));
  const ui::LivePlot fresh(sc);  // the axes before any run
  const auto axes = const_cast<QLineSeries*>(kinetic)->attachedAxes();
  const auto axes0 = const_cast<QLineSeries*>(fresh.series("kinetic T"))->attachedAxes();
  ASSERT_EQ(axes.size(), 2);
  ASSERT_EQ(axes0.size(), 2);
  for (int i = 0; i < 2; ++i) {
    auto *v = qobject_cast<QValueAxis*>(axes[i]), *v0 = qobject_cast<QValueAxis*>(axes0[i]);
    ASSERT_TRUE(v && v0);
    EXPECT_EQ(v->min(), v0->min()) << i;
    EXPECT_EQ(v->max(), v0->max()) << i;
  }
}

TEST(Gui, SaveNeverWritesOverAShippedScene) {
  auto w = openFig2a();
  w->editor()->edit(1, 5, 0.3);
  auto readAll = [](const std::string& p) {
    std::string text(std::filesystem::file_size(p), '\0');
    std::ifstream(p, std::ios::binary).read(text.data(), static_cast<std::streamsize>(text.size()));
    return text;
  };
  const std::string twist = scenePath("fig2b-style-twist");
  const std::string before = readAll(twist);
  ASSERT_FALSE(before.empty());
  // What Save as hands over after Qt's "replace?" prompt was answered Yes: the shipped file.
  const bool saved = w->saveScene(QString::fromStdString(twist), ShapeAs::Initial);
  if (readAll(twist) != before) std::ofstream(twist, std::ios::binary) << before;  // put it back at once
  EXPECT_FALSE(saved);
  EXPECT_EQ(readAll(twist), before);
  QApplication::processEvents();
  QMessageBox* box = visibleBox(w.get(), "report");
  ASSERT_NE(box, nullptr) << "no dialog";
  EXPECT_NE(box->text().indexOf("shipped scenes folder"), -1) << box->text().toStdString();
  EXPECT_NE(box->text().indexOf("never written over"), -1) << box->text().toStdString();
  EXPECT_NE(w->statusText().indexOf("not saved"), -1) << w->statusText().toStdString();
  box->accept();
  QApplication::processEvents();
  EXPECT_TRUE(w->isWindowModified());  // the edit is still unsaved
  // A new name in the folder, reached through a symlink to it: refused too, nothing created.
  const std::filesystem::path link = outPath("scenes-link");
  std::filesystem::remove(link);
  std::filesystem::create_directory_symlink(std::string(ANCF_SOURCE_DIR) + "/scenes", link);
  const std::string fresh = std::string(ANCF_SOURCE_DIR) + "/scenes/zz-never-written.json";
  const bool saved2 = w->saveScene(QString::fromStdString((link / "zz-never-written.json").string()), ShapeAs::Initial);
  const bool created = std::filesystem::exists(fresh);
  std::filesystem::remove(fresh);
  EXPECT_FALSE(saved2);
  EXPECT_FALSE(created);
  for (QMessageBox* b : w->findChildren<QMessageBox*>("report")) b->accept();
  // Save on a scene opened from the shipped folder goes to Save as, never to the file.
  EXPECT_EQ(w->path().toStdString(), std::filesystem::absolute(scenePath("fig2a-reconstruction")).string());
}

TEST(Gui, TheTableRefusesNonFiniteAndAbsurdValues) {
  auto w = openFig2a();
  const VecX e0 = w->shape();
  QTableWidgetItem* cell = w->editor()->item(1, 0);  // r.x of node B
  for (const char* typed : {"nan", "inf", "-inf", "1e308", "-3e6"}) {
    cell->setText(typed);  // as the cell's editor commits what was typed
    EXPECT_EQ(w->shape(), e0) << typed;
    EXPECT_EQ(w->editor()->value(1, 0), e0[nodeStart(1)]) << typed;
    EXPECT_EQ(cell->text(), ui::NodeEditor::cellText(e0[nodeStart(1)])) << typed;  // the old value stays
    EXPECT_EQ(w->statusText().indexOf("cannot edit: node B (1) r.x"), 0)
        << typed << ": " << w->statusText().toStdString();
    EXPECT_TRUE(w->statusText().contains("not a finite number") || w->statusText().contains("beyond"))
        << w->statusText().toStdString();
    EXPECT_EQ(cell->toolTip(), w->statusText().mid(QString("cannot edit: ").size()));
  }
  EXPECT_EQ(w->undoStack().count(), 0);
  EXPECT_TRUE(w->view()->editable());
  cell->setText("1.25");  // a sensible value is taken
  EXPECT_EQ(w->shape()[nodeStart(1)], 1.25);
  EXPECT_EQ(w->undoStack().count(), 1);
}

TEST(Gui, TheTableRefusesWhatAConstraintFixesAsTheViewDoes) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-3element")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  const VecX e0 = w.shape();
  // The spherical joint fixes r of node 0: those three cells are read-only and greyed; the rest not.
  for (int n = 0; n < w.editor()->rowCount(); ++n)
    for (int k = 0; k < kCoordinatesPerNode; ++k) {
      const bool fixed = n == 0 && k < 3;
      EXPECT_EQ(w.editor()->fixed(n, k), fixed) << n << " " << k;
      EXPECT_EQ(bool(w.editor()->item(n, k)->flags() & Qt::ItemIsEditable), !fixed) << n << " " << k;
    }
  EXPECT_NE(w.editor()->item(0, 0)->background(), w.editor()->item(0, 3)->background());
  w.editor()->item(0, 1)->setText("0.2");  // typed anyway (the delegate is bypassed)
  EXPECT_EQ(w.shape(), e0);
  EXPECT_NE(w.statusText().indexOf("fixed by a constraint"), -1) << w.statusText().toStdString();
  // A table drag of a fixed cell is refused at the press.
  QWidget* vp = w.editor()->viewport();
  const QPointF p0 = w.editor()->visualRect(w.editor()->model()->index(0, 2)).center(), p1 = p0 + QPointF(50, 0);
  QMouseEvent press(QEvent::MouseButtonPress, p0, vp->mapToGlobal(p0), Qt::MiddleButton, Qt::MiddleButton,
                    Qt::NoModifier);
  QMouseEvent move(QEvent::MouseMove, p1, vp->mapToGlobal(p1), Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
  QMouseEvent release(QEvent::MouseButtonRelease, p1, vp->mapToGlobal(p1), Qt::MiddleButton, Qt::NoButton,
                      Qt::NoModifier);
  QApplication::sendEvent(vp, &press);
  QApplication::sendEvent(vp, &move);
  QApplication::sendEvent(vp, &release);
  EXPECT_EQ(w.shape(), e0);
  EXPECT_EQ(w.undoStack().count(), 0);
  // The view refuses the same node (its r), and both accept the free r_x.
  const QPointF r0 = w.view()->handleScreenPosition(0, 0);
  dragInView(w.view(), r0, r0 + QPointF(30, 20));
  EXPECT_EQ(w.shape(), e0);
  EXPECT_NE(w.statusText().indexOf("fixed by a constraint"), -1) << w.statusText().toStdString();
  w.editor()->item(0, 3)->setText("0.9");
  EXPECT_EQ(w.shape()[nodeStart(0) + 3], 0.9);
}

TEST(Gui, OpeningAFifoIsRefusedAtOnce) {
  auto w = openFig2a();
  const std::string fifo = outPath("fifo-scene.json");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Should the window open it (the defect), a writer that comes and goes after 3 s lets it go on.
  std::atomic<bool> done{false};
  std::thread unblock([&] {
    const auto t0 = std::chrono::steady_clock::now();
    while (!done && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3)) continue;
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // fails while nobody reads
      if (fd >= 0) {
        ::close(fd);
        return;
      }
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  w->openScene(QString::fromStdString(fifo));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  done = true;
  unblock.join();
  EXPECT_LT(seconds, 2.0) << "the UI thread was blocked";
  QApplication::processEvents();
  QMessageBox* box = visibleBox(w.get(), "report");
  ASSERT_NE(box, nullptr) << "no dialog";
  EXPECT_NE(box->text().indexOf("not a regular file"), -1) << box->text().toStdString();
  EXPECT_TRUE(w->isVisible());
  EXPECT_TRUE(otherWindows(w.get()).empty());
  box->accept();
  // A link to /dev/zero: the same, at once.
  const std::string zero = outPath("zero-scene.json");
  std::filesystem::remove(zero);
  std::filesystem::create_symlink("/dev/zero", zero);
  w->openScene(QString::fromStdString(zero));
  QApplication::processEvents();
  box = visibleBox(w.get(), "report");
  ASSERT_NE(box, nullptr) << "no dialog";
  EXPECT_NE(box->text().indexOf("not a regular file"), -1) << box->text().toStdString();
  box->accept();
  std::filesystem::remove(fifo);
}

TEST(Gui, SlowPlaybackGoesOnToTheEndAfterTheRunFinishedComputing) {
  // At ×0.1 the 0.1 s pendulum takes 1 s to play and far less to compute: playback must go on
  // to the last snapshot on the same clock, not stop where the computation ended.
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.1"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.speedBox()->setCurrentIndex(1);  // ×0.1
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  ASSERT_EQ(w.history().size(), 21u);
  if (w.timeSlider()->value() < 20) { EXPECT_TRUE(w.replaying()) << "playback stopped with the computation"; }
  ASSERT_TRUE(waitFor([&] { return !w.replaying(); }));
  EXPECT_EQ(w.timeSlider()->value(), 20);
  EXPECT_EQ(w.view()->state(), w.history().back()->e);
}

TEST(Gui, ReplayAFinishedRunFromTheSliderAtTheChosenSpeed) {  // order, not timing, is checked
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.3"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  ASSERT_EQ(w.history().size(), 61u);
  w.speedBox()->setCurrentIndex(2);  // ×0.25: 1.2 s of replay, many polls even on a loaded machine
  w.timeSlider()->setValue(0);
  w.play();  // no new run: the stored one, replayed
  EXPECT_TRUE(w.replaying());
  EXPECT_FALSE(w.worker().running());
  int last = 0;
  bool monotonic = true, moved = false;
  ASSERT_TRUE(waitFor([&] {
    const int i = w.timeSlider()->value();
    monotonic = monotonic && i >= last;
    moved = moved || (i > 0 && i < 60);
    last = i;
    return !w.replaying();
  }));
  EXPECT_TRUE(monotonic);
  EXPECT_TRUE(moved) << "the replay jumped straight to the end";
  EXPECT_EQ(w.timeSlider()->value(), 60);
  EXPECT_EQ(w.view()->state(), w.history().back()->e);
  // Pause holds a replay where it is.
  w.timeSlider()->setValue(10);
  w.togglePlay();
  ASSERT_TRUE(waitFor([&] { return w.timeSlider()->value() > 10; }));
  w.togglePlay();
  const int held = w.timeSlider()->value();
  QTest::qWait(200);
  EXPECT_EQ(w.timeSlider()->value(), held);
  EXPECT_FALSE(w.replaying());
}

TEST(Gui, LivePlotsTheEnergyAndTheTrackedPoints) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.05"});
  ASSERT_FALSE(sc.output.points.empty());
  ui::MainWindow w(sc);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  const auto& h = w.history();
  ASSERT_EQ(h.size(), 11u);
  const QLineSeries* kinetic = w.livePlot()->series("kinetic T");
  ASSERT_NE(kinetic, nullptr);
  ASSERT_EQ(kinetic->count(), 11);
  for (int k = 0; k < 11; ++k) {
    EXPECT_DOUBLE_EQ(kinetic->at(k).x(), h[k]->t);
    EXPECT_DOUBLE_EQ(kinetic->at(k).y(), h[k]->energy.kinetic);
  }
  const TrackedPoint& p = sc.output.points[0];
  const QLineSeries* z = w.livePlot()->series(QString("z of %1").arg(QString::fromStdString(p.name)));
  ASSERT_NE(z, nullptr);
  ASSERT_EQ(z->count(), 11);
  EXPECT_DOUBLE_EQ(z->at(10).y(), materialPosition(sc.model, h[10]->e, p.element, p.xi, p.eta, p.zeta).z());
  EXPECT_LT(z->at(10).y(), z->at(0).y());  // the pendulum falls
  w.resetRun();
  EXPECT_EQ(kinetic->count(), 0);
}

TEST(Gui, LivePlotCurvesStayBoundedInLongRuns) {
  // 5000 snapshots in batches of 10, as polls bring them: every curve keeps at most 2000 points,
  // the first and the newest among them, in time order.
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  ui::LivePlot plot(sc);
  for (int b = 0; b < 500; ++b) {
    std::vector<std::shared_ptr<const ui::Snapshot>> batch;
    for (int k = 10 * b; k < 10 * b + 10; ++k) {
      auto s = std::make_shared<ui::Snapshot>();
      s->t = 1e-3 * k;
      s->e = sc.model.initialPositions;
      s->energy.kinetic = k;
      batch.push_back(s);
    }
    plot.append(batch);
  }
  const QLineSeries* kinetic = plot.series("kinetic T");
  ASSERT_NE(kinetic, nullptr);
  EXPECT_LE(kinetic->count(), 2000);
  EXPECT_GE(kinetic->count(), 1000);
  EXPECT_EQ(kinetic->at(0).x(), 0.0);
  EXPECT_DOUBLE_EQ(kinetic->at(kinetic->count() - 1).x(), 4.999);
  EXPECT_EQ(kinetic->at(kinetic->count() - 1).y(), 4999.0);
  for (int i = 1; i < kinetic->count(); ++i) ASSERT_LT(kinetic->at(i - 1).x(), kinetic->at(i).x());
}

TEST(Gui, ColorRangeAutomaticFixedOrOverTheWholeRun) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=0.05"});
  ui::MainWindow w(sc);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  ASSERT_TRUE(w.view()->waitForFrame());
  auto rangeOf = [&](const VecX& e, double& lo, double& hi) {
    const SampledSurface surf = sampleMidSurface(sc.model, e, sc.output.sampling, sc.output.zeta);
    for (double v : surf.field("E")) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  double lo = 1e300, hi = -1e300;
  rangeOf(w.history().back()->e, lo, hi);
  EXPECT_NEAR(w.view()->pipeline().colorRange()[0], lo, 1e-12);  // automatic: the frame's own
  EXPECT_NEAR(w.view()->pipeline().colorRange()[1], hi, 1e-12);
  auto* box = w.findChild<QComboBox*>("range");
  ASSERT_NE(box, nullptr);
  box->setCurrentIndex(2);  // the whole run
  lo = 1e300, hi = -1e300;
  for (const auto& s : w.history()) rangeOf(s->e, lo, hi);
  EXPECT_NEAR(w.view()->pipeline().colorRange()[0], lo, 1e-12);
  EXPECT_NEAR(w.view()->pipeline().colorRange()[1], hi, 1e-12);
  w.timeSlider()->setValue(3);  // a fixed range stays fixed on another frame
  ASSERT_TRUE(w.view()->waitForFrame());
  EXPECT_NEAR(w.view()->pipeline().colorRange()[1], hi, 1e-12);
  box->setCurrentIndex(0);
  ASSERT_TRUE(w.view()->waitForFrame());
  double lo0 = 1e300, hi0 = -1e300;
  rangeOf(w.history()[3]->e, lo0, hi0);
  EXPECT_LT(hi0, hi);
  EXPECT_NEAR(w.view()->pipeline().colorRange()[1], hi0, 1e-12);
}

TEST(Gui, LongerArrowsMoveTheTipHandlesAndDragsStillLandUnderTheMouse) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  const QPointF before = v->handleScreenPosition(1, 1);
  v->setArrowFactor(2.0);
  EXPECT_DOUBLE_EQ(v->pipeline().arrowScale(), 0.5);  // a quarter of the side, doubled
  const QPointF tip = v->handleScreenPosition(1, 1);
  EXPECT_GT(std::hypot(tip.x() - before.x(), tip.y() - before.y()), 5.0);
  hoverInView(v, tip);
  EXPECT_EQ(v->hovered().node, 1);
  EXPECT_EQ(v->hovered().vector, 1);
  const QPointF to = tip + QPointF(20, 25);
  dragInView(v, tip, to);
  EXPECT_NEAR(Vec3(w->shape().segment<3>(15)).norm(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(v->handleScreenPosition(1, 1).x(), to.x(), 1e-6);
  EXPECT_NEAR(v->handleScreenPosition(1, 1).y(), to.y(), 1e-6);
}

TEST(Gui, ViewOptionsLabelsSymbolsThicknessColorMapAndDeformationScale) {
  auto w = openFig2a();
  ui::PlateView* v = w->view();
  EXPECT_TRUE(v->pipeline().marks().nodeLabels());  // one element: A–D on by default
  const QImage base = shot(*w, "view-options-base");
  v->setNodeLabels(false);
  const QImage unlabeled = shot(*w, "view-options-unlabeled");
  EXPECT_NE(base, unlabeled);
  v->setThickness(10);
  const QImage thick = shot(*w, "view-options-thick");
  EXPECT_NE(thick, unlabeled);
  v->setThickness(0);
  EXPECT_EQ(v->geometry().thickness, 0.0);
  // The color map combo: auto is viridis for E; gray recolors.
  auto* maps = w->findChild<QComboBox*>("colormap");
  ASSERT_NE(maps, nullptr);
  EXPECT_EQ(v->pipeline().colorMap(), "viridis");
  maps->setCurrentText("gray");
  EXPECT_EQ(v->pipeline().colorMap(), "gray");
  EXPECT_NE(shot(*w, "view-options-gray"), unlabeled);
  maps->setCurrentIndex(0);
  w->setField("F");
  EXPECT_EQ(v->pipeline().colorMap(), "cool-warm");
  w->setField("E");
  // Deformation ×3: the handles sit on the drawn shape e0 + 3 (e − e0), and cannot be dragged.
  const VecX e0 = w->shape();
  const VecX ref = loadSceneFile(scenePath("fig2a-reconstruction")).model.mesh.referenceVector();
  w->setDeformationScale(3);
  const VecX drawn = v->drawnState();
  for (int i = 0; i < drawn.size(); ++i) ASSERT_NEAR(drawn[i], ref[i] + 3 * (e0[i] - ref[i]), 1e-12) << i;
  ASSERT_TRUE(v->waitForFrame());
  const QPointF tip = v->handleScreenPosition(1, 1);
  dragInView(v, tip, tip + QPointF(20, 25));
  EXPECT_EQ(w->shape(), e0);
  EXPECT_NE(w->statusText().indexOf("deformation"), -1) << w->statusText().toStdString();
  w->setDeformationScale(1);
  EXPECT_EQ(v->drawnState(), e0);
}

/// The main window against tests/baselines/gui_main_window.png: mean absolute difference
/// ≤ 2 of 255 per channel and ≤ 1 % of the pixels off by more than 48 (llvmpipe's rounding,
/// text antialiasing). A missing baseline writes the image and fails, saying where.
TEST(Gui, MainWindowMatchesItsScreenshotBaseline) {
  ui::MainWindow w(loadSceneFile(scenePath("fig2a-reconstruction")));
  w.resize(1100, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  ASSERT_TRUE(w.view()->waitForFrame());
  for (int i = 0; i < 10; ++i) QApplication::processEvents();
  w.view()->renderNow();
  const QImage img = w.windowImage();
  const std::string actual = outPath("gui_main_window.png");
  img.save(QString::fromStdString(actual));
  const std::string baseline = std::string(ANCF_SOURCE_DIR) + "/tests/baselines/gui_main_window.png";
  if (!std::filesystem::exists(baseline))
    FAIL() << "no baseline " << baseline << "; the new image is " << actual
           << " (look at it, then copy it there to make it the baseline)";
  const QImage ref = QImage(QString::fromStdString(baseline)).convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(ref.size(), img.size()) << "the window's size changed; the new image is " << actual;
  double sum = 0;
  long off = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb a = img.pixel(x, y), b = ref.pixel(x, y);
      const int d[3] = {std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))};
      sum += d[0] + d[1] + d[2];
      if (std::max({d[0], d[1], d[2]}) > 48) ++off;
    }
  const double pixels = double(img.width()) * img.height();
  EXPECT_LE(sum / (3 * pixels), 2.0) << actual << " differs from " << baseline;
  EXPECT_LE(off / pixels, 0.01) << actual << " differs from " << baseline;
}

// The rigid bodies of a multibody scene drawn during playback (render::BodyMarks in the view):
// the rigid pendulum's plate never moves, and its bob (steel blue) is where the shown snapshot's
// natural coordinates put it, no longer where it was released.
TEST(Gui, PlaybackDrawsTheRigidBodiesWhereTheSnapshotPutsThem) {
  ui::MainWindow w(loadSceneFile(scenePath("rigid-pendulum"), {"analysis.t_end=0.6"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] {
    w.poll();
    return !w.worker().running() && w.history().size() > 50;
  }));
  w.timeSlider()->setValue(w.timeSlider()->maximum());
  const ui::Snapshot& last = *w.history().back();
  ASSERT_EQ(last.bodies.size(), 12);
  const Vec3 bob = last.bodies.head<3>();
  ASSERT_LT(bob.z(), -0.8);  // a quarter period after its release from level: near the bottom
  w.view()->fitView();       // the camera fitted at t = 0 did not see the bottom
  ASSERT_TRUE(w.view()->waitForFrame());
  const QImage img = w.view()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  auto bluish = [&](const Vec3& p) {
    const Eigen::Vector3d s = ui::project(w.view()->viewProjection(), p);
    const QColor c = img.pixelColor(static_cast<int>(s.x()), static_cast<int>(s.y()));
    return c.red() < 170 && c.blue() - c.red() > 40;
  };
  EXPECT_TRUE(bluish(bob)) << "no body at the bob's centre";
  EXPECT_FALSE(bluish(Vec3(1, 0, 0))) << "a body left where the bob was released";
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui";
  std::filesystem::create_directories(dir);
  img.save(QString::fromStdString(dir + "/rigid-pendulum-playback.png"));
}

namespace {

/// The clamped plate of scenes/clamped-plate-pressure.json on n × n, its static run finished and
/// its equilibrium shown.
Scene clampedPlate(int n) {
  return loadSceneFile(
      scenePath("clamped-plate-pressure"),
      {"mesh.nx=" + std::to_string(n), "mesh.ny=" + std::to_string(n), "output.points=[]", "loads[0].pressure=0.5"});
}

std::unique_ptr<ui::MainWindow> clampedPlateEquilibrium(int n) {
  auto w = std::make_unique<ui::MainWindow>(clampedPlate(n));
  w->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get(), 30000));
  w->runAnalysis();
  const auto t0 = std::chrono::steady_clock::now();
  while (w->worker().running() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) QTest::qWait(20);
  w->poll();
  EXPECT_TRUE(w->view()->waitForFrame());
  return w;
}

}  // namespace

TEST(Gui, StaticDragReachesTheEquilibriumOfThePrescribedNode) {
  auto w = clampedPlateEquilibrium(8);
  ui::PlateView* v = w->view();
  ui::StaticDragTool* tool = w->staticDragTool();
  ASSERT_NE(tool, nullptr);
  ASSERT_TRUE(tool->available()) << w->statusText().toStdString();
  const VecX start = v->state();  // the run's equilibrium under the pressure
  const VecX shape0 = w->shape();
  const int centre = 40;
  const QPointF p0 = v->handleScreenPosition(centre, 0), to = p0 + QPointF(0, -60);
  const QImage before = shot(*w, "static-drag-before");
  const long undoBefore = w->undoStack().count();
  QTest::keyPress(v, Qt::Key_Z);  // along z
  dragInView(v, p0, to, Qt::NoModifier, 12);
  QTest::keyRelease(v, Qt::Key_Z);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !tool->dragging(); }, 60000));
  // Kept: one undoable edit, the shape is the equilibrium with the centre where the mouse put it.
  EXPECT_EQ(w->undoStack().count(), undoBefore + 1);
  const VecX kept = w->shape();
  const Vec3 target = kept.segment<3>(positionIndex(centre));
  const Vec3 d = target - start.segment<3>(positionIndex(centre));
  EXPECT_GT(d.z(), 1e-3);  // up, as the mouse went
  EXPECT_NEAR(d.x(), 0.0, 1e-12);
  EXPECT_NEAR(d.y(), 0.0, 1e-12);
  // Independent truth: the drag solved again, away from the GUI, from the run's equilibrium.
  const Scene sc = clampedPlate(8);
  StaticDrag truth(sc.model, start, centre);
  truth.moveTo(target);
  EXPECT_LT((truth.equilibrium() - kept).lpNorm<Eigen::Infinity>(), 1e-9 * d.norm());
  // The rest followed: the centre's neighbour moved too, and the readout gives the reaction.
  EXPECT_GT((kept - start).segment<3>(positionIndex(centre + 1)).norm(), 0.1 * d.norm());
  ASSERT_NE(tool->shown(), nullptr);
  EXPECT_LT((tool->shown()->reaction - truth.reaction()).norm(), 1e-6 * truth.reaction().norm());
  EXPECT_NE(w->statusText().indexOf("reaction"), -1) << w->statusText().toStdString();
  EXPECT_NE(w->statusText().indexOf(" N"), -1) << w->statusText().toStdString();
  EXPECT_GT(tool->equilibriaShown(), 0);
  EXPECT_NE(shot(*w, "static-drag-after"), before);
  // Dragging the kept equilibrium again holds the first node where it was left; Shift on
  // release springs back: nothing kept, the state before shown again.
  ASSERT_TRUE(tool->available());
  const int other = 30;
  const QPointF q0 = v->handleScreenPosition(other, 0);
  dragInView(v, q0, q0 + QPointF(30, 0), Qt::ShiftModifier, 6);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !tool->dragging(); }, 60000));
  EXPECT_EQ(w->undoStack().count(), undoBefore + 1);
  EXPECT_EQ(v->state(), kept);
  // Undo: the shape before the drag.
  w->undoStack().undo();
  EXPECT_EQ(w->shape(), shape0);
}

namespace {

/// When a widget first got its Hide event (sent inside hide(), before close() returns), and what
/// probe() said then.
class HideClock : public QObject {
 public:
  std::chrono::steady_clock::time_point at{};
  bool seen = false, probed = false;
  std::function<bool()> probe = [] { return false; };

 protected:
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::Hide && !seen) {
      at = std::chrono::steady_clock::now();
      seen = true;
      probed = probe();
    }
    return QObject::eventFilter(o, e);
  }
};

void mouseInView(ui::PlateView* v, QEvent::Type type, QPointF p, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent e(type, p, v->mapToGlobal(p), button, held, mods);
  QApplication::sendEvent(v, &e);
}

/// Press on node's dot, move up by `up` pixels with Z held (along z), and wait until the drag's
/// newest equilibrium is shown (the button still down).
bool dragUpAndHold(ui::MainWindow& w, int node, double up) {
  ui::PlateView* v = w.view();
  ui::StaticDragTool* tool = w.staticDragTool();
  const QPointF p0 = v->handleScreenPosition(node, 0);
  QTest::keyPress(v, Qt::Key_Z);
  mouseInView(v, QEvent::MouseButtonPress, p0);
  for (int k = 1; k <= 8; ++k) {
    mouseInView(v, QEvent::MouseMove, p0 + QPointF(0, -up * k / 8));
    QApplication::processEvents();
  }
  QTest::keyRelease(v, Qt::Key_Z);
  return QTest::qWaitFor(
      [&] { return tool->worker().idle() && tool->shown() && tool->shown() == tool->worker().newest(); }, 60000);
}

int actorCount(ui::PlateView* v) { return v->pipeline().renderer()->GetActors()->GetNumberOfItems(); }

/// The window as a screenshot for the docs: into $ANCF_GUI_SHOTS (scripts/gui-screenshots.sh)
/// where it is set, and test-out/ui always.
void docShot(ui::MainWindow& w, const std::string& name) {
  EXPECT_TRUE(w.view()->waitForFrame());
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  const QImage img = w.windowImage();
  img.save(QString::fromStdString(outPath(name + ".png")));
  if (const char* dir = std::getenv("ANCF_GUI_SHOTS")) {
    std::filesystem::create_directories(dir);
    EXPECT_TRUE(img.save(QString::fromStdString(std::string(dir) + "/" + name + ".png")));
  }
}

/// Pixels of the view's image within r pixels of screen point p whose color is near c.
int pixelsNear(const QImage& img, QPointF p, int r, QColor c) {
  int n = 0;
  for (int y = int(p.y()) - r; y <= int(p.y()) + r; ++y)
    for (int x = int(p.x()) - r; x <= int(p.x()) + r; ++x) {
      if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) continue;
      const QColor q = img.pixelColor(x, y);
      if (std::abs(q.red() - c.red()) + std::abs(q.green() - c.green()) + std::abs(q.blue() - c.blue()) < 90) ++n;
    }
  return n;
}

}  // namespace

TEST(Gui, TheStaticDragDrawsItsReactionAsAnArrowUntilReleaseOrSpringBack) {
  auto w = clampedPlateEquilibrium(8);
  ui::PlateView* v = w->view();
  ui::StaticDragTool* tool = w->staticDragTool();
  ASSERT_TRUE(tool->available()) << w->statusText().toStdString();
  const int centre = 40, actors0 = actorCount(v);
  EXPECT_EQ(tool->reactionArrow(), nullptr) << "no drag: no arrow";
  ASSERT_TRUE(dragUpAndHold(*w, centre, 50));
  ASSERT_TRUE(tool->dragging());
  const ui::ForceArrow* arrow = tool->reactionArrow();
  ASSERT_NE(arrow, nullptr);
  const ui::DragSolution& s = *tool->shown();
  // The reaction that holds the centre lifted along z: up, and by the plate's symmetry nothing
  // in plane; the arrow goes from the node along it, its value in N beside it.
  ASSERT_GT(s.reaction.z(), 0);
  EXPECT_LT(s.reaction.head<2>().norm(), 1e-6 * s.reaction.norm());
  const ui::ForceArrowGeometry& g = arrow->geometry();
  EXPECT_EQ(g.tail, s.position);
  EXPECT_EQ(g.force, s.reaction);
  const Vec3 along = g.tip - g.tail;
  EXPECT_GT(along.normalized().dot(s.reaction.normalized()), 1 - 1e-12);
  EXPECT_GT(along.norm(), 0.05 * tool->reactionArrowLength());
  EXPECT_LE(along.norm(), tool->reactionArrowLength() * (1 + 1e-12));
  EXPECT_EQ(g.label, "R = " + formatNumber(s.reaction.norm(), 3) + " N");
  // In the renderer: one actor more, visible, whose matrix takes the unit arrow (+x from the
  // origin) onto tail → tip; the label at the tip with the value.
  EXPECT_EQ(actorCount(v), actors0 + 1);
  vtkActor* actor = arrow->actor();
  EXPECT_TRUE(v->pipeline().renderer()->GetActors()->IsItemPresent(actor));
  EXPECT_TRUE(actor->GetVisibility());
  double o[4] = {0, 0, 0, 1}, x[4] = {1, 0, 0, 1}, mo[4], mx[4];
  actor->GetUserMatrix()->MultiplyPoint(o, mo);
  actor->GetUserMatrix()->MultiplyPoint(x, mx);
  EXPECT_LT((Vec3(mo[0], mo[1], mo[2]) - g.tail).norm(), 1e-12);
  EXPECT_LT((Vec3(mx[0], mx[1], mx[2]) - g.tip).norm(), 1e-12);
  EXPECT_TRUE(arrow->label()->GetVisibility());
  EXPECT_EQ(std::string(arrow->label()->GetInput()), g.label);
  // Drawn: the arrow's purple about its middle, on screen.
  ASSERT_TRUE(v->waitForFrame());
  const QImage img = v->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  const Eigen::Vector3d mid = ui::project(v->viewProjection(), 0.5 * (g.tail + g.tip));
  EXPECT_GT(pixelsNear(img, QPointF(mid.x(), mid.y()), 4, QColor::fromRgbF(0.55, 0.15, 0.8)), 0);
  // Release: kept, and the arrow is gone (the status line keeps the reaction).
  const QPointF at = v->handleScreenPosition(centre, 0);
  mouseInView(v, QEvent::MouseButtonRelease, at);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !tool->dragging(); }, 60000));
  EXPECT_EQ(tool->reactionArrow(), nullptr);
  EXPECT_EQ(actorCount(v), actors0);
  EXPECT_NE(w->statusText().indexOf("reaction"), -1) << w->statusText().toStdString();
  // Spring back (Esc during the drag): the arrow goes with the drag.
  ASSERT_TRUE(tool->available());
  ASSERT_TRUE(dragUpAndHold(*w, centre + 1, 30));
  ASSERT_NE(tool->reactionArrow(), nullptr);
  EXPECT_EQ(actorCount(v), actors0 + 1);
  tool->cancel();
  EXPECT_EQ(tool->reactionArrow(), nullptr);
  EXPECT_EQ(actorCount(v), actors0);
  mouseInView(v, QEvent::MouseButtonRelease, v->handleScreenPosition(centre + 1, 0));
}

// The README's and docs/gui.md's screenshots (scripts/gui-screenshots.sh sets ANCF_GUI_SHOTS to
// docs/gui/): the 16 x 16 clamped plate's centre dragged up with its reaction drawn, and a pull
// on the swinging pendulum with the rubber band and its force. Skipped without ANCF_GUI_SHOTS:
// the 16 x 16 static run and drag take longer than a test of the suite may (the 8 x 8 tests
// above check the same drawing).
namespace {

bool makingShots() { return std::getenv("ANCF_GUI_SHOTS") != nullptr; }

}  // namespace

TEST(GuiShots, TheSixteenBySixteenClampedPlateDraggedWithItsReaction) {
  if (!makingShots()) GTEST_SKIP() << "screenshots for the docs: scripts/gui-screenshots.sh";
  auto w = clampedPlateEquilibrium(16);
  w->resize(1100, 800);
  ASSERT_TRUE(w->staticDragTool()->available()) << w->statusText().toStdString();
  const int centre = 8 * 17 + 8;
  ASSERT_TRUE(dragUpAndHold(*w, centre, 70));
  const ui::ForceArrow* arrow = w->staticDragTool()->reactionArrow();
  ASSERT_NE(arrow, nullptr);
  EXPECT_GT(arrow->geometry().force.z(), 0);
  docShot(*w, "gui-static-drag-reaction");
  mouseInView(w->view(), QEvent::MouseButtonRelease, w->view()->handleScreenPosition(centre, 0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w->staticDragTool()->dragging(); }, 60000));
}

TEST(GuiShots, APullOnTheSwingingPendulumWithItsRubberBandAndForce) {
  if (!makingShots()) GTEST_SKIP() << "screenshots for the docs: scripts/gui-screenshots.sh";
  // The paper's one-element pendulum 0.06 s into its swing, grabbed near its free corner C and
  // pulled up for a hundredth of a second (the spring at strength 1).
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=1", "analysis.dt=2e-5"}));
  w.resize(1100, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 12; }));
  w.pause();
  ASSERT_TRUE(waitFor([&] { return w.worker().holding(); }));
  w.poll();
  ui::PlateView* v = w.view();
  v->pipeline().renderer()->GetActiveCamera()->Zoom(0.5);  // room for the band (Follow keeps it)
  v->requestRender();
  ASSERT_TRUE(v->waitForFrame());
  w.pullTool()->setStrength(0.05);  // a softer spring: the plate lags, the band stays long
  // Near corner C (opposite the joint at A), at one of the pull's pick samples (ξ = η = 7/8).
  const Scene& sc = *w.worker().scene();
  const Eigen::Vector3d s0 =
      ui::project(v->viewProjection(), pullPoint(sc.model, {0, 0.875, 0.875, Vec3::Zero(), 0, 0}, v->state()));
  const QPointF from(s0.x(), s0.y()), to = from + QPointF(-230, -40);
  mouseInView(v, QEvent::MouseButtonPress, from, Qt::ControlModifier);
  ASSERT_TRUE(w.pullTool()->active()) << "Ctrl+press on the plate during a run grabs it";
  for (int k = 1; k <= 6; ++k) mouseInView(v, QEvent::MouseMove, from + (to - from) * (k / 6.0), Qt::ControlModifier);
  const size_t held = w.history().size();
  w.togglePlay();  // resume, the pull held
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= held + 2 || !w.worker().running(); }));
  w.pause();
  ASSERT_TRUE(waitFor([&] { return w.worker().holding(); }));
  w.poll();
  QTest::qWait(100);  // the band's redraw (30 per second)
  EXPECT_GT(w.pullTool()->shownForce().norm(), 0);
  docShot(w, "gui-pull");
  mouseInView(v, QEvent::MouseButtonRelease, to, Qt::ControlModifier);
  EXPECT_FALSE(w.pullTool()->active());
  w.stopAnalysis();
}

TEST(Gui, ClosingDuringALongStaticRunHidesTheWindowAtOnceAndStops) {
  // Issue 23, item 28: a static run whose Newton iterations take seconds each (64 x 64 in one load
  // step, 65 x 65 nodes, 50 700 coordinates: 48 s for its two iterations on the 2-core development machine
  // under load), closed while it computes. The promise is responsiveness, not speed: the window
  // is hidden, and says why, within 1 s of the close, however long the solver takes to answer the
  // stop (before the fix it stayed on screen, unchanged, until the solver answered: 3-6 s at
  // 128 x 128).
  ui::MainWindow w(loadSceneFile(scenePath("clamped-plate-pressure"),
                                 {"mesh.nx=64", "mesh.ny=64", "output.points=[]", "analysis.steps=1"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  HideClock hidden;
  hidden.probe = [&] { return w.worker().running(); };  // the solver not yet stopped
  w.installEventFilter(&hidden);
  w.runAnalysis();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.worker().newest() != nullptr; }, 60000));  // in its Newton iterations
  ASSERT_TRUE(w.worker().running());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(w.close());
  const auto t1 = std::chrono::steady_clock::now();
  ASSERT_TRUE(hidden.seen);
  const double hideS = std::chrono::duration<double>(hidden.at - t0).count();
  const double closeS = std::chrono::duration<double>(t1 - t0).count();
  EXPECT_LT(hideS, 1.0) << "the window stayed on screen while the solver answered the stop (close took " << closeS
                        << " s)";
  EXPECT_TRUE(hidden.probed) << "hidden only once the solver had stopped";
  EXPECT_TRUE(w.isHidden());
  EXPECT_TRUE(w.statusText().startsWith("closing: stopping the analysis")) << w.statusText().toStdString();
  EXPECT_FALSE(w.worker().running());
  EXPECT_EQ(w.worker().lastStatus(), "stopped");
  std::cout << "closed a 64 x 64 static run: hidden after " << hideS << " s, close() returned after " << closeS << " s\n";
}

int main(int argc, char** argv) {
  ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  // Recent files and other settings go to the build folder, not the user's.
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, QString(ANCF_BINARY_DIR) + "/test-out/ui/settings");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace {

void stepTo(Simulation& sim, double t) {
  while (sim.state().solver.t < t - 1e-12 && sim.advance()) {}
}

/// The pendulum in the window, stepped to its third snapshot (a run left to go on could end first), its gravity changed
/// to g1 through the Run panel's controls, then one Step. Returns the gravity edit as recorded.
LiveEdit liveGravityEdit(ui::MainWindow& w, const Vec3& g1) {
  w.show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  EXPECT_FALSE(w.liveControls()->isEnabled()) << "no run: nothing to edit live";
  for (int k = 0; k < 2; ++k) stepAndHold(w);  // the first Step starts the run: t = 0, 0.005, 0.01
  EXPECT_TRUE(w.liveControls()->isEnabled());
  const double tHeld = w.worker().newest()->t;
  w.liveControls()->setGravity(g1);
  EXPECT_TRUE(w.worker().recordedEdits().empty()) << "taken between two steps, not at once";
  w.stepRun();
  EXPECT_TRUE(waitFor([&] { return w.worker().newest()->t > tHeld + 1e-9 && w.worker().holding(); }));
  w.poll();
  const std::vector<LiveEdit> edits = w.worker().recordedEdits();
  EXPECT_EQ(edits.size(), 1u);
  return edits.empty() ? LiveEdit{} : edits[0];
}

}  // namespace

TEST(Gui, LiveGravityChangeTakesEffectAtTheNextStep) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  const Vec3 g1(0, 2, -3);
  const LiveEdit edit = liveGravityEdit(w, g1);
  ASSERT_EQ(edit.kind, LiveEdit::Kind::Gravity);
  EXPECT_EQ(edit.gravity, g1);
  const auto shown = w.worker().newest();
  // Stamped with the t the run had reached when the worker took it: after the frames before the
  // pause, before the frame the Step made.
  EXPECT_GE(edit.t, w.history()[w.history().size() - 2]->t);
  EXPECT_LT(edit.t, shown->t);
  // The run in the window is the core run with that edit acting from the next step on: the
  // same bits; the edit one step later (or none) gives others.
  const Scene& sc = *w.worker().scene();
  Simulation now(sc), late(sc), none(sc);
  now.addEdit(edit);
  LiveEdit later = edit;
  later.t = edit.t + sc.analysis.dt;
  late.addEdit(later);
  for (Simulation* s : {&now, &late, &none}) stepTo(*s, shown->t);
  EXPECT_EQ(now.state().solver.t, shown->t);
  EXPECT_TRUE(now.state().solver.e == shown->e) << "the edit acts from the step after it was taken";
  EXPECT_FALSE(late.state().solver.e == shown->e);
  EXPECT_FALSE(none.state().solver.e == shown->e);
  EXPECT_EQ(now.model().loads[0].vector, g1);
  // The potential's jump is the edit's work: the balance holds.
  EXPECT_NE(shown->energy.externalWork, 0.0);
  EXPECT_LT(std::abs(shown->energy.error), 0.01);
  w.stopAnalysis();
}

TEST(Gui, TheSpeedOfPlayIsRecordedWithTheRunAndChangesNoNumber) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  w.speedBox()->setCurrentIndex(2);  // ×0.25 before the run: the box's, not a row
  liveGravityEdit(w, Vec3(0, 0, -4));
  w.speedBox()->setCurrentIndex(6);  // ×5 during the run (paused)
  const double held = w.worker().newest()->t;
  w.stepRun();
  ASSERT_TRUE(waitFor([&] { return w.worker().newest()->t > held + 1e-9 && w.worker().holding(); }));
  w.poll();
  const std::vector<LiveEdit> edits = w.worker().recordedEdits();
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(edits[1].kind, LiveEdit::Kind::PlaySpeed);
  EXPECT_EQ(edits[1].playSpeed, 5);
  EXPECT_GE(edits[1].t, edits[0].t);
  // The run with it is the run without it: the same bits as the core run of the gravity edit alone.
  const Scene& sc = *w.worker().scene();
  Simulation gravityOnly(sc);
  gravityOnly.addEdit(edits[0]);
  stepTo(gravityOnly, w.worker().newest()->t);
  EXPECT_TRUE(gravityOnly.state().solver.e == w.worker().newest()->e);
  w.stopAnalysis();
}

TEST(Gui, SaveRunRecordWritesWhatReplaysTheRunBitForBit) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), kPullRun));
  const std::string dir = outPath("run-record");
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(w.saveRunRecord(QString::fromStdString(dir))) << "no run yet";
  QApplication::processEvents();
  for (QWidget* top : QApplication::topLevelWidgets())
    if (auto* box = qobject_cast<QMessageBox*>(top)) box->close();
  liveGravityEdit(w, Vec3(0, 0, -4));
  w.togglePlay();  // on to the end
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  const auto last = w.worker().newest();
  ASSERT_TRUE(w.saveRunRecord(QString::fromStdString(dir)));
  EXPECT_TRUE(std::filesystem::exists(dir + "/scene.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/edits.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/pulls.csv"));  // no pull in this run
  EXPECT_NE(w.statusText().indexOf("--replay-edits"), -1) << w.statusText().toStdString();
  // `ancf run dir/scene.json --replay-edits dir/edits.csv`, without the window.
  const Scene sc = loadSceneFile(dir + "/scene.json", {});
  RunOptions opt;
  opt.outDir = dir + "/replay";
  opt.edits = readEditsCsv(dir + "/edits.csv");
  std::optional<State> end;
  opt.onOutput = [&](const State& s, const EnergyRow&) { end = s; };
  ASSERT_TRUE(runScene(sc, opt).ok());
  ASSERT_TRUE(end);
  EXPECT_EQ(end->t, last->t);
  EXPECT_TRUE(end->e == last->e) << "the record replays bit for bit";
  EXPECT_EQ(readFileText(dir + "/edits.csv"), readFileText(dir + "/replay/edits.csv"));
}

TEST(Gui, UndoRedoAndResetShapeDuringARunAreRefusedAndTheRunGoesOn) {
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), {"analysis.t_end=100", "analysis.dt=2e-5"}));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  const VecX e0 = w.shape();
  w.editor()->edit(2, 2, 0.05);
  const VecX edited = w.shape();
  ASSERT_EQ(edited[nodeStart(2) + 2], 0.05);
  ASSERT_EQ(w.undoStack().count(), 1);
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 3; }));
  for (const auto& [what, act] : std::vector<std::pair<QString, std::function<void()>>>{
           {"undo", [&] { w.undoEdit(); }}, {"reset the shape", [&] { w.resetShape(); }}}) {
    act();
    EXPECT_EQ(w.shape(), edited) << what.toStdString();
    EXPECT_EQ(w.statusText(), "cannot " + what + ": " + ui::kRunShownRefusal) << w.statusText().toStdString();
    EXPECT_TRUE(w.worker().running()) << "the run goes on";
    EXPECT_EQ(w.undoStack().index(), 1);
  }
  const size_t n = w.history().size();
  ASSERT_TRUE(waitFor([&] {
    w.poll();
    return w.history().size() > n;
  }));
  w.resetRun();  // the shape editable again: undo and redo act
  w.undoEdit();
  EXPECT_EQ(w.shape(), e0);
  w.redoEdit();
  EXPECT_EQ(w.shape(), edited);
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.history().size() >= 2; }));
  w.redoEdit();  // nothing to redo, and refused all the same while the run is shown
  EXPECT_EQ(w.statusText(), QString("cannot redo: ") + ui::kRunShownRefusal);
  w.stopAnalysis();
}

TEST(Gui, ClosingTheWindowDuringAMovieExportCancelsItAndSaysSo) {
  std::vector<std::string> sets = {"analysis.kind=\"explicit\"", "analysis.scheme=null", "analysis.rho_inf=null",
                                   "analysis.dt=2e-4",           "analysis.t_end=0.3",   "output.interval=0.001"};
  ui::MainWindow w(loadSceneFile(scenePath("pendulum-1element"), sets));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  w.play();
  ASSERT_TRUE(waitFor([&] { return !w.worker().running(); }));
  w.poll();
  ASSERT_GE(w.history().size(), 300u);
  const std::string dir = outPath("export-closed");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string mp4 = dir + "/closed.mp4";
  // Alt+F4 goes to the active window, the export's progress dialog: closing it cancels the
  // export, and the status line says so; nothing is left under the name or beside it.
  bool dialogClosed = false;
  QTimer closeDialog;
  QObject::connect(&closeDialog, &QTimer::timeout, [&] {
    auto* d = w.findChild<QProgressDialog*>();
    if (!w.exporting() || dialogClosed || !d || !d->isVisible()) return;
    dialogClosed = true;
    d->close();
  });
  closeDialog.start(20);
  EXPECT_FALSE(w.exportMovie(QString::fromStdString(mp4), 30));
  closeDialog.stop();
  ASSERT_TRUE(dialogClosed) << "the export ended before the dialog could be closed";
  EXPECT_EQ(w.statusText(), QString::fromStdString("movie export cancelled: " + mp4 + " was not written"));
  EXPECT_FALSE(std::filesystem::exists(mp4));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_TRUE(w.isVisible());
  // The window closed during an export (a session's end, a Quit): cancelled, said, then closed.
  bool closedDuring = false;
  // Alt+F4 while the frames are written: a close event to the window once the export runs.
  QTimer poke;
  QObject::connect(&poke, &QTimer::timeout, [&] {
    if (!w.exporting() || closedDuring) return;
    closedDuring = true;
    w.close();
  });
  poke.start(20);
  EXPECT_FALSE(w.exportMovie(QString::fromStdString(mp4), 30));
  poke.stop();
  ASSERT_TRUE(closedDuring) << "the export ended before the close could come";
  EXPECT_NE(w.statusText().indexOf("cancelled by closing the window"), -1) << w.statusText().toStdString();
  ASSERT_TRUE(waitFor([&] { return !w.isVisible(); })) << "the close goes on after the cancel";
  EXPECT_FALSE(std::filesystem::exists(mp4)) << "no movie under the final name";
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "and no temporary file left";
}
