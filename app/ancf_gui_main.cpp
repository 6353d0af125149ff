// Entry point of the GUI: `ancf-gui [SCENE] [--set key=value ...]`; everything it does lives in ui/.
#include <QApplication>
#include <QMessageBox>
#include <iostream>

#include "MainWindow.hpp"
#include "Scene.hpp"

int main(int argc, char** argv) {
  ancf::ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  std::string path = ANCF_DEFAULT_SCENE;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: ancf-gui [SCENE] [--set key=value ...]\n\n"
                   "Shows the scene's plate colored by a field, its nodes and gradient arrows as handles: drag a node\n"
                   "(X/Y/Z held: along that axis) or an arrow tip (Shift: length only, Ctrl: snap to 0.05), or edit\n"
                   "the table. Ctrl+Z / Ctrl+Shift+Z undo and redo; Ctrl+S saves the shape as a scene. Play (Space)\n"
                   "runs the analysis on a worker thread; pause, step, scrub the time slider; File > Export writes\n"
                   "a PNG or a movie. F1 in the window lists every binding.\n";
      return 0;
    }
    if (a == "--set" && i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) sets.push_back(argv[++i]);
    else path = a;
  }
  try {
    auto* w = new ancf::ui::MainWindow(ancf::loadSceneFile(path, sets));
    w->setAttribute(Qt::WA_DeleteOnClose);  // Open… replaces the window
    w->show();
    return app.exec();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
