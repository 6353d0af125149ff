// ancf-gui's start (app/ancf_gui_main.cpp): the scene of its command line in a main window, or,
// where that scene cannot be opened, the reason on stderr and in a dialog (issue 23, item 28: a
// launcher or a file manager shows no terminal). Here so that the dialog is tested in the GUI
// tests' own process (tests/test_ui.cpp, under Xvfb).
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace ancf::ui {

class MainWindow;

/// The title of the dialog that says a scene of the command line cannot be opened.
inline constexpr const char* kStartupErrorTitle = "ancf-gui: cannot open the scene";

/// Opens the scene at path (with --set overrides) in a new main window, shown, deleted when
/// closed. Where it cannot be opened: the reason on err, then in a modal dialog, and nullptr once
/// the dialog is closed (ancf-gui then exits 2).
MainWindow* openStartupScene(const std::string& path, const std::vector<std::string>& overrides, std::ostream& err);

}  // namespace ancf::ui
