"""What the evaluators produce: the vertices of glEvalCoord, glEvalPoint and glEvalMesh, computed as
Mesa computes them (src/mesa/vbo/vbo_exec_eval.c, src/mesa/main/draw.c's _mesa_EvalMesh1/2), for
the entry points (app/gl/evaluator_calls.py) to feed to primitive assembly as ordinary vertices.

- Each enabled map gives its attribute (app/gl/evaluator_state.py, `Evaluators.active`); with
  GL_AUTO_NORMAL a surface's normal is du x dv, normalised, computed with the point by de Casteljau
  (app/gl/evaluator_math.py), and it replaces a GL_MAP2_NORMAL's. Without a vertex map nothing is
  drawn. An evaluated attribute of fewer than 4 components is padded (0, 0, 0, 1) as the matching
  glTexCoord/glVertex spelling pads it.
- The grid's parameters are Mesa's floats: `u1 + i1 * du`, then `u += du` step by step (so a long
  grid's last u is not exactly u2, in Mesa as here); glEvalPoint's `i * du + u1`.
- glEvalMesh2(GL_FILL) is a GL_TRIANGLE_STRIP per row of the grid (v, v + dv alternating), as Mesa
  issues it; GL_LINE the rows' GL_LINE_STRIPs and then the columns'; GL_POINT one GL_POINTS.

`evaluate_mesh2(evaluators, enabled, mode, i1, i2, j1, j2)` is the whole of glEvalMesh2 as a list of
(glBegin mode, Evaluated) primitives, usable by whatever draws surfaces through the evaluators."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.enums import GL
from app.gl.evaluator_math import auto_normal, de_casteljau_surface, horner_curve, horner_surface
from app.gl.evaluator_state import GL_AUTO_NORMAL, Evaluators

F32 = np.float32
GL_POINTS, GL_LINE_STRIP, GL_TRIANGLE_STRIP = GL["GL_POINTS"], GL["GL_LINE_STRIP"], GL["GL_TRIANGLE_STRIP"]
GL_POINT, GL_LINE, GL_FILL = GL["GL_POINT"], GL["GL_LINE"], GL["GL_FILL"]


@dataclass
class Evaluated:
    """n evaluated vertices: the position (n, 4), and each attribute a map gave (None: the
    current value)."""

    position: np.ndarray
    color: np.ndarray | None = None  # (n, 4)
    normal: np.ndarray | None = None  # (n, 3)
    texcoord: np.ndarray | None = None  # (n, 4)

    def take(self, index: np.ndarray) -> Evaluated:
        pick = lambda a: None if a is None else a[index]  # noqa: E731
        return Evaluated(pick(self.position), pick(self.color), pick(self.normal), pick(self.texcoord))


def _padded(values: np.ndarray) -> np.ndarray:
    n, size = values.shape
    if size == 4:
        return values
    out = np.zeros((n, 4), dtype=F32)
    out[:, 3] = 1.0
    out[:, :size] = values
    return out


def evaluate_curve(evaluators: Evaluators, enabled: set, u) -> Evaluated | None:
    """glEvalCoord1 at each of `u` (float32), or None without a vertex map."""
    active = evaluators.active(enabled, surface=False)
    if "position" not in active:
        return None
    u = np.atleast_1d(np.asarray(u, dtype=F32))
    values = {}
    for attribute, (m, _size) in active.items():
        values[attribute] = horner_curve(m.points, m.mapped_u(u))
    return _evaluated(values)


def evaluate_surface(evaluators: Evaluators, enabled: set, u, v) -> Evaluated | None:
    """glEvalCoord2 at each (u, v) (float32), or None without a vertex map."""
    active = evaluators.active(enabled, surface=True)
    if "position" not in active:
        return None
    u = np.atleast_1d(np.asarray(u, dtype=F32))
    v = np.atleast_1d(np.asarray(v, dtype=F32))
    values = {}
    for attribute, (m, _size) in active.items():
        uu, vv = m.mapped_u(u), m.mapped_v(v)
        if attribute == "position" and GL_AUTO_NORMAL in enabled:
            point, du, dv = de_casteljau_surface(m.points, uu, vv)
            values["position"], values["normal"] = point, auto_normal(point, du, dv)
        elif attribute == "normal" and GL_AUTO_NORMAL in enabled:
            continue  # the automatic normal replaces the map's
        else:
            values[attribute] = horner_surface(m.points, uu, vv)
    return _evaluated(values)


def _evaluated(values: dict) -> Evaluated:
    color, texcoord = values.get("color"), values.get("texcoord")
    return Evaluated(
        _padded(values["position"]),
        None if color is None else color,
        values.get("normal"),
        None if texcoord is None else _padded(texcoord),
    )


def grid_steps(start: np.float32, step: np.float32, first: int, last: int) -> np.ndarray:
    """Mesa's grid parameters: `start + first * step`, then `+= step` to `last`, in float."""
    count = max(last - first + 1, 0)
    out = np.empty(count, dtype=F32)
    value = F32(start) + F32(first) * F32(step)
    for k in range(count):
        out[k] = value
        value = F32(value + step)
    return out


