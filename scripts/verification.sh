#!/usr/bin/env bash
# The tables and plots of docs/verification.md, from one command:
#   scripts/verification.sh [OUTDIR]      (default docs/verification)
# Builds first (scripts/setup.sh) unless ANCF=path/to/ancf is given. Writes, per benchmark, the
# CSV behind each table and plot, the table as markdown (NAME.md) and the plot as PNG.
# Run time on the 2-core development machine: about 5 minutes (3 of them Sze 3.3); CI runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/verification}"
if [ -z "${ANCF:-}" ]; then scripts/setup.sh; ANCF=build/app/ancf; fi
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive
ancf() { env -u DISPLAY "$ANCF" "$@"; }
step() { [ -t 2 ] && printf '\rverification: %-60s' "$1" >&2 || true; }
json_number() { grep "\"$2\"" "$1" | head -1 | sed 's/.*: *//; s/,$//'; }

# Run a strip scene on nx x 1 elements (tip load on the last element) into $work/NAME-nx.
strip_run() {  # strip_run SCENE NAME NX
  local n=$3 place=()
  # A scene that places its tip load and point by element index needs them moved to the last
  # element; one that places them by position (where, at) follows the mesh by itself.
  if grep -q '"element"' "scenes/$1.json"; then
    place=(--set "loads[0].element=$((n - 1))" --set "output.points[0].element=$((n - 1))")
  fi
  ancf run "scenes/$1.json" --quiet --out "$work/$2-$n" --set mesh.nx=$n "${place[@]}" > /dev/null
}

# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.2: the cantilever rolled into a full circle by an end moment.
# Exact elastica: -U = L - sin(theta)/kappa, W = (1 - cos(theta))/kappa, kappa = tau 2 pi / L.
L=12
meshes="${SZE32_MESHES:-4 8 16 32 64 128 256}"
for n in $meshes; do step "sze 3.2, $n elements"; strip_run sze-cantilever-moment sze32 $n; done
exact_moment='function ex(tau, which,   k, th) { if (tau == 0) return 0; k = 2 * 3.141592653589793 * tau / L; th = k * L;
  return which == "U" ? L - sin(th) / k : (1 - cos(th)) / k }'
{
  echo "| elements | M/M_max = 0.25: −U, W | 0.5: −U, W | 0.75: −U, W | 1: −U, W | error at 1 (\|Δr\|/L) | Newton iterations | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|"
  awk -v L=$L "$exact_moment"' BEGIN { printf "| exact |"; for (i = 1; i <= 4; ++i) printf " %.4f, %.4f |", ex(i / 4, "U"), ex(i / 4, "W"); print " 0 | | |" }'
  for n in $meshes; do
    d="$work/sze32-$n"
    awk -F, -v L=$L -v it="$(json_number "$d/summary.json" newton_iterations)" -v wall="$(json_number "$d/summary.json" wall_seconds)" -v n=$n "$exact_moment"'
      NR > 1 { for (i = 1; i <= 4; ++i) if (($1 - i / 4) ^ 2 < 1e-18) { u[i] = L - $2; w[i] = $4; seen[i] = 1 } }
      END { printf "| %d |", n; for (i = 1; i <= 4; ++i) printf(seen[i] ? " %.4f, %.4f |" : " (no output) |", u[i], w[i]);
            printf " %.2e | %d | %.2f |\n", sqrt((u[4] - ex(1, "U")) ^ 2 + (w[4] - ex(1, "W")) ^ 2) / L, it, wall }' "$d/points.csv"
  done
} > "$out/sze-moment-convergence.md"
# The load-displacement curve of the finest and a coarse mesh against the elastica.
awk -F, -v L=$L "$exact_moment"' NR == 1 { print "M/M_max,-U/L exact,W/L exact,-U/L 64 elements,W/L 64 elements"; next }
  { printf "%.6g,%.8g,%.8g,%.8g,%.8g\n", $1, ex($1, "U") / L, ex($1, "W") / L, (L - $2) / L, $4 / L }' \
  "$work/sze32-64/points.csv" > "$work/curve.csv"
