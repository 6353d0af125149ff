#!/usr/bin/python3
"""The tables and plots of docs/verification.md, from one command:
    scripts/verification.py [OUTDIR]      (default docs/verification)
Builds first (scripts/setup.sh) unless ANCF=path/to/ancf is given. Writes, per benchmark, the
CSV behind each table and plot, the table as markdown (NAME.md) and the plot as PNG, and for the
default OUTDIR fills the tables into docs/verification.md between their markers (scripts/pages.py).
Each run is an `ancf run` (or `ancf modes`) of a shipped scene with --set overrides. Meshes:
SZE32_MESHES, MODES_MESHES, PLATE_MESHES, ANNULAR_MESHES, HEMISPHERE_MESHES, REMEDY_MESHES; the
element formulations of Sze 3.3: ANNULAR_FORMULATIONS (default "paper").
Run time on the 2-core development machine: about 5 minutes (3 of them Sze 3.3); CI runs it.
"""
import json
import math
import os

from pages import Page, overrides, table, write_csv

page = Page("verification", "docs/verification")
import numpy as np  # noqa: E402 (after the build, which installs python3-numpy)

out, work = page.out, page.work
PI = 3.141592653589793


def meshes(variable, default):
    return os.environ.get(variable, default).split()


def exactly(tau, value):
    return (tau - value) ** 2 < 1e-18


def strip_run(scene, name, n):
    """The strip scene on n x 1 elements: a scene that places its tip load and point by element
    index has them moved to the last element (one that places them by position follows the mesh)."""
    place = []
    if '"element"' in open(f"scenes/{scene}.json").read():
        place = overrides(("loads[0].element", n - 1), ("output.points[0].element", n - 1))
    return page.run(f"scenes/{scene}.json", work / f"{name}-{n}", *overrides(("mesh.nx", n)), *place)


def tip_rows(run, length, count=4):
    """-U, W of the tip at tau = 1/count ... 1 (None where there is no output row)."""
    found = [None] * count
    for row in run.csv("points")[1:]:
        for i in range(1, count + 1):
            if exactly(float(row[0]), i / count):
                found[i - 1] = (length - float(row[1]), float(row[3]))
    return found


def convergence_row(label, run, found, exact_end, length):
    cells = ["%.4f, %.4f" % f if f else "(no output)" for f in found]
    u, w = found[-1] or (0, 0)
    error = math.sqrt((u - exact_end[0]) ** 2 + (w - exact_end[1]) ** 2) / length
    return [label, *cells, "%.2e" % error, "%d" % run["newton_iterations"], "%.2f" % run["wall_seconds"]]


def convergence_header(load):
    return ["elements", f"{load} = 0.25: −U, W", "0.5: −U, W", "0.75: −U, W", "1: −U, W", r"error at 1 (\|Δr\|/L)",
            "Newton iterations", "wall [s]"]


# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.2: the cantilever rolled into a full circle by an end moment.
# Exact elastica: -U = L - sin(theta)/kappa, W = (1 - cos(theta))/kappa, kappa = tau 2 pi / L.
L = 12


def rolled(tau):
    if tau == 0:
        return 0, 0
    k = 2 * PI * tau / L
    return L - math.sin(k * L) / k, (1 - math.cos(k * L)) / k


sze32 = {}
for n in map(int, meshes("SZE32_MESHES", "4 8 16 32 64 128 256")):
    page.step(f"sze 3.2, {n} elements")
    sze32[n] = strip_run("sze-cantilever-moment", "sze32", n)
rows = [["exact", *("%.4f, %.4f" % rolled(i / 4) for i in range(1, 5)), "0", "", ""]]
rows += [convergence_row(str(n), r, tip_rows(r, L), rolled(1), L) for n, r in sze32.items()]
page.write("sze-moment-convergence.md", table(convergence_header("M/M_max"), rows))
# The load-displacement curve of the finest and a coarse mesh against the elastica.
fine, coarse = sze32[64].csv("points")[1:], sze32[16].csv("points")[1:]
write_csv(out / "sze-moment-curve.csv",
          ["M/M_max", "-U/L exact", "W/L exact", "-U/L 64 elements", "W/L 64 elements", "-U/L 16 elements",
           "W/L 16 elements"],
          [["%.6g" % float(a[0]), *("%.8g" % (x / L) for x in rolled(float(a[0]))), "%.8g" % ((L - float(a[1])) / L),
            "%.8g" % (float(a[3]) / L), "%.8g" % ((L - float(b[1])) / L), "%.8g" % (float(b[3]) / L)]
           for a, b in zip(fine, coarse)])
