#!/usr/bin/python3
"""Stability at the extremes (issue 9, section 3): the tables and plots of docs/extremes/ and the
page docs/extremes.md that shows them, from one command:
    scripts/extremes.py [OUTDIR]      (default docs/extremes; the page is OUTDIR/../extremes.md)
Builds first (scripts/setup.sh) unless ANCF=path/to/ancf is given. Each measurement writes its
CSV, its table as markdown (NAME.md) and, where there is one, its plot as PNG; the page is
docs/extremes.md with these tables filled in between their markers (scripts/pages.py). Each row
is one `ancf run` of a shipped scene with --set overrides. The same outcomes are held by
tests/test_extremes.cpp. Run time on the 2-core development machine: about 2 minutes (the 1000
turns of the spinning strip: 35 s; 1e6 explicit steps: 11 s).
"""
import json
import math
import subprocess
import time

from pages import Page, Run, g, num, overrides, table, write_csv

page = Page("extremes", "docs/extremes", threads=1)
import ancf  # noqa: E402 (the package the build put in build/python)

out, work = page.out, page.work
STALL_S = 10  # a run that may never end (the strip at a/t = 1000 crept) is stopped after this
PLATE = "scenes/clamped-plate-pressure.json"
STRIP = "scenes/sze-cantilever-strip.json"
SPIN = "scenes/extreme-spinning-strip.json"
PENDULUM = "scenes/pendulum-1element.json"


def capped(scene, name, *args, stall=STALL_S):
    """`ancf run` stopped by SIGTERM after `stall` seconds (its files complete; exit code 124)."""
    r = page.run(scene, work / name, *args, timeout=stall)
    r.stall = stall
    return r


def outcome(r):
    """A run's outcome in words: converges, or fails and why (its failure kind), or stalled."""
    if r.rc == 124:
        return f"**stalled** (stopped after {r.stall}s at τ = {r.text('t_reached')})"
    if r.get("status") == "completed":
        return "converges"
    return "**fails**: %s at t = %.4g" % (r.get("failure", ""), r.number("t_reached"))


def tip_z(r):
    return r.last()[3]


def log10(x):
    return math.log(x) / math.log(10) if x > 0 else -math.inf


# ---------------------------------------------------------------------------------------------
# 1. a/t from 10 to 1e4: the clamped square plate (side 1 m, 8 x 8 elements of a = 1/8, nu = 0)
# under a pressure scaled to a Kirchhoff centre deflection of 1e-3 m, w_K = 0.00126532 q a^4 / D.
def plate(name, n, h, nu, E, w):
    q = "%.12g" % (float(w) * float(E) * float(h) ** 3 / (12 * (1 - float(nu) ** 2)) / 0.00126532)
    return capped(PLATE, name, *overrides(("mesh.nx", n), ("mesh.ny", n), ("mesh.thickness", h), ("material.nu", nu),
                                          ("material.E", E), ("loads[0].pressure", q),
                                          ("output.points", '[{"name":"C","at":[0.5,0.5,0]}]')))


AT = (10, 30, 100, 300, 1000, 3000, 10000)
rows, curve = [], []
for at in AT:
    page.step(f"clamped plate, a/t = {at}")
    h = "%.10g" % (0.125 / at)
    r = plate(f"plate-at-{at}", 8, h, 0, "1e6", "1e-3")
    ratio = "%.4g" % (tip_z(r) / 1e-3)
    rows.append([str(at), h, outcome(r), r.text("newton_iterations"), ratio, "%.3f" % (float(ratio) * at * at),
                 "%.2f" % r.number("wall_seconds")])
    curve.append(["%g" % log10(at), "%.6f" % log10(float(ratio)), "%.6f" % log10(0.7328 * 100 / (at * at))])
page.write("thickness-plate.md", table(["a/t", "h [m]", "outcome", "Newton iterations", "w_c / Kirchhoff",
                                        "(w_c / Kirchhoff) · (a/t)²", "wall [s]"], rows))
