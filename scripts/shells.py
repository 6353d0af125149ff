#!/usr/bin/env python3
"""Shell benchmarks of issue 20, per element formulation and mesh
(docs/verification.md#shell-benchmarks-issue-20-sze-35-36-and-the-macnealharder-obstacle-course):

  PYTHONPATH=build/python python3 scripts/shells.py [--full] [--only NAME,...] [--out DIR] [--no-docs]
      [--variants LABEL,...] [--meshes 24x24,...] [--from-csv DIR] [--write-scenes]

(python3 with NumPy and matplotlib: Debian's, which scripts/setup.sh installs.) --variants and
--meshes run a part of a refinement; --from-csv DIR writes the tables, plots and docs again from
DIR/NAME.csv of earlier runs (rows of several runs may be concatenated into one file).

Sze, Liu & Lo (2004) 3.5 (pull-out of an open-ended cylinder) and 3.6 (pinched cylinder with
rigid diaphragms), geometrically nonlinear, and the linear MacNeal & Harder (1985) obstacle
course: the Scordelis-Lo roof, the pinched cylinder with diaphragms, the pinched hemisphere
with an 18 degree hole and the twisted beam. Every choice of `element.formulation` that the
built ancf offers (read from `ancf schema`) runs side by side with the same material law
(`svk-decoupled-thickness`, Kirchhoff's bending stiffness), and the plain element of the paper
(formulation "paper", law "svk") beside them. Writes into OUT (default docs/verification/shells)
NAME.md (the table), NAME.csv (every run) and NAME.png (the convergence with the mesh; the
nonlinear ones also NAME-curve.csv/.png, the load-displacement curves on the finest mesh), and
fills the blocks between `<!-- shells NAME -->` and `<!-- shells end -->` in
docs/verification.md (unless --no-docs or another OUT).

The default (CI) mode runs coarse meshes only (under 4 minutes on the 2-core development
machine); --full runs the refinements. Linear cases run one static load step at 1e-3 of the
published load and report u / 1e-3: the element is geometrically exact, and at that load the
nonlinear part of the answer is about 1e-3 of it or less (the linear answer, to that digit).
Nothing here is tuned to a published value: those are listed beside the results with their
source, only for the reader.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

try:
    import ancf
except ImportError:  # not on PYTHONPATH: the build tree's package
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))
    import ancf

SCENES = os.path.join(ROOT, "scenes")
LAW = "svk-decoupled-thickness"
LINEAR_SCALE = 1e-3
CI_STEPS = 20


# ---------------------------------------------------------------------------------------------
# The formulations the built ancf offers.


def formulations(ancf_exe=None):
    """The values of `element.formulation` in `ancf schema` (docs/scene-format.md), in order."""
    exe = ancf_exe or os.environ.get("ANCF") or os.environ.get("ANCF_EXE") or os.path.join(ROOT, "build", "app", "ancf")
    text = subprocess.run([exe, "schema"], check=True, capture_output=True, text=True).stdout
    for line in text.splitlines():
        if line.startswith("| `element.formulation` |"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            return re.findall(r'"([^"]+)"', cells[4])
    raise RuntimeError("`ancf schema` has no element.formulation row")


def variants(forms):
    """(label, formulation, law): each formulation with the Poisson remedy, then the plain element."""
    return [(f, f, LAW) for f in forms] + [("paper + svk", "paper", "svk")]


# ---------------------------------------------------------------------------------------------
# The twisted beam's helicoid (no mesh.kind for it: ancf.mesh.parametric, docs/python.md).

TWIST_L, TWIST_W, TWIST_H, TWIST_E, TWIST_NU = 12.0, 1.1, 0.32, 29e6, 0.22


def twisted_beam_mesh(nx, ny):
    """The helicoid r(x, s) = (x, s cos t, s sin t), t = (pi/2) x / L, s across the width: the
    root's width along y, the tip's along z; nx elements along, ny across, exact gradients."""
    k = math.pi / 2 / TWIST_L
    return ancf.mesh.parametric(
        lambda x, s: (x, s * math.cos(k * x), s * math.sin(k * x)),
        lambda x, s: (1.0, -s * k * math.sin(k * x), s * k * math.cos(k * x)),
        lambda x, s: (0.0, math.cos(k * x), math.sin(k * x)),
        (0.0, TWIST_L), (-TWIST_W / 2, TWIST_W / 2), nx, ny, TWIST_H, scale=(1.0, 1.0))


def twisted_beam_scene(nx, ny, direction="in-plane"):
    """The MacNeal-Harder twisted beam as a scene dict: root clamped (all 12 coordinates), a
    tip shear of 1 spread along the tip edge, in the tip's plane (z) or normal to it (y)."""
    force = [0.0, 0.0, 1.0 / TWIST_W] if direction == "in-plane" else [0.0, 1.0 / TWIST_W, 0.0]
    return {
        "version": 1,
        "name": "macneal-twisted-beam",
        "description": (
            "MacNeal & Harder (1985) linear test: the twisted beam, L = 12, width 1.1, h = 0.32, twisted "
            "90 degrees from root to tip, E = 29e6, nu = 0.22, clamped at the root x = 0 (all 12 coordinates), "
            "a tip shear P = 1 spread along the tip edge as a line force 1/1.1: in the tip's plane (along z, "
            "'in-plane', this file) or normal to it (along y, 'out-of-plane': loads[0].force = [0, 1/1.1, 0]). "
            "The helicoid r(x, s) = (x, s cos t, s sin t), t = (pi/2) x / L, has no mesh.kind: the nodes "
            "(12 x 2 elements, exact gradients) are written by `scripts/shells.py --write-scenes` with "
            "ancf.mesh.parametric. Tracked point T at the centre of the tip; the quantity is its displacement "
            "along the load."),
        "mesh": twisted_beam_mesh(nx, ny),
        "material": {"E": TWIST_E, "nu": TWIST_NU, "rho": 1.0, "law": LAW},
        "constraints": [{"where": {"x": 0}, "type": "clamp_normal"}],
        "loads": [{"kind": "line", "where": {"x": TWIST_L}, "force": force}],
        "analysis": {"kind": "static", "steps": 1, "newton_tol": 1e-10},
        "output": {"points": [{"name": "T", "at": [TWIST_L, 0, 0]}]},
    }


