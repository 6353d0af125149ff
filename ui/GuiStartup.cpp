// ancf-gui's start: its scene in a window, or the reason in a dialog (GuiStartup.hpp).
#include "GuiStartup.hpp"

#include <QMessageBox>
#include <exception>

#include "MainWindow.hpp"
#include "Scene.hpp"

namespace ancf::ui {

MainWindow* openStartupScene(const std::string& path, const std::vector<std::string>& overrides, std::ostream& err) {
  try {
    auto* w = new MainWindow(loadSceneFile(path, overrides));
    w->setAttribute(Qt::WA_DeleteOnClose);  // Open… replaces the window
    w->show();
    return w;
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    QMessageBox::critical(nullptr, kStartupErrorTitle, QString::fromStdString(e.what()));
    return nullptr;
  }
}

}  // namespace ancf::ui
