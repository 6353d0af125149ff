#!/usr/bin/env bash
# The GUI's screenshots of pulling and dragging in README.md and docs/gui.md, made by the GUI
# itself under Xvfb: the GUI tests GuiShots.* (tests/test_ui.cpp) open the scenes, drive the
# mouse as a user would (a plain drag of the 16 x 16 clamped plate's centre node along z with the
# static equilibrium shown; a Ctrl+drag on the swinging one-element pendulum during its run)
# and write the window, with the reaction arrow or the rubber band on screen, into
# $ANCF_GUI_SHOTS: docs/gui/gui-static-drag-reaction.png and docs/gui/gui-pull.png. Installs
# what is missing and builds into build/ (scripts/setup.sh), as the other scripts do.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ANCF_GUI_SHOTS="$PWD/docs/gui" xvfb-run -a -s "-screen 0 1280x1024x24" build/tests/test_ui --gtest_filter='GuiShots.*'
ls -l docs/gui/gui-static-drag-reaction.png docs/gui/gui-pull.png
