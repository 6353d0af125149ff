"""Simulation.bodies() and Simulation.joints() (docs/python.md) on the rigid pendulum
(scenes/rigid-pendulum.json): the release's joint reaction against the closed form, the body's
kinematics against the rigid rotation about the pivot, and both against the CLI's bodies.csv
and joints.csv rows at the same t."""
import math
import os
import subprocess

import numpy as np
import pytest

import ancf

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PENDULUM = os.path.join(ROOT, "scenes", "rigid-pendulum.json")
M, D, I_C, G = 1.0, 1.0, 0.02, 9.81  # the scene's mass, pivot distance, inertia about the centre, gravity


def ancf_cli():
    exe = os.environ.get("ANCF_EXE", os.path.join(ROOT, "build", "app", "ancf"))
    if not os.path.exists(exe):
        pytest.skip("the ancf executable is not built")
    return exe


def csv_rows(path):
    lines = open(path).read().split("\n")
    header = lines[0].split(",")
    return [dict(zip(header, map(float, line.split(",")))) for line in lines[1:] if line]


def test_release_reaction_is_the_closed_form():
    # Released from rest level with the pivot: angular acceleration α = m g d / I_O, so the
    # pivot holds up m (g − α d) and pushes nothing sideways.
    sim = ancf.Simulation(ancf.load_scene(PENDULUM, {"analysis.t_end": 0.01}))
    sim.advance()  # the start: t = 0 with its multipliers
    assert sim.t == 0
    pivot = sim.joints()["pivot"]
    alpha = M * G * D / (I_C + M * D * D)
    assert pivot["force"] == pytest.approx([0, 0, M * (G - alpha * D)], abs=1e-9)
    assert pivot["moment"] == pytest.approx([0, 0, 0], abs=1e-9)
    bob = sim.bodies()["bob"]
    assert set(bob) == {"position", "orientation", "velocity", "angular_velocity"}
    assert [bob[k].shape for k in ("position", "orientation", "velocity", "angular_velocity")] == [(3,), (4,), (3,), (3,)]
    assert list(bob["position"]) == [1.0, 0.0, 0.0]
    assert list(bob["orientation"]) == [1.0, 0.0, 0.0, 0.0]


def test_bodies_and_joints_are_the_csv_rows_and_a_rotation_about_the_pivot(tmp_path):
    sets = {"analysis.t_end": 0.3}
    args = [a for k, v in sets.items() for a in ("--set", k + "=" + str(v))]
    subprocess.run([ancf_cli(), "run", PENDULUM, "--out", str(tmp_path), *args], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    body_row, joint_row = csv_rows(tmp_path / "bodies.csv")[-1], csv_rows(tmp_path / "joints.csv")[-1]
    sim = ancf.Simulation(ancf.load_scene(PENDULUM, sets))
    sim.run()
    assert body_row["t"] == joint_row["t"] == sim.t == 0.3
    bob, pivot = sim.bodies()["bob"], sim.joints()["pivot"]
    assert list(bob["position"]) == [body_row["bob_" + c] for c in "xyz"]
    assert list(bob["orientation"]) == [body_row["bob_q" + c] for c in "wxyz"]
    assert list(bob["angular_velocity"]) == [body_row["bob_w" + c] for c in "xyz"]
    assert list(pivot["force"]) == [joint_row["pivot_f" + c] for c in "xyz"]
    assert list(pivot["moment"]) == [joint_row["pivot_m" + c] for c in "xyz"]
    # A rotation by θ about +y through the pivot: centre at D (cos θ, 0, −sin θ), the
    # quaternion (cos θ/2, 0, sin θ/2, 0), v = ω × r, ω along y.
    r, w, q = bob["position"], bob["angular_velocity"], bob["orientation"]
    theta = math.atan2(-r[2], r[0])
    assert 0.1 < theta < math.pi / 2  # it has swung down
    assert r == pytest.approx([D * math.cos(theta), 0, -D * math.sin(theta)], abs=1e-9)
    assert q == pytest.approx([math.cos(theta / 2), 0, math.sin(theta / 2), 0], abs=1e-9)
    assert w[0] == pytest.approx(0, abs=1e-9) and w[2] == pytest.approx(0, abs=1e-9) and w[1] > 0
    # The index-3 scheme holds the joint at the position level only: the velocities meet
    # v = ω × r to its error, O(h²) (6e-6 at dt = 1 ms).
    assert bob["velocity"] == pytest.approx(np.cross(w, r), abs=2e-5)
    assert np.linalg.norm(bob["velocity"]) > 1
    # Energy: ½ I_O ω² = m g d sin θ (the scheme keeps it to about 1e-7 here).
    assert 0.5 * (I_C + M * D * D) * w[1] ** 2 == pytest.approx(M * G * D * math.sin(theta), rel=1e-5)


def test_a_scene_without_bodies_has_empty_views():
    sim = ancf.Simulation(ancf.load_scene(os.path.join(ROOT, "scenes", "pendulum-1element.json"),
                                          {"analysis.t_end": 0.001}))
    sim.advance()
    assert sim.bodies() == {} and sim.joints() == {}


def test_render_png_draws_the_bodies_where_they_are():
    """The bob (a sphere of radius 0.35 at x = 1, released from there) fills the centre of a view
    of the box around its start at t = 0; after 0.5 s it has swung down and away, and the centre
    shows the background. With the bodies left out both pictures would be the same there."""
    import io

    import matplotlib.image

    scene = ancf.load_scene(PENDULUM)
    box = {"size": (200, 200), "camera": "top", "view": (0.7, 1.3, -0.3, 0.3, -0.3, 0.3)}

    def centre(source):
        return matplotlib.image.imread(io.BytesIO(ancf.render_png(source, **box)))[100, 100, :3]

    sim = ancf.Simulation(scene)
    at_start = centre(scene)
    assert np.array_equal(centre(sim), at_start)  # a fresh Simulation draws the same bodies
    while sim.t < 0.5 and sim.advance():
        pass
    assert sim.bodies()["bob"]["position"][2] < -0.5  # it has swung down
    assert np.abs(centre(sim) - at_start).max() > 0.1