page.plot(out / "sze-moment-curve.csv", out / "sze-moment-curve.png",
          "Sze 3.2: cantilever rolled up by an end moment (tip displacements / L)", "M / M_max", "displacement / L")


# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.1: the cantilever strip under an end shear P_max = 4, against the
# inextensible elastica and Sze's S4R 16x1 values.
def elastica(P, EI, length, steps=2000):
    """The inextensible elastica of a cantilever under a fixed transverse tip force P (Euler),
    for each P of an array at once: EI θ'' = −P cos θ, θ(0) = 0, θ'(L) = 0, RK4 in `steps` steps
    carrying x' = cos θ, z' = sin θ along, shooting on θ'(0) in [0, c L] (c = P / EI; the linear
    root curvature is the largest) by regula falsi (Illinois) until θ'(L) is 1e-15 of c L. Returns −U =
    L − x(L) and W = z(L) of the tip."""
    c = np.asarray(P, dtype=float) / EI
    h = length / steps

    def shoot(k0):  # θ'(L), x(L), z(L)
        th, w, x, z = np.zeros_like(c), k0, np.zeros_like(c), np.zeros_like(c)
        for _ in range(steps):
            t1, k1w = th, -c * np.cos(th)
            t2 = th + h / 2 * w
            k2t, k2w = w + h / 2 * k1w, -c * np.cos(t2)
            t3 = th + h / 2 * k2t
            k3t, k3w = w + h / 2 * k2w, -c * np.cos(t3)
            t4 = th + h * k3t
            k4t, k4w = w + h * k3w, -c * np.cos(t4)
            th = th + h / 6 * (w + 2 * k2t + 2 * k3t + k4t)
            w = w + h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w)
            x = x + h / 6 * (np.cos(t1) + 2 * np.cos(t2) + 2 * np.cos(t3) + np.cos(t4))
            z = z + h / 6 * (np.sin(t1) + 2 * np.sin(t2) + 2 * np.sin(t3) + np.sin(t4))
        return w, x, z

    lo, hi = np.zeros_like(c), c * length
    (flo, *_), (fhi, *_) = shoot(lo), shoot(hi)
    side = np.zeros_like(c)
    for _ in range(60):
        k0 = np.where(fhi != flo, hi - fhi * (hi - lo) / np.where(fhi != flo, fhi - flo, 1), lo)
        f, x, z = shoot(k0)
        high = (f > 0) == (fhi > 0)  # k0 replaces hi, else lo; the end kept twice has its f halved
        flo, fhi = np.where(high & (side > 0), flo / 2, np.where(high, flo, f)), \
            np.where(~high & (side < 0), fhi / 2, np.where(high, f, fhi))
        lo, hi = np.where(high, lo, k0), np.where(high, k0, hi)
        side = np.where(high, 1, -1)
        if np.all((np.abs(f) <= 1e-15 * c * length) | (np.abs(hi - lo) <= 4e-16 * np.abs(k0))):
            break
    return np.where(c == 0, 0, length - x), np.where(c == 0, 0, z)


sze31 = {}
for n in (8, 16, 32, 64):
    page.step(f"sze 3.1, {n} elements")
    sze31[n] = strip_run("sze-cantilever-strip", "sze31", n)
page.step("sze 3.1, elastica")
curve = sze31[32].csv("points")[1:]
loads = [1, 2, 3, 4] + [4 * float(r[0]) for r in curve]
mU, W = elastica(loads, 100, 10)
rows = [["elastica", *("%.4f, %.4f" % (mU[i], W[i]) for i in range(4)), "0", "", ""],
        ["Sze S4R 16×1", "0.563, 3.015", "1.604, 4.933", "2.541, 6.031", "3.286, 6.698", "", "", ""]]
rows += [convergence_row(str(n), r, tip_rows(r, 10), (mU[3], W[3]), 10) for n, r in sze31.items()]
page.write("sze-shear-convergence.md", table(convergence_header("P/P_max"), rows))
write_csv(out / "sze-shear-curve.csv", ["P/P_max", "-U elastica", "W elastica", "-U 32 elements", "W 32 elements"],
          [["%.6g" % float(r[0]), "%.8g" % u, "%.8g" % w, "%.8g" % (10 - float(r[1])), "%.8g" % float(r[3])]
           for r, u, w in zip(curve, mU[4:], W[4:])])
page.plot(out / "sze-shear-curve.csv", out / "sze-shear-curve.png",
          "Sze 3.1: cantilever strip under end shear (tip displacements)", "P / P_max", "displacement [m]")

