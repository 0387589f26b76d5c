"""How finely libGLU (SGI's libnurbs, as Mesa ships it) samples one Bezier patch or curve: its step
sizes in parameter space, from the control points taken into sampling space (the projected pixels
of gluLoadSamplingMatrices) and the sampling method. The formulas are those of
libnurbs/internals/patch.cc (Patch::getstepsize), curve.cc (Curve::getstepsize) and mapdescv.cc
(Mapdesc::calcPartialVelocity), in float32 as libnurbs' REAL is."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PATH_LENGTH, PARAMETRIC_ERROR, DOMAIN_DISTANCE = "path_length", "parametric_error", "domain_distance"
F = np.float32


@dataclass
class Sampling:
    """The properties that shape the sampling (gluNurbsProperty), with gluNewNurbsRenderer's
    defaults (libnurbs/interface/glrenderer.cc)."""

    method: str = PATH_LENGTH
    tolerance: float = 50.0  # GLU_SAMPLING_TOLERANCE: pixels of path between samples
    error: float = 0.5  # GLU_PARAMETRIC_TOLERANCE: pixels between surface and tessellation
    u_step: float = 100.0  # GLU_U_STEP
    v_step: float = 100.0  # GLU_V_STEP


@dataclass
class Steps:
    """One direction's step sizes: the interior's and each side's (side 0 at the other
    parameter's lower end, side 1 at its upper end), and whether libGLU would subdivide."""

    step: float
    side: tuple[float, float]
    subdivide: bool = False


def sampling_transform(points: np.ndarray, smat: np.ndarray) -> np.ndarray:
    """Control points (..., 3 or 4: x y z [w]) through the sampling matrix, as homogeneous row
    vectors (Mapdesc::xformSampling): what libnurbs subdivides."""
    p = points.astype(F)
    if p.shape[-1] == 3:
        p = np.concatenate([p, np.ones(p.shape[:-1] + (1,), F)], axis=-1)
    return (p @ smat.astype(F)).astype(F)


def project(h: np.ndarray) -> np.ndarray | None:
    """Mapdesc::project: (x/w, y/w, z/w); None where the w's signs differ (libnurbs then falls
    back to the U/V step counts)."""
    w = h[..., 3]
    s = np.sign(w.flat[0])
    if np.any(np.sign(w) != s):
        return None
    return (h[..., :3] / w[..., None]).astype(F)


def sampling_points(points: np.ndarray, smat: np.ndarray) -> np.ndarray | None:
    """Control points in sampling space, projected: pixels from the viewport's centre."""
    return project(sampling_transform(points, smat))


def _velocity(p: np.ndarray, s_partial: int, t_partial: int, s_range: float, t_range: float):
    """Mapdesc::calcPartialVelocity for a patch: the largest magnitude of the (s, t) partial
    derivative's control points, and that largest on the first and last column (t sides) when
    differentiating in s, or on the first and last row (s sides) when in t."""
    d = p.astype(F)
    for _ in range(s_partial):
        d = (d[1:] - d[:-1]).astype(F)
    for _ in range(t_partial):
        d = (d[:, 1:] - d[:, :-1]).astype(F)
    mag = np.sum(d * d, axis=-1, dtype=F)
    rows, cols = p.shape[0], p.shape[1]
    fac = F(1.0)
    for s in range(rows - 1, rows - 1 - s_partial, -1):
        fac = F(fac * F(s) * F(F(1.0) / F(s_range)))
    for t in range(cols - 1, cols - 1 - t_partial, -1):
        fac = F(fac * F(t) * F(F(1.0) / F(t_range)))
    top = F(fac * np.sqrt(F(mag.max())))
    if s_partial and not t_partial:
        sides = (mag[:, 0].max(), mag[:, -1].max())
    else:
        sides = (mag[0, :].max(), mag[-1, :].max())
    return float(top), tuple(float(F(fac * np.sqrt(F(x)))) for x in sides)


def patch_steps(
    spts: np.ndarray | None, ranges: tuple[float, float], sampling: Sampling
) -> tuple[Steps, Steps]:
    """Patch::getstepsize for a vertex patch: `spts` its projected control points (uorder,
    vorder, 3) or None (they cross infinity), `ranges` its parameter extents."""
    sr, tr = ranges
    if sampling.method == DOMAIN_DISTANCE:
        return _fixed(sr, sampling.u_step * sr), _fixed(tr, sampling.v_step * tr)
    if spts is None:
        return _fixed(sr, sampling.u_step), _fixed(tr, sampling.v_step)
    s_min = sr / sampling.u_step if sampling.u_step > 0 else 0.0
    t_min = tr / sampling.v_step if sampling.v_step > 0 else 0.0
    if sampling.method == PATH_LENGTH:
        s, t = _path_length(spts, sr, tr, float(F(sampling.tolerance)))
    else:
        s, t = _parametric_error(spts, sr, tr, float(F(sampling.error)))
    s.subdivide = s.step < s_min
    t.subdivide = t.step < t_min
    return s, t


