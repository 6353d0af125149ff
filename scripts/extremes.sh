#!/usr/bin/env bash
# Stability at the extremes (issue 9, section 3): the tables and plots of docs/extremes/ and the
# page docs/extremes.md that shows them, from one command:
#   scripts/extremes.sh [OUTDIR]      (default docs/extremes; the page is OUTDIR/../extremes.md)
# Builds first (scripts/setup.sh) unless ANCF=path/to/ancf is given. Each measurement writes its
# CSV, its table as markdown (NAME.md) and, where there is one, its plot as PNG. The same
# outcomes are held by tests/test_extremes.cpp. Run time on the 2-core development machine:
# about 2 minutes (the 1000 turns of the spinning strip: 35 s; 1e6 explicit steps: 11 s).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/extremes}"
page="$(dirname "$out")/extremes.md"
if [ -z "${ANCF:-}" ]; then scripts/setup.sh; ANCF=build/app/ancf; fi
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
ancf() { env -u DISPLAY "$ANCF" "$@"; }
step() { [ -t 2 ] && printf '\rextremes: %-60s' "$1" >&2 || true; }
json_number() { grep "\"$2\"" "$1" | head -1 | sed 's/.*: *//; s/,$//'; }
json_string() { grep "\"$2\"" "$1" | head -1 | sed 's/.*: *"//; s/",*$//'; }
plot() { ancf plot "$1" --png "$2" --size 1000x650 --title "$3" --xlabel "$4" --ylabel "$5" > /dev/null; }
# A run's outcome in words: completed, or failed and why (its failure kind), or stalled.
outcome() {  # outcome DIR RC
  local s; s="$(json_string "$1/summary.json" status)"
  if [ "$2" = 124 ]; then echo "**stalled** (stopped after ${STALL_S}s at τ = $(json_number "$1/summary.json" t_reached))"
  elif [ "$s" = completed ]; then echo "converges"
  else echo "**fails**: $(json_string "$1/summary.json" failure) at t = $(json_number "$1/summary.json" t_reached | awk '{ printf "%.4g", $1 }')"; fi
}
STALL_S=10
# A run that may never end (the strip at a/t = 1000 creeps): stopped by SIGTERM after STALL_S
# seconds, its files complete (exit 143 from ancf, 124 from timeout).
run_capped() { local rc=0; timeout -s TERM "$STALL_S" env -u DISPLAY "$ANCF" run "$@" --quiet > /dev/null 2>&1 || rc=$?; echo $rc; }

# ---------------------------------------------------------------------------------------------
# 1. a/t from 10 to 1e4: the clamped square plate (side 1 m, 8 x 8 elements of a = 1/8, nu = 0)
# under a pressure scaled to a Kirchhoff centre deflection of 1e-3 m, w_K = 0.00126532 q a^4 / D.
plate() {  # plate DIR N H NU E W  -> runs scenes/clamped-plate-pressure.json
  local q; q=$(awk -v h=$3 -v nu=$4 -v E=$5 -v w=$6 'BEGIN { printf "%.12g", w * E * h^3 / (12 * (1 - nu^2)) / 0.00126532 }')
  run_capped scenes/clamped-plate-pressure.json --out "$1" --set mesh.nx=$2 --set mesh.ny=$2 --set mesh.thickness=$3 \
    --set material.nu=$4 --set material.E=$5 --set "loads[0].pressure=$q" --set 'output.points=[{"name":"C","at":[0.5,0.5,0]}]'
}
tip_z() { tail -1 "$1/points.csv" | awk -F, '{ print $4 }'; }
{
  echo "| a/t | h [m] | outcome | Newton iterations | w_c / Kirchhoff | (w_c / Kirchhoff) · (a/t)² | wall [s] |"
  echo "|---|---|---|---|---|---|---|"
  echo "a/t,log10 w/Kirchhoff,log10 (t/a)^2 (slope -2)" > "$work/at-plate.csv"
  for at in 10 30 100 300 1000 3000 10000; do
    step "clamped plate, a/t = $at"
    h=$(awk -v a=$at 'BEGIN { printf "%.10g", 0.125 / a }')
    d="$work/plate-at-$at"; rc=$(plate "$d" 8 "$h" 0 1e6 1e-3)
    r=$(awk -v z="$(tip_z "$d")" 'BEGIN { printf "%.4g", z / 1e-3 }')
    printf "| %s | %s | %s | %s | %s | %.3f | %.2f |\n" "$at" "$h" "$(outcome "$d" "$rc")" "$(json_number "$d/summary.json" newton_iterations)" \
      "$r" "$(awk -v r=$r -v a=$at 'BEGIN { print r * a * a }')" "$(json_number "$d/summary.json" wall_seconds)"
    awk -v r=$r -v a=$at 'BEGIN { printf "%g,%.6f,%.6f\n", log(a) / log(10), log(r) / log(10), log(0.7328 * 100 / (a * a)) / log(10) }' >> "$work/at-plate.csv"
  done
} > "$out/thickness-plate.md"
sed '1s/^a\/t/log10 a\/t/' "$work/at-plate.csv" > "$out/thickness-plate.csv"
plot "$out/thickness-plate.csv" "$out/thickness-plate.png" "Clamped plate 8 x 8, nu = 0: centre deflection / Kirchhoff against a/t (log-log)" \
  "log10 (element side / thickness)" "log10 (w_c / Kirchhoff)"

