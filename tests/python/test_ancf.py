"""The ancf Python package (docs/python.md) against independent truth: the one-element
pendulum's exact initial accelerations, the element's total mass, and the CLI's own results."""
import json
import os
import signal
import subprocess
import threading
import _thread
import time

import numpy as np
import pytest

import ancf

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PENDULUM = os.path.join(ROOT, "scenes", "pendulum-1element.json")
G = 9.81


def pendulum(t_end=0.01, **more):
    return ancf.load_scene(PENDULUM, {"analysis.t_end": t_end, **more})


def test_initial_accelerations_are_the_exact_ones():
    # docs/element.md: flat at rest under gravity, C falls at -(25/28) g, B and D at -(19/14) g.
    sim = ancf.Simulation(pendulum())
    assert sim.advance()
    assert sim.t == 0.0
    B, C, D = 1, 3, 2  # grid nodes: A (0,0), B (a,0), D (0,b), C (a,b)
    assert sim.a[C, 2] == pytest.approx(-25 / 28 * G, rel=1e-12)
    assert sim.a[B, 2] == pytest.approx(-19 / 14 * G, rel=1e-12)
    assert sim.a[D, 2] == pytest.approx(-19 / 14 * G, rel=1e-12)
    assert np.all(np.abs(sim.a[:, 0:2]) < 1e-10)


def test_views_are_live_read_only_and_shaped_by_node():
    sim = ancf.Simulation(pendulum())
    e, v = sim.e, sim.v
    assert e.shape == (4, 12) and v.shape == (4, 12) and sim.a.shape == (4, 12)
    assert list(e[3, 0:3]) == [0.3, 0.3, 0.0]  # node C's r in the reference
    with pytest.raises(ValueError):
        e[0, 0] = 1.0
    for _ in range(5):
        sim.advance()
    assert np.shares_memory(e, sim.e)
    assert e[3, 2] < 0 and v[3, 2] < 0  # the free corner has fallen, seen through the old views
    assert np.array_equal(e, sim.e) and np.array_equal(v, sim.v)


def test_restore_continues_bit_for_bit():
    whole = ancf.Simulation(pendulum(0.05))
    whole.run()
    first = ancf.Simulation(pendulum(0.05))
    for _ in range(37):
        first.advance()
    saved = first.state()
    first.run()  # moves on past the saved state
    resumed = ancf.Simulation(pendulum(0.05))
    resumed.restore(saved)
    assert resumed.t == saved.t
    summary = resumed.run()
    assert summary["status"] == "completed"
    assert np.array_equal(resumed.e, whole.e)
    assert np.array_equal(resumed.v, whole.v)
    assert np.array_equal(resumed.points()["H"], whole.points()["H"])


def test_scene_error_lists_problems_with_paths_and_did_you_mean():
    with pytest.raises(ancf.SceneError) as err:
        pendulum(**{"analysis.dtt": 1e-3})
    assert isinstance(err.value, ValueError)
    assert err.value.problems == [("analysis.dtt", 'unknown key; did you mean "dt"?')]
    assert str(err.value).startswith(PENDULUM + ": 1 problem")
    scene = pendulum().to_dict()
    scene["material"]["E"] = -1.0
    with pytest.raises(ancf.SceneError) as err:
        ancf.load_scene(scene)
    assert [p for p, _ in err.value.problems] == ["material.E"]


def test_to_dict_and_save_round_trip(tmp_path):
    scene = pendulum(0.02)
    d = scene.to_dict()
    assert d["analysis"]["t_end"] == 0.02 and d["name"] == "pendulum-1element"
    scene.save(str(tmp_path / "copy.json"))
    assert ancf.load_scene(str(tmp_path / "copy.json")).to_dict() == d
    assert ancf.load_scene(d).to_dict() == d


def test_run_summary_and_observers():
    sim = ancf.Simulation(pendulum(0.02))
    rows, steps = [], []
    sim.on_output(lambda s, row: rows.append((row["t"], s.e[3, 2])))
    sim.on_step(lambda s: steps.append(s.t))
    summary = sim.run()
    assert summary == sim.summary() | {"wall_seconds": summary["wall_seconds"]}
    assert summary["status"] == "completed" and summary["steps"] == 40
    assert summary["t_reached"] == pytest.approx(0.02)
    assert steps == pytest.approx([0.0005 * (k + 1) for k in range(40)])  # after each accepted step
    assert [t for t, _ in rows] == pytest.approx([0.0, 0.005, 0.01, 0.015, 0.02])
    assert rows[-1][1] == sim.e[3, 2]
    assert not sim.advance()


