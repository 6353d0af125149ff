#!/usr/bin/env bash
# One command for the pendulum movie, headless (OSMesa, no X server needed): installs what is
# missing, builds, runs the one-element pendulum and renders it colored by E with a scalar bar.
# Output: artifacts/pendulum-1element.mp4 (and its run files in artifacts/pendulum-1element/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p artifacts
env -u DISPLAY build/app/ancf render scenes/pendulum-1element.json --field E --size 1280x720 \
  --movie artifacts/pendulum-1element.mp4 --out artifacts/pendulum-1element "$@"