def grid_point(un: int, u1: np.float32, u2: np.float32, i: int) -> np.float32:
    """glEvalPoint's parameter: `i * du + u1`, du = (u2 - u1) / un in float."""
    du = F32(u2 - u1) / F32(un)
    return F32(F32(i) * du + u1)


def evaluate_mesh1(evaluators: Evaluators, enabled: set, mode: int, i1: int, i2: int) -> list:
    """glEvalMesh1 as [(glBegin mode, Evaluated)]: one GL_POINTS or GL_LINE_STRIP."""
    un, u1, u2 = evaluators.grid1
    du = F32(u2 - u1) / F32(un)
    evaluated = evaluate_curve(evaluators, enabled, grid_steps(u1, du, i1, i2))
    if evaluated is None:
        return []
    return [(GL_POINTS if mode == GL_POINT else GL_LINE_STRIP, evaluated)]


def evaluate_mesh2(
    evaluators: Evaluators, enabled: set, mode: int, i1: int, i2: int, j1: int, j2: int
) -> list:
    """glEvalMesh2 as [(glBegin mode, Evaluated)], the primitives in Mesa's order. The grid is
    evaluated once: a strip's second row, `v + dv`, is the float the next row's `v += dv` makes."""
    if not evaluators.has_vertex_map(enabled, surface=True):
        return []
    un, u1, u2, vn, v1, v2 = evaluators.grid2
    du, dv = F32(u2 - u1) / F32(un), F32(v2 - v1) / F32(vn)
    us = grid_steps(u1, du, i1, i2)
    if mode == GL_FILL:  # rows j1 .. j2 - 1, each with the row above it
        vs = grid_steps(v1, dv, j1, j2)
        if len(vs) < 2 or not len(us):
            return []
    else:
        vs = grid_steps(v1, dv, j1, j2)
        if not len(vs) or not len(us):
            return []
    nu, nv = len(us), len(vs)
    # The grid's points row by row (v outer, u inner): index j * nu + i.
    evaluated = evaluate_surface(evaluators, enabled, np.tile(us, nv), np.repeat(vs, nu))
    grid = np.arange(nu * nv).reshape(nv, nu)
    if mode == GL_POINT:
        return [(GL_POINTS, evaluated)]
    if mode == GL_LINE:
        rows = [(GL_LINE_STRIP, evaluated.take(grid[j])) for j in range(nv)]
        return rows + [(GL_LINE_STRIP, evaluated.take(grid[:, i])) for i in range(nu)]
    strips = []
    for j in range(nv - 1):
        index = np.stack([grid[j], grid[j + 1]], axis=1).reshape(-1)
        strips.append((GL_TRIANGLE_STRIP, evaluated.take(index)))
    return strips
