#!/usr/bin/env python3
"""Sze, Liu & Lo (2004) 3.5, the pull-out of an open-ended cylinder, traced by arc length
(docs/verification.md, "Sze 3.5 traced by arc length"):

  python3 scripts/pullout_arclength.py [--mesh 8x6] [--steps 200] [--ancf build/app/ancf] [--out DIR]

Runs scenes/sze-cylinder-pullout.json with element.formulation = "ans",
analysis.continuation = "arc-length" (analysis.steps = STEPS: the first arc length is the
linear increment of 1/STEPS of the load, and no step takes more than about 1/STEPS of it) and
with load control (the scene's 40 load steps), then writes into OUT (default docs/verification)
sze-pullout-arclength-NXxNY.csv (P and the radial displacements u_r at A, B, C of every
converged point), its PNG by `ancf plot`, the snap (-snap.csv/.png: P against u_r at A), and prints the
limit load, the fall after it, and the largest difference of u_r between the two paths at
load control's levels (the arc-length path interpolated linearly in P on its rising stretches).
"""
import argparse
import csv
import os
import subprocess
import sys

P_MAX, R = 40000.0, 4.953


def run(ancf, mesh, sets, out):
    nx, ny = mesh.split("x")
    cmd = [ancf, "run", "scenes/sze-cylinder-pullout.json", "--quiet", "--out", out,
           "--set", "mesh.nx=" + nx, "--set", "mesh.ny=" + ny, "--set", "element.formulation=ans"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    rows = []
    with open(os.path.join(out, "points.csv")) as f:
        for r in csv.DictReader(f):
            rows.append((float(r["t"]) * P_MAX, float(r["A_x"]) - R, float(r["B_x"]) - R, float(r["C_y"]) - R))
    return rows


def write(path, rows):
    with open(path, "w") as f:
        f.write("P,u_r A,u_r B,u_r C\n")
        for r in rows:
            f.write(",".join("%.8g" % v for v in r) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mesh", default="8x6")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--ancf", default="build/app/ancf")
    ap.add_argument("--out", default="docs/verification")
    a = ap.parse_args()
    work = os.path.join("out", "pullout-arclength-" + a.mesh)
    al = run(a.ancf, a.mesh, ["analysis.continuation=arc-length", "analysis.steps=%d" % a.steps], work + "-al")
    lc = run(a.ancf, a.mesh, [], work + "-lc")
    base = os.path.join(a.out, "sze-pullout-arclength-" + a.mesh)
    write(base + ".csv", al)
    k = next(i for i in range(1, len(al) - 1) if al[i][0] > al[i - 1][0] and al[i][0] > al[i + 1][0])
    kmin = min(range(k, len(al)), key=lambda i: al[i][0] if al[i][0] < al[k][0] else float("inf"))
    # The snap: P against u_r at A (which grows all along the path), from 5 % below the limit load.
    lo = al[k][0] * 0.95
    with open(base + "-snap.csv", "w") as f:
        f.write("u_r A,P\n")
        for r in al[1:]:
            if r[0] >= lo and r[1] <= al[kmin][1] + 2 * (al[kmin][1] - al[k][1]) + 0.05:
                f.write("%.8g,%.8g\n" % (r[1], r[0]))
    title = "Sze 3.5, %s ans, arc length (%d points)" % (a.mesh.replace("x", " x "), len(al))
    for suffix, t, x, y in (("", title, "P", "u_r"), ("-snap", title + ": the snap", "u_r at A", "P")):
        subprocess.run([a.ancf, "plot", base + suffix + ".csv", "--png", base + suffix + ".png", "--title", t,
                        "--xlabel", x, "--ylabel", y], check=True)
    # Load control's levels against the arc-length path (its rising stretches, interpolated in P).
    worst = 0.0
    for p, *u in lc[1:]:
        for i in range(1, len(al)):
            p0, p1 = al[i - 1][0], al[i][0]
            if p0 < p <= p1 and not (i - 1 <= kmin and i >= k):  # not across the snap's fold
                f = (p - p0) / (p1 - p0)
                worst = max(worst, max(abs((1 - f) * al[i - 1][j + 1] + f * al[i][j + 1] - u[j]) for j in range(3)))
    jump = max(range(1, len(lc)), key=lambda i: lc[i][3] - lc[i - 1][3])  # C falls back the most
    print("limit point: P = %.1f (tau %.5f), u_r A, B, C = %.4f, %.4f, %.4f" % ((al[k][0], al[k][0] / P_MAX) + al[k][1:]))
    print("lowest P after it: %.1f (tau %.5f), u_r A, B, C = %.4f, %.4f, %.4f"
          % ((al[kmin][0], al[kmin][0] / P_MAX) + al[kmin][1:]))
    print("load control's jump: P = %.0f -> %.0f, u_r A %.4f -> %.4f, C %.4f -> %.4f"
          % (lc[jump - 1][0], lc[jump][0], lc[jump - 1][1], lc[jump][1], lc[jump - 1][3], lc[jump][3]))
    print("at P_max: arc length u_r A, B, C = %.4f, %.4f, %.4f; load control %.4f, %.4f, %.4f"
          % (al[-1][1:] + lc[-1][1:]))
    print("largest |u_r| difference at load control's levels: %.2g" % worst)


if __name__ == "__main__":
    sys.exit(main())
