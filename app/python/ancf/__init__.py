"""The Mikkola-Shabana ANCF plate element from Python (docs/python.md).

load_scene(path_or_dict, overrides=None) -> Scene; Simulation(scene); eval(request);
modes(scene, count=6, about="reference"); SceneError (a ValueError with .problems).
"""
import numpy as _np

from ._ancf import Scene, SceneError, Simulation, State, load_scene, modes
from ._ancf import _eval
from . import mesh  # ancf.mesh.parametric: a mesh dict on any surface (ancf/mesh.py)

__all__ = ["Scene", "SceneError", "Simulation", "State", "load_scene", "modes", "eval"]


def eval(request):
    """The answer of `ancf eval` for a request dict (core/scene/Eval.hpp), with NumPy arrays:
    mass and stiffness (48, 48), force (48,), fundamental_form a list of dicts."""
    answer = _eval(request)
    for key in ("mass", "stiffness", "force"):
        if key in answer:
            answer[key] = _np.asarray(answer[key], dtype=float)
    return answer