# The cantilever strip (Sze's geometry, 32 x 1 elements of a = 0.3125, nu = 0) under a tip shear
# scaled to a beam-theory deflection W = P L^3 / (3 E I) = 1e-2 m (W/L = 1e-3).
strip() {  # strip DIR H E W/L
  local P; P=$(awk -v h=$2 -v E=$3 -v w=$4 'BEGIN { printf "%.12g", 3 * E * h^3 / 12 * w * 10 / 1000 }')
  run_capped scenes/sze-cantilever-strip.json --out "$1" --set mesh.thickness=$2 --set material.E=$3 \
    --set "loads[0].force=[0,0,$P]" --set analysis.steps=1
}
{
  echo "| a/t | h [m] | load P [N] | P / (1e-13 E t ℓ), the old load floor | outcome | load steps | Newton iterations | W / beam theory | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for at in 10 30 100 300 1000 3000 10000; do
    step "cantilever strip, a/t = $at"
    h=$(awk -v a=$at 'BEGIN { printf "%.10g", 0.3125 / a }')
    d="$work/strip-at-$at"; rc=$(strip "$d" "$h" 1.2e6 1e-3)
    P=$(awk -v h=$h 'BEGIN { printf "%.3g", 3 * 1.2e6 * h^3 / 12 * 1e-2 / 1000 }')
    printf "| %s | %s | %s | %.2g | %s | %s | %s | %.5f | %.2f |\n" "$at" "$h" "$P" "$(awk -v P=$P -v h=$h 'BEGIN { print P / (1e-13 * 1.2e6 * h * 1) }')" \
      "$(outcome "$d" "$rc")" "$(json_number "$d/summary.json" steps)" "$(json_number "$d/summary.json" newton_iterations)" \
      "$(awk -v z="$(tip_z "$d")" 'BEGIN { print z / 1e-2 }')" "$(json_number "$d/summary.json" wall_seconds)"
  done
} > "$out/thickness-strip.md"

# ---------------------------------------------------------------------------------------------
# 2. E from 1e5 to 2e11 Pa: the load scaled with E (the same deflection), and a fixed load (the
# one of E = 1e6) whose deflection shrinks as 1/E. Plate 16 x 16, h = 0.01, nu = 0.3, w_K = 1e-4 m
# at E = 1e6; strip h = 0.1 (a/t = 3.1), W/L = 1e-3 at E = 1.2e6.
{
  echo "| E [Pa] | plate, scaled load: outcome, iterations, w_c / Kirchhoff | plate, fixed load: w_c [m], w_c / Kirchhoff | strip, scaled load: outcome, iterations, W / beam | strip, fixed load: W [m], W / beam |"
  echo "|---|---|---|---|---|"
  for E in 1e5 1e6 1e7 1e9 1e11 2e11; do
    step "E = $E"
    d1="$work/E-plate-$E"; rc1=$(plate "$d1" 16 0.01 0.3 "$E" 1e-4)
    wf=$(awk -v E=$E 'BEGIN { printf "%.12g", 1e-4 * 1e6 / E }')
    d2="$work/E-plate-fixed-$E"; rc2=$(plate "$d2" 16 0.01 0.3 "$E" "$wf")
    d3="$work/E-strip-$E"; rc3=$(strip "$d3" 0.1 "$E" 1e-3)
    Wf=$(awk -v E=$E 'BEGIN { printf "%.12g", 1e-3 * 1.2e6 / E }')
    d4="$work/E-strip-fixed-$E"; rc4=$(strip "$d4" 0.1 "$E" "$Wf")
    printf "| %s | %s, %s, %s | %.4g, %s | %s, %s, %s | %.4g, %s |\n" "$E" \
      "$(outcome "$d1" "$rc1")" "$(json_number "$d1/summary.json" newton_iterations)" "$(awk -v z="$(tip_z "$d1")" 'BEGIN { printf "%.9f", z / 1e-4 }')" \
      "$(tip_z "$d2")" "$(awk -v z="$(tip_z "$d2")" -v w=$wf 'BEGIN { printf "%.6f", z / w }')" \
      "$(outcome "$d3" "$rc3")" "$(json_number "$d3/summary.json" newton_iterations)" "$(awk -v z="$(tip_z "$d3")" 'BEGIN { printf "%.9f", z / 1e-2 }')" \
      "$(tip_z "$d4")" "$(awk -v z="$(tip_z "$d4")" -v w=$Wf 'BEGIN { printf "%.6f", z / (w * 10) }')"
  done
} > "$out/youngs-modulus.md"

