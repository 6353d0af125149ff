#!/usr/bin/env python3
"""Per-step cost of a Python loop `while sim.advance(): pass` against the C++ loop (Simulation.run(),
the same Simulation::advance() calls without leaving C++) on the one-element explicit pendulum.
A benchmark, not a test: run PYTHONPATH=build/python python3 tests/bench/bench_python.py."""
import json
import os
import time

import ancf

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def explicit_pendulum(steps, dt=1e-5):
    with open(os.path.join(ROOT, "scenes", "pendulum-1element.json")) as f:
        scene = json.load(f)
    scene["analysis"] = {"kind": "explicit", "t_end": steps * dt, "dt": dt}
    scene["output"]["interval"] = steps * dt  # rows at t = 0 and t_end only, in both loops
    return ancf.load_scene(scene)


def seconds_per_step(scene, python_loop):
    sim = ancf.Simulation(scene)
    sim.advance()  # the start: initial accelerations, stable-step check, row at t = 0
    t0 = time.perf_counter()
    if python_loop:
        while sim.advance():
            pass
    else:
        sim.run()
    seconds = time.perf_counter() - t0
    return seconds / sim.summary()["steps"]


def main():
    scene = explicit_pendulum(200000)
    best = {True: float("inf"), False: float("inf")}
    for _ in range(5):
        for python_loop in (False, True):
            best[python_loop] = min(best[python_loop], seconds_per_step(scene, python_loop))
    cpp, py = best[False] * 1e6, best[True] * 1e6
    print(f"one-element explicit pendulum, 200000 steps, best of 5:")
    print(f"  C++ loop (run()):             {cpp:.3f} us/step")
    print(f"  Python loop (advance()):      {py:.3f} us/step")
    print(f"  Python overhead per step:     {py - cpp:.3f} us")


if __name__ == "__main__":
    main()
