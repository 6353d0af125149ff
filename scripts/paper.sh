#!/usr/bin/env bash
# Every figure of Mikkola & Shabana (2000) that our element can redraw, from one command:
#   scripts/paper.sh [OUTDIR]        (default docs/paper; docs/paper.md shows and discusses them)
# One PNG per figure (fig02a, fig02b, fig03 ... fig05, fig07 ... fig13) and, for the plots, the
# data beside it as figNN.csv (a header row, then the abscissa t, xi or eta in the first
# column). Installs what is missing and builds first (scripts/setup.sh); headless (OSMesa).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/paper}"
scripts/setup.sh
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ancf() { env -u DISPLAY build/app/ancf "$@"; }
step() { [ -t 2 ] && printf '\rpaper: %-60s' "$1" >&2 || true; }
size=1000x750

# Copy a plot and its CSV; optionally rename the abscissa column and scale it (s [m] -> xi, eta).
plot() {  # plot SRC_DIR SRC_NAME FIG [ABSCISSA DIVISOR]
  cp "$1/$2.png" "$out/$3.png"
  if [ $# -ge 5 ]; then
    awk -F, -v OFS=, -v name="$4" -v d="$5" \
      'NR == 1 { $1 = name; print; next } { $1 = sprintf("%.17g", $1 / d); print }' "$1/$2.csv" > "$out/$3.csv"
  else
    cp "$1/$2.csv" "$out/$3.csv"
  fi
}

# Fig. 2: deformed shapes of one element (2a: our reconstruction of the scan's numbers; 2b:
# a shape of our own in its spirit, the scan lost all of 2b's numbers), colored by E.
step "fig02a, fig02b"
ancf render scenes/fig2a-reconstruction.json --png "$out/fig02a.png" --field E --gradients --size "$size" > /dev/null
ancf render scenes/fig2b-style-twist.json --png "$out/fig02b.png" --field E --gradients --size "$size" > /dev/null

# Figs. 3-5: norms, dot products, E F G along (xi, 0.5, 0) of the Fig. 2b shape (a = 1: s = xi).
step "fig03 ... fig05"
ancf run scenes/fig2b-style-twist.json --out "$work/twist" --plots --quiet > /dev/null 2>&1
plot "$work/twist/plots" profile_norms fig03 xi 1
plot "$work/twist/plots" profile_dots fig04 xi 1
plot "$work/twist/plots" profile_fundamental_form fig05 xi 1

# Figs. 7-8: the one-element pendulum, its motion and the coordinates of point H against t.
step "fig07, fig08 (one-element pendulum)"
ancf run scenes/pendulum-1element.json --out "$work/p1" --plots --quiet > /dev/null 2>&1
plot "$work/p1/plots" point_H fig08
ancf render scenes/pendulum-1element.json --png "$out/fig07.png" --strobe 9 --field E --size "$size" > /dev/null

# Figs. 9-13: the three-element pendulum; r_x, r_y, r_z along line I at t = 1.1 s. Line I is
# taken along the free long edge xi = 1 (through the nodes, where the paper shows the gradients
# continuous); eta is the coordinate along the whole 0.6 m side.
step "fig09 ... fig13 (three-element pendulum)"
ancf run scenes/pendulum-3element.json --out "$work/p3" --plots --quiet \
  --set output.profile.time=1.1 --set output.profile.at=1 > /dev/null 2>&1
plot "$work/p3/plots" point_H fig10
plot "$work/p3/plots" profile_rx fig11 eta 0.6
plot "$work/p3/plots" profile_ry fig12 eta 0.6
plot "$work/p3/plots" profile_rz fig13 eta 0.6
ancf render scenes/pendulum-3element.json --png "$out/fig09.png" --strobe 9 --field E --size "$size" > /dev/null
cp "$work/p1/summary.json" "$out/pendulum-1element-summary.json"
cp "$work/p3/summary.json" "$out/pendulum-3element-summary.json"

[ -t 2 ] && printf '\r%-70s\r' '' >&2
echo "paper: $(ls "$out"/fig*.png | wc -l) figures in $out"