write_csv(out / "thickness-plate.csv", ["log10 a/t", "log10 w/Kirchhoff", "log10 (t/a)^2 (slope -2)"], curve)
page.plot(out / "thickness-plate.csv", out / "thickness-plate.png",
          "Clamped plate 8 x 8, nu = 0: centre deflection / Kirchhoff against a/t (log-log)",
          "log10 (element side / thickness)", "log10 (w_c / Kirchhoff)")


# The cantilever strip (Sze's geometry, 32 x 1 elements of a = 0.3125, nu = 0) under a tip shear
# scaled to a beam-theory deflection W = P L^3 / (3 E I) = 1e-2 m (W/L = 1e-3).
def strip(name, h, E, w):
    P = "%.12g" % (3 * float(E) * float(h) ** 3 / 12 * float(w) * 10 / 1000)
    return capped(STRIP, name, *overrides(("mesh.thickness", h), ("material.E", E), ("loads[0].force", f"[0,0,{P}]"),
                                          ("analysis.steps", 1)))


rows = []
for at in AT:
    page.step(f"cantilever strip, a/t = {at}")
    h = "%.10g" % (0.3125 / at)
    r = strip(f"strip-at-{at}", h, "1.2e6", "1e-3")
    P = "%.3g" % (3 * 1.2e6 * float(h) ** 3 / 12 * 1e-2 / 1000)
    rows.append([str(at), h, P, "%.2g" % (float(P) / (1e-13 * 1.2e6 * float(h) * 1)), outcome(r), r.text("steps"),
                 r.text("newton_iterations"), "%.5f" % (tip_z(r) / 1e-2), "%.2f" % r.number("wall_seconds")])
page.write("thickness-strip.md", table(["a/t", "h [m]", "load P [N]", "P / (1e-13 E t ℓ), the old load floor", "outcome",
                                        "load steps", "Newton iterations", "W / beam theory", "wall [s]"], rows))

# ---------------------------------------------------------------------------------------------
# 2. E from 1e5 to 2e11 Pa: the load scaled with E (the same deflection), and a fixed load (the
# one of E = 1e6) whose deflection shrinks as 1/E. Plate 16 x 16, h = 0.01, nu = 0.3, w_K = 1e-4 m
# at E = 1e6; strip h = 0.1 (a/t = 3.1), W/L = 1e-3 at E = 1.2e6.
rows = []
for E in ("1e5", "1e6", "1e7", "1e9", "1e11", "2e11"):
    page.step(f"E = {E}")
    scaled = plate(f"E-plate-{E}", 16, 0.01, 0.3, E, "1e-4")
    wf = "%.12g" % (1e-4 * 1e6 / float(E))
    fixed = plate(f"E-plate-fixed-{E}", 16, 0.01, 0.3, E, wf)
    scaled_strip = strip(f"E-strip-{E}", 0.1, E, "1e-3")
    Wf = "%.12g" % (1e-3 * 1.2e6 / float(E))
    fixed_strip = strip(f"E-strip-fixed-{E}", 0.1, E, Wf)
    rows.append([E, ", ".join([outcome(scaled), scaled.text("newton_iterations"), "%.9f" % (tip_z(scaled) / 1e-4)]),
                 "%.4g, %.6f" % (tip_z(fixed), tip_z(fixed) / float(wf)),
                 ", ".join([outcome(scaled_strip), scaled_strip.text("newton_iterations"),
                            "%.9f" % (tip_z(scaled_strip) / 1e-2)]),
                 "%.4g, %.6f" % (tip_z(fixed_strip), tip_z(fixed_strip) / (float(Wf) * 10))])
page.write("youngs-modulus.md", table(["E [Pa]", "plate, scaled load: outcome, iterations, w_c / Kirchhoff",
                                       "plate, fixed load: w_c [m], w_c / Kirchhoff",
                                       "strip, scaled load: outcome, iterations, W / beam",
                                       "strip, fixed load: W [m], W / beam"], rows))

