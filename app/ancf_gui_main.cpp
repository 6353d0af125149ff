// Entry point of the GUI: `ancf-gui [SCENE] [--set key=value ...]`; everything it does lives in ui/.
// The arguments are read against the GUI's option table (GuiOptions.hpp): an unknown option is
// refused with the usage, not taken for a scene path.
#include <QApplication>
#include <filesystem>
#include <iostream>

#include "GuiOptions.hpp"
#include "GuiStartup.hpp"
#include "MainWindow.hpp"

namespace {

/// The scene shown when none is given: the installed copy where this program is installed
/// (<prefix>/bin/ancf-gui next to <prefix>/share/ancf/scenes, cmake/Install.cmake), else the
/// source tree's.
std::string defaultScene() {
  const std::filesystem::path installed = std::filesystem::path(QCoreApplication::applicationDirPath().toStdString()) /
                                          "../share/ancf/scenes" / std::filesystem::path(ANCF_DEFAULT_SCENE).filename();
  return std::filesystem::exists(installed) ? installed.lexically_normal().string() : std::string(ANCF_DEFAULT_SCENE);
}

}  // namespace

int main(int argc, char** argv) {
  ancf::ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);  // takes Qt's own arguments (-platform, -style, ...) out of argv
  const std::vector<std::string> args(argv + 1, argv + argc);
  const ancf::cli::CommandSpec& spec = ancf::cli::guiSpec();
  if (ancf::cli::wantsHelp(args)) {
    std::cout << ancf::cli::commandHelp(spec);
    return 0;
  }
  ancf::cli::ParsedArgs parsed;
  if (!ancf::cli::parseArgs(spec, args, 0, parsed, std::cerr)) {
    std::cerr << ancf::cli::usageText(spec);
    return 1;
  }
  const std::string path = parsed.positionals.empty() ? defaultScene() : parsed.positionals[0];
  // A scene that cannot be opened is said on stderr for a shell, and in a dialog for a launcher or
  // file manager that shows no terminal (issue 23, item 28); exit 2 once the dialog is closed.
  if (!ancf::ui::openStartupScene(path, parsed.all("--set"), std::cerr)) return 2;
  return app.exec();
}
