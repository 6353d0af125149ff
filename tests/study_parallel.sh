#!/usr/bin/env bash
# `ancf study` run three ways gives the same study: one process, --jobs 2, and mpirun -n 2
# (cases spread over two ranks, results gathered by rank 0). Usage: study_parallel.sh ANCF SOURCE_DIR OUT_DIR
set -euo pipefail
ancf=$1 src=$2 out=$3
rm -rf "$out"
args=("$src/scenes/pendulum-1element.json" --sweep quadrature.in_plane=2,3 --sweep analysis.dt=2e-3,1e-3
      --set analysis.t_end=0.1 --quiet)
"$ancf" study "${args[@]}" --out "$out/serial"
"$ancf" study "${args[@]}" --out "$out/jobs" --jobs 2
mpirun --allow-run-as-root --oversubscribe -n 2 "$ancf" study "${args[@]}" --out "$out/mpi"
# The same cases and errors (the columns that do not depend on timing).
cols() { cut -d, -f1-4,6-11 "$1/study.csv"; }
for v in jobs mpi; do
  if ! diff <(cols "$out/serial") <(cols "$out/$v"); then echo "study.csv of $v differs from the serial one" >&2; exit 1; fi
done
[ "$(wc -l < "$out/mpi/study.csv")" -eq 5 ] || { echo "expected 4 cases" >&2; exit 1; }
grep -q ',completed,' "$out/mpi/study.csv"
for f in study.md study.png cases/000/points.csv cases/003/points.csv reference/points.csv; do
  [ -s "$out/mpi/$f" ] || { echo "missing $out/mpi/$f" >&2; exit 1; }
done
# An error that only rank 0 meets ends every rank with its exit code (they waited forever before):
# a --reference that is missing (2), an --out that cannot be made (4).
mpi() { timeout 120 mpirun --allow-run-as-root --oversubscribe -n 2 "$ancf" study "${args[@]}" "$@"; }
set +e
mpi --out "$out/mpi-noref" --reference "$out/no-such.csv" 2> "$out/noref.log"; rc=$?
[ $rc -eq 2 ] || { echo "mpirun with a missing --reference: exit $rc, expected 2" >&2; cat "$out/noref.log" >&2; exit 1; }
: > "$out/a-file"
mpi --out "$out/a-file/study" 2> "$out/noout.log"; rc=$?
[ $rc -eq 4 ] || { echo "mpirun with an --out that cannot be made: exit $rc, expected 4" >&2; cat "$out/noout.log" >&2; exit 1; }
set -e
echo "study: serial, --jobs 2 and mpirun -n 2 agree; an error on rank 0 ends every rank"