paste -d, "$work/curve.csv" <(awk -F, -v L=$L 'NR == 1 { print "-U/L 16 elements,W/L 16 elements"; next } { printf "%.8g,%.8g\n", (L - $2) / L, $4 / L }' "$work/sze32-16/points.csv") > "$out/sze-moment-curve.csv"
ancf plot "$out/sze-moment-curve.csv" --png "$out/sze-moment-curve.png" --size 1000x650 \
  --title "Sze 3.2: cantilever rolled up by an end moment (tip displacements / L)" --xlabel "M / M_max" --ylabel "displacement / L" > /dev/null

# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.1: the cantilever strip under an end shear P_max = 4, against the
# inextensible elastica (scripts/elastica.awk: shooting, RK4) and Sze's S4R 16x1 values.
meshes31="8 16 32 64"
for n in $meshes31; do step "sze 3.1, $n elements"; strip_run sze-cantilever-strip sze31 $n; done
{
  echo "| elements | P/P_max = 0.25: −U, W | 0.5: −U, W | 0.75: −U, W | 1: −U, W | error at 1 (\|Δr\|/L) | Newton iterations | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|"
  awk -f scripts/elastica.awk -f /dev/stdin <<'AWK'
BEGIN { printf "| elastica |"; for (i = 1; i <= 4; ++i) { elastica(i, 100, 10); printf " %.4f, %.4f |", mU, W } ; print " 0 | | |"
        print "| Sze S4R 16×1 | 0.563, 3.015 | 1.604, 4.933 | 2.541, 6.031 | 3.286, 6.698 | | | |" }
AWK
  for n in $meshes31; do
    d="$work/sze31-$n"
    awk -F, -f scripts/elastica.awk -v it="$(json_number "$d/summary.json" newton_iterations)" \
      -v wall="$(json_number "$d/summary.json" wall_seconds)" -v n=$n -f /dev/stdin "$d/points.csv" <<'AWK'
NR > 1 { for (i = 1; i <= 4; ++i) if (($1 - i / 4) ^ 2 < 1e-18) { u[i] = 10 - $2; w[i] = $4; seen[i] = 1 } }
END { printf "| %d |", n; for (i = 1; i <= 4; ++i) printf(seen[i] ? " %.4f, %.4f |" : " (no output) |", u[i], w[i])
      elastica(4, 100, 10); printf " %.2e | %d | %.2f |\n", sqrt((u[4] - mU) ^ 2 + (w[4] - W) ^ 2) / 10, it, wall }
AWK
  done
} > "$out/sze-shear-convergence.md"
step "sze 3.1, elastica curve"
awk -F, -f scripts/elastica.awk -f /dev/stdin "$work/sze31-32/points.csv" > "$out/sze-shear-curve.csv" <<'AWK'
NR == 1 { print "P/P_max,-U elastica,W elastica,-U 32 elements,W 32 elements"; next }
{ elastica(4 * $1, 100, 10); printf "%.6g,%.8g,%.8g,%.8g,%.8g\n", $1, mU, W, 10 - $2, $4 }
AWK
ancf plot "$out/sze-shear-curve.csv" --png "$out/sze-shear-curve.png" --size 1000x650 \
  --title "Sze 3.1: cantilever strip under end shear (tip displacements)" --xlabel "P / P_max" --ylabel "displacement [m]" > /dev/null

