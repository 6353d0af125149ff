"""Meshes for a scene dict, from Python (docs/python.md#meshes).

parametric(f, df_du, df_dv, u_range, v_range, nu, nv, thickness) -> a `mesh` dict of kind
"nodes" on any surface r = f(u, v), with the nodal coordinates of the Mikkola-Shabana element
taken from the surface exactly, as core/model/ParametricMesh.hpp does for the kinds "cylinder",
"sphere" and "annulus" (docs/element.md#curved-meshes).
"""
import numpy as _np

__all__ = ["parametric"]


def _parameter(lo, hi, i, n):
    # As patchParameter in core/model/ParametricMesh.cpp: the last node exactly at `hi`.
    return hi if i == n else lo + (hi - lo) * i / n


def parametric(f, df_du, df_dv, u_range, v_range, nu, nv, thickness, scale=None):
    """The mesh dict of the surface r = f(u, v) over u_range x v_range with nu x nv elements.

    f, df_du, df_dv: functions (u, v) -> 3 numbers, r [m] and its partial derivatives.
    Nodes at u_i = u0 + (u1 - u0) i / nu (likewise v_j), numbered i + (nu + 1) j as a grid
    (docs/element.md#grid-meshes); element coordinates x = s_u (u - u0), y = s_v (v - v0), so
    each node has r_x = df_du / s_u, r_y = df_dv / s_v and r_z the unit normal r_x x r_y / |..|,
    and every element is a = s_u |u1 - u0| / nu by b = s_v |v1 - v0| / nv, of thickness [m].
    scale = (s_u, s_v) [m per unit of u, v]; None (or a 0 entry) takes |df_du|, |df_dv| at the
    centre of the parameter rectangle. Raises ValueError for counts < 1, an empty range or a
    singular surface (df_du x df_dv = 0 at a node).
    Returns {"kind": "nodes", "thickness": ..., "nodes": [[12 numbers], ...], "elements": [...]},
    to put under "mesh" in a scene dict for ancf.load_scene.
    """
    nu, nv = int(nu), int(nv)
    if nu < 1 or nv < 1:
        raise ValueError(f"a parametric mesh needs at least 1 x 1 elements, not {nu} x {nv}")
    (u0, u1), (v0, v1) = (float(x) for x in u_range), (float(x) for x in v_range)
    if u1 == u0 or v1 == v0:
        raise ValueError("a parametric mesh needs u and v ranges of nonzero length")
    su, sv = (0.0, 0.0) if scale is None else (float(scale[0]), float(scale[1]))
    if su < 0 or sv < 0:
        raise ValueError("the scales s_u, s_v must be >= 0 (0: from the surface)")
    uc, vc = (u0 + u1) / 2, (v0 + v1) / 2
    su = su or float(_np.linalg.norm(df_du(uc, vc)))
    sv = sv or float(_np.linalg.norm(df_dv(uc, vc)))
    if not (su > 0 and sv > 0 and _np.isfinite(su) and _np.isfinite(sv)):
        raise ValueError("the surface has no tangent at the centre of its parameter range")
    nodes = []
    for j in range(nv + 1):
        v = _parameter(v0, v1, j, nv)
        for i in range(nu + 1):
            u = _parameter(u0, u1, i, nu)
            rx = _np.asarray(df_du(u, v), dtype=float) / su
            ry = _np.asarray(df_dv(u, v), dtype=float) / sv
            n = _np.cross(rx, ry)
            length = _np.linalg.norm(n)
            if not (length > 0 and _np.isfinite(length)):
                raise ValueError(f"the surface is singular at node ({i}, {j}): df_du x df_dv = 0")
            r = _np.asarray(f(u, v), dtype=float)
            nodes.append([float(x) for x in _np.concatenate([r, rx, ry, n / length])])
    a, b = abs(su * (u1 - u0) / nu), abs(sv * (v1 - v0) / nv)
    elements = []
    for j in range(nv):
        for i in range(nu):
            A = i + (nu + 1) * j
            elements.append({"nodes": [A, A + 1, A + nu + 2, A + nu + 1], "a": a, "b": b})
    return {"kind": "nodes", "thickness": float(thickness), "nodes": nodes, "elements": elements}