def twisted_beam_closed_form(direction):
    """Tip deflection of the naturally twisted Euler-Bernoulli cantilever under a tip load P = 1:
    P L^3 / E (c / I_thin + s / I_wide), c = int_0^1 (1 - u)^2 cos^2(pi u / 2) du = 1/6 + 1/pi^2,
    s = 1/3 - c, for the load along the tip's width (in-plane; along y: c and s swapped)."""
    c = 1 / 6 + 1 / math.pi ** 2
    s = 1 / 3 - c
    i_thin, i_wide = TWIST_W * TWIST_H ** 3 / 12, TWIST_H * TWIST_W ** 3 / 12
    if direction != "in-plane":
        c, s = s, c
    return TWIST_L ** 3 / TWIST_E * (c / i_thin + s / i_wide)


def format_scene(d):
    """A scene dict as JSON in the layout of the shipped scenes: one key a line, arrays of
    objects one item a line (mesh nodes too)."""
    import json

    def dump(v):
        return json.dumps(v, separators=(", ", ": "))

    lines = ["{"]
    for k, (key, v) in enumerate(d.items()):
        end = "," if k < len(d) - 1 else ""
        if key == "mesh" and v.get("kind") == "nodes":
            lines.append('  "mesh": {')
            lines.append(f'    "kind": "nodes", "thickness": {dump(v["thickness"])},')
            for name in ("nodes", "elements"):
                lines.append(f'    "{name}": [')
                lines += [f"      {dump(x)}" + ("," if i < len(v[name]) - 1 else "") for i, x in enumerate(v[name])]
                lines.append("    ]" + ("," if name == "nodes" else ""))
            lines.append("  }" + end)
        elif isinstance(v, list) and len(v) > 1 and isinstance(v[0], dict):
            lines.append(f'  "{key}": [')
            lines += [f"    {dump(x)}" + ("," if i < len(v) - 1 else "") for i, x in enumerate(v)]
            lines.append("  ]" + end)
        else:
            lines.append(f'  "{key}": {dump(v)}{end}')
    return "\n".join(lines + ["}"]) + "\n"


# ---------------------------------------------------------------------------------------------
# The benchmarks.


class Benchmark:
    """name (the scene file and output names), title, meshes (CI, full), the scene on a mesh as
    (path or dict, overrides), the quantities [(label, f(points, reference points))], published
    values [(label, value, source)] and whether it is linear (one step at LINEAR_SCALE)."""

    def __init__(self, name, title, ci, full, scene, quantities, published=(), linear=True, curve_loads=(),
                 scale=LINEAR_SCALE):
        self.name, self.title, self.ci, self.full, self.scale = name, title, ci, full, scale
        self.scene, self.quantities, self.published = scene, quantities, list(published)
        self.linear, self.curve_loads = linear, curve_loads