# ---------------------------------------------------------------------------------------------
# 3. nu from 0 to 0.499: the clamped plate 16 x 16, h = 0.01 (a/h = 100), w_K = 1e-4 m, against
# Kirchhoff and the Poisson thickness-locking factor (1 - 2 nu)/(1 - nu)^2 (docs/element.md#locking).
rows, curve, r0 = [], [], None
for nu in ("0", "0.1", "0.2", "0.3", "0.4", "0.45", "0.49", "0.495", "0.499"):
    page.step(f"nu = {nu}")
    r = plate(f"nu-{nu}", 16, 0.01, nu, "1e6", "1e-4")
    ratio = "%.6g" % (tip_z(r) / 1e-4)
    r0 = r0 or ratio
    v = float(nu)
    f = "%.6g" % ((1 - 2 * v) / (1 - v) ** 2)
    rows.append([nu, outcome(r), r.text("newton_iterations"), ratio, f,
                 "%.4f" % (float(ratio) / (float(r0) * float(f))), "%.2f" % r.number("wall_seconds")])
    curve.append([nu, ratio, g(float(r0) * float(f))])
page.write("poisson.md", table(["ν", "outcome", "Newton iterations", "w_c / Kirchhoff", "(1 − 2ν)/(1 − ν)²",
                                "w_c / Kirchhoff over (its ν = 0 value × the factor)", "wall [s]"], rows))
write_csv(out / "poisson.csv", ["nu", "w_c / Kirchhoff", "0.966 (1 - 2 nu)/(1 - nu)^2"], curve)
page.plot(out / "poisson.csv", out / "poisson.png",
          "Clamped plate 16 x 16, a/h = 100: centre deflection / Kirchhoff against nu", "nu", "w_c / Kirchhoff")

# ---------------------------------------------------------------------------------------------
# 4. The free strip spun at 100 rad/s (scenes/extreme-spinning-strip.json). Closed form of the
# tip radius: L/2 + rho omega^2 L^3 / (24 E).
T = 0.06283185307179587
CLOSED = float("%.10g" % (7810 * 1e4 / (24 * 2e11)))


def stretch(row):
    return (math.sqrt((row[1] - row[4]) ** 2 + (row[2] - row[5]) ** 2) - 0.5) / CLOSED


rows = []
for rho in ("0.5", "0.9", "1.0"):
    for n in (40, 80, 160, 320):
        page.step(f"spinning strip, rho_inf = {rho}, {n} steps a turn")
        r = capped(SPIN, f"spin-{rho}-{n}", *overrides(("analysis.rho_inf", rho), ("analysis.dt", "%.17g" % (T / n)),
                                                       ("analysis.t_end", "%.17g" % (20 * T))))
        energy = [num(e[8]) for e in r.csv("energy")]  # the header as 0
        turns = ["%.3g" % energy[2], "%.3g" % ((energy[21] - energy[11]) / 10)] if len(energy) >= 22 else ["—", "—"]
        rows.append([rho, str(n), "%.0f" % (T / n / 1.1379575900040955e-06), outcome(r), *turns,
                     "%.3g" % energy[-1], "%.5f" % stretch(r.last()) if r.get("status") == "completed" else "—",
                     r.text("newton_iterations"), "%.2f" % r.number("wall_seconds")])
page.write("spinning-20-turns.md", table(["ρ∞", "steps a turn", "dt / explicit stable step", "outcome (20 turns)",
                                          "energy change / energy, first turn", "a turn, turns 10 to 20",
                                          "all 20 turns", "tip stretch / closed form", "Newton iterations",
                                          "wall [s]"], rows))