def _fixed(extent: float, samples: float) -> Steps:
    """Patchspec::getstepsize: `samples` steps over the extent (one when fewer than one)."""
    step = abs(float(F(extent / samples)) if samples >= 1.0 else extent)
    return Steps(step, (step, step))


def _single(extent: float) -> Steps:
    return Steps(abs(extent), (abs(extent), abs(extent)))


def _path_length(spts, sr, tr, t1):
    ms, msv = _velocity(spts, 1, 0, sr, tr)
    mt, mtv = _velocity(spts, 0, 1, sr, tr)

    def side(v, extent):
        return float(F(t1 / v)) if v * extent > t1 else extent

    if ms != 0.0 and mt != 0.0:
        ds, dt = float(F(t1 / (2.0 * ms))), float(F(t1 / (2.0 * mt)))
        return (
            Steps(min(ds, sr), (side(msv[0], sr), side(msv[1], sr))),
            Steps(min(dt, tr), (side(mtv[0], tr), side(mtv[1], tr))),
        )
    if ms != 0.0:
        step = float(F(t1 / ms)) if t1 < ms * sr else sr
        return Steps(step, (side(msv[0], sr), side(msv[1], sr))), _single(tr)
    if mt != 0.0:
        step = float(F(t1 / mt)) if t1 < mt * tr else tr
        return _single(sr), Steps(step, (side(mtv[0], tr), side(mtv[1], tr)))
    return _single(sr), _single(tr)


def _parametric_error(spts, sr, tr, t2):
    ss, ssv = _velocity(spts, 2, 0, sr, tr) if spts.shape[0] > 2 else (0.0, (0.0, 0.0))
    st, _ = _velocity(spts, 1, 1, sr, tr)
    tt, ttv = _velocity(spts, 0, 2, sr, tr) if spts.shape[1] > 2 else (0.0, (0.0, 0.0))
    ss, st, tt = abs(ss), abs(st), abs(tt)
    f = lambda x: float(F(x))  # noqa: E731

    def sides(v, extent):
        cutoff = 2.0 * t2 / (extent * extent)
        return tuple(f(np.sqrt(f(2.0 * t2 / x))) if x > cutoff else extent for x in v)

    if ss != 0.0 and tt != 0.0:
        ttq, ssq = f(np.sqrt(F(ss))), f(np.sqrt(F(tt)))
        ds = f(np.sqrt(F(4 * t2 * ttq / (ss * ttq + st * ssq))))
        dt = f(np.sqrt(F(4 * t2 * ssq / (tt * ssq + st * ttq))))
        return Steps(min(ds, sr), sides(ssv, sr)), Steps(min(dt, tr), sides(ttv, tr))
    if ss != 0.0:
        x = tr * st
        ds = f((np.sqrt(F(x * x + 8.0 * t2 * ss)) - x) / ss)
        return Steps(min(ds, sr), sides(ssv, sr)), _single(tr)
    if tt != 0.0:
        x = sr * st
        dt = f((np.sqrt(F(x * x + 8.0 * t2 * tt)) - x) / tt)
        return _single(sr), Steps(min(dt, tr), sides(ttv, tr))
    if 4.0 * t2 > st * sr * tr:
        return _single(sr), _single(tr)
    area = 4.0 * t2 / st
    ds, dt = f(np.sqrt(F(area * sr / tr))), f(np.sqrt(F(area * tr / sr)))
    return Steps(min(ds, sr), (sr, sr)), Steps(min(dt, tr), (tr, tr))


def curve_step(spts: np.ndarray | None, extent: float, sampling: Sampling) -> tuple[float, bool]:
    """Curve::getstepsize: the step along a Bezier curve with projected control points `spts`
    (order, 3) or None, and whether libGLU would halve the curve (the step below extent/U_STEP)."""
    if sampling.method == DOMAIN_DISTANCE:
        return _fixed(extent, sampling.u_step * extent).step, False
    if spts is None:
        return _fixed(extent, sampling.u_step).step, False
    order = spts.shape[0]
    partial = 1 if sampling.method == PATH_LENGTH else 2
    if order <= partial:
        d = 0.0
    else:
        d, _ = _velocity(spts[:, None, :], partial, 0, extent, 1.0)
    t = float(F(sampling.tolerance))
    if partial == 1:
        step = float(F(t / d)) if d > 0.0 else extent
    else:  # libnurbs' curves read the sampling tolerance here too, not the parametric one
        step = float(F(np.sqrt(F(8.0 * t / d)))) if d > 0.0 else extent
    minimum = extent / sampling.u_step if sampling.u_step > 0 else 0.0
    return step, step < minimum
