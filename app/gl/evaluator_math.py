"""Bezier curves and surfaces as Mesa's evaluators compute them (src/mesa/math/m_eval.c): the Horner
scheme for a point, and the de Casteljau scheme where GL_AUTO_NORMAL also needs the two partial
derivatives. Everything is float32, one operation at a time in Mesa's order, so that each result
is the float Mesa gets (numpy's float32 arithmetic is IEEE single precision, as Mesa's C is on
x86-64); the points are evaluated all at once, the control points' loops running over arrays of
parameters.

`cp` is a curve's control points, (order, dim); `cn` a surface's control net, (uorder, vorder,
dim); parameters are already mapped to [0, 1] (`(u - u1) / (u2 - u1)`, as the map stores it)."""

from __future__ import annotations

import numpy as np

F32 = np.float32
MAX_ORDER = 30  # GL_MAX_EVAL_ORDER, Mesa's MAX_EVAL_ORDER
# Mesa's inv_tab: 1/i in float, by which the binomial coefficients are built up.
_INV = [F32(0.0)] + [F32(1.0) / F32(i) for i in range(1, MAX_ORDER + 1)]


def horner_curve(cp: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The curve's points at `t` (n,): (n, dim). `cp` may also be one curve per point, (n, order,
    dim), as a surface's first pass makes them."""
    t = np.asarray(t, dtype=F32)
    order = cp.shape[-2]
    if order < 2:
        return np.broadcast_to(cp[..., 0, :], (len(t), cp.shape[-1])).astype(F32)
    bincoeff = F32(order - 1)
    s = (F32(1.0) - t)[:, None]
    tt = t[:, None]
    out = s * cp[..., 0, :] + (bincoeff * tt) * cp[..., 1, :]
    power = tt * tt
    for i in range(2, order):
        bincoeff = bincoeff * F32(order - i)
        bincoeff = bincoeff * _INV[i]
        out = s * out + (bincoeff * power) * cp[..., i, :]
        power = power * tt
    return out


