"""glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2, glEvalMesh1/2 and glGetMap: the
evaluators' entry points (GL 1.x §5.1). The state is app/gl/evaluator_state.py, the evaluation
app/gl/evaluation.py; the evaluated vertices enter primitive assembly as glVertex's do, so they
are batched, lit, textured and compiled into lists like any other.

- glMap1/glMap2 take PyOpenGL's spelling (the orders and the stride from the shape of the
  points: `glMap2f(target, u1, u2, v1, v2, points)`) and C's (`glMap2f(target, u1, u2, ustride,
  uorder, v1, v2, vstride, vorder, points)`). The points are copied when called; in a display list
  the copy is recorded, as Mesa's lists record it.
- glEvalCoord and glEvalPoint make one vertex of the open primitive. The attributes they evaluate
  are that vertex's only: the current colour, normal and texture coordinate stay as they were (Mesa
  restores them after each evaluation, src/mesa/vbo/vbo_exec_api.c). Outside glBegin/glEnd they
  make no vertex, as in Mesa. In a display list they evaluate when the list plays, with the maps
  and grids current then, as Mesa's lists do (app/gl/evaluator_list.py).
- glEvalMesh1/2 are commands: in a display list they are recorded and evaluate at glCallList with
  the maps and the grid current then, as Mesa's lists do."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.batch import LIT_LAYOUTS, TEXTURED, texcoord_columns
from app.gl.commands import IMMEDIATE, command
from app.gl.evaluation import (
    GL_FILL,
    GL_LINE,
    GL_POINT,
    Evaluated,
    evaluate_mesh1,
    evaluate_mesh2,
)
from app.gl.evaluator_list import defer_evaluation
from app.gl.evaluator_state import MAP1, MAP2, MAP_TARGETS, MAX_EVAL_ORDER, Map, copied_points
from app.gl.evaluator_vertices import cached, defer_vertex

F32 = np.float32
GL_COEFF, GL_ORDER, GL_DOMAIN = GL["GL_COEFF"], GL["GL_ORDER"], GL["GL_DOMAIN"]


def _shape_of(points) -> tuple[int, ...]:
    return np.shape(np.asarray(points, dtype=np.float64))


class EvaluatorCalls:
    # --- glMap1 / glMap2 ------------------------------------------------------------------
    def glMap1f(self, target, u1, u2, *rest) -> None:
        self._map1("glMap1f", target, u1, u2, rest)

    def glMap1d(self, target, u1, u2, *rest) -> None:
        self._map1("glMap1d", target, u1, u2, rest)

    def glMap2f(self, target, u1, u2, *rest) -> None:
        self._map2("glMap2f", target, u1, u2, rest)

    def glMap2d(self, target, u1, u2, *rest) -> None:
        self._map2("glMap2d", target, u1, u2, rest)

    def _map1(self, name: str, target, u1, u2, rest: tuple) -> None:
        if len(rest) == 1:  # PyOpenGL: the points' shape is (order, stride)
            points = rest[0]
            shape = _shape_of(points)
            order, stride = shape[0], (shape[1] if len(shape) > 1 else 1)
        elif len(rest) == 3:
            stride, order, points = rest
        else:
            raise TypeError(f"{name}: (target, u1, u2, points) or (target, u1, u2, stride, order, points)")
        dim = MAP_TARGETS[MAP1[target]][0] if target in MAP1 else 0
        copied = self._copied_points(name, points, dim, (int(order),), (int(stride),), int(order) >= 1)
        self.evaluator_map(name, int(target), (F32(u1), F32(u2)), (int(order),), (int(stride),), copied)

    def _map2(self, name: str, target, u1, u2, rest: tuple) -> None:
        if len(rest) == 3:  # PyOpenGL: the points' shape is (uorder, vorder, vstride)
            v1, v2, points = rest
            shape = _shape_of(points)
            if len(shape) != 3:
                raise TypeError(f"{name}: points of shape (uorder, vorder, components), not {shape}")
            uorder, vorder, vstride = shape
            ustride = vstride * vorder
        elif len(rest) == 7:
            ustride, uorder, v1, v2, vstride, vorder, points = rest
        else:
            raise TypeError(
                f"{name}: (target, u1, u2, v1, v2, points) or "
                "(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)"
            )
        orders, strides = (int(uorder), int(vorder)), (int(ustride), int(vstride))
        dim = MAP_TARGETS[MAP2[target]][0] if target in MAP2 else 0
        copied = self._copied_points(name, points, dim, orders, strides, min(orders) >= 1)
        domain = (F32(u1), F32(u2), F32(v1), F32(v2))
        self.evaluator_map(name, int(target), domain, orders, strides, copied)

    def _copied_points(self, name, points, dim, orders, strides, valid_orders: bool):
        """The control points, copied now (a list records the copy); None where the call is an
        error that evaluator_map records (no target, bad orders or strides)."""
        if not dim or not valid_orders or max(orders) > MAX_EVAL_ORDER or min(strides) < dim:
            return None
        try:
            return copied_points(points, dim, orders, strides)
        except ValueError as error:
            raise ValueError(f"{name}: the control points are too few: {error}") from None

    @command()
    def evaluator_map(self, name: str, target: int, domain: tuple, orders: tuple, strides: tuple, points):
        """glMap1/glMap2 after the points are copied: Mesa's checks, in its order, then the map."""
        surface = len(orders) == 2
        if domain[0] == domain[1] or (surface and domain[2] == domain[3]):
            return self.errors.record("GL_INVALID_VALUE", f"{name}: u1 == u2 or v1 == v2")
        if any(order < 1 or order > MAX_EVAL_ORDER for order in orders):
            return self.errors.record("GL_INVALID_VALUE", f"{name}: order outside 1..{MAX_EVAL_ORDER}")
        maps = self.state.evaluators.map2 if surface else self.state.evaluators.map1
        targets = MAP2 if surface else MAP1
        if target not in targets:
            return self.errors.record("GL_INVALID_ENUM", f"{name}: target {target}")
        if min(strides) < MAP_TARGETS[targets[target]][0]:
            return self.errors.record("GL_INVALID_VALUE", f"{name}: a stride below the components")
        maps[targets[target]] = Map(points, *domain)

    # --- glMapGrid -----------------------------------------------------------------------
    @command()
    def glMapGrid1f(self, un, u1, u2) -> None:
        if int(un) < 1:
            return self.errors.record("GL_INVALID_VALUE", "glMapGrid1: un < 1")
        self.state.evaluators.grid1 = (int(un), F32(u1), F32(u2))

    glMapGrid1d = glMapGrid1f

    @command()
    def glMapGrid2f(self, un, u1, u2, vn, v1, v2) -> None:
        if int(un) < 1 or int(vn) < 1:
            return self.errors.record("GL_INVALID_VALUE", "glMapGrid2: un or vn < 1")
        self.state.evaluators.grid2 = (int(un), F32(u1), F32(u2), int(vn), F32(v1), F32(v2))

    glMapGrid2d = glMapGrid2f

    # --- glEvalMesh ------------------------------------------------------------------------
    @command()
    def glEvalMesh1(self, mode, i1, i2) -> None:
        if mode not in (GL_POINT, GL_LINE):
            return self.errors.record("GL_INVALID_ENUM", f"glEvalMesh1({mode})")
        ev, enabled, args = self.state.evaluators, self.state.enabled, (int(mode), int(i1), int(i2))
        key = ("mesh1", ev.grid1, args)
        for primitive, evaluated in cached(
            ev, enabled, False, key, lambda: evaluate_mesh1(ev, enabled, *args)
        ):
            self.draw_evaluated(primitive, evaluated)
        self._drawn_if_played()

    @command()
    def glEvalMesh2(self, mode, i1, i2, j1, j2) -> None:
        if mode not in (GL_POINT, GL_LINE, GL_FILL):
            return self.errors.record("GL_INVALID_ENUM", f"glEvalMesh2({mode})")
        ev, enabled = self.state.evaluators, self.state.enabled
        args = (int(mode), int(i1), int(i2), int(j1), int(j2))
        key = ("mesh2", ev.grid2, args)  # a program draws the same mesh frame after frame
        for primitive, evaluated in cached(
            ev, enabled, True, key, lambda: evaluate_mesh2(ev, enabled, *args)
        ):
            self.draw_evaluated(primitive, evaluated)
        self._drawn_if_played()

    def _drawn_if_played(self) -> None:
        """A list plays its commands without flushing the batch before each: a mesh it evaluates is
        drawn at once, before the list's next command changes the state it is drawn with."""
        if self.lists.depth:
            self.batch.flush()

    def draw_evaluated(self, mode: int, evaluated: Evaluated) -> None:
        """One primitive of evaluated vertices, handed to assembly as one array in the layout
        glBegin chose (the vertex-array path): the current values where no map gave one."""
        assembly = self.assembly
        assembly.begin(mode)
        layout = assembly.layout
        row = np.array((0.0, 0.0, 0.0, 1.0) + tuple(self.current.values), dtype=F32)
        vertices = np.tile(row, (len(evaluated.position), 1))
        vertices[:, 0:4] = evaluated.position
        normal_at = 4 if layout in LIT_LAYOUTS else 8
        if evaluated.color is not None and normal_at == 8:
            vertices[:, 4:8] = evaluated.color
        if evaluated.normal is not None:
            vertices[:, normal_at : normal_at + 3] = evaluated.normal
        if evaluated.texcoord is not None and layout in TEXTURED:
            vertices[:, texcoord_columns(layout)] = evaluated.texcoord
        assembly.end(vertices=vertices)

    # --- glEvalCoord / glEvalPoint: one vertex of the open primitive ---------------------------
    # The parameters are kept as given; they become float32 where they are evaluated
    # (app/gl/evaluator_vertices.py, `parameters`), as Mesa's glEvalCoord*d round them.
    def glEvalCoord1f(self, u) -> None:
        if self.assembly.mode is not None:
            self._evaluate_vertex(("coord1", u))

    glEvalCoord1d = glEvalCoord1f

    def glEvalCoord1fv(self, u) -> None:
        self.glEvalCoord1f(u[0])

    glEvalCoord1dv = glEvalCoord1fv

    def glEvalCoord2f(self, u, v) -> None:
        if self.assembly.mode is not None:
            self._evaluate_vertex(("coord2", u, v))

    glEvalCoord2d = glEvalCoord2f

    def glEvalCoord2fv(self, uv) -> None:
        self.glEvalCoord2f(uv[0], uv[1])

    glEvalCoord2dv = glEvalCoord2fv

    def glEvalPoint1(self, i) -> None:
        if self.assembly.mode is not None:
            self._evaluate_vertex(("point1", int(i)))

    def glEvalPoint2(self, i, j) -> None:
        if self.assembly.mode is not None:
            self._evaluate_vertex(("point2", int(i), int(j)))

    def _evaluate_vertex(self, mark: tuple) -> None:
        """A vertex, inside glBegin/glEnd only (none outside, as in Mesa), evaluated with the
        primitive's others at glEnd (app/gl/evaluator_vertices.py); while a list compiles, when
        the list plays (app/gl/evaluator_list.py)."""
        if self.lists.compiling is not None:
            return defer_evaluation(self, mark)
        defer_vertex(self, mark)

    # --- glGetMap ---------------------------------------------------------------------------
    def _get_map(self, target, query) -> np.ndarray | None:
        ev = self.state.evaluators
        if target in MAP1:
            m, surface = ev.map1[MAP1[target]], False
        elif target in MAP2:
            m, surface = ev.map2[MAP2[target]], True
        else:
            self.errors.record("GL_INVALID_ENUM", f"glGetMap target {target}")
            return None
        if query == GL_COEFF:
            return m.points.reshape(-1).astype(np.float64)
        if query == GL_ORDER:
            return np.array(m.points.shape[:-1], dtype=np.float64)
        if query == GL_DOMAIN:
            domain = (m.u1, m.u2, m.v1, m.v2) if surface else (m.u1, m.u2)
            return np.array(domain, dtype=np.float64)
        self.errors.record("GL_INVALID_ENUM", f"glGetMap query {query}")
        return None

    def _answer(self, value, out, dtype):
        if value is None:
            return None
        value = np.rint(value).astype(dtype) if dtype == np.int32 else value.astype(dtype)
        if out is not None:
            np.asarray(out).reshape(-1)[: value.size] = value
            return out
        return value

    @command(flush=False, compiled=IMMEDIATE)
    def glGetMapdv(self, target, query, out=None):
        return self._answer(self._get_map(target, query), out, np.float64)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetMapfv(self, target, query, out=None):
        return self._answer(self._get_map(target, query), out, np.float32)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetMapiv(self, target, query, out=None):
        return self._answer(self._get_map(target, query), out, np.int32)