def test_advance_to_next_output():
    sim = ancf.Simulation(pendulum(0.02))
    times = []
    while sim.advance_to_next_output():
        times.append(sim.t)
    assert times[:3] == pytest.approx([0.0, 0.005, 0.01])


def test_stop_from_a_callback_and_from_another_thread():
    sim = ancf.Simulation(pendulum(1.0))
    sim.on_step(lambda s: s.stop() if s.t >= 0.01 else None)
    assert sim.run()["status"] == "stopped"
    assert sim.t == pytest.approx(0.01)
    sim = ancf.Simulation(pendulum(2.0, **{"analysis.dt": 1e-5}))  # seconds of work
    runner = threading.Thread(target=sim.run)
    runner.start()
    time.sleep(0.05)  # the GIL is released while it runs
    sim.stop()
    runner.join(10)
    assert not runner.is_alive()
    assert sim.summary()["status"] == "stopped" and sim.t < 2.0


def test_keyboard_interrupt_stops_the_run_cleanly():
    sim = ancf.Simulation(pendulum(2.0, **{"analysis.dt": 1e-5}))  # seconds of work
    threading.Timer(0.1, _thread.interrupt_main).start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    assert sim.summary()["status"] == "stopped"
    assert 0 < sim.t < 2.0 and np.all(np.isfinite(sim.e))
    sim = ancf.Simulation(pendulum(2.0, **{"output.interval": 2.0, "analysis.dt": 1e-5}))
    assert sim.advance_to_next_output() and sim.t == 0.0
    threading.Timer(0.1, _thread.interrupt_main).start()
    with pytest.raises(KeyboardInterrupt):
        sim.advance_to_next_output()  # the next row is at t = 2 s
    assert sim.summary()["status"] == "stopped" and 0 < sim.t < 2.0


def test_ctrl_c_stops_one_long_static_step():
    # one load level of Sze's cantilever under its end moment: tens of Newton iterations
    scene = ancf.load_scene(os.path.join(ROOT, "scenes", "sze-cantilever-moment.json"), {"analysis.steps": 1})
    sim = ancf.Simulation(scene)
    assert sim.advance() and sim.t == 0.0  # the start: no load yet
    threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()  # a real SIGINT, as Ctrl+C
    began = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        sim.advance()
    assert time.perf_counter() - began < 20  # the whole step takes a minute on a loaded machine
    summary = sim.summary()
    assert summary["status"] == "stopped" and summary["newton_iterations"] < 30
    assert sim.t == 0.0 and np.all(np.isfinite(sim.e))  # the interrupted level left no trace
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # Python's handler is back
    assert not sim.advance()


def test_one_thread_at_a_time_steps_a_simulation():
    sim = ancf.Simulation(pendulum(2.0, **{"analysis.dt": 1e-5}))  # seconds of work
    saved = sim.state()
    stepping = threading.Event()
    sim.on_step(lambda s: stepping.set())
    runner = threading.Thread(target=sim.run)
    runner.start()
    assert stepping.wait(10)
    for call in (sim.advance, sim.advance_to_next_output, sim.run, sim.state, sim.points, sim.sample,
                 lambda: sim.restore(saved)):
        with pytest.raises(RuntimeError, match="another thread is stepping this Simulation"):
            call()
    assert sim.e.shape == (4, 12) and sim.t > 0  # the views and t stay readable
    sim.stop()
    runner.join(10)
    assert not runner.is_alive() and sim.summary()["status"] == "stopped"
    sim.restore(saved)  # the other thread is done: this one may step it
    assert sim.advance() and sim.advance()


def test_an_observer_may_read_but_not_step_its_simulation():
    sim = ancf.Simulation(pendulum())
    seen = []
    sim.on_step(lambda s: seen.append((s.state().t, s.points()["H"][2])))
    sim.advance()
    sim.advance()
    assert seen[-1][0] == sim.t
    sim.on_step(lambda s: s.advance())
    with pytest.raises(RuntimeError, match="called by an observer of this Simulation"):
        sim.advance()
    assert sim.t == pytest.approx(0.001)


