#!/usr/bin/env bash
# Speed against accuracy of the elastic quadrature: Sze's cantilever strip (static, 32 x 1) and
# the one-element pendulum (implicit, 2 s), for each Gauss order. Prints a table and writes
# out/study-quadrature.csv. Needs a build (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
ancf=build/app/ancf
mkdir -p out/study
csv=out/study-quadrature.csv
echo "in_plane,thickness,sze_wall_s,sze_newton,sze_minus_U,sze_W,sze_W_error_vs_elastica,pendulum_wall_s,pendulum_status,pendulum_energy_error" > "$csv"
printf "%-9s %-9s %10s %8s %9s %9s %10s %12s %-10s %12s\n" in_plane thickness sze_wall newton -U W W_err pend_wall pend energy_err
for q in "2 2" "3 2" "4 2" "5 3" "6 3" "8 4" "10 5"; do
  set -- $q
  $ancf run scenes/sze-cantilever-strip.json --quiet --out out/study/sze --set quadrature.in_plane=$1 --set quadrature.thickness=$2 > /dev/null || true
  tip=$(tail -1 out/study/sze/points.csv)
  mU=$(echo "$tip" | awk -F, '{printf "%.5f", 10 - $2}')
  W=$(echo "$tip" | awk -F, '{printf "%.5f", $4}')
  werr=$(echo "$W" | awk '{printf "%+.3f%%", 100 * ($1 / 6.6996 - 1)}')
  swall=$(grep '"wall_seconds"' out/study/sze/summary.json | grep -o '[0-9.e-]*' | tail -1)
  snew=$(grep '"newton_iterations"' out/study/sze/summary.json | grep -o '[0-9]*' | tail -1)
  $ancf run scenes/pendulum-1element.json --quiet --out out/study/pend --set quadrature.in_plane=$1 --set quadrature.thickness=$2 > /dev/null 2>&1 || true
  pwall=$(grep '"wall_seconds"' out/study/pend/summary.json | grep -o '[0-9.e-]*' | tail -1)
  pstat=$(grep '"status"' out/study/pend/summary.json | grep -o '"[a-z]*"' | tail -1 | tr -d '"')
  perr=$(grep '"energy_error_max"' out/study/pend/summary.json | grep -o '[-0-9.e]*' | tail -1)
  echo "$1,$2,$swall,$snew,$mU,$W,$werr,$pwall,$pstat,$perr" >> "$csv"
  printf "%-9s %-9s %10.3f %8s %9s %9s %10s %12.3f %-10s %12s\n" "$1" "$2" "$swall" "$snew" "$mU" "$W" "$werr" "$pwall" "$pstat" "$perr"
done
echo "written: $csv"
