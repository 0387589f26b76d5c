"""Bezier pieces of B-splines and their evaluation, with numpy: the control points of each Bezier
segment of a B-spline (blossoming, which gives the same points as libGLU's knot insertion), halves
of a Bezier curve (de Casteljau), and the Bernstein evaluation of a Bezier patch or curve at many
parameters at once (what a GL evaluator map computes for glEvalCoord)."""

from __future__ import annotations

from math import comb

import numpy as np


def breakpoints(knots: np.ndarray, order: int) -> list[float]:
    """The distinct knots of the B-spline's valid range [knots[order-1], knots[n]] (n control
    points), in order: the ends of its Bezier segments."""
    n = len(knots) - order
    lo, hi = float(knots[order - 1]), float(knots[n])
    out: list[float] = []
    for k in knots[order - 1 : n + 1]:
        k = float(k)
        if lo <= k <= hi and (not out or k > out[-1]):
            out.append(k)
    return out


def _blossom(knots: np.ndarray, order: int, points: np.ndarray, span: int, args) -> np.ndarray:
    """The B-spline's blossom at `args` (order-1 parameters) on knot span `span`
    (knots[span] <= t < knots[span+1]), by de Boor's triangle with one argument per level."""
    p = order - 1
    d = [points[span - p + i].astype(np.float64) for i in range(p + 1)]
    for r in range(1, p + 1):
        t = args[r - 1]
        for i in range(p, r - 1, -1):
            k = span - p + i
            denom = knots[k + p - r + 1] - knots[k]
            alpha = 0.0 if denom == 0 else (t - knots[k]) / denom
            d[i] = (1.0 - alpha) * d[i - 1] + alpha * d[i]
    return d[p]


def bezier_segments(knots, order: int, points: np.ndarray) -> list[np.ndarray]:
    """The Bezier control points (order, ...) of each segment between consecutive breakpoints of
    the B-spline with these knots and control points (axis 0 of `points`)."""
    knots = np.asarray(knots, np.float64)
    bps = breakpoints(knots, order)
    n = len(knots) - order
    segments = []
    for a, b in zip(bps, bps[1:], strict=False):
        span = max(i for i in range(order - 1, n) if knots[i] <= a and knots[i + 1] > a)
        segments.append(
            np.stack(
                [_blossom(knots, order, points, span, [a] * (order - 1 - j) + [b] * j) for j in range(order)]
            )
        )
    return segments


def bernstein(order: int, t: np.ndarray) -> np.ndarray:
    """The Bernstein basis of degree order-1 at the parameters t (in [0, 1]): shape (len(t), order)."""
    t = np.asarray(t, np.float64)[:, None]
    i = np.arange(order)[None, :]
    binom = np.array([comb(order - 1, k) for k in range(order)], np.float64)[None, :]
    return binom * t**i * (1.0 - t) ** (order - 1 - i)


def evaluate_patch(points: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The patch with control points (uorder, vorder, dim) at (u[k], v[k]), both in [0, 1]."""
    bu = bernstein(points.shape[0], u)
    bv = bernstein(points.shape[1], v)
    weights = (bu[:, :, None] * bv[:, None, :]).reshape(len(bu), -1)
    return weights @ points.astype(np.float64).reshape(weights.shape[1], -1)


def evaluate_curve(points: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The curve with control points (order, dim) at u[k] in [0, 1]."""
    return bernstein(points.shape[0], u) @ points.astype(np.float64)


def split_curve(points: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """The two halves of a Bezier curve (control points along axis 0) at parameter t (de Casteljau)."""
    pts = points.astype(np.float64)
    lower, upper = [pts[0]], [pts[-1]]
    while len(pts) > 1:
        pts = (1.0 - t) * pts[:-1] + t * pts[1:]
        lower.append(pts[0])
        upper.append(pts[-1])
    return np.stack(lower), np.stack(upper[::-1])


def _partials(p: np.ndarray, u: np.ndarray, v: np.ndarray):
    """The patch's value and its partial derivatives in u and v (for homogeneous points the
    numerators of the quotient rule, as Mesa's and libGLU's evaluators take them)."""
    uo, vo = p.shape[0], p.shape[1]
    value = evaluate_patch(p, u, v)
    du = np.zeros_like(value) if uo < 2 else evaluate_patch((uo - 1) * (p[1:] - p[:-1]), u, v)
    dv = np.zeros_like(value) if vo < 2 else evaluate_patch((vo - 1) * (p[:, 1:] - p[:, :-1]), u, v)
    if p.shape[2] == 4:
        w = value[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * value[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * value[:, :3]
    return value, du[:, :3], dv[:, :3]


def patch_normals(points: np.ndarray, u: np.ndarray, v: np.ndarray, avoid_zero=False) -> np.ndarray:
    """GL_AUTO_NORMAL's normals as Mesa computes them: the cross product of the patch's partial
    derivatives in u and v, normalised, zero where it vanishes. `avoid_zero`: libGLU's own
    evaluator (AVOID_ZERO_NORMAL in insurfeval.cc) takes a vanishing partial a thousandth of the
    domain away, inward."""
    p = points.astype(np.float64)
    _, du, dv = _partials(p, u, v)
    if avoid_zero:
        flat_v = np.all(np.abs(dv) <= 1e-6, axis=1)
        flat_u = ~flat_v & np.all(np.abs(du) <= 1e-6, axis=1)
        if flat_v.any():
            uu = np.where(u[flat_v] - 0.001 < 0.0, u[flat_v] + 0.001, u[flat_v] - 0.001)
            dv[flat_v] = _partials(p, uu, v[flat_v])[2]
        if flat_u.any():
            vv = np.where(v[flat_u] - 0.001 < 0.0, v[flat_u] + 0.001, v[flat_u] - 0.001)
            du[flat_u] = _partials(p, u[flat_u], vv)[1]
    n = np.cross(du, dv)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)