def scene_file(name):
    return os.path.join(SCENES, name + ".json")


def square(n):
    return {"mesh.nx": n, "mesh.ny": n}


def linear_load(overrides, loads):
    """Scale the scene's loads to LINEAR_SCALE: loads = [(index, key, vector)]."""
    out = dict(overrides)
    for i, key, v in loads:
        out[f"loads[{i}].{key}"] = [LINEAR_SCALE * x for x in v]
    return out


def roof(n):
    return scene_file("macneal-scordelis-lo-roof"), linear_load(square(n), [(0, "g", [-1, 0, 0])])


def pinched_mh(n):
    # P = 1 itself is linear here (u = 6e-8 R); at 1e-3 of it Newton's relative residual stalls
    # at roundoff on the finer meshes.
    return scene_file("macneal-pinched-cylinder"), square(n)


def hemisphere_mh(n):
    o = square(n)
    o["loads[1].node"] = n
    return scene_file("macneal-hemisphere"), linear_load(o, [(0, "force", [1, 0, 0]), (1, "force", [0, -1, 0])])


def twisted(direction):
    def make(m):
        d = twisted_beam_scene(m[0], m[1], direction)
        d["loads"][0]["force"] = [LINEAR_SCALE * x for x in d["loads"][0]["force"]]
        return d, {}
    return make


def pullout(m):
    return scene_file("sze-cylinder-pullout"), {"mesh.nx": m[0], "mesh.ny": m[1]}


def pinched_sze(m):
    return scene_file("sze-pinched-cylinder"), {"mesh.nx": m[0], "mesh.ny": m[1]}


def disp(point, axis, sign=1.0, scale=1.0):
    """The displacement of a tracked point along an axis (x, y, z = 0, 1, 2), times sign / scale."""
    return lambda p, p0: sign * (p[point][axis] - p0[point][axis]) / scale


def benchmarks():
    s = LINEAR_SCALE
    return [
        Benchmark("macneal-scordelis-lo-roof", "Scordelis–Lo roof (MacNeal & Harder 1985)",
                  [4, 8], [4, 8, 16, 32], roof, [("−u_vert at the free edge's mid-side", disp("M", 0, -1, s))],
                  [("−u_vert", 0.3024, "MacNeal & Harder 1985 (0.3086 also quoted)")]),
        Benchmark("macneal-pinched-cylinder", "Pinched cylinder with diaphragms (MacNeal & Harder 1985)",
                  [4, 8], [4, 8, 16, 32, 64], pinched_mh, [("−u_r under the load", disp("A", 0, -1))],
                  [("−u_r", 1.8248e-5, "MacNeal & Harder 1985")], scale=1.0),
        Benchmark("macneal-hemisphere", "Pinched hemisphere with an 18° hole (MacNeal & Harder 1985)",
                  [4, 8], [4, 8, 16, 32], hemisphere_mh,
                  [("u_out along +x", disp("P_out", 0, 1, s)), ("u_in along −y", disp("P_in", 1, -1, s))],
                  [("u_out, u_in", 0.094, "MacNeal & Harder 1985 (0.0924 also quoted)")]),
        Benchmark("macneal-twisted-beam-in-plane", "Twisted beam, in-plane tip shear (MacNeal & Harder 1985)",
                  [(12, 2)], [(6, 1), (12, 2), (24, 4), (48, 8)], twisted("in-plane"),
                  [("u_z at the tip", disp("T", 2, 1, s))],
                  [("u_z", 5.424e-3, "MacNeal & Harder 1985"),
                   ("u_z", twisted_beam_closed_form("in-plane"), "twisted Euler–Bernoulli beam, closed form")]),
        Benchmark("macneal-twisted-beam-out-of-plane", "Twisted beam, out-of-plane tip shear (MacNeal & Harder 1985)",
                  [(12, 2)], [(6, 1), (12, 2), (24, 4), (48, 8)], twisted("out-of-plane"),
                  [("u_y at the tip", disp("T", 1, 1, s))],
                  [("u_y", 1.754e-3, "MacNeal & Harder 1985"),
                   ("u_y", twisted_beam_closed_form("out-of-plane"), "twisted Euler–Bernoulli beam, closed form")]),
        Benchmark("sze-cylinder-pullout", "Sze 3.5: pull-out of an open-ended cylinder",
                  [(8, 6)], [(8, 6), (16, 12), (24, 18)], pullout,
                  [("u_r,A", disp("A", 0)), ("u_r,B", disp("B", 0)), ("u_r,C", disp("C", 1))],
                  linear=False, curve_loads=(0.25, 0.5, 0.75, 1.0)),
        Benchmark("sze-pinched-cylinder", "Sze 3.6: pinched cylinder with rigid diaphragms",
                  [(6, 6)], [(8, 8), (16, 16), (24, 24)], pinched_sze,
                  [("−u_r,A", disp("A", 0, -1)), ("u_r,B", disp("B", 1))],
                  linear=False, curve_loads=(0.25, 0.5, 0.75, 1.0)),
    ]