page.step("spinning strip, 1000 turns")
r = capped(SPIN, "spin-1000", stall=300)
page.write("spinning-1000-turns.md",
           table(["turns", "outcome", "steps", "Newton iterations", "energy change / energy", "tip stretch / closed form",
                  "wall [s]"],
                 [["1000", outcome(r), r.text("steps"), r.text("newton_iterations"), "%.3g" % r.last("energy")[8],
                   "%.5f" % stretch(r.last()), "%.1f" % r.number("wall_seconds")]]))
write_csv(out / "spinning-1000-turns.csv", ["turn", "tip stretch / closed form", "1 + 100 (energy change / energy)"],
          [[a, b] for a, b in zip(
              ("%.6g,%.6f" % (num(p[0]) / T, stretch([num(x) for x in p])) for p in r.csv("points")[1:]),
              ("%.8f" % (1 + 100 * num(e[8])) for e in r.csv("energy")[1:]))])
page.plot(out / "spinning-1000-turns.csv", out / "spinning-1000-turns.png",
          "Strip spun at 100 rad/s, 1000 turns, 80 steps a turn, rho_inf = 0.9", "turn", "ratio")


# ---------------------------------------------------------------------------------------------
# 5. The implicit scheme at 100x and 1000x the explicit stable step 2/omega_max (power iteration),
# which the Python API gives in-process: a few explicit steps and the summary's estimate.
def stable(scene, **sets):
    sets["analysis"] = {"kind": "explicit", "t_end": 1e-7, "dt": 1e-8, "stable_step": "power"}
    return ancf.Simulation(ancf.load_scene(scene, sets)).run()["stable_step_estimate"]


def large_step_row(model, dts, k, dt, rho, r, result):
    return [model, "%.4g" % dts, str(k), "%.4g" % float(dt), rho, outcome(r), r.text("steps"),
            "%.2g" % r.number("energy_error_max"), result, "%.2f" % r.number("wall_seconds")]


STEEL = {"mesh.nx": 8, "material.E": 2e11, "material.rho": 7810, "loads": [{"kind": "gravity", "g": [0, 0, -9.81]}]}
static = float(g(1.5 * 7810 * 9.81 * 1e4 / (2e11 * 0.01)))  # the steel strip's static tip deflection
rows, steel = [], {}
dts = stable(STRIP, **STEEL)
for k in (100, 1000):
    page.step(f"steel strip at {k}x the explicit step")
    dt = "%.10g" % (dts * k)
    analysis = json.dumps({"kind": "implicit", "t_end": 2.44, "rho_inf": 0.9, "dt": float(dt)})
    r = steel[k] = capped(STRIP, f"steel-{k}", *overrides(*((key, json.dumps(v)) for key, v in STEEL.items())),
                          *overrides(("analysis", analysis), ("output.interval", "%.10g" % (1000 * dts))))
    z = [num(p[3]) for p in r.csv("points")[1:]]
    result = "lowest tip %.3f, mean %.3f of the static %.4f m" % (-min(z + [0]) / static, -sum(z) / len(z) / static, static)
    rows.append(large_step_row("steel strip under gravity (8 elements)", dts, k, dt, "0.9", r, result))
# (the rows both runs have: one stopped by the cap, on a loaded machine, has fewer)
write_csv(out / "large-steps-steel.csv", ["t [s]", "tip z / static 100x", "tip z / static 1000x"],
          [[a, b] for a, b in zip(
              ("%.4f,%.6f" % (num(p[0]), num(p[3]) / static) for p in steel[100].csv("points")[1:]),
              ("%.6f" % (num(p[3]) / static) for p in steel[1000].csv("points")[1:]))])
dts = stable(SPIN)
for k in (100, 690):
    page.step(f"spinning strip at {k}x the explicit step")
    dt = "%.10g" % (dts * k)
    r = capped(SPIN, f"spin-x{k}", *overrides(("analysis.dt", dt), ("analysis.t_end", "%.17g" % (5 * T))))
    rows.append(large_step_row("spinning strip, 5 turns", dts, k, dt, "0.9", r,
                               "tip stretch %.5f of the closed form" % stretch(r.last())))