# ---------------------------------------------------------------------------------------------
# Free vibration of the square cantilever plate (ancf modes) against Leissa's lambda^2 (nu = 0.3):
# lambda^2 = omega a^2 sqrt(rho h / D). 64 x 64 takes about 40 s and 2.2 GB: MODES_MESHES="... 64".
LEISSA = [3.4917, 8.5246, 21.429, 27.331, 31.111]
LAMBDA2_PER_HZ = 2 * PI * math.sqrt(0.01 / (1e6 * 1e-6 / (12 * (1 - 0.3 * 0.3))))  # 2 pi sqrt(rho h / D), a = 1


def modes(*args):
    return json.loads(page.ancf_out("modes", "scenes/cantilever-plate-modes.json", "--count", 5, *args))


rows = [["Leissa (Kirchhoff)", *map(str, LEISSA), "", ""]]
for n in map(int, meshes("MODES_MESHES", "4 8 16 32")):
    page.step(f"modes, {n} x {n}")
    m = modes(*overrides(("mesh.nx", n), ("mesh.ny", n)))
    lam = [f * LAMBDA2_PER_HZ for f in m["frequencies_hz"]]
    rows.append([f"{n} × {n}", *("%.4f (%.3f)" % (x, x / ref) for x, ref in zip(lam, LEISSA)),
                 "%d" % m["free_dofs"], "%.2f" % m["wall_seconds"]])
page.write("cantilever-plate-modes.md",
           table(["elements", "λ²₁ (ratio)", "λ²₂", "λ²₃", "λ²₄", "λ²₅", "free coordinates", "wall [s]"], rows))

# ---------------------------------------------------------------------------------------------
# Square plates under uniform pressure, simply supported and clamped, against Kirchhoff:
# w_c = c q a^4 / D, c = 0.00406235 (simply supported), 0.00126532 (clamped).
KIRCHHOFF = {"simply-supported": 0.00406235, "clamped": 0.00126532}