def test_sample_is_the_vtk_sampler():
    sim = ancf.Simulation(pendulum())
    s = sim.sample(fields=("E", "F", "G", "von_mises"), per_edge=5)
    assert s["points"].shape == (25, 3) and s["triangles"].shape == (32, 3)
    assert s["triangles"].dtype.kind == "i" and s["triangles"].max() == 24
    # the reference is flat and unstretched: E = G = 1, F = 0, no stress
    assert np.allclose(s["E"], 1) and np.allclose(s["G"], 1) and np.allclose(s["F"], 0)
    assert np.allclose(s["von_mises"], 0)
    with pytest.raises(IndexError):
        sim.sample(fields=("nope",))


def test_eval_mass_matrix_holds_the_total_mass():
    a, b, t, rho = 0.3, 0.2, 0.01, 7810.0
    e0 = np.zeros(48)
    for j, (x, y) in enumerate([(0, 0), (a, 0), (a, b), (0, b)]):
        e0[12 * j:12 * j + 12] = [x, y, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]
    answer = ancf.eval({"element": {"a": a, "b": b, "t": t}, "material": {"E": 1e5, "nu": 0.3, "rho": rho},
                        "e": e0.tolist(), "compute": ["mass", "force"]})
    M = answer["mass"]
    assert M.shape == (48, 48) and np.allclose(M, M.T, rtol=0, atol=1e-15 * abs(M).max())
    for c in range(3):  # a rigid translation along c: u^T M u = rho a b t
        u = np.zeros(48)
        u[[12 * j + c for j in range(4)]] = 1
        assert u @ M @ u == pytest.approx(rho * a * b * t, rel=1e-12)
    assert answer["force"].shape == (48,) and np.allclose(answer["force"], 0, atol=1e-9)
    with pytest.raises(ancf.SceneError):
        ancf.eval({"element": {"a": a, "b": b, "t": t}, "compute": ["mass"]})


def ancf_cli():
    exe = os.environ.get("ANCF_EXE", os.path.join(ROOT, "build", "app", "ancf"))
    if not os.path.exists(exe):
        pytest.skip("the ancf executable is not built")
    return exe