dts = stable(PENDULUM)
for rho in ("0.9", "0"):
    for k in (10, 100):
        page.step(f"pendulum at {k}x the explicit step, rho_inf = {rho}")
        dt = "%.10g" % (dts * k)
        r = capped(PENDULUM, f"pend-{k}-{rho}", *overrides(("analysis.dt", dt), ("output.interval", dt),
                                                           ("analysis.rho_inf", rho)))
        rows.append(large_step_row("one-element pendulum, 2 s", dts, k, dt, rho, r,
                                   "H_z at the end %.3f m" % tip_z(r)))
page.write("large-steps.md", table(["model", "explicit stable step [s]", "factor", "dt [s]", "ρ∞", "outcome", "steps",
                                    "max energy error", "result", "wall [s]"], rows))
page.plot(out / "large-steps-steel.csv", out / "large-steps-steel.png",
          "Steel cantilever under gravity, implicit at 100x and 1000x the explicit stable step", "t [s]",
          "tip z / static deflection")

# ---------------------------------------------------------------------------------------------
# 6. The one-element pendulum to 10 s (the shipped scene, t_end = 10).
page.step("pendulum to 10 s")
r = capped(PENDULUM, "pendulum-10s", *overrides(("analysis.t_end", 10)), stall=120)
page.write("pendulum-10s.md", table(
    ["t_end [s]", "outcome", "steps", "Newton iterations", "max energy error", "energy error at 10 s", "first inversion",
     "most inverted points", "wall [s]"],
    [["10", outcome(r), r.text("steps"), r.text("newton_iterations"), "%.3g" % r.number("energy_error_max"),
      "%.3g" % r.number("energy_error_final"), "t = %.4g s" % r.number("first_t"), r.text("max_points"),
      "%.2f" % r.number("wall_seconds")]]))
energy, points = r.csv("energy")[1:], r.csv("points")[1:]
write_csv(out / "pendulum-10s-energy.csv",
          ["t [s]", "kinetic [J]", "strain [J]", "gravity [J]", "total [J]", "inverted points / 100"],
          [[*e[0:4], e[7], "%.2f" % (num(e[9]) / 100)] for e in energy])
write_csv(out / "pendulum-10s-error.csv", ["t [s]", "total energy error [% of the energy scale]", "inverted points"],
          [[e[0], "%.6f" % (100 * num(e[8])), e[9]] for e in energy])
write_csv(out / "pendulum-10s-H.csv", ["t [s]", "H_x [m]", "H_y [m]", "H_z [m]"], [p[0:4] for p in points])
for name, title, ylabel in (("error", "energy error and inverted Gauss points", "% / count"),
                            ("energy", "energies (generalized-alpha, rho_inf = 0.9, dt = 5e-4)", "energy [J]"),
                            ("H", "corner H", "position [m]")):
    page.plot(out / f"pendulum-10s-{name}.csv", out / f"pendulum-10s-{name}.png", f"One-element pendulum to 10 s: {title}",
              "t [s]", ylabel)


# ---------------------------------------------------------------------------------------------
# 7. 1e5 and 1e6 explicit steps of one element (scenes/extreme-million-explicit-steps.json): the
# resident memory of the ancf process, read from /proc/PID/status every 0.1 s while it runs
# (VmHWM, the peak so far, and VmRSS at the last reading before it ends).
def resident_memory(args):
    """Runs the command; VmHWM and VmRSS [KiB] at its last reading."""
    p = subprocess.Popen(args, env=page.env, stdout=subprocess.DEVNULL)
    hwm = rss = ""
    while p.poll() is None:
        try:
            status = dict(line.split(":", 1) for line in open(f"/proc/{p.pid}/status"))
            hwm, rss = status["VmHWM"].split()[0], status["VmRSS"].split()[0]
        except (OSError, KeyError):
            pass  # ended between poll() and the reading
        time.sleep(0.1)
    if p.returncode != 0:
        raise subprocess.CalledProcessError(p.returncode, args)
    return hwm, rss