# ---------------------------------------------------------------------------------------------
# 3. nu from 0 to 0.499: the clamped plate 16 x 16, h = 0.01 (a/h = 100), w_K = 1e-4 m, against
# Kirchhoff and the Poisson thickness-locking factor (1 - 2 nu)/(1 - nu)^2 (docs/element.md#locking).
{
  echo "| ν | outcome | Newton iterations | w_c / Kirchhoff | (1 − 2ν)/(1 − ν)² | w_c / Kirchhoff over (its ν = 0 value × the factor) | wall [s] |"
  echo "|---|---|---|---|---|---|---|"
  echo "nu,w_c / Kirchhoff,0.966 (1 - 2 nu)/(1 - nu)^2" > "$out/poisson.csv"
  r0=""
  for nu in 0 0.1 0.2 0.3 0.4 0.45 0.49 0.495 0.499; do
    step "nu = $nu"
    d="$work/nu-$nu"; rc=$(plate "$d" 16 0.01 "$nu" 1e6 1e-4)
    r=$(awk -v z="$(tip_z "$d")" 'BEGIN { printf "%.6g", z / 1e-4 }')
    [ -z "$r0" ] && r0=$r
    f=$(awk -v nu=$nu 'BEGIN { printf "%.6g", (1 - 2 * nu) / (1 - nu)^2 }')
    printf "| %s | %s | %s | %s | %s | %.4f | %.2f |\n" "$nu" "$(outcome "$d" "$rc")" "$(json_number "$d/summary.json" newton_iterations)" \
      "$r" "$f" "$(awk -v r=$r -v r0=$r0 -v f=$f 'BEGIN { print r / (r0 * f) }')" "$(json_number "$d/summary.json" wall_seconds)"
    echo "$nu,$r,$(awk -v r0=$r0 -v f=$f 'BEGIN { print r0 * f }')" >> "$out/poisson.csv"
  done
} > "$out/poisson.md"
plot "$out/poisson.csv" "$out/poisson.png" "Clamped plate 16 x 16, a/h = 100: centre deflection / Kirchhoff against nu" "nu" "w_c / Kirchhoff"

