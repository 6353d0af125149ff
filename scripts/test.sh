#!/usr/bin/env bash
# One command for the whole test suite: install what is missing, build, run CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 1200
