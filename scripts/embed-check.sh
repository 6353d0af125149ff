#!/usr/bin/env bash
# Checks the installed copy from outside the tree (docs/building.md#install-and-use-from-your-own-cmake-project):
# `cmake --install` of the build into a temporary prefix, the downstream project
# docs/examples/embed configured with find_package(ancf) against that prefix, built and run on
# an installed scene: its final tracked points must be the text of the last row of points.csv
# of `ancf run` in the build tree. Then the installed `ancf` validates that scene, and the
# installed Python package imports from the prefix and runs the scene to the same numbers.
# Usage: scripts/embed-check.sh [BUILD_DIR] (default build; CTest runs it as install_embed).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
scene=pendulum-1element.json
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ancf-embed.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "embed-check: $*" >&2; exit 1; }
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "install failed"; }
for f in bin/ancf include/ancf/ancf.hpp lib/libancf_core.a lib/cmake/ancf/ancfConfig.cmake \
         share/ancf/scenes/$scene share/doc/ancf/building.md; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
echo "embed-check: installed $(wc -l < "$build/install_manifest.txt") files into a temporary prefix"

# The example, with the build's own compiler (and its launcher, ccache say).
launcher=$(cache CMAKE_CXX_COMPILER_LAUNCHER)
cmake -S docs/examples/embed -B "$tmp/embed" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" \
  ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} > "$tmp/embed.log" 2>&1 || { cat "$tmp/embed.log" >&2; fail "configure failed"; }
cmake --build "$tmp/embed" >> "$tmp/embed.log" 2>&1 || { cat "$tmp/embed.log" >&2; fail "build failed"; }
"$tmp/embed/embed" "$prefix/share/ancf/scenes/$scene" > "$tmp/embed.csv"
"$build/app/ancf" run "scenes/$scene" --out "$tmp/run" --quiet 2> "$tmp/run.log" || { cat "$tmp/run.log" >&2; fail "ancf run failed"; }
want=$(tail -n 1 "$tmp/run/points.csv")
got=$(tail -n 1 "$tmp/embed.csv")
[ "$got" = "$want" ] || fail "the example's final points differ from ancf run's:"$'\n'"  embed:    $got"$'\n'"  ancf run: $want"
echo "embed-check: docs/examples/embed built against the prefix; its final row equals ancf run's: $got"

"$prefix/bin/ancf" validate "$prefix/share/ancf/scenes/$scene" > /dev/null || fail "the installed ancf does not validate $scene"
echo "embed-check: the installed ancf validates the installed $scene"

# The Python package, where the build made one.
if [ -f "$build/python/ancf/__init__.py" ]; then
  pydir=$(find "$prefix/lib" -maxdepth 3 -type d -path '*/dist-packages/ancf' -printf '%h\n' | head -n 1)
  [ -n "$pydir" ] || fail "the build has a Python package but the install has none"
  python=$(cache ANCF_PYTHON_EXECUTABLE)
  PYTHONPATH=$pydir "${python:-python3}" - "$pydir" "$prefix/share/ancf/scenes/$scene" "$want" << 'PY' || fail "the installed Python package failed"
import sys
import ancf
pydir, scene, want = sys.argv[1:]
assert ancf.__file__.startswith(pydir), f"ancf imported from {ancf.__file__}, not from {pydir}"
sim = ancf.Simulation(ancf.load_scene(scene))
sim.run()
got = [sim.t] + [float(c) for p in sim.points().values() for c in p]
assert got == [float(w) for w in want.split(",")], f"Python's final points {got} differ from {want}"
print(f"embed-check: import ancf from the prefix ({ancf.__file__}): the same final points")
PY
fi
