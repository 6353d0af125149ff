#!/usr/bin/env bash
# One command for a newcomer: install what is missing, build, and run the paper's one-element
# pendulum. Results: out/pendulum-1element/{points.csv,energy.csv,summary.json}.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/app/ancf run scenes/pendulum-1element.json --out out/pendulum-1element "$@"