def plate(support, n, nu, *args, name=""):
    """The plate under pressure on n x n elements, point at the centre; its centre deflection
    over Kirchhoff's and the run."""
    r = page.run(f"scenes/{support}-plate-pressure.json", work / f"plate-{support}-{nu}-{n}{name}",
                 *overrides(("mesh.nx", n), ("mesh.ny", n), ("material.nu", nu),
                            ("output.points[0].element", n // 2 + n * (n // 2))), *args)
    D = 1e6 * 1e-6 / (12 * (1 - float(nu) * float(nu)))
    return r.last()[3] / (KIRCHHOFF[support] * 1e-3 / D), r


rows = []
for support in ("simply-supported", "clamped"):
    for nu in ("0", "0.3"):
        for n in map(int, meshes("PLATE_MESHES", "4 8 16 32")):
            page.step(f"{support} plate, nu = {nu}, {n} x {n}")
            ratio, r = plate(support, n, nu)
            v = float(nu)
            rows.append([support, nu, f"{n} × {n}", "%.4f" % ratio, "%.4f" % ((1 - 2 * v) / (1 - v) ** 2),
                         "%.2f" % r["wall_seconds"]])
page.write("plates-pressure.md", table(["support", "ν", "elements", "w_c / Kirchhoff",
                                        "Poisson-locking factor (1 − 2ν)/(1 − ν)²", "wall [s]"], rows))


# ---------------------------------------------------------------------------------------------
# Tables of two tracked displacements at every 1/count of the load, one column per mesh.
def load_rows(run, count, digits, values):
    """{"%.{digits}f" % tau: (a, b)} of the output rows at the multiples of 1/count (tau > 0)."""
    found = {}
    for row in run.csv("points")[1:]:
        k = float(row[0]) * count
        if (k - int(k + 0.5)) ** 2 < 1e-14 and int(k + 0.5) > 0:
            found["%.*f" % (digits, float(row[0]))] = ["%.4f" % v for v in values([float(x) for x in row])]
    return found


def by_load(name, runs, header, count, digits, values):
    """The table NAME.md (a row per load level, a last one of wall times) of runs {mesh: run};
    returns the rows found per mesh."""
    found = {m: load_rows(r, count, digits, values) for m, r in runs.items()}
    taus = ["%.*f" % (digits, k / count) for k in range(1, count + 1)]
    rows = [[t, *(", ".join(f[t]) if t in f else "(no output)" for f in found.values())] for t in taus]
    rows.append(["wall [s]", *("%.1f" % r["wall_seconds"] for r in runs.values())])
    page.write(name, table(["P/P_max", *(header(m) for m in runs)], rows))
    return taus, found


# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.3: the slit annular plate lifted by a line force (a curved
# reference). scenes/sze-annular-plate.json (mesh.kind annulus) on nr x nc elements: the slit's
# two edges are distinct nodes at the same place, so the clamp (nodes 0..nr), the line loads (the
# last ring of elements, edge CD) and the points are set by id; W_A, W_B (the lift of the loaded
# edge at the inner and outer radius) at every 0.05 of the load, per mesh. About 3 minutes for
# the default meshes; finer ones by hand: ANNULAR_MESHES="4x32 6x48 8x64 12x96 16x128".
# ANNULAR_FORMULATIONS (default "paper") picks the element.formulation values to run on every
# mesh: "paper" writes sze-annular.md (and its curves), the others side by side in
# sze-annular-formulations.md, e.g. ANNULAR_MESHES="8x64 12x96" ANNULAR_FORMULATIONS="ans ans-eas".
def annular_run(m, formulation):
    nr, nc = map(int, m.split("x"))
    last = nr * (nc - 1)
    page.step(f"sze 3.3, {nr} x {nc}, {formulation}")
    line = ",".join(f'{{"kind":"line","element":{last + i},"edge":"CD","force":[0,0,0.8]}}' for i in range(nr))
    form = overrides(("element.formulation", formulation)) if formulation != "paper" else []
    return page.run("scenes/sze-annular-plate.json", work / f"annular-{m}-{formulation}",
                    *overrides(("mesh.nx", nr), ("mesh.ny", nc),
                               ("constraints[0].nodes", "[" + ",".join(map(str, range(nr + 1))) + "]"),
                               ("loads", f"[{line}]"), ("output.points[0].element", last),
                               ("output.points[1].element", last + nr - 1)), *form)


def annular_curves(name, taus, found, title):
    """NAME.csv and NAME.png: the curves W_A, W_B against P/P_max of every column, with the origin."""
    write_csv(out / f"{name}.csv", ["P/P_max", *(f"W_{p} {m}" for m in found for p in "AB")],
              [["0", *("0" for _ in found for _ in "AB")]] +
              [[t, *(v for f in found.values() for v in f.get(t, []))] for t in taus])
    page.plot(out / f"{name}.csv", out / f"{name}.png", title, "P / P_max", "W [m]")


annular_forms = meshes("ANNULAR_FORMULATIONS", "paper")
annular = {}
for m in meshes("ANNULAR_MESHES", "4x32 6x48 8x64"):
    for formulation in annular_forms:
        annular[m, formulation] = annular_run(m, formulation)
if "paper" in annular_forms:
    paper_runs = {m: r for (m, f), r in annular.items() if f == "paper"}
    taus, found = by_load("sze-annular.md", paper_runs, lambda m: f"{m}: W_A, W_B", 20, 2, lambda r: (r[3], r[6]))
    annular_curves("sze-annular-curve", taus, found, "Sze 3.3: slit annular plate, lift of the loaded edge")
others = {f"{m} {f}": r for (m, f), r in annular.items() if f != "paper"}
if others:
    taus, found = by_load("sze-annular-formulations.md", others, lambda c: f"{c}: W_A, W_B", 20, 2,
                          lambda r: (r[3], r[6]))
    annular_curves("sze-annular-formulations-curve", taus, found,
                   "Sze 3.3: slit annular plate, lift of the loaded edge, " + ", ".join(annular_forms))


# ---------------------------------------------------------------------------------------------
# Sze, Liu & Lo (2004) test 3.4: the hemispherical shell with an 18° hole under four alternating
# radial point forces (a quarter by symmetry, a doubly curved reference: scenes/sze-hemisphere.json,
# mesh.kind sphere, on n x n elements; its symmetry planes, loads and tracked points are placed
# by position). u_out (outward load, along +x) and u_in (inward load, along -y) at every 0.1 of
# the load.
# Finer meshes by hand: HEMISPHERE_MESHES="8 16 24 32" (24: about 2 minutes, 32: about 6).
def hemisphere(n, name, *args):
    return page.run("scenes/sze-hemisphere.json", work / name, *overrides(("mesh.nx", n), ("mesh.ny", n)), *args)


def u_out_in(row):
    return row[1] - 10, 10 - row[5]


hemi = {}
for n in map(int, meshes("HEMISPHERE_MESHES", "8 16")):
    page.step(f"sze 3.4, {n} x {n}")
    hemi[n] = hemisphere(n, f"hemi-{n}")
by_load("sze-hemisphere.md", hemi, lambda n: f"{n} × {n}: u_out, u_in", 10, 1, u_out_in)

# ---------------------------------------------------------------------------------------------
# The Poisson thickness locking remedy, material.law = "svk-decoupled-thickness", against the
# paper's "svk" at nu = 0.3: clamped and simply supported plates (w_c / Kirchhoff), the
# cantilever plate's first five frequencies (/ Leissa), Sze 3.2 at 1 % of its moment (tip lift /
# elastica), the hemisphere at full load (16 x 16, as above), and the one-element pendulum.
LAWS = ("svk", "svk-decoupled-thickness")


def remedy_row(case, measure):
    """[case, value svk, value remedy, walls]: measure(law) -> (value text, wall seconds)."""
    values = [measure(law) for law in LAWS]
    return [case, *(v for v, _ in values), " " + " ".join("%.2f" % w for _, w in values)]


def plate_remedy(support, n):
    def measure(law):
        page.step(f"remedy: {support} plate {n} x {n}, {law}")
        ratio, r = plate(support, n, "0.3", *overrides(("material.law", law)), name=f"-{law}")
        return "%.4f" % ratio, r["wall_seconds"]
    return remedy_row(f"{support} plate, ν = 0.3, {n} × {n}: w_c / Kirchhoff", measure)


def modes_remedy(law):
    page.step(f"remedy: modes, {law}")
    m = modes(*overrides(("material.law", law)))
    return ", ".join("%.3f" % (f * LAMBDA2_PER_HZ / ref) for f, ref in zip(m["frequencies_hz"], LEISSA)), m["wall_seconds"]


def moment_remedy(law):
    page.step(f"remedy: sze 3.2 at 1 %, {law}")
    r = page.run("scenes/sze-cantilever-moment.json", work / f"remedy-moment-{law}",
                 *overrides(("material.nu", 0.3), ("material.law", law), ("analysis.steps", 2),
                            ("loads[0].moment", "[0,-0.5235987755982989,0]")))
    k = 0.5235987755982989 / 100  # M / EI
    return "%.4f" % (r.last()[3] / ((1 - math.cos(k * 12)) / k)), r["wall_seconds"]


rows = [plate_remedy(support, n) for support in ("clamped", "simply-supported")
        for n in map(int, meshes("REMEDY_MESHES", "8 16 32"))]
rows.append(remedy_row("cantilever plate 16 × 16, λ²₁…λ²₅ / Leissa", modes_remedy))
rows.append(remedy_row("Sze 3.2 strip, ν = 0.3, M = 0.01 M_max: W_tip / elastica", moment_remedy))
if 16 in hemi:
    page.step("remedy: hemisphere 16 x 16")
    remedy = hemisphere(16, "hemi-16-remedy", *overrides(("material.law", "svk-decoupled-thickness")))
    rows.append(["Sze 3.4 hemisphere 16 × 16, full load: u_out, u_in",
                 *("%.4f, %.4f" % u_out_in(r.last()) for r in (hemi[16], remedy)),
                 "%.1f %.1f" % (hemi[16]["wall_seconds"], remedy["wall_seconds"])])
pendulum = {}
for law in LAWS:
    page.step(f"remedy: pendulum, {law}")
    pendulum[law] = page.run("scenes/pendulum-1element.json", work / f"remedy-pendulum-{law}",
                             *overrides(("material.law", law)))
a, b = (np.array(r.csv("points")[1:], dtype=float) for r in pendulum.values())
apart = np.sqrt(((a[:, 1:4] - b[:, 1:4]) ** 2).sum(axis=1))
most = int(np.argmax(apart))  # the first of the largest, as a strict > keeps it
rows.append(["pendulum-1element, 2 s: H_z at t = 2 s (max distance between the two H paths: "
             "%.4f m at t = %s s)" % (apart[most], pendulum["svk"].csv("points")[1 + most][0]),
             "%.4f" % a[-1, 3], "%.4f" % b[-1, 3], " " + " ".join("%.2f" % r["wall_seconds"] for r in pendulum.values())])
page.write("locking-remedy.md", table(["case", "svk", "svk-decoupled-thickness", "wall [s] svk, remedy"], rows))

# The roll-up of Sze 3.2 as a movie and one picture (at 3/4 of the load).
page.step("sze 3.2 movie")
render = ["render", "scenes/sze-cantilever-moment.json", "--size", "960x540", "--field", "displacement"]
page.ancf_out(*render, "--movie", out / "sze-moment-rollup.mp4")
page.ancf_out(*render, "--png", out / "sze-moment-rollup.png", "--time", 0.75)

if os.path.abspath(out) == os.path.abspath("docs/verification"):
    page.fill("docs/verification.md")
page.done(f"tables and plots in {out}")
