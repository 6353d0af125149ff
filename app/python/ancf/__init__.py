"""The Mikkola-Shabana ANCF plate element from Python (docs/python.md).

load_scene(path_or_dict, overrides=None) -> Scene; Simulation(scene); eval(request);
modes(scene, count=6, about="reference"); render_png(scene_or_sim, path=None, field="E", ...);
SceneError (a ValueError with .problems).
"""
import os as _os

import numpy as _np

from ._ancf import Scene, SceneError, Simulation, State, load_scene, modes
from ._ancf import _eval, _render_png
from . import mesh  # ancf.mesh.parametric: a mesh dict on any surface (ancf/mesh.py)

__all__ = ["Scene", "SceneError", "Simulation", "State", "load_scene", "modes", "eval", "render_png", "mesh"]


def eval(request):
    """The answer of `ancf eval` for a request dict (core/scene/Eval.hpp), with NumPy arrays:
    mass and stiffness (48, 48), force (48,), fundamental_form and stress lists of dicts."""
    answer = _eval(request)
    for key in ("mass", "stiffness", "force"):
        if key in answer:
            answer[key] = _np.asarray(answer[key], dtype=float)
    return answer


def render_png(scene_or_sim, path=None, field="E", size=(1280, 720), **options):
    """A picture as the bytes of a PNG file, drawn headless (OSMesa) by the renderer of
    `ancf render --png`: a Scene in its initial state (t = 0), a Simulation in its current one.
    Also written to `path` (atomically) when given. IPython.display.Image(data=...) shows it.

    field: the surface's color (E, F, G, norm_rx, ..., von_mises, displacement); size: (width,
    height) [px], each within the limits of `ancf render --size` (16 to 8192). options, as the
    CLI's: range=(lo, hi) (default: the field's range on this state), view=(x0, x1, y0, y1, z0,
    z1) [m] (default: the camera fitted to this state), colormap="auto", camera="iso" (top,
    bottom, front, side), sampling and zeta (default: the scene's output.sampling and
    output.zeta), edges=True, gradients=False, thickness=0 (> 0: the faces, thickness exaggerated
    so many times), deformation_scale=1, labels=False, constraints=False, loads=False, title
    (default: the scene's name).
    """
    data = _render_png(scene_or_sim, field, tuple(size), **options)
    if path is not None:
        path = _os.fspath(path)
        partial = path + ".partial"
        with open(partial, "wb") as f:
            f.write(data)
        _os.replace(partial, path)
    return data