def mesh_label(m):
    return f"{m} × {m}" if isinstance(m, int) else f"{m[0]} × {m[1]}"


def mesh_size(m):
    """Elements along the first direction (the convergence plot's abscissa)."""
    return m if isinstance(m, int) else m[0]


# ---------------------------------------------------------------------------------------------
# Running.


def run_one(bench, mesh, formulation, law, extra=None):
    """One run: {'status', 'curve': [(tau, q1, q2, ...)], 'newton', 'wall', 'elements'}; extra:
    more overrides (scene files only)."""
    source, overrides = bench.scene(mesh)
    overrides = dict(overrides, **{"element.formulation": formulation, "material.law": law}, **(extra or {}))
    if isinstance(source, dict):
        source = dict(source)
        source["element"] = {"formulation": formulation}
        source["material"] = dict(source["material"], law=law)
        scene = ancf.load_scene(source)
    else:
        scene = ancf.load_scene(source, overrides)
    sim = ancf.Simulation(scene)
    p0 = sim.points()
    start = time.perf_counter()
    curve = []
    try:
        more = True
        while more:
            more = sim.advance()  # False once the run has ended (after its last step, too)
            if not curve or sim.t > curve[-1][0]:
                p = sim.points()
                curve.append((sim.t, *[f(p, p0) for _, f in bench.quantities]))
    except RuntimeError as e:  # a failed step: keep what was reached
        print(f"  {bench.name} {mesh_label(mesh)} {formulation}/{law}: {e}", file=sys.stderr)
    summary = sim.summary()
    return {"status": summary.get("status", "?"), "curve": [c for c in curve if c[0] > 0],
            "newton": summary.get("newton_iterations", 0), "wall": time.perf_counter() - start,
            "elements": scene.n_elements}


def final(run):
    """The quantities at the full load, or None where the run did not reach it."""
    if run["curve"] and abs(run["curve"][-1][0] - 1.0) < 1e-12:
        return run["curve"][-1][1:]
    return None


def at_load(run, tau):
    """The quantities at load level tau, linear between the load steps; None past the last."""
    c = np.array(run["curve"]) if run["curve"] else np.zeros((0, 1))
    if len(c) == 0 or c[-1, 0] < tau - 1e-12:
        return None
    c = np.vstack([np.zeros((1, c.shape[1])), c])
    return [float(np.interp(tau, c[:, 0], c[:, k])) for k in range(1, c.shape[1])]


def fmt(x):
    if x is None:
        return "—"
    return f"{x:.4e}" if abs(x) < 1e-2 else f"{x:.5g}"


# ---------------------------------------------------------------------------------------------
# Tables and plots.


