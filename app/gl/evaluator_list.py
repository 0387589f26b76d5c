"""glEvalCoord and glEvalPoint between glBegin and glEnd while a display list compiles. Mesa records
them as commands and evaluates them when the list plays, with the maps and grids current then
(its display-list compiler falls back to recording the primitive call by call there). The
emulation's lists hold whole primitives, so such a primitive is recorded differently:

- at the first evaluation in it, an `EvaluatedPrimitive` takes the list's place as primitive
  assembly's sink (app/gl/assembly.py) for this one primitive, and each evaluation adds a marked
  placeholder vertex (carrying the list's view of the current values, as any vertex does);
- at glEnd the primitive's vertices and marks are recorded into the list as one command,
  `replay`, which at glCallList issues the primitive through immediate mode: the plain vertices as
  compiled (the caller's current values where the list left them unknown), the marked ones
  evaluated then (app/gl/evaluator_vertices.py).

Refused by name (NotImplementedError), not drawn differently: such a primitive with glMaterial in
it, or one that sets the colour, normal or texture coordinate after a vertex that left it to the
caller (Mesa's "dangling" attributes, which its immediate replay would take from the caller)."""

from __future__ import annotations

import numpy as np

from app.gl.batch import FLOATS, MATERIAL_TEX, WITH_MATERIAL
from app.gl.commands import unsupported
from app.gl.evaluator_vertices import defer_vertex

# The attribute columns of a list's vertices (BASIC_TEX: position, colour, normal, texcoord).
COLOR, NORMAL, TEXCOORD = slice(4, 8), slice(8, 11), slice(11, 15)


class EvaluatedPrimitive:
    """The sink of one primitive of a compiling list that has evaluations in it."""

    def __init__(self, gl, mode: int) -> None:
        self.gl = gl
        self.mode = mode
        self.list_sink = gl.assembly.sink
        self.marks: dict[int, tuple] = {}  # vertex index -> the evaluation's mark

    def _restore(self) -> None:
        if self.gl.assembly.sink is self:
            self.gl.assembly.sink = self.list_sink

    def layout_for(self, state) -> str:
        """A glBegin after a primitive that assembly dropped (too few vertices): the list again."""
        self._restore()
        return self.list_sink.layout_for(state)

    def wants_edge_flags(self, state) -> bool:
        return False  # replayed through immediate mode, which finds its own edges

    def add(self, kind, layout, vertices, indices, clipped=None, edges=None) -> None:
        self._restore()
        if layout in (WITH_MATERIAL, MATERIAL_TEX):
            raise unsupported("glEvalCoord/glEvalPoint", "glMaterial in the same primitive of a display list")
        rows = np.asarray(vertices, dtype=np.float32).reshape(-1, FLOATS[layout])
        for columns in (COLOR, NORMAL, TEXCOORD):
            unknown = np.isnan(rows[:, columns.start])
            if unknown.any() and not unknown.all():
                raise unsupported(
                    "glEvalCoord/glEvalPoint",
                    "a primitive of a display list that sets a current attribute after a vertex that "
                    "left it to the caller",
                )
        self.gl.lists.record(self.gl, replay, (self.mode, rows, dict(self.marks)), {}, False)


def defer_evaluation(gl, mark: tuple) -> None:
    """An evaluation inside the open primitive of a compiling list: a marked placeholder vertex."""
    sink = gl.assembly.sink
    if not isinstance(sink, EvaluatedPrimitive):
        sink = EvaluatedPrimitive(gl, gl.assembly.mode)
        gl.assembly.sink = sink
    current = gl.current
    sink.marks[len(current.floats) // FLOATS[gl.assembly.layout]] = mark
    current.vertex4(0.0, 0.0, 0.0, 1.0)  # its position and mapped attributes come at playback


def replay(gl, mode: int, rows: np.ndarray, marks: dict) -> None:
    """The recorded primitive, issued through immediate mode as the list plays."""
    current = gl.current
    saved = (current.color, current.normal, current.texcoord)
    filled = rows.copy()
    for columns, value in zip((COLOR, NORMAL, TEXCOORD), saved, strict=True):
        unknown = np.isnan(filled[:, columns.start])
        filled[unknown, columns] = value
    gl.assembly.begin(mode)
    for index, row in enumerate(filled.tolist()):
        current.set_color(tuple(row[COLOR]))
        current.set_normal(tuple(row[NORMAL]))
        current.set_texcoord(tuple(row[TEXCOORD]))
        mark = marks.get(index)
        if mark is None:
            current.vertex4(*row[:4])
        else:
            defer_vertex(gl, mark)
    gl.assembly.end()
    gl.batch.flush()  # drawn now: the list's next commands play without flushing the batch
    current.set_color(saved[0])
    current.set_normal(saved[1])
    current.set_texcoord(saved[2])
