"""ancf.mesh.parametric (app/python/ancf/mesh.py) against the C++ kinds and closed forms: a
cylinder made with it has the nodes of mesh.kind "cylinder" and the same static answer."""
import math

import numpy as np
import pytest

import ancf

R, L, ANGLE, NX, NY, T = 2.0, 3.0, 90.0, 6, 3, 0.02


def cylinder_dict(mesh):
    return {
        "version": 1,
        "mesh": mesh,
        "material": {"E": 2e7, "nu": 0.3, "rho": 1000},
        "constraints": [{"where": {"z": 0}, "type": "clamp"}],
        "loads": [{"kind": "line", "where": {"z": L}, "force": [0, 0, -0.5]}],
        "analysis": {"kind": "static", "steps": 2},
        "output": {"points": [{"name": "P", "at": [R, 0, L]}]},
    }


def parametric_cylinder(scale=None):
    return ancf.mesh.parametric(
        lambda p, z: (R * math.cos(p), R * math.sin(p), z),
        lambda p, z: (-R * math.sin(p), R * math.cos(p), 0),
        lambda p, z: (0, 0, 1),
        (0, math.radians(ANGLE)), (0, L), NX, NY, T, scale)


def test_parametric_cylinder_equals_the_cylinder_kind():
    kind = {"kind": "cylinder", "radius": R, "length": L, "angle": ANGLE, "nx": NX, "ny": NY, "thickness": T}
    mesh = parametric_cylinder()
    assert mesh["kind"] == "nodes" and len(mesh["nodes"]) == (NX + 1) * (NY + 1) and len(mesh["elements"]) == NX * NY
    assert mesh["elements"][0]["a"] == pytest.approx(R * math.radians(ANGLE) / NX, rel=1e-15)  # the arc
    assert mesh["elements"][0]["b"] == pytest.approx(L / NY, rel=1e-15)
    assert mesh["elements"][NX + 1]["nodes"] == [NX + 2, NX + 3, 2 * NX + 4, 2 * NX + 3]
    a = ancf.Simulation(ancf.load_scene(cylinder_dict(kind)))
    b = ancf.Simulation(ancf.load_scene(cylinder_dict(mesh)))
    np.testing.assert_allclose(np.array(b.e), np.array(a.e), rtol=0, atol=1e-14 * R)
    # The same element sizes show in the answer: the static tip sag agrees to round-off.
    sa, sb = a.run(), b.run()
    assert sa["status"] == sb["status"] == "completed"
    np.testing.assert_allclose(b.points()["P"], a.points()["P"], rtol=0, atol=1e-10)
    assert a.points()["P"][2] < L - 1e-6  # it did sag


def test_nodes_lie_on_the_surface_with_unit_normals():
    mesh = parametric_cylinder(scale=(R, 1))
    for row in mesh["nodes"]:
        r, rx, ry, rz = (np.array(row[k:k + 3]) for k in (0, 3, 6, 9))
        assert math.hypot(r[0], r[1]) == pytest.approx(R, rel=1e-15)
        np.testing.assert_allclose(rz, [r[0] / R, r[1] / R, 0], atol=1e-15)  # outward e_r
        assert np.linalg.norm(rx) == pytest.approx(1, rel=1e-15) and rx @ ry == pytest.approx(0, abs=1e-15)


def test_bad_counts_ranges_and_singular_surfaces_raise():
    plane = (lambda u, v: (u, v, 0), lambda u, v: (1, 0, 0), lambda u, v: (0, 1, 0))
    with pytest.raises(ValueError, match="at least 1 x 1"):
        ancf.mesh.parametric(*plane, (0, 1), (0, 1), 0, 1, 0.01)
    with pytest.raises(ValueError, match="nonzero length"):
        ancf.mesh.parametric(*plane, (0, 0), (0, 1), 1, 1, 0.01)
    with pytest.raises(ValueError, match="singular"):
        ancf.mesh.parametric(plane[0], plane[1], plane[1], (0, 1), (0, 1), 1, 1, 0.01)