def horner_surface(cn: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The surface's points at (u, v) (n each): (n, dim). Mesa reduces the shorter direction first:
    along u into a curve in v where vorder > uorder, along v into a curve in u otherwise."""
    uorder, vorder = cn.shape[0], cn.shape[1]
    if vorder > uorder:
        if uorder < 2:
            return horner_curve(cn[0], v)
        curve = np.stack([horner_curve(cn[:, j, :], u) for j in range(vorder)], axis=1)
        return horner_curve(curve, v)
    if vorder < 2:
        return horner_curve(cn[:, 0, :], u)
    curve = np.stack([horner_curve(cn[i], v) for i in range(uorder)], axis=1)
    return horner_curve(curve, u)


def de_casteljau_surface(cn: np.ndarray, u: np.ndarray, v: np.ndarray):
    """(point, du, dv) at (u, v), each (n, dim): Mesa's _math_de_casteljau_surf, whose derivatives
    are directions only (not scaled by the orders or the domain). Both orders must be at least 2:
    with an order of 1 Mesa reads past the control points."""
    uorder, vorder, dim = cn.shape
    if uorder < 2 or vorder < 2:
        raise NotImplementedError(
            "glEvalCoord2/glEvalMesh2: GL_AUTO_NORMAL with a map of order 1 (Mesa reads past its "
            "control points there)"
        )
    u = np.asarray(u, dtype=F32)[:, None]
    v = np.asarray(v, dtype=F32)[:, None]
    us, vs = F32(1.0) - u, F32(1.0) - v
    minorder = min(uorder, vorder)
    C = cn  # C[i, j] is one control point (dim,)
    # Mesa's scratch net DCN(i, j), one (n, dim) array an entry; entries Mesa reads before they are
    # written for this point never reach its results, so zeros stand in for them.
    D = np.zeros((max(uorder, 3), max(vorder, 3), len(u), dim), dtype=F32)
    if minorder < 3:
        if uorder == vorder:
            du = vs * (C[1, 0] - C[0, 0]) + v * (C[1, 1] - C[0, 1])
            dv = us * (C[0, 1] - C[0, 0]) + u * (C[1, 1] - C[1, 0])
            out = us * (vs * C[0, 0] + v * C[0, 1]) + u * (vs * C[1, 0] + v * C[1, 1])
            return out, du, dv
        if minorder == uorder:
            D[1, 0] = C[1, 0] - C[0, 0]
            D[0, 0] = us * C[0, 0] + u * C[1, 0]
            for j in range(vorder - 1):
                D[1, j + 1] = C[1, j + 1] - C[0, j + 1]
                D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                D[0, j + 1] = us * C[0, j + 1] + u * C[1, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            return vs * D[0, 0] + v * D[0, 1], vs * D[1, 0] + v * D[1, 1], D[0, 1] - D[0, 0]
        D[0, 1] = C[0, 1] - C[0, 0]
        D[0, 0] = vs * C[0, 0] + v * C[0, 1]
        for i in range(uorder - 1):
            D[i + 1, 1] = C[i + 1, 1] - C[i + 1, 0]
            D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
            D[i + 1, 0] = vs * C[i + 1, 0] + v * C[i + 1, 1]
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        return us * D[0, 0] + u * D[1, 0], D[1, 0] - D[0, 0], us * D[0, 1] + u * D[1, 1]
    # Both orders at least 3: bilinear steps down to a 2x2 net (or 2 x k, k x 2).
    for i in range(uorder - 1):
        D[i, 0] = us * C[i, 0] + u * C[i + 1, 0]
        for j in range(vorder - 1):
            D[i, j + 1] = us * C[i, j + 1] + u * C[i + 1, j + 1]
            D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    for h in range(2, minorder - 1):
        for i in range(uorder - h):
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            for j in range(vorder - h):
                D[i, j + 1] = us * D[i, j + 1] + u * D[i + 1, j + 1]
                D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    if uorder == vorder:
        du = vs * (D[1, 0] - D[0, 0]) + v * (D[1, 1] - D[0, 1])
        dv = us * (D[0, 1] - D[0, 0]) + u * (D[1, 1] - D[1, 0])
        out = us * (vs * D[0, 0] + v * D[0, 1]) + u * (vs * D[1, 0] + v * D[1, 1])
        return out, du, dv
    if minorder == uorder:
        D[2, 0] = D[1, 0] - D[0, 0]
        D[0, 0] = us * D[0, 0] + u * D[1, 0]
        for j in range(vorder - 1):
            D[2, j + 1] = D[1, j + 1] - D[0, j + 1]
            D[2, j] = vs * D[2, j] + v * D[2, j + 1]
            D[0, j + 1] = us * D[0, j + 1] + u * D[1, j + 1]
            D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        return vs * D[0, 0] + v * D[0, 1], vs * D[2, 0] + v * D[2, 1], D[0, 1] - D[0, 0]
    D[0, 2] = D[0, 1] - D[0, 0]
    D[0, 0] = vs * D[0, 0] + v * D[0, 1]
    for i in range(uorder - 1):
        D[i + 1, 2] = D[i + 1, 1] - D[i + 1, 0]
        D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
        D[i + 1, 0] = vs * D[i + 1, 0] + v * D[i + 1, 1]
        D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    for h in range(minorder, uorder - 1):
        for i in range(uorder - h):
            D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    return us * D[0, 0] + u * D[1, 0], D[1, 0] - D[0, 0], us * D[0, 2] + u * D[1, 2]


def auto_normal(point: np.ndarray, du: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """GL_AUTO_NORMAL's normal, du x dv normalised, as Mesa computes it: for a rational map (dim 4)
    the derivatives of the projected point first (times w, which the normalisation removes); a
    zero cross product (a degenerate edge, the pole of a patch) stays zero."""
    if point.shape[1] == 4:
        w = point[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * point[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * point[:, :3]
    n = np.stack(
        [
            du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1],
            du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2],
            du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0],
        ],
        axis=1,
    )
    length = n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]
    nonzero = length != 0
    scale = np.ones_like(length)
    scale[nonzero] = F32(1.0) / np.sqrt(length[nonzero])
    return n * scale[:, None]
