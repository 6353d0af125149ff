// The GUI's start and File → Open under hostile input (issue 23, items 22 and 28), in the GUI
// tests' process (test_ui, under Xvfb): a bad scene on ancf-gui's command line is said in a
// dialog, found here while it is open; a large scene file is read off the UI thread, which keeps
// handling events meanwhile.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMessageBox>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "GuiStartup.hpp"
#include "MainWindow.hpp"
#include "Scene.hpp"
#include "SceneLoad.hpp"

using namespace ancf;

namespace {

std::string scenePath(const std::string& name) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"; }

std::string outFile(const std::string& name) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out/ui";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

QMessageBox* reportBox(QWidget* w) {
  for (QMessageBox* b : w->findChildren<QMessageBox*>("report"))
    if (b->isVisible()) return b;
  return nullptr;
}

}  // namespace

// Item 28: `ancf-gui SCENE` with a scene that cannot be opened says so in a modal dialog (found
// here, from a timer, while openStartupScene waits on it), and on stderr; nullptr (exit 2) once
// the dialog is closed. Before: stderr only, exit 2 at once, no dialog to find.
TEST(GuiCommandLine, ABadSceneIsSaidInADialogToo) {
  QString title, text;
  QTimer look;
  QObject::connect(&look, &QTimer::timeout, [&] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      title = box->windowTitle();
      text = box->text();
      box->accept();
    }
  });
  look.start(50);
  // Should no dialog be found, the test must still end: every modal widget closed after 20 s.
  QTimer::singleShot(20000, [] {
    if (QWidget* m = QApplication::activeModalWidget()) m->close();
  });
  std::ostringstream err;
  const auto t0 = std::chrono::steady_clock::now();
  ui::MainWindow* w = ui::openStartupScene("/nonexistent/scene.json", {}, err);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  look.stop();
  EXPECT_EQ(w, nullptr);
  EXPECT_EQ(title.toStdString(), ui::kStartupErrorTitle) << "no dialog while it waited";
  EXPECT_NE(text.indexOf("/nonexistent/scene.json"), -1) << text.toStdString();
  EXPECT_NE(err.str().find("/nonexistent/scene.json"), std::string::npos) << err.str();
  EXPECT_LT(s, 15.0) << "the dialog was found and closed by the timer, not by the 20 s fallback";
  // A good scene opens a window and no dialog.
  w = ui::openStartupScene(scenePath("fig2a-reconstruction"), {}, err);
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(w->isVisible());
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  w->close();  // deletes itself
  QApplication::processEvents();
}

// Item 22: File → Open of a large regular file (here 48 MiB: a scene with its padding) returns to
// the event loop at once and reads the file on a thread of its own; a timer of the window's thread
// keeps firing while it is read and parsed, the status line says what is being opened, and the
// loader's sentence comes in the window's dialog, the window staying. Before: the file was read
// and parsed inside openScene() on the UI thread, the dialog already there when it returned.
TEST(Gui, OpeningALargeFileLeavesTheWindowResponsive) {
  const std::string big = outFile("large-scene.json");
  {
    std::ofstream out(big, std::ios::binary);
    out << "{\"analysis\": {\"kind\": \"implicitt\"}, \"padding\": \"";
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 48; ++i) out << chunk;
    out << "\"}\n";
  }
  ASSERT_GT(std::filesystem::file_size(big), ui::SceneLoad::kWaitAtOnceBytes);
  ui::MainWindow w(loadSceneFile(scenePath("fig2a-reconstruction")));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 30000));
  int ticks = 0;
  bool dialogBeforeReturn = false;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] { ++ticks; });
  tick.start(1);
  const auto t0 = std::chrono::steady_clock::now();
  w.openScene(QString::fromStdString(big));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  dialogBeforeReturn = reportBox(&w) != nullptr;
  const int ticksAtReturn = ticks;
  EXPECT_FALSE(dialogBeforeReturn) << "the file was read on the UI thread (" << s << " s in openScene)";
  EXPECT_TRUE(w.statusText().startsWith("opening ")) << w.statusText().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return reportBox(&w) != nullptr; }, 60000)) << "no dialog";
  tick.stop();
  EXPECT_GT(ticks, ticksAtReturn) << "no event was handled while the file was read";
  QMessageBox* box = reportBox(&w);
  EXPECT_NE(box->text().indexOf("analysis.kind"), -1) << box->text().toStdString();
  EXPECT_TRUE(w.isVisible());
  box->accept();
  std::cout << "openScene returned after " << s << " s; " << ticks - ticksAtReturn << " timer events while loading\n";
  std::filesystem::remove(big);
}