# ---------------------------------------------------------------------------------------------
# 4. The free strip spun at 100 rad/s (scenes/extreme-spinning-strip.json). Closed form of the
# tip radius: L/2 + rho omega^2 L^3 / (24 E).
T=0.06283185307179587
closed=$(awk 'BEGIN { printf "%.10g", 7810 * 1e4 / (24 * 2e11) }')
spin_stretch() { tail -1 "$1/points.csv" | awk -F, -v c=$closed '{ printf "%.5f", (sqrt(($2 - $5)^2 + ($3 - $6)^2) - 0.5) / c }'; }
{
  echo "| ρ∞ | steps a turn | dt / explicit stable step | outcome (20 turns) | energy change / energy, first turn | a turn, turns 10 to 20 | all 20 turns | tip stretch / closed form | Newton iterations | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  for rho in 0.5 0.9 1.0; do
    for n in 40 80 160 320; do
      step "spinning strip, rho_inf = $rho, $n steps a turn"
      d="$work/spin-$rho-$n"
      rc=$(run_capped scenes/extreme-spinning-strip.json --out "$d" --set analysis.rho_inf=$rho \
        --set analysis.dt=$(awk -v T=$T -v n=$n 'BEGIN { printf "%.17g", T / n }') --set analysis.t_end=$(awk -v T=$T 'BEGIN { printf "%.17g", 20 * T }'))
      printf "| %s | %s | %.0f | %s | %s | %.3g | %s | %s | %.2f |\n" "$rho" "$n" "$(awk -v T=$T -v n=$n 'BEGIN { print T / n / 1.1379575900040955e-06 }')" \
        "$(outcome "$d" "$rc")" "$(awk -F, 'NR == 3 { e1 = $9 } NR == 12 { e10 = $9 } NR == 22 { e20 = $9; ok = 1 }
          END { if (ok) printf "%.3g | %.3g", e1, (e20 - e10) / 10; else printf "— | —" }' "$d/energy.csv")" "$(tail -1 "$d/energy.csv" | awk -F, '{ print $9 }')" \
        "$([ "$(json_string "$d/summary.json" status)" = completed ] && spin_stretch "$d" || echo "—")" "$(json_number "$d/summary.json" newton_iterations)" "$(json_number "$d/summary.json" wall_seconds)"
    done
  done
} > "$out/spinning-20-turns.md"
step "spinning strip, 1000 turns"
d="$work/spin-1000"
rc=$(STALL_S=300 run_capped scenes/extreme-spinning-strip.json --out "$d")
{
  echo "| turns | outcome | steps | Newton iterations | energy change / energy | tip stretch / closed form | wall [s] |"
  echo "|---|---|---|---|---|---|---|"
  printf "| 1000 | %s | %s | %s | %.3g | %s | %.1f |\n" "$(STALL_S=300 outcome "$d" "$rc")" "$(json_number "$d/summary.json" steps)" \
    "$(json_number "$d/summary.json" newton_iterations)" "$(tail -1 "$d/energy.csv" | awk -F, '{ print $9 }')" "$(spin_stretch "$d")" \
    "$(json_number "$d/summary.json" wall_seconds)"
} > "$out/spinning-1000-turns.md"
paste -d, <(awk -F, -v T=$T -v c=$closed 'NR == 1 { print "turn,tip stretch / closed form"; next }
  { printf "%.6g,%.6f\n", $1 / T, (sqrt(($2 - $5)^2 + ($3 - $6)^2) - 0.5) / c }' "$d/points.csv") \
  <(awk -F, 'NR == 1 { print "1 + 100 (energy change / energy)"; next } { printf "%.8f\n", 1 + 100 * $9 }' "$d/energy.csv") > "$out/spinning-1000-turns.csv"
plot "$out/spinning-1000-turns.csv" "$out/spinning-1000-turns.png" \
  "Strip spun at 100 rad/s, 1000 turns, 80 steps a turn, rho_inf = 0.9" "turn" "ratio"

# ---------------------------------------------------------------------------------------------
# 5. The implicit scheme at 100x and 1000x the explicit stable step 2/omega_max (power iteration).
steel=(--set mesh.nx=8 --set material.E=2e11 --set material.rho=7810 --set 'loads=[{"kind":"gravity","g":[0,0,-9.81]}]')
stable() {  # stable SCENE SETS... -> the explicit stable step
  ancf run "$1" --quiet --out "$work/stable" "${@:2}" --set 'analysis={"kind":"explicit","t_end":1e-7,"dt":1e-8,"stable_step":"power"}' > /dev/null
  json_number "$work/stable/summary.json" stable_step_estimate
}
ws=$(awk 'BEGIN { print 1.5 * 7810 * 9.81 * 1e4 / (2e11 * 0.01) }')
{
  echo "| model | explicit stable step [s] | factor | dt [s] | ρ∞ | outcome | steps | max energy error | result | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  dts=$(stable scenes/sze-cantilever-strip.json "${steel[@]}")
  echo "t [s],tip z / static 100x,tip z / static 1000x" > "$work/steel.csv"
  for k in 100 1000; do
    step "steel strip at ${k}x the explicit step"
    dt=$(awk -v s=$dts -v k=$k 'BEGIN { printf "%.10g", s * k }')
    d="$work/steel-$k"
    rc=$(run_capped scenes/sze-cantilever-strip.json --out "$d" "${steel[@]}" --set "analysis={\"kind\":\"implicit\",\"t_end\":2.44,\"rho_inf\":0.9,\"dt\":$dt}" \
      --set output.interval=$(awk -v s=$dts 'BEGIN { printf "%.10g", 1000 * s }'))
    res=$(awk -F, -v ws=$ws 'NR > 1 { if ($4 < m) m = $4; s += $4; n++ } END { printf "lowest tip %.3f, mean %.3f of the static %.4f m", -m / ws, -s / n / ws, ws }' "$d/points.csv")
    printf "| steel strip under gravity (8 elements) | %.4g | %s | %.4g | 0.9 | %s | %s | %.2g | %s | %.2f |\n" "$dts" "$k" "$dt" "$(outcome "$d" "$rc")" \
      "$(json_number "$d/summary.json" steps)" "$(json_number "$d/summary.json" energy_error_max)" "$res" "$(json_number "$d/summary.json" wall_seconds)"
  done
  paste -d, <(awk -F, -v ws=$ws 'NR > 1 { printf "%.4f,%.6f\n", $1, $4 / ws }' "$work/steel-100/points.csv") \
    <(awk -F, -v ws=$ws 'NR > 1 { printf "%.6f\n", $4 / ws }' "$work/steel-1000/points.csv") >> "$work/steel.csv"
  dts=$(stable scenes/extreme-spinning-strip.json)
  for k in 100 690; do
    step "spinning strip at ${k}x the explicit step"
    dt=$(awk -v s=$dts -v k=$k 'BEGIN { printf "%.10g", s * k }')
    d="$work/spin-x$k"
    rc=$(run_capped scenes/extreme-spinning-strip.json --out "$d" --set analysis.dt=$dt --set analysis.t_end=$(awk -v T=$T 'BEGIN { printf "%.17g", 5 * T }'))
    printf "| spinning strip, 5 turns | %.4g | %s | %.4g | 0.9 | %s | %s | %.2g | tip stretch %s of the closed form | %.2f |\n" "$dts" "$k" "$dt" "$(outcome "$d" "$rc")" \
      "$(json_number "$d/summary.json" steps)" "$(json_number "$d/summary.json" energy_error_max)" "$(spin_stretch "$d")" "$(json_number "$d/summary.json" wall_seconds)"
  done
  dts=$(stable scenes/pendulum-1element.json)
  for rho in 0.9 0; do
    for k in 10 100; do
      step "pendulum at ${k}x the explicit step, rho_inf = $rho"
      dt=$(awk -v s=$dts -v k=$k 'BEGIN { printf "%.10g", s * k }')
      d="$work/pend-$k-$rho"
      rc=$(run_capped scenes/pendulum-1element.json --out "$d" --set analysis.dt=$dt --set output.interval=$dt --set analysis.rho_inf=$rho)
      printf "| one-element pendulum, 2 s | %.4g | %s | %.4g | %s | %s | %s | %.2g | %s | %.2f |\n" "$dts" "$k" "$dt" "$rho" \
        "$(outcome "$d" "$rc")" "$(json_number "$d/summary.json" steps)" \
        "$(json_number "$d/summary.json" energy_error_max)" "H_z at the end $(tip_z "$d" | awk '{ printf "%.3f", $1 }') m" "$(json_number "$d/summary.json" wall_seconds)"
    done
  done
} > "$out/large-steps.md"
cp "$work/steel.csv" "$out/large-steps-steel.csv"
plot "$out/large-steps-steel.csv" "$out/large-steps-steel.png" \
  "Steel cantilever under gravity, implicit at 100x and 1000x the explicit stable step" "t [s]" "tip z / static deflection"

# ---------------------------------------------------------------------------------------------
# 6. The one-element pendulum to 10 s (the shipped scene, t_end = 10).
step "pendulum to 10 s"
d="$work/pendulum-10s"
rc=$(STALL_S=120 run_capped scenes/pendulum-1element.json --out "$d" --set analysis.t_end=10)
{
  echo "| t_end [s] | outcome | steps | Newton iterations | max energy error | energy error at 10 s | first inversion | most inverted points | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|"
  printf "| 10 | %s | %s | %s | %.3g | %.3g | t = %s s | %s | %.2f |\n" "$(outcome "$d" "$rc")" "$(json_number "$d/summary.json" steps)" \
    "$(json_number "$d/summary.json" newton_iterations)" "$(json_number "$d/summary.json" energy_error_max)" \
    "$(json_number "$d/summary.json" energy_error_final)" "$(json_number "$d/summary.json" first_t | awk '{ printf "%.4g", $1 }')" \
    "$(json_number "$d/summary.json" max_points)" "$(json_number "$d/summary.json" wall_seconds)"
} > "$out/pendulum-10s.md"
awk -F, 'NR == 1 { print "t [s],kinetic [J],strain [J],gravity [J],total [J],inverted points / 100"; next }
  { printf "%s,%s,%s,%s,%s,%.2f\n", $1, $2, $3, $4, $8, $10 / 100 }' "$d/energy.csv" > "$out/pendulum-10s-energy.csv"
awk -F, 'NR == 1 { print "t [s],total energy error [% of the energy scale],inverted points"; next } { printf "%s,%.6f,%s\n", $1, 100 * $9, $10 }' "$d/energy.csv" > "$out/pendulum-10s-error.csv"
plot "$out/pendulum-10s-error.csv" "$out/pendulum-10s-error.png" "One-element pendulum to 10 s: energy error and inverted Gauss points" "t [s]" "% / count"
plot "$out/pendulum-10s-energy.csv" "$out/pendulum-10s-energy.png" "One-element pendulum to 10 s: energies (generalized-alpha, rho_inf = 0.9, dt = 5e-4)" "t [s]" "energy [J]"
awk -F, 'NR == 1 { print "t [s],H_x [m],H_y [m],H_z [m]"; next } { print $1 "," $2 "," $3 "," $4 }' "$d/points.csv" > "$out/pendulum-10s-H.csv"
plot "$out/pendulum-10s-H.csv" "$out/pendulum-10s-H.png" "One-element pendulum to 10 s: corner H" "t [s]" "position [m]"

# ---------------------------------------------------------------------------------------------
# 7. 1e5 and 1e6 explicit steps of one element (scenes/extreme-million-explicit-steps.json): the
# resident memory of the ancf process, read from /proc/PID/status every 0.1 s while it runs
# (VmHWM, the peak so far, and VmRSS at the last reading before it ends).
{
  echo "| steps | outcome | peak RSS, VmHWM [KiB] | RSS at the end, VmRSS [KiB] | max energy error | wall [s] |"
  echo "|---|---|---|---|---|---|"
  for n in 100000 1000000; do
    step "$n explicit steps"
    d="$work/steps-$n"
    env -u DISPLAY "$ANCF" run scenes/extreme-million-explicit-steps.json --quiet --out "$d" \
      --set analysis.t_end=$(awk -v n=$n 'BEGIN { print n / 1000 }') > /dev/null &
    pid=$! hwm="" rss=""
    while kill -0 $pid 2> /dev/null; do
      read -r h r < <(awk '/^VmHWM/ { h = $2 } /^VmRSS/ { r = $2 } END { print h, r }' /proc/$pid/status 2> /dev/null) || true
      [ -n "${h:-}" ] && hwm=$h rss=$r
      sleep 0.1
    done
    wait $pid
    printf "| %s | %s | %s | %s | %.2g | %.2f |\n" "$n" "$(outcome "$d" 0), $(json_number "$d/summary.json" steps) steps" "$hwm" "$rss" \
      "$(json_number "$d/summary.json" energy_error_max)" "$(json_number "$d/summary.json" wall_seconds)"
  done
} > "$out/million-steps.md"

# ---------------------------------------------------------------------------------------------
# 8. Bad numbers: what `ancf validate` says (exit code 2, the JSON path first).
cat > "$work/coincident.json" <<'EOF'
{"version": 1,
 "mesh": {"kind": "nodes", "thickness": 0.01,
          "nodes": [[0,0,0, 1,0,0, 0,1,0, 0,0,1], [1,0,0, 1,0,0, 0,1,0, 0,0,1],
                    [1,0,0, 1,0,0, 0,1,0, 0,0,1], [0,1,0, 1,0,0, 0,1,0, 0,0,1]],
          "elements": [{"nodes": [0, 1, 2, 3], "a": 1, "b": 1}]},
 "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
 "analysis": {"kind": "static"}}
EOF
validate() {  # validate WHAT SCENE SETS...
  local rc=0 msg
  msg=$(ancf validate "${@:2}" 2>&1) || rc=$?
  msg=$(printf '%s\n' "$msg" | grep -v "^  *$" | sed -n '2,3p' | sed 's/^ *//; s/|/\\|/g' | paste -sd ' ')
  printf '| %s | %s | `%s` |\n' "$1" "$rc" "$msg"
}
{
  echo "| bad number | exit code | what \`ancf validate\` says |"
  echo "|---|---|---|"
  validate "E = NaN (text)" scenes/pendulum-1element.json --set material.E=nan
  validate "ρ = Inf (text)" scenes/pendulum-1element.json --set material.rho=inf
  validate "ν = 0.5" scenes/pendulum-1element.json --set material.nu=0.5
  validate "a number beyond a double" scenes/pendulum-1element.json --set analysis.dt=1e999
  validate "E = 1e308 (finite, above the rules' 1e300)" scenes/pendulum-1element.json --set material.E=1e308
  validate "zero thickness" scenes/pendulum-1element.json --set mesh.thickness=0
  validate "zero length" scenes/pendulum-1element.json --set mesh.Lx=0
  validate "zero elements" scenes/pendulum-1element.json --set mesh.nx=0
  validate "zero time step" scenes/pendulum-1element.json --set analysis.dt=0
  validate "NaN in a gravity vector" scenes/pendulum-1element.json --set 'loads[0].g=[0,0,"nan"]'
  validate "coincident corners B = C" "$work/coincident.json"
  validate "every coordinate fixed" scenes/pendulum-1element.json --set 'constraints=[{"where":{"z":0},"type":"clamp_normal"}]'
  validate "one coordinate fixed and moved" scenes/pendulum-1element.json \
    --set 'constraints=[{"nodes":[0],"type":"spherical"},{"nodes":[0],"fix":["r.z"],"motion":{"kind":"linear","rate":1}}]'
} > "$out/bad-numbers.md"
[ -t 2 ] && printf '\r%-72s\r' '' >&2 || true

# ---------------------------------------------------------------------------------------------
# The page.
include() { cat "$out/$1"; }
{
cat <<'EOF'
# Stability at the extremes

Issue 9, section 3: where the element and its solvers hold and where they break down, measured.
Every table and plot below is regenerated by `scripts/extremes.sh` (about 2 minutes on the 2-core
development machine; `.ci/run` does not call it yet, it is meant to run there like
`scripts/verification.sh`), which also writes this page; the same outcomes are pinned by
`tests/test_extremes.cpp` (`ctest -R Extreme`; the 1000 turns and the million steps carry the
label `long`). Each table row is one `ancf run` of a shipped scene with `--set` overrides
(the script shows them); the scenes new for this page are `scenes/extreme-spinning-strip.json`
and `scenes/extreme-million-explicit-steps.json`.

## 1. Thickness: a/t from 10 to 10⁴

**Clamped square plate** (`clamped-plate-pressure.json`, side 1 m, 8 × 8 elements of side
a = 1/8 m, ν = 0, E = 1e6 Pa), pressure scaled so that Kirchhoff's centre deflection
0.00126532 q a⁴/D is 1e-3 m. Outcome: **Newton converges at every a/t, in 1 to 3 iterations,
and the element shear-locks**: the deflection is 0.73 of Kirchhoff at a/t = 10, 3 % at
a/t = 100, and from there on falls as (t/a)² (the last column tends to 347): 3.5e-6 at 10⁴.
This is the fully integrated element's transverse shear locking (docs/verification.md: 8 × 8 at
a/h = 100 is 0.653); only refinement (or a remedy law, section 2 of the issue) cures it.

EOF
include thickness-plate.md
cat <<'EOF'

![deflection against a/t](extremes/thickness-plate.png)

**Cantilever strip** (`sze-cantilever-strip.json`, L = 10, b = 1, 32 × 1 elements of a = 0.3125,
ν = 0), a tip shear scaled to a beam-theory deflection of 1e-2 m, one load step. Outcome up to
a/t = 300: **converges and matches P L³/(3 E I) within 0.03 %** (no shear locking in this load
case). From a/t = 1000 on the load (it scales as E t³/L²) is below 1e-13 E t ℓ (ℓ the largest
element side, b = 1 m). **This page found a bug there, since fixed**: the statics took such a
load for "below the roundoff of the elastic forces" and accepted the start as the equilibrium
(a false "converged" with W = 0 at a/t = 3000 and 10⁴; at a/t = 1000 load steps creeping
without end towards the τ where the load crossed that floor). Now a residual at the roundoff of
the elastic forces (1e-14 E t ℓ) ends Newton only after a step, and only once Newton stops
reducing it (core/solve/Statics.cpp, `staticNewton`): a/t = 1000 and 3000 match beam theory
within 1 % (`Extremes.CantileverStripAtAOverT1000To1e4MatchesBeamTheory`), and at a/t = 10⁴
(t/L = 3e-6) the strip comes out 2 % stiff, the same with 1 or 4 load steps: the discrete
model's answer at that slenderness, not a solver floor. Runs are stopped after 10 s here, so
that a creeping run would show as **stalled**.

EOF
include thickness-strip.md
cat <<'EOF'

## 2. Young's modulus from 1e5 to 2e11 Pa

With the load scaled with E the problem is the same up to units: **every E converges in the same
iterations to the same ratio** (to 9 digits: no tolerance or scale in Pa breaks between 1e5
and 2e11). With the load of E = 1e6 held fixed the deflection falls as 1/E (at E = 1e5 the plate
is at w/h = 0.08 and its membrane stiffening shows); it is resolved down to 4e-10 m for the plate
(E = 2e11) and the strip (E = 2e11) alike. Before the fix of section 1 the plate at 2e11 Pa
and the strip at 1e11 and 2e11 Pa (w of 4e-10 to 1.2e-7 m) came out as 0; with only that fix
the plate at 2e11 Pa then failed ("did not converge"), because the reference's own roundoff
forces were 0.8 of its load. The statics now take those forces, computed once at the stress-free
reference, out of the residual as the bias they are (`Extremes.YoungsModulusFrom1e5To2e11GivesTheSameScaledDeflection`
pins the fixed-load plate at 2e11 Pa).

EOF
include youngs-modulus.md
cat <<'EOF'

## 3. Poisson's ratio from 0 to 0.499

Clamped plate 16 × 16, a/h = 100, Kirchhoff deflection 1e-4 m = h/100. Outcome: **converges at
every ν in 2 to 3 iterations; locks by the Poisson thickness-locking factor** (1 − 2ν)/(1 − ν)²
of [docs/element.md](element.md#locking) (the element's plain 3-D law: the thickness cannot contract freely) times the
ν = 0 shear-locking ratio 0.966, within 3 % up to ν = 0.45. Closer to ½ the 3-D law's volumetric
stiffness is no longer just that factor: at ν = 0.49 the plate is 1.05 times the product, 1.08 at
0.495, and at ν = 0.499 it deflects 0.0100 of Kirchhoff (locked by a factor of 100), 1.30 times
the product.
ν = 0.5 is refused (`material.nu: expected a number in [0, 0.5), got 0.5`).

EOF
include poisson.md
cat <<'EOF'

![deflection against nu](extremes/poisson.png)

## 4. A free plate spun at 100 rad/s for 1000 turns

`scenes/extreme-spinning-strip.json`: a free steel strip 1 × 0.1 × 0.01 m (E = 2e11, ν = 0,
ρ = 7810), 2 × 1 elements, spinning about its normal at ω = 100 rad/s. It starts at the
centrifugal stretch of a thin bar spinning about its middle, u(x) = ρω²x(L²/4 − x²/3)/(2E)
(1.627e-5 m at the tips; cubic in x, so exact for the element), with the rigid-rotation
velocities ω × r, ω × r_x, ω × r_y at every node. 1000 turns is 62.8 s.

Which integrator: the explicit stable step is 1.14e-6 s (the thickness modes of a steel plate
1 cm thick), 55 000 steps a turn, 5.5e7 steps for 1000 turns: not affordable. Generalized-α at
40–320 steps a turn (1380 to 173 times the explicit step), 20 turns each:

EOF
include spinning-20-turns.md
cat <<'EOF'

Outcome: with ρ∞ = 1 (no numerical damping) 40 and 80 steps a turn invert an element within
0.15 s (the stiff thickness and axial modes, far above 1/dt, are not damped and the nonlinear
coupling feeds them), 160 and 320 steps go through the 20 turns; ρ∞ = 0.9 inverts at 40 steps;
ρ∞ = 0.5 is stable at every step but dissipates the rotation itself (3.6 % over 20 turns at 40
steps a turn; the tip stretch follows the lost energy). The energy account has two parts: a
loss in the first turn, of second order in the step (5e-5, 1.2e-5, 3e-6 of the energy at 80,
160, 320 steps a turn with ρ∞ = 0.9: the start-up transient of the unresolved modes, damped),
and then a steady loss a turn of **third order** (8.8e-7, 1.1e-7, 1.4e-8: ratio 8 a halving;
2.2e-4, 2.8e-5, 3.5e-6 at ρ∞ = 0.5): the algorithmic damping of generalized-α on a resolved
motion, which is O((ω dt)³) a cycle for this second-order scheme. It never grows. Where
ρ∞ = 1 runs (160 and 320 steps a turn) it loses energy too, 6.4e-7 and 7.3e-8 a turn: for this
nonlinear motion the undamped scheme does not conserve energy exactly either.
**ρ∞ = 0.9 with 80 steps a turn** is the cheapest setting that is stable and accurate; the tip
sits at the closed-form stretch within 0.01 %. The full run:

EOF
include spinning-1000-turns.md
cat <<'EOF'

![1000 turns: stretch and energy](extremes/spinning-1000-turns.png)

Over 1000 turns the energy falls by 9.3e-4 of itself: 5e-5 in the first turn, then a steady
8.8e-7 a turn (the straight line; it never grows); the tip radius stays at the closed-form
stretch at every turn; its last value, 0.9991 of the closed form, is the stretch of the 4.6e-4
lower angular velocity that the lost energy leaves (stretch ∝ ω²). The run takes about
35 s, so CI runs 20 turns in `Extremes.SpinningStripKeepsItsCentrifugalStretchAndLosesEnergyAtTheSchemesOrder`
and the 1000 in `ExtremesLong.SpinningStripFor1000Turns` (label `long`, which CI also runs) and
in this script.

## 5. The implicit scheme at 100× the explicit limit

The explicit stable step 2/ω_max is the power iteration's (`analysis.stable_step = "power"`).

EOF
include large-steps.md
cat <<'EOF'

![steel cantilever at 100x and 1000x](extremes/large-steps-steel.png)

Outcome: **stable at 100× and 1000× where the explicit limit is set by stiff modes** (the steel
cantilever under gravity: the tip swings to 1.98 of the static deflection, the step response of
the first mode, with energy errors of 1e-6 to 4e-5; the spinning strip at 100× and 690×). Where the
explicit limit is set by the motion itself — the soft pendulum (E = 1e5 Pa, stretched by 50 % as
it swings) — 10× and 100× (15 steps for 2 s) are too coarse for Newton at ρ∞ = 0.9; with ρ∞ = 0
both complete without energy growth but dissipate 13 % and 47 % of the energy scale: stable,
not accurate.

## 6. The one-element pendulum to 10 s

The shipped scene (generalized-α ρ∞ = 0.9, dt = 5e-4 s, `inversion = "warn"`) with
`--set analysis.t_end=10`:

EOF
include pendulum-10s.md
cat <<'EOF'

![energies](extremes/pendulum-10s-energy.png)

![energy error](extremes/pendulum-10s-error.png)

![corner H](extremes/pendulum-10s-H.png)

Outcome: **completes, no blow-up, and the energy never grows**: the total energy stays within
6e-5 of its scale until t = 3.18 s, when Gauss points near the joint start to invert (det F ≤ 0,
up to 18 of the 32 at once: the St. Venant–Kirchhoff plate collapses under the compression of
its swing, a known weakness of the law); from then on, through the inversions, as the scene
asks, it falls steadily (the numerical damping of ρ∞ = 0.9 on the crumpling modes) to −0.99 %
at 10 s, −1.35 % at most.

## 7. 10⁶ explicit steps without memory growth

`scenes/extreme-million-explicit-steps.json`: one clamped element vibrating, dt = 1e-3 s (0.7 of
the stable step), 200 output rows. Resident memory of the `ancf` process, read from
/proc/PID/status while it runs:

EOF
include million-steps.md
cat <<'EOF'

Outcome: **no growth** (10⁶ steps end with the resident memory of 10⁵, within the noise of
the allocator). `ExtremesLong.AMillionExplicitStepsWithoutMemoryGrowth` steps the same scene by
`Simulation::advance()` and reads VmRSS from /proc/self/status after 10⁴ and 10⁶ steps: equal
within 256 KiB.

## 8. Bad numbers are refused at load time with their path

Every number of a scene set to NaN, +Inf or −Inf (one at a time, as a program can hand them
to `sceneFromJson`) is refused with its JSON path (`ExtremesRefused.NaNAndInfEverywhereANumberGoes`);
so are zero sizes, coincident nodes (the reference Jacobian is singular: reported as an inverted
element, naming it), a zero reference gradient and over-constrained coordinates
(`ExtremesRefused.*`, which reference the messages already pinned by `tests/test_scene.cpp` and
the 4000 mutations of `tests/test_fuzz.cpp`). From the command line:

EOF
include bad-numbers.md
cat <<'EOF'

Two gaps, reported rather than fixed (core/scene is not this task's):
- A NaN handed over by a program is shown as `got null` (nlohmann's dump of NaN), and a finite
  number above the rules' hidden bound of 1e300 as `expected a number > 0, got 1e+308`: the
  sentence should say NaN, and name the bound.
- Finite numbers that the rules accept but whose products overflow (E or ρ of 1e299, a velocity
  of 1e200 m/s, a gravity of 1e299) are not refused at load time: the first step stops as
  `not_finite` with a sentence and the last good state t = 0
  (`ExtremesRefused.HugeButFiniteNumbersAreRefusedOrStopWithASentence`); for E = 1e299 the
  sentence blames the coordinates ("the coordinates are beyond what double precision can
  evaluate").
EOF
} > "$page"
echo "extremes: tables and plots in $out, the page in $page"
