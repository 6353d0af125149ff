"""The shell benchmarks of scripts/shells.py
(docs/verification.md#shell-benchmarks-issue-20-sze-35-36-and-the-macnealharder-obstacle-course):
the shipped twisted beam is the helicoid the script meshes, and its linear tip deflections agree
with the closed form of the naturally twisted Euler-Bernoulli cantilever."""
import json
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

import shells  # noqa: E402


def test_shipped_twisted_beam_is_the_helicoid_of_the_script():
    with open(os.path.join(ROOT, "scenes", "macneal-twisted-beam.json")) as f:
        shipped = json.load(f)
    assert shipped == json.loads(json.dumps(shells.twisted_beam_scene(12, 2)))
    # Every node on the helicoid, r_z its unit normal: x, s from the node's place.
    for node in shipped["mesh"]["nodes"]:
        r, rx, ry, rz = (node[3 * k:3 * k + 3] for k in range(4))
        t = shells.math.pi / 2 * r[0] / shells.TWIST_L
        assert ry == pytest.approx([0, shells.math.cos(t), shells.math.sin(t)], abs=1e-15)
        assert sum(a * b for a, b in zip(rx, ry)) == pytest.approx(0, abs=1e-15)
        assert sum(a * a for a in rz) == pytest.approx(1, rel=1e-15)


@pytest.mark.parametrize("direction", ["in-plane", "out-of-plane"])
def test_twisted_beam_deflection_is_the_twisted_cantilevers(direction):
    # 12 x 2 "ans" elements at 1e-3 of the unit tip shear (linear), against P L^3/E (c/I1 + s/I2):
    # the closed form leaves out transverse shear (about 1 % here) and the twist's coupling,
    # hence 2 %; a load in the wrong direction or a misplaced clamp is off by a factor of 3.
    bench = next(b for b in shells.benchmarks() if b.name == "macneal-twisted-beam-" + direction)
    run = shells.run_one(bench, (12, 2), "ans", shells.LAW)
    assert run["status"] == "completed"
    (u,) = shells.final(run)
    assert u == pytest.approx(shells.twisted_beam_closed_form(direction), rel=0.02)