rows = []
for n in (100000, 1000000):
    page.step(f"{n} explicit steps")
    folder = work / f"steps-{n}"
    hwm, rss = resident_memory(page.command("run", "scenes/extreme-million-explicit-steps.json", "--quiet", "--out",
                                            folder, *overrides(("analysis.t_end", g(n / 1000)))))
    r = Run(folder)
    rows.append([str(n), f"{outcome(r)}, {r.text('steps')} steps", hwm, rss, "%.2g" % r.number("energy_error_max"),
                 "%.2f" % r.number("wall_seconds")])
page.write("million-steps.md", table(["steps", "outcome", "peak RSS, VmHWM [KiB]", "RSS at the end, VmRSS [KiB]",
                                      "max energy error", "wall [s]"], rows))

# ---------------------------------------------------------------------------------------------
# 8. Bad numbers: what `ancf validate` says (exit code 2, the JSON path first).
(work / "coincident.json").write_text("""{"version": 1,
 "mesh": {"kind": "nodes", "thickness": 0.01,
          "nodes": [[0,0,0, 1,0,0, 0,1,0, 0,0,1], [1,0,0, 1,0,0, 0,1,0, 0,0,1],
                    [1,0,0, 1,0,0, 0,1,0, 0,0,1], [0,1,0, 1,0,0, 0,1,0, 0,0,1]],
          "elements": [{"nodes": [0, 1, 2, 3], "a": 1, "b": 1}]},
 "material": {"E": 1e6, "nu": 0.3, "rho": 1000},
 "analysis": {"kind": "static"}}
""")


def validate(what, scene, *sets):
    """The row of `ancf validate SCENE --set ...`: its exit code and the two lines after the first
    of what it says (lines of blanks dropped, indentation stripped)."""
    p = subprocess.run(page.command("validate", scene, *overrides(*sets)), env=page.env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    lines = [line for line in p.stdout.rstrip("\n").split("\n") if not (line and line.strip(" ") == "")]
    said = " ".join(line.lstrip(" ").replace("|", "\\|") for line in lines[1:3])
    return [what, str(p.returncode), f"`{said}`"]


page.write("bad-numbers.md", table(["bad number", "exit code", "what `ancf validate` says"], [
    validate("E = NaN (text)", PENDULUM, ("material.E", "nan")),
    validate("ρ = Inf (text)", PENDULUM, ("material.rho", "inf")),
    validate("ν = 0.5", PENDULUM, ("material.nu", 0.5)),
    validate("a number beyond a double", PENDULUM, ("analysis.dt", "1e999")),
    validate("E = 1e308 (finite, above the rules' 1e300)", PENDULUM, ("material.E", "1e308")),
    validate("zero thickness", PENDULUM, ("mesh.thickness", 0)),
    validate("zero length", PENDULUM, ("mesh.Lx", 0)),
    validate("zero elements", PENDULUM, ("mesh.nx", 0)),
    validate("zero time step", PENDULUM, ("analysis.dt", 0)),
    validate("NaN in a gravity vector", PENDULUM, ("loads[0].g", '[0,0,"nan"]')),
    validate("coincident corners B = C", work / "coincident.json"),
    validate("every coordinate fixed", PENDULUM, ("constraints", '[{"where":{"z":0},"type":"clamp_normal"}]')),
    validate("one coordinate fixed and moved", PENDULUM,
             ("constraints", '[{"nodes":[0],"type":"spherical"},{"nodes":[0],"fix":["r.z"],'
                             '"motion":{"kind":"linear","rate":1}}]')),
]))

# The page: docs/extremes.md with these tables filled in.
page_path = out.parent / "extremes.md"
page.fill("docs/extremes.md", into=page_path)
page.done(f"tables and plots in {out}, the page in {page_path}")
