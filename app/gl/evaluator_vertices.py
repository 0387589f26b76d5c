"""glEvalCoord and glEvalPoint between glBegin and glEnd in immediate mode: evaluated at glEnd, all
of the primitive's at once. Nothing an evaluation reads can change inside glBegin/glEnd (GL refuses
glMap, glMapGrid and glEnable there), so evaluating at glEnd is evaluating at the call; done one
vertex at a time, numpy's per-call cost made the Red Book's bezsurf (558 glEvalCoord2f a frame)
60 times slower than Mesa.

At the primitive's first evaluation a `PendingEvaluations` takes the batch's place as primitive
assembly's sink (app/gl/assembly.py), and each evaluation adds a placeholder vertex carrying the
current values (so a glColor between two evaluations reaches the second, as in GL). At glEnd the
placeholders get their evaluated position and mapped attributes, and the primitive goes on to the
batch as one array. The evaluations are cached by the maps they used and their parameters, so a
program drawing the same curve every frame evaluates it once."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.batch import FLOATS, LIT_LAYOUTS, TEXTURED, texcoord_columns
from app.gl.evaluation import evaluate_curve, evaluate_surface
from app.gl.evaluator_state import EVALUATOR_CAPS, Evaluators

F32 = np.float32
_CAPS = tuple(sorted(EVALUATOR_CAPS))
CACHE_SIZE = 64
_CURVE, _SURFACE = (
    (GL["GL_MAP1_VERTEX_3"], GL["GL_MAP1_VERTEX_4"]),
    (GL["GL_MAP2_VERTEX_3"], GL["GL_MAP2_VERTEX_4"]),
)
VERTEX_MAPS = {"coord1": _CURVE, "point1": _CURVE, "coord2": _SURFACE, "point2": _SURFACE}


class PendingEvaluations:
    """The sink of one immediate-mode primitive with evaluations in it, in front of the batch."""

    def __init__(self, gl) -> None:
        self.gl = gl
        self.sink = gl.assembly.sink
        self.marks: dict[int, tuple] = {}  # vertex index -> ("coord1", u) ... ("point2", i, j)

    def _restore(self) -> None:
        if self.gl.assembly.sink is self:
            self.gl.assembly.sink = self.sink

    def layout_for(self, state) -> str:
        """A glBegin after a primitive that assembly dropped (too few vertices): the batch again."""
        self._restore()
        return self.sink.layout_for(state)

    def wants_edge_flags(self, state) -> bool:
        return self.sink.wants_edge_flags(state)

    def add(self, kind, layout, vertices, indices, clipped=None, edges=None) -> None:
        self._restore()
        rows = np.array(vertices, dtype=F32).reshape(-1, FLOATS[layout])
        fill_evaluated(self.gl.state, rows, layout, self.marks)
        self.sink.add(kind, layout, rows, indices, clipped, edges)


def defer_vertex(gl, mark: tuple) -> None:
    """An evaluation in the open primitive: a placeholder vertex, evaluated at glEnd. Without a
    vertex map an evaluation makes no vertex (and the maps cannot change before glEnd)."""
    enabled = gl.state.enabled
    vertex_3, vertex_4 = VERTEX_MAPS[mark[0]]
    if vertex_3 not in enabled and vertex_4 not in enabled:
        return
    sink = gl.assembly.sink
    if not isinstance(sink, PendingEvaluations):
        sink = PendingEvaluations(gl)
        gl.assembly.sink = sink
    current = gl.current
    sink.marks[len(current.floats) // FLOATS[gl.assembly.layout]] = mark
    current.vertex4(0.0, 0.0, 0.0, 1.0)


def fill_evaluated(state, rows: np.ndarray, layout: str, marks: dict) -> None:
    """Write each mark's evaluation into its row: the position, and the colour, normal and texture
    coordinate where a map gave them and the layout carries them."""
    ev = state.evaluators
    normal_at = 4 if layout in LIT_LAYOUTS else 8
    for surface in (False, True):
        kinds = ("coord2", "point2") if surface else ("coord1", "point1")
        index = [i for i, mark in marks.items() if mark[0] in kinds]
        if not index:
            continue
        evaluated = _evaluated(ev, state.enabled, [marks[i] for i in index], surface)
        rows[index, 0:4] = evaluated.position
        if evaluated.color is not None and normal_at == 8:
            rows[index, 4:8] = evaluated.color
        if evaluated.normal is not None:
            rows[index, normal_at : normal_at + 3] = evaluated.normal
        if evaluated.texcoord is not None and layout in TEXTURED:
            rows[index, texcoord_columns(layout)] = evaluated.texcoord


def parameters(ev: Evaluators, marks: list, surface: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """The (u, v) of each mark: glEvalCoord's own, glEvalPoint's `i * du + u1` of the grid."""
    kinds = {mark[0] for mark in marks}
    if kinds == {"coord2"}:  # the common case, in one conversion each (a float64 rounds as F32 does)
        return np.array([m[1] for m in marks], dtype=F32), np.array([m[2] for m in marks], dtype=F32)
    if kinds == {"coord1"}:
        return np.array([m[1] for m in marks], dtype=F32), None
    n = len(marks)
    u = np.empty(n, dtype=F32)
    v = np.empty(n, dtype=F32) if surface else None
    grid = ev.grid2 if surface else ev.grid1
    du = F32(grid[2] - grid[1]) / F32(grid[0])
    dv = F32(grid[5] - grid[4]) / F32(grid[3]) if surface else None
    for k, mark in enumerate(marks):
        if mark[0].startswith("coord"):
            u[k] = mark[1]
            if surface:
                v[k] = mark[2]
        else:
            u[k] = F32(F32(mark[1]) * du + grid[1])
            if surface:
                v[k] = F32(F32(mark[2]) * dv + grid[4])
    return u, v


def _evaluated(ev: Evaluators, enabled: set, marks: list, surface: bool):
    u, v = parameters(ev, marks, surface)
    key = (u.tobytes(), None if v is None else v.tobytes())
    if surface:
        return cached(ev, enabled, True, key, lambda: evaluate_surface(ev, enabled, u, v))
    return cached(ev, enabled, False, key, lambda: evaluate_curve(ev, enabled, u))


def cached(ev: Evaluators, enabled: set, surface: bool, key: tuple, compute):
    """`compute()`, remembered by the maps of its dimension (by identity: glMap replaces a map,
    never changes it), which of them are enabled, and `key` (what else it reads)."""
    maps = ev.map2 if surface else ev.map1
    on = tuple(cap in enabled for cap in _CAPS)
    full = (surface, on, tuple(id(m) for m in maps.values()), key)
    cache = ev.cache
    hit = cache.get(full)
    if hit is not None:
        return hit[0]
    value = compute()
    if len(cache) >= CACHE_SIZE:
        cache.pop(next(iter(cache)))
    cache[full] = (value, tuple(maps.values()))  # the maps kept alive: their ids stay theirs
    return value