def test_overrides_are_the_cli_set(tmp_path):
    sets = {"analysis.t_end": 0.03, "loads[0].g": [0, 0, -1.62], "analysis.dt": 2.5e-4}
    args = [a for k, v in sets.items() for a in ("--set", k + "=" + json.dumps(v))]
    subprocess.run([ancf_cli(), "run", PENDULUM, "--out", str(tmp_path), *args], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    last = open(tmp_path / "points.csv").read().split("\n")[-2].split(",")
    sim = ancf.Simulation(ancf.load_scene(PENDULUM, sets))
    summary = sim.run()
    assert float(last[0]) == sim.t
    assert [float(x) for x in last[1:4]] == list(sim.points()["H"])
    on_disk = json.load(open(tmp_path / "summary.json"))
    assert on_disk["steps"] == summary["steps"] == 120
    assert set(on_disk) == set(summary)


def test_modes_match_the_cli():
    scene_file = os.path.join(ROOT, "scenes", "cantilever-plate-modes.json")
    small = {"mesh.nx": 4, "mesh.ny": 4}
    out = ancf.modes(ancf.load_scene(scene_file, small), count=4)
    assert out["frequencies_hz"].shape == (4,) and out["shapes"].shape == (4, 25, 12)
    assert np.all(np.diff(out["frequencies_hz"]) >= 0)
    args = [a for k, v in small.items() for a in ("--set", f"{k}={v}")]
    cli = json.loads(subprocess.run([ancf_cli(), "modes", scene_file, "--count", "4", *args], check=True,
                                    capture_output=True, text=True).stdout)
    assert list(out["frequencies_hz"]) == cli["frequencies_hz"]
    with pytest.raises(ancf.SceneError):
        ancf.modes(ancf.load_scene(scene_file, small), about="nowhere")
    with pytest.raises(ancf.SceneError, match="need a static scene"):
        ancf.modes(pendulum(), about="static")


def test_modes_past_buckling_give_the_clis_negative_frequency_and_warning():
    # A pinned strip compressed to 3 times its Euler load (as tests/test_modes.cpp's
    # PastBucklingTheNegativeOmegaSquaredIsReportedNotHidden): omega^2 < 0 must not read 0 Hz.
    scene_file = os.path.join(ROOT, "scenes", "sze-cantilever-strip.json")
    sets = {"mesh.nx": 16, "loads[0].force": [-30, 0, 0], "analysis.steps": 2,
            "constraints": [{"where": {"x": 0}, "type": "spherical"}, {"where": {"x": 10}, "fix": ["r.y", "r.z"]}]}
    out = ancf.modes(ancf.load_scene(scene_file, sets), count=2, about="static")
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={json.dumps(v)}")]
    cli = json.loads(subprocess.run([ancf_cli(), "modes", scene_file, "--count", "2", "--about", "static", *args],
                                    check=True, capture_output=True, text=True).stdout)
    assert out["frequencies_hz"][0] < 0 and out["frequencies_hz"][1] > 0
    assert list(out["frequencies_hz"]) == cli["frequencies_hz"]
    assert out["warnings"] == cli["warnings"] and len(out["warnings"]) == 1
    assert ancf.modes(pendulum(), count=4)["warnings"] == []


def test_an_observer_error_is_raised_from_the_call_that_stepped():
    sim = ancf.Simulation(pendulum())

    def observer(s):
        if s.t > 0.004:
            raise ValueError("from the observer")

    sim.on_step(observer)
    with pytest.raises(ValueError, match="from the observer"):
        sim.run()
    assert sim.t == pytest.approx(0.0045)


def png_image(data):
    """(width, height, bit depth, color type, rows): the IHDR and the inflated IDAT of a PNG."""
    import struct
    import zlib
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, at = {}, 8
    while at < len(data):
        (length,), kind = struct.unpack(">I", data[at:at + 4]), data[at + 4:at + 8]
        body = data[at + 8:at + 8 + length]
        assert struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0] == zlib.crc32(kind + body)
        chunks[kind] = chunks.get(kind, b"") + body
        at += 12 + length
    width, height, depth, color = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
    return width, height, depth, color, zlib.decompress(chunks[b"IDAT"])


def test_render_png_is_a_png_of_the_state(tmp_path):
    scene = pendulum(0.05)
    width, height, depth, color, rows = png_image(ancf.render_png(scene, size=(320, 200)))
    assert (width, height, depth, color) == (320, 200, 8, 2)  # 8-bit RGB
    assert len(rows) == height * (1 + 3 * width)  # a filter byte, then the pixels, per row
    assert png_image(ancf.render_png(scene))[:2] == (1280, 720)
    sim = ancf.Simulation(scene)
    fixed = {"size": (320, 200), "range": (0.99, 1.01), "view": (-0.1, 0.4, -0.1, 0.4, -0.4, 0.1)}
    first = ancf.render_png(sim, **fixed)
    assert first == ancf.render_png(scene, **fixed)  # a fresh Simulation shows the initial state
    sim.run()
    last = ancf.render_png(sim, path=tmp_path / "last.png", **fixed)
    assert open(tmp_path / "last.png", "rb").read() == last
    assert png_image(last)[4] != png_image(first)[4]  # the plate has swung: other pixels
    assert ancf.render_png(sim, field="G", **fixed) != last


def test_render_png_takes_the_sizes_of_ancf_render():
    scene = pendulum()
    assert png_image(ancf.render_png(scene, size=(16, 16)))[:2] == (16, 16)  # the smallest
    for size in ((15, 100), (100, 15), (8193, 100), (100, 8193), (0, 0)):
        # refused before rendering, with the limits `ancf render --size` says
        with pytest.raises(ValueError, match="each 16 to 8192"):
            ancf.render_png(scene, size=size)


def test_render_png_checks_its_options():
    scene = pendulum()
    with pytest.raises(ValueError):
        ancf.render_png(scene, field="nope", size=(64, 64))
    with pytest.raises(ValueError, match="camera is iso"):
        ancf.render_png(scene, camera="above")
    with pytest.raises(ValueError, match="range expects"):
        ancf.render_png(scene, range=(1, 0))
    with pytest.raises(TypeError, match="no option \"colour\""):
        ancf.render_png(scene, colour="red")
    with pytest.raises(TypeError):
        ancf.render_png("scenes/pendulum-1element.json")