def write_outputs(bench, meshes, vs, runs, out):
    """NAME.csv, NAME.md, NAME.png (and the curves of the nonlinear ones)."""
    qlabels = [q for q, _ in bench.quantities]
    for m in meshes:  # a variant left out on a mesh (--variants) shows as "not run"
        for label, _, _ in vs:
            runs.setdefault((mesh_label(m), label),
                            {"status": "not run", "curve": [], "newton": 0, "wall": 0.0, "elements": 0})
    with open(os.path.join(out, bench.name + ".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["mesh", "elements", "variant", "formulation", "law", "status", "load", *qlabels,
                    "newton_iterations", "wall_s"])
        for m in meshes:
            for label, form, law in vs:
                r = runs[(mesh_label(m), label)]
                rows = r["curve"] if not bench.linear else r["curve"][-1:]
                for c in rows:
                    w.writerow([mesh_label(m), r["elements"], label, form, law, r["status"], f"{c[0]:.6g}",
                                *[f"{x:.10g}" for x in c[1:]], r["newton"], f"{r['wall']:.2f}"])
    lines = []
    if bench.linear:
        head = ["mesh"] + [f"{label}: {q}" if len(qlabels) > 1 else label for label, _, _ in vs for q in qlabels]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for m in meshes:
            cells = [mesh_label(m)]
            for label, _, _ in vs:
                v = final(runs[(mesh_label(m), label)])
                cells += [fmt(x) for x in (v if v is not None else [None] * len(qlabels))]
            lines.append("| " + " | ".join(cells) + " |")
        unit = (" (one load step at the published load)" if bench.scale == 1 else
                f" (one load step at {bench.scale:g} of the published load, divided by {bench.scale:g})")
        lines.append("")
        lines.append(f"Quantities: {', '.join(qlabels)}{unit}. Published, for the reader only (nothing is tuned to it):")
        lines += [f"{q} = {fmt(v)} ({src})." for q, v, src in bench.published]
    else:
        head = ["mesh", "variant"] + [f"P/P_max = {t:g}: " + ", ".join(qlabels) for t in bench.curve_loads] + [
            "Newton iterations", "wall [s]", "status"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for m in meshes:
            for label, _, _ in vs:
                r = runs[(mesh_label(m), label)]
                cells = [mesh_label(m), label]
                for t in bench.curve_loads:
                    v = at_load(r, t)
                    cells.append(", ".join(fmt(x) for x in v) if v is not None else "—")
                cells += [str(r["newton"]), f"{r['wall']:.1f}", r["status"]]
                lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Wall time of each run [s]: " + "; ".join(
        f"{mesh_label(m)} " + ", ".join(f"{label} {runs[(mesh_label(m), label)]['wall']:.1f}" for label, _, _ in vs
                                        if runs[(mesh_label(m), label)]["status"] != "not run")
        for m in meshes) + ".")
    with open(os.path.join(out, bench.name + ".md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    plot(bench, meshes, vs, runs, out)


def plot(bench, meshes, vs, runs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    qlabels = [q for q, _ in bench.quantities]
    fig, axes = plt.subplots(1, len(qlabels), figsize=(6.5 * len(qlabels), 4.5), squeeze=False)
    for k, ax in enumerate(axes[0]):
        for j, (label, _, _) in enumerate(vs):  # marker and line style per variant: coinciding ones stay visible
            xs, ys = [], []
            for m in meshes:
                v = final(runs[(mesh_label(m), label)])
                if v is not None:
                    xs.append(mesh_size(m))
                    ys.append(v[k])
            ax.plot(xs, ys, ["-", "--", "-.", ":"][j % 4], marker="osD^v"[j % 5], ms=7 - 1.2 * (j % 4),
                    mfc="none" if j % 2 else None, label=label)
        if bench.linear:
            for (q, v, src), ls in zip(bench.published, ["--", ":", "-."]):
                ax.axhline(v, ls=ls, lw=0.8, color="grey", label=src.split(" (")[0] + f" ({q}, for the reader)")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("elements along the first mesh direction")
        ax.set_title(qlabels[k] + ("" if bench.linear else " at P_max"), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(bench.title, fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(out, bench.name + ".png"), dpi=90)
    plt.close(fig)
    if bench.linear:
        return
    # The load-displacement curves on the finest mesh, every variant.
    m = meshes[-1]
    with open(os.path.join(out, bench.name + "-curve.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "P/P_max", *qlabels])
        for label, _, _ in vs:
            for c in runs[(mesh_label(m), label)]["curve"]:
                w.writerow([label, f"{c[0]:.6g}", *[f"{x:.8g}" for x in c[1:]]])
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for j, (label, _, _) in enumerate(vs):  # a colour per variant, a line style per quantity
        c = np.array(runs[(mesh_label(m), label)]["curve"])
        for k, q in enumerate(qlabels):
            if len(c):
                ax.plot(np.r_[0, c[:, 1 + k]], np.r_[0, c[:, 0]], ["-", "--", ":"][k % 3], color=f"C{j}",
                        label=f"{label}: {q}")
    ax.set_xlabel("displacement")
    ax.set_ylabel("P / P_max")
    ax.set_title(f"{bench.title}, {mesh_label(m)}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, bench.name + "-curve.png"), dpi=90)
    plt.close(fig)


def load_runs(bench, path):
    """The meshes and runs of bench from its NAME.csv (as write_outputs wrote it)."""
    meshes, runs = [], {}
    labels = {mesh_label(m): m for m in bench.full + bench.ci}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            m = labels[row["mesh"]]
            if m not in meshes:
                meshes.append(m)
            r = runs.setdefault((row["mesh"], row["variant"]), {
                "status": row["status"], "curve": [], "newton": int(row["newton_iterations"]),
                "wall": float(row["wall_s"]), "elements": int(row["elements"])})
            r["curve"].append((float(row["load"]), *[float(row[q]) for q, _ in bench.quantities]))
    return meshes, runs


def fill_docs(names, out, note):
    """Replace the blocks `<!-- shells NAME -->` ... `<!-- shells end -->` of docs/verification.md."""
    path = os.path.join(ROOT, "docs", "verification.md")
    text = open(path).read()
    for name in names:
        table = open(os.path.join(out, name + ".md")).read().rstrip("\n")
        pattern = re.compile(r"(<!-- shells " + re.escape(name) + r" -->\n).*?(<!-- shells end -->)", re.S)
        if not pattern.search(text):
            print(f"shells: docs/verification.md has no block for {name}", file=sys.stderr)
            continue
        text = pattern.sub(lambda mo: mo.group(1) + table + "\n" + note + "\n" + mo.group(2), text)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--full", action="store_true", help="run the mesh refinements (default: coarse meshes, CI)")
    ap.add_argument("--only", default="", help="comma-separated benchmark names")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "verification", "shells"))
    ap.add_argument("--no-docs", action="store_true", help="do not fill docs/verification.md")
    ap.add_argument("--variants", default="", help="comma-separated variants to run (default all), e.g. ans")
    ap.add_argument("--meshes", default="", help="only these meshes of the list, e.g. 24x24")
    ap.add_argument("--from-csv", metavar="DIR", help="write the tables and plots from DIR/NAME.csv of earlier runs")
    ap.add_argument("--write-scenes", action="store_true", help="write scenes/macneal-twisted-beam.json and stop")
    args = ap.parse_args()
    if args.write_scenes:
        with open(scene_file("macneal-twisted-beam"), "w") as f:
            f.write(format_scene(twisted_beam_scene(12, 2)))
        return 0
    os.makedirs(args.out, exist_ok=True)
    vs = variants(formulations())
    chosen = [b for b in benchmarks() if not args.only or b.name in args.only.split(",")]
    start = time.perf_counter()
    if args.from_csv:  # tables and plots again from the CSV of earlier runs, nothing run
        for bench in chosen:
            meshes, runs = load_runs(bench, os.path.join(args.from_csv, bench.name + ".csv"))
            kept = [v for v in vs if any((mesh_label(m), v[0]) in runs for m in meshes)]
            write_outputs(bench, meshes, kept, runs, args.out)
    names = [b.name for b in chosen]
    for bench in [] if args.from_csv else chosen:
        meshes = bench.full if args.full else bench.ci
        if args.meshes:
            meshes = [m for m in meshes if mesh_label(m).replace(" × ", "x") in args.meshes.split(",")]
        # CI: the nonlinear ones in 20 load steps instead of the scene's 40.
        extra = {} if args.full or bench.linear else {"analysis.steps": CI_STEPS}
        runs = {}
        for k, m in enumerate(meshes):
            for label, form, law in vs:
                if args.variants and label not in args.variants.split(","):
                    continue
                print(f"shells: {bench.name} {mesh_label(m)} {label}", file=sys.stderr, flush=True)
                runs[(mesh_label(m), label)] = run_one(bench, m, form, law, extra)
            write_outputs(bench, meshes[:k + 1], vs, runs, args.out)  # after each mesh: a long run keeps its coarse ones
    wall = time.perf_counter() - start
    print(f"shells: {len(names)} benchmarks in {wall:.0f} s, tables and plots in {args.out}", file=sys.stderr)
    default_out = os.path.abspath(args.out) == os.path.join(ROOT, "docs", "verification", "shells")
    if not args.no_docs and default_out:
        how = ("the refinements" if args.full else "the coarse CI meshes") + f", variants {', '.join(v[0] for v in vs)}"
        note = (f"\n(Tables from {'earlier runs (--from-csv)' if args.from_csv else how}: `scripts/shells.py"
                f"{' --full' if args.full else ''}`{'' if args.from_csv else f'; {wall:.0f} s for {len(names)} benchmarks'}.)")
        fill_docs(names, args.out, note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