# ---------------------------------------------------------------------------------------------
# Free vibration of the square cantilever plate (ancf modes) against Leissa's lambda^2 (nu = 0.3):
# lambda^2 = omega a^2 sqrt(rho h / D). 64 x 64 takes about 40 s and 2.2 GB: MODES_MESHES="... 64".
modes_meshes="${MODES_MESHES:-4 8 16 32}"
{
  echo "| elements | λ²₁ (ratio) | λ²₂ | λ²₃ | λ²₄ | λ²₅ | free coordinates | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|"
  echo "| Leissa (Kirchhoff) | 3.4917 | 8.5246 | 21.429 | 27.331 | 31.111 | | |"
  for n in $modes_meshes; do
    step "modes, $n x $n"
    ancf modes scenes/cantilever-plate-modes.json --count 5 --set mesh.nx=$n --set mesh.ny=$n > "$work/modes-$n.json"
    sed 's/.*"free_dofs":\([0-9]*\).*"frequencies_hz":\[\([^]]*\)\].*"wall_seconds":\([0-9.e-]*\).*/\1 \3 \2/' "$work/modes-$n.json" |
      awk -v n=$n '{ split($3, f, ","); split("3.4917 8.5246 21.429 27.331 31.111", L, " ")
        nu = 0.3; D = 1e6 * 1e-6 / (12 * (1 - nu * nu)); c = 2 * 3.141592653589793 * sqrt(0.01 / D)
        printf "| %d × %d |", n, n; for (i = 1; i <= 5; ++i) printf " %.4f (%.3f) |", f[i] * c, f[i] * c / L[i]
        printf " %d | %.2f |\n", $1, $2 }'
  done
} > "$out/cantilever-plate-modes.md"

# ---------------------------------------------------------------------------------------------
# Square plates under uniform pressure, simply supported and clamped, against Kirchhoff:
# w_c = c q a^4 / D, c = 0.00406235 (simply supported), 0.00126532 (clamped).
plate_meshes="${PLATE_MESHES:-4 8 16 32}"
{
  echo "| support | ν | elements | w_c / Kirchhoff | Poisson-locking factor (1 − 2ν)/(1 − ν)² | wall [s] |"
  echo "|---|---|---|---|---|---|"
  for support in simply-supported clamped; do
    c=$([ $support = clamped ] && echo 0.00126532 || echo 0.00406235)
    for nu in 0 0.3; do
      for n in $plate_meshes; do
        step "$support plate, nu = $nu, $n x $n"
        d="$work/plate-$support-$nu-$n"
        ancf run "scenes/$support-plate-pressure.json" --quiet --out "$d" --set mesh.nx=$n --set mesh.ny=$n \
          --set material.nu=$nu --set "output.points[0].element=$((n / 2 + n * (n / 2)))" > /dev/null
        tail -1 "$d/points.csv" | awk -F, -v c=$c -v nu=$nu -v n=$n -v s=$support -v wall="$(json_number "$d/summary.json" wall_seconds)" \
          '{ D = 1e6 * 1e-6 / (12 * (1 - nu * nu)); printf "| %s | %s | %d × %d | %.4f | %.4f | %.2f |\n", s, nu, n, n, $4 / (c * 1e-3 / D), (1 - 2 * nu) / (1 - nu) ^ 2, wall }'
      done
    done
  done
} > "$out/plates-pressure.md"

# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.3: the slit annular plate lifted by a line force (a curved
# reference). scenes/sze-annular-plate.json (mesh.kind annulus) on nr x nc elements: the slit's
# two edges are distinct nodes at the same place, so the clamp (nodes 0..nr), the line loads (the
# last ring of elements, edge CD) and the points are set by id; W_A, W_B (the lift of the loaded
# edge at the inner and outer radius) at every 0.05 of the load, per mesh. About 3 minutes for
# the default meshes; finer ones by hand: ANNULAR_MESHES="4x32 6x48 8x64 12x96 16x128".
annular_meshes="${ANNULAR_MESHES:-4x32 6x48 8x64}"
header="| P/P_max |"; rule="|---|"; wall=""
for m in $annular_meshes; do
  nr=${m%x*}; nc=${m#*x}; last=$((nr * (nc - 1)))
  step "sze 3.3, $nr x $nc"
  loads=""
  for ((i = 0; i < nr; ++i)); do loads+="${loads:+,}{\"kind\":\"line\",\"element\":$((last + i)),\"edge\":\"CD\",\"force\":[0,0,0.8]}"; done
  ancf run scenes/sze-annular-plate.json --quiet --out "$work/annular-$m" --set mesh.nx=$nr --set mesh.ny=$nc \
    --set "constraints[0].nodes=[$(seq -s, 0 $nr)]" --set "loads=[$loads]" \
    --set "output.points[0].element=$last" --set "output.points[1].element=$((last + nr - 1))" > /dev/null
  # rows: tau,W_A,W_B at the multiples of 0.05
  awk -F, 'NR > 1 { k = $1 * 20; if ((k - int(k + 0.5)) ^ 2 < 1e-14 && int(k + 0.5) > 0) printf "%.2f,%.4f,%.4f\n", $1, $4, $7 }' \
    "$work/annular-$m/points.csv" > "$work/annular-$m.rows"
  header="$header $m: W_A, W_B |"; rule="$rule---|"
  wall="$wall $(json_number "$work/annular-$m/summary.json" wall_seconds)"
done
{
  echo "$header"; echo "$rule"
  for k in $(seq 1 20); do
    tau=$(awk -v k=$k 'BEGIN { printf "%.2f", k / 20 }')
    printf "| %s |" "$tau"
    for m in $annular_meshes; do
      awk -F, -v t="$tau" '$1 == t { printf " %s, %s |", $2, $3; found = 1 } END { if (!found) printf " (no output) |" }' "$work/annular-$m.rows"
    done
    echo
  done
  printf "| wall [s] |"; for w in $wall; do printf " %.1f |" "$w"; done; echo
} > "$out/sze-annular.md"
# The curves W_A, W_B against P/P_max of every mesh, with the origin.
{
  printf "P/P_max"; for m in $annular_meshes; do printf ",W_A %s,W_B %s" "$m" "$m"; done; echo
  printf "0"; for m in $annular_meshes; do printf ",0,0"; done; echo
  for k in $(seq 1 20); do
    tau=$(awk -v k=$k 'BEGIN { printf "%.2f", k / 20 }'); printf "%s" "$tau"
    for m in $annular_meshes; do awk -F, -v t="$tau" '$1 == t { printf ",%s,%s", $2, $3 }' "$work/annular-$m.rows"; done; echo
  done
} > "$out/sze-annular-curve.csv"
ancf plot "$out/sze-annular-curve.csv" --png "$out/sze-annular-curve.png" --size 1000x650 \
  --title "Sze 3.3: slit annular plate, lift of the loaded edge" --xlabel "P / P_max" --ylabel "W [m]" > /dev/null

# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.4: the hemispherical shell with an 18° hole under four alternating
# radial point forces (a quarter by symmetry, a doubly curved reference: scenes/sze-hemisphere.json,
# mesh.kind sphere, on n x n elements; its symmetry planes are selected by position, the inward
# load's node and P_in's element set by id). u_out (outward load, along +x) and u_in (inward
# load, along -y) at every 0.1 of the load.
# Finer meshes by hand: HEMISPHERE_MESHES="8 16 24 32" (24: about 2 minutes, 32: about 6).
hemi_meshes="${HEMISPHERE_MESHES:-8 16}"
hemi_run() {  # hemi_run N OUTDIR [ancf run arguments...]: the scene on N x N elements
  local n=$1 d=$2; shift 2
  ancf run scenes/sze-hemisphere.json --quiet --out "$d" --set mesh.nx=$n --set mesh.ny=$n --set "loads[1].node=$n" \
    --set "output.points[1].element=$((n - 1))" "$@" > /dev/null
}
header="| P/P_max |"; rule="|---|"; wall=""
for n in $hemi_meshes; do
  step "sze 3.4, $n x $n"
  hemi_run $n "$work/hemi-$n"
  awk -F, 'NR > 1 { k = $1 * 10; if ((k - int(k + 0.5)) ^ 2 < 1e-14 && int(k + 0.5) > 0) printf "%.1f,%.4f,%.4f\n", $1, $2 - 10, 10 - $6 }' \
    "$work/hemi-$n/points.csv" > "$work/hemi-$n.rows"
  header="$header $n × $n: u_out, u_in |"; rule="$rule---|"
  wall="$wall $(json_number "$work/hemi-$n/summary.json" wall_seconds)"
done
{
  echo "$header"; echo "$rule"
  for k in $(seq 1 10); do
    tau=$(awk -v k=$k 'BEGIN { printf "%.1f", k / 10 }')
    printf "| %s |" "$tau"
    for n in $hemi_meshes; do
      awk -F, -v t="$tau" '$1 == t { printf " %s, %s |", $2, $3; found = 1 } END { if (!found) printf " (no output) |" }' "$work/hemi-$n.rows"
    done
    echo
  done
  printf "| wall [s] |"; for w in $wall; do printf " %.1f |" "$w"; done; echo
} > "$out/sze-hemisphere.md"

# ---------------------------------------------------------------------------------------------
# The Poisson thickness locking remedy, material.law = "svk-decoupled-thickness", against the
# paper's "svk" at nu = 0.3: clamped and simply supported plates (w_c / Kirchhoff), the
# cantilever plate's first five frequencies (/ Leissa), Sze 3.2 at 1 % of its moment (tip lift /
# elastica), the hemisphere at full load (16 x 16, as above), and the one-element pendulum.
remedy_meshes="${REMEDY_MESHES:-8 16 32}"
{
  echo "| case | svk | svk-decoupled-thickness | wall [s] svk, remedy |"
  echo "|---|---|---|---|"
  for support in clamped simply-supported; do
    c=$([ $support = clamped ] && echo 0.00126532 || echo 0.00406235)
    for n in $remedy_meshes; do
      row="| $support plate, ν = 0.3, $n × $n: w_c / Kirchhoff |"; walls=""
      for law in svk svk-decoupled-thickness; do
        step "remedy: $support plate $n x $n, $law"
        d="$work/remedy-$support-$n-$law"
        ancf run "scenes/$support-plate-pressure.json" --quiet --out "$d" --set mesh.nx=$n --set mesh.ny=$n \
          --set material.nu=0.3 --set material.law=$law --set "output.points[0].element=$((n / 2 + n * (n / 2)))" > /dev/null
        row="$row $(tail -1 "$d/points.csv" | awk -F, -v c=$c '{ D = 1e6 * 1e-6 / (12 * 0.91); printf "%.4f", $4 / (c * 1e-3 / D) }') |"
        walls="$walls $(json_number "$d/summary.json" wall_seconds | awk '{ printf "%.2f", $1 }')"
      done
      echo "$row $walls |"
    done
  done
  row="| cantilever plate 16 × 16, λ²₁…λ²₅ / Leissa |"; walls=""
  for law in svk svk-decoupled-thickness; do
    step "remedy: modes, $law"
    ancf modes scenes/cantilever-plate-modes.json --count 5 --set material.law=$law > "$work/remedy-modes-$law.json"
    row="$row $(sed 's/.*"frequencies_hz":\[\([^]]*\)\].*/\1/' "$work/remedy-modes-$law.json" | awk -F, '{
      split("3.4917 8.5246 21.429 27.331 31.111", L, " "); D = 1e6 * 1e-6 / (12 * 0.91); c = 2 * 3.141592653589793 * sqrt(0.01 / D)
      for (i = 1; i <= 5; ++i) printf "%s%.3f", (i > 1 ? ", " : ""), $i * c / L[i] }') |"
    walls="$walls $(json_number "$work/remedy-modes-$law.json" wall_seconds | awk '{ printf "%.2f", $1 }')"
  done
  echo "$row $walls |"
  row="| Sze 3.2 strip, ν = 0.3, M = 0.01 M_max: W_tip / elastica |"; walls=""
  for law in svk svk-decoupled-thickness; do
    step "remedy: sze 3.2 at 1 %, $law"
    d="$work/remedy-moment-$law"
    ancf run scenes/sze-cantilever-moment.json --quiet --out "$d" --set material.nu=0.3 --set material.law=$law \
      --set analysis.steps=2 --set 'loads[0].moment=[0,-0.5235987755982989,0]' > /dev/null
    row="$row $(tail -1 "$d/points.csv" | awk -F, '{ EI = 100; k = 0.5235987755982989 / EI; printf "%.4f", $4 / ((1 - cos(k * 12)) / k) }') |"
    walls="$walls $(json_number "$d/summary.json" wall_seconds | awk '{ printf "%.2f", $1 }')"
  done
  echo "$row $walls |"
  if [ -f "$work/hemi-16/points.csv" ]; then
    step "remedy: hemisphere 16 x 16"
    hemi_run 16 "$work/hemi-16-remedy" --set material.law=svk-decoupled-thickness
    printf "| Sze 3.4 hemisphere 16 × 16, full load: u_out, u_in | %s | %s | %.1f %.1f |\n" \
      "$(tail -1 "$work/hemi-16/points.csv" | awk -F, '{ printf "%.4f, %.4f", $2 - 10, 10 - $6 }')" \
      "$(tail -1 "$work/hemi-16-remedy/points.csv" | awk -F, '{ printf "%.4f, %.4f", $2 - 10, 10 - $6 }')" \
      "$(json_number "$work/hemi-16/summary.json" wall_seconds)" "$(json_number "$work/hemi-16-remedy/summary.json" wall_seconds)"
  fi
  walls=""
  for law in svk svk-decoupled-thickness; do
    step "remedy: pendulum, $law"
    ancf run scenes/pendulum-1element.json --quiet --out "$work/remedy-pendulum-$law" --set material.law=$law > /dev/null
    walls="$walls $(json_number "$work/remedy-pendulum-$law/summary.json" wall_seconds | awk '{ printf "%.2f", $1 }')"
  done
  paste -d, "$work/remedy-pendulum-svk/points.csv" "$work/remedy-pendulum-svk-decoupled-thickness/points.csv" | awk -F, -v walls="$walls" '
    NR > 1 { d = sqrt(($2 - $6) ^ 2 + ($3 - $7) ^ 2 + ($4 - $8) ^ 2); if (d > m) { m = d; t = $1 }; z1 = $4; z2 = $8 }
    END { printf "| pendulum-1element, 2 s: H_z at t = 2 s (max distance between the two H paths: %.4f m at t = %s s) | %.4f | %.4f | %s |\n", m, t, z1, z2, walls }'
} > "$out/locking-remedy.md"

# The roll-up of Sze 3.2 as a movie and one picture (at 3/4 of the load).
step "sze 3.2 movie"
ancf render scenes/sze-cantilever-moment.json --movie "$out/sze-moment-rollup.mp4" --size 960x540 --field displacement > /dev/null
ancf render scenes/sze-cantilever-moment.json --png "$out/sze-moment-rollup.png" --size 960x540 --time 0.75 --field displacement > /dev/null

# The tables into docs/verification.md, between their markers (only for the default OUTDIR).
if [ "$out" = docs/verification ]; then
  awk -v dir="$out" '
    /^<!-- table .* -->$/ { print; name = $3; while ((getline line < (dir "/" name)) > 0) print line; close(dir "/" name); skip = 1; next }
    /^<!-- end table -->$/ { skip = 0 }
    !skip { print }' docs/verification.md > "$work/verification.md"
  cp "$work/verification.md" docs/verification.md
fi

[ -t 2 ] && printf '\rverification: done%60s\n' "" >&2 || true
echo "verification: tables and plots in $out" >&2
