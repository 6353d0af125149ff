#!/usr/bin/env bash
# Regenerates docs/performance/ (docs/performance.md quotes it): `ancf bench` (bench.md,
# bench.json), the element kernels and the solvers (tests/bench/bench_element, bench_solve;
# console tables) and the shipped studies of the speed–accuracy trade (ancf study). Timings: run it on an idle machine; it is not part
# of CI (a timing is not a test). Needs a build (scripts/setup.sh); a -march=native build in
# build-native/ (cmake -DANCF_NATIVE=ON) is measured too when it exists. About 10 minutes.
# Usage: scripts/performance.sh [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/performance}
ancf=build/app/ancf
mkdir -p "$out"
# `ancf bench`: this machine's rates and ratios as tables (bench.md, which docs/performance.md
# quotes) and as data (bench.json: CPU, compiler flags, library versions included).
echo "performance: ancf bench" >&2
$ancf bench --quiet --out "$out/bench.json" > "$out/bench.md"
echo "performance: kernels (one thread)" >&2
OMP_NUM_THREADS=1 build/tests/bench/bench_element --benchmark_min_time=0.5 > "$out/bench_element.txt"
if [ -x build-native/tests/bench/bench_element ]; then
  OMP_NUM_THREADS=1 build-native/tests/bench/bench_element --benchmark_min_time=0.5 > "$out/bench_element_native.txt"
fi
echo "performance: solvers (both cores)" >&2
build/tests/bench/bench_solve > "$out/bench_solve.txt"
echo "performance: solvers (one thread)" >&2
OMP_NUM_THREADS=1 build/tests/bench/bench_solve --benchmark_filter='explicitStep|implicitIteration/.*/0|pendulum' > "$out/bench_solve_1thread.txt"
# The scaling plots: cost per element of an explicit step and of a Newton iteration, one thread.
awk '
  function value(field,   v, k) { v = field; sub(/.*=/, "", v); k = substr(v, length(v)); v = v + 0;
                                  if (k == "k") v *= 1e3; if (k == "M") v *= 1e6; return v }
  /^explicitStep\// { n = $1; sub(/.*\//, "", n); for (i = 1; i <= NF; ++i) if ($i ~ /^us_per_element=/) print "E", n * n, value($i) }
  /^implicitIteration\// { n = $1; sub(/^implicitIteration\//, "", n); sub(/\/.*/, "", n);
                           for (i = 1; i <= NF; ++i) if ($i ~ /^us_per_iteration=/) print "N", n * n, value($i) / (n * n) }
' "$out/bench_solve_1thread.txt" > "$out/scaling.txt"
{ echo "elements,explicit step [us per element]"; awk '$1 == "E" { print $2 "," $3 }' "$out/scaling.txt" | sort -t, -k1,1n; } > "$out/scaling-explicit.csv"
{ echo "elements,Newton iteration [us per element]"; awk '$1 == "N" { print $2 "," $3 }' "$out/scaling.txt" | sort -t, -k1,1n; } > "$out/scaling-newton.csv"
rm -f "$out/scaling.txt"
$ancf plot "$out/scaling-explicit.csv" --png "$out/scaling-explicit.png" --title "Explicit step, one thread" \
  --xlabel "elements (N x N grids, 8 to 128)" --ylabel "microseconds per element"
$ancf plot "$out/scaling-newton.csv" --png "$out/scaling-newton.png" --title "Implicit Newton iteration, one thread" \
  --xlabel "elements (N x N grids, 8 to 64)" --ylabel "microseconds per element"

# The studies. The one-element pendulum over 1 s: step, quadrature, numerical damping.
$ancf study scenes/pendulum-1element.json --set analysis.t_end=1 \
  --sweep analysis.dt=4e-3,2e-3,1e-3,5e-4 --sweep quadrature.in_plane=3,4,5 --sweep analysis.rho_inf=0.8,1 \
  --out "$out/study-pendulum-1element" --quiet
# The three-element pendulum over 1 s: step, quadrature, and modified Newton.
$ancf study scenes/pendulum-3element.json --set analysis.t_end=1 \
  --sweep analysis.dt=2e-3,1e-3,5e-4 --sweep quadrature.in_plane=3,4,5 --sweep analysis.jacobian=fresh,reuse \
  --out "$out/study-pendulum-3element" --quiet
# Sze's strip: mesh and quadrature (static).
$ancf study scenes/sze-cantilever-strip.json \
  --sweep mesh.nx=8,16,32 --sweep quadrature.in_plane=3,4,5 --sweep quadrature.thickness=2,3 \
  --out "$out/study-sze-cantilever-strip" --quiet
# Keep the tables and pictures, not every case's files.
for d in "$out"/study-*; do rm -rf "$d/cases" "$d/reference"; done
echo "performance: written $out" >&2
