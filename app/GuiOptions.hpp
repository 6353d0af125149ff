// The options of `ancf-gui` (Options.hpp): its table, shared by the GUI's main (parsing, --help) and by
// `ancf help --markdown` (docs/cli.md).
#pragma once
#include "HelpText.hpp"

namespace ancf::cli {

inline const CommandSpec& guiSpec() {
  static const CommandSpec spec{
      "ancf-gui",
      "scene",
      "the interactive viewer: edit the shape, play the analysis, export PNG or movie",
      {{"--set", "key=value", "Override a scene value by its JSON path (as for `ancf run`); repeatable.",
        Use::Repeatable}},
      "Shows the scene's plate colored by a field, its nodes and gradient arrows as handles: drag a node (X/Y/Z "
      "held: along that axis) or an arrow tip (Shift: length only, Ctrl: snap to 0.05), or edit the table. Ctrl+Z / "
      "Ctrl+Shift+Z undo and redo; Ctrl+S saves the shape as a scene. Play (Space) runs the analysis on a worker "
      "thread; pause, step, scrub the time slider; File > Export writes a PNG or a movie. F1 in the window lists "
      "every binding.",
      "",
      "[SCENE]"};
  return spec;
}

}  // namespace ancf::cli
