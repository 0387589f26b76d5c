"""Display lists (GL 1.x §5.4): the stage that compiles and plays them (its entry points are in
app/gl/display_list_calls.py).

Compiling records what GL records, through the pipeline's own seams: commands arrive from the
command seam (app/gl/commands.py) as (function, arguments), replayed on glCallList; geometry arrives
from primitive assembly (app/gl/assembly.py) as the stage's sink, in place of the draw batch — each
primitive already assembled into triangles, lines or points, merged into one vertex buffer and one
index buffer per run of consecutive primitives of one kind and layout, uploaded once. Playback draws
them through the same draw stage as immediate mode, so lighting and every other state apply at
call time, as in GL.

A list does not bake in what it does not set. While compiling, the current colour, normal and
materials hold the list's own view of them (`Compiling.view`), which starts unknown (NaN) and
becomes known where the list sets a value (glColor, glNormal, glMaterial; after a nested glCallList
it is unknown again, as that list may be redefined). Vertices carry the view, so a vertex made
before the list set its colour carries NaN there; at playback those entries take the colour, normal
or material current at that moment (`ListDraw.bring_up_to_date`, a rewrite only when it changed
since the last call). The list's own settings persist after it, as in GL: where the view changed,
a "current" entry sets the known values, at the next command, nested call or glEndList.

Where a run's vertices leave an attribute to the caller only in part (a glColor after the run's
first vertex), Mesa's lists cannot hold it as a vertex attribute ("dangling" references) and play
the run back through immediate mode, whose GL_QUADS split is the per-draw one of immediate mode
(app/gl/primitives.py); such a run keeps both splits and chooses as the batch does.

GL_COMPILE_AND_EXECUTE runs the list's commands as they would run after a GL_COMPILE: the list is
played up to where it was compiled before any command GL executes immediately (a glGet sees the
effects of the commands before it) and at glEndList."""

from __future__ import annotations

import ctypes
import math
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from app.enums import GL
from app.gl.batch import (
    BASIC_MULTI,
    MATERIAL_LAYOUTS,
    TEXCOORD_UNITS,
    index_dtype,
    to_array,
    vertex_array,
)
from app.gl.constant_color import may_gain, primitives_share_color
from app.gl.draw_batch import CONSTANT_COLOR_SHAPES, SHAPES, takes_pipeline
from app.gl.lighting_state import MATERIAL_PROPERTIES
from app.gl.line_stipple import stipple_on
from app.gl.list_front_faces import ListFrontFaces
from app.gl.polygon_edges import corner_flags
from app.gl.primitives import LINES
from app.gl.shader_key import DrawShape
from app.gl.texture_units import UNITS
from app.models.materials import MaterialState

GL_LINE = GL["GL_LINE"]
GL_COMPILE, GL_COMPILE_AND_EXECUTE = 0x1300, 0x1301
MAX_LIST_NESTING = 64  # GL_MAX_LIST_NESTING
NAN = float("nan")
UNKNOWN_COLOR, UNKNOWN_NORMAL = (NAN,) * 4, (NAN,) * 3
UNKNOWN_TEXCOORDS = ((NAN,) * 4,) * UNITS  # every texture unit's coordinate


def unknown_material() -> MaterialState:
    return MaterialState(UNKNOWN_COLOR, UNKNOWN_COLOR, UNKNOWN_COLOR, UNKNOWN_COLOR, NAN)


def _known(values: tuple) -> bool:
    return not math.isnan(values[0])


@dataclass
class ListDraw:
    """One run of primitives: its vertices as compiled (NaN where the list left an attribute to the
    caller), where those are, and the GL buffers and vertex arrays drawing them."""

    kind: str
    layout: str
    vertices: np.ndarray  # (n, floats of the layout) float32
    indices: np.ndarray
    inherited: np.ndarray | None  # (n, floats) bool: entries taken from the current values at playback
    edge_flags: np.ndarray | None  # one float per triangle corner (line mode), None if all are edges
    # Played back as immediate mode plays it: the split of an unclipped draw, and its edge flags.
    unclipped: tuple[np.ndarray, np.ndarray | None] | None = None
    buffer: object = None
    index_buffers: tuple = ()  # the indices' buffer, and the unclipped ones' where they differ
    written: bytes | None = None  # the current values the buffer last received for `inherited`
    drawn: np.ndarray | None = None  # the vertices as the buffer holds them
    modes: tuple = ()  # per primitive: (its glBegin mode, its primitives), for selection and feedback
    # (the drawn vertices and indices looked at, whether their primitives share one colour each)
    _shares_color: tuple | None = None
    front_faces: ListFrontFaces = field(default_factory=ListFrontFaces)  # its hidden faces left out

    def shape(self, state, indices: np.ndarray) -> DrawShape:
        """The draw's shape: with a flat colour where each primitive's vertices share one (looked at
        once per drawn vertices, which change only with an inherited current value)."""
        if not may_gain(state, self.layout):
            return SHAPES[self.kind, self.layout]
        seen = self._shares_color
        if seen is None or seen[0] is not self.drawn or seen[1] is not indices:
            seen = (self.drawn, indices, primitives_share_color(self.kind, self.drawn, indices))
            self._shares_color = seen
        return (CONSTANT_COLOR_SHAPES if seen[2] else SHAPES)[self.kind, self.layout]

    def bring_up_to_date(self, row: np.ndarray) -> None:
        """Write `row` (the current values, a whole vertex's worth) into the inherited entries, if it
        changed since the last call."""
        raw = row.tobytes()
        if raw == self.written:
            return
        self.drawn = np.where(self.inherited, row, self.vertices)
        self.buffer.orphan()
        self.buffer.write(self.drawn)
        self.written = raw


@dataclass
class DisplayList:
    ops: list = field(default_factory=list)
    buffers: list = field(default_factory=list)
    arrays: dict = field(default_factory=dict)  # (draw index, program glo) -> vertex array

    def release(self) -> None:
        for vao in self.arrays.values():
            vao.release()
        for buffer in self.buffers:
            buffer.release()
        for op in self.ops:
            if op[0] == "draw":
                op[1].front_faces.release()


@dataclass
class Compiling:
    name: int
    mode: int
    target: DisplayList
    real: tuple  # the current colour, normal, front and back material, texcoord outside the list
    view: tuple  # the list's view of them, as last written into its ops
    geometry_key: tuple | None = None
    geometry: list = field(default_factory=list)
    edge_flags: list = field(default_factory=list)  # per primitive: (corners, flags or None)
    modes: list = field(default_factory=list)  # per primitive: (its glBegin mode, its primitives)
    played: int = 0  # GL_COMPILE_AND_EXECUTE: how many ops have run


class DisplayLists:
    def __init__(self, ctx, state, assembly, batch, draw) -> None:
        self.ctx = ctx
        self.state = state
        self.assembly = assembly
        self.batch = batch
        self.draw = draw
        self.lists: dict[int, DisplayList] = {}
        self.compiling: Compiling | None = None
        self.base = 0
        self.depth = 0  # glCallList nesting
        # The list being compiled while a command runs outside it (glGet's GL_LIST_INDEX sees it).
        self.suspended: Compiling | None = None
        self.divert = None  # the render-mode pipeline outside GL_RENDER (app/gl/render_mode_pipeline.py)
        self.meshes = None  # the GLUT meshes' stage, whose `hide_back_faces` switch covers lists too

    def release(self) -> None:
        """Every list's buffers and vertex arrays (the context is going away)."""
        for display_list in self.lists.values():
            display_list.release()
        self.lists.clear()
        if self.compiling is not None:
            self.compiling.target.release()
            self.compiling = None

    # --- the current values: outside the list and as the list sees them -------------------
    def _values(self) -> tuple:
        lit = self.state.lighting
        current = self.state.current
        return (current.color, current.normal, lit.front, lit.back, tuple(current.texcoords))

    def _load(self, values: tuple) -> None:
        color, normal, front, back, texcoords = values
        self.state.current.load(color, normal)
        for unit, texcoord in enumerate(texcoords):
            self.state.current.set_texcoord(texcoord, unit)
        lit = self.state.lighting
        lit.front, lit.back = front, back
        lit.touch_material()

    def _unknown_view(self) -> tuple:
        return (UNKNOWN_COLOR, UNKNOWN_NORMAL, unknown_material(), unknown_material(), UNKNOWN_TEXCOORDS)

    def _write_view(self) -> None:
        """A "current" entry for what the list set since the last one."""
        compiling = self.compiling
        color, normal, front, back, texcoords = self._values()
        last_color, last_normal, last_front, last_back, last_texcoords = compiling.view
        materials = None
        if front.values() != last_front.values() or back.values() != last_back.values():
            materials = (front.copy(), back.copy())
        changed_color = color if color != last_color and _known(color) else None
        changed_normal = normal if normal != last_normal and _known(normal) else None
        changed_texcoords = tuple(
            texcoord if texcoord != last and _known(texcoord) else None
            for texcoord, last in zip(texcoords, last_texcoords, strict=True)
        )
        changed = any(t is not None for t in changed_texcoords)
        if changed_color or changed_normal or materials or changed:
            compiling.target.ops.append(
                ("current", changed_color, changed_normal, materials, changed_texcoords if changed else None)
            )
        compiling.view = (color, normal, front.copy(), back.copy(), texcoords)

    # --- compiling ------------------------------------------------------------------------
    def begin(self, name: int, mode: int) -> None:
        real = self._values()
        unknown = self._unknown_view()
        self.compiling = Compiling(name, mode, DisplayList(), real, unknown)
        self._load(self._unknown_view())
        self.assembly.sink = self

    def end(self, gl) -> None:
        compiling = self.compiling
        self._close_geometry()
        self._write_view()
        self._load(compiling.real)
        self.compiling = None
        self.assembly.sink = self.batch
        old = self.lists.get(compiling.name)
        if old is not None:
            old.release()
        self.lists[compiling.name] = compiling.target
        if compiling.mode == GL_COMPILE_AND_EXECUTE:
            self._play_ops(gl, compiling.target, compiling.played)

    def record(self, gl, function, args, kwargs, attribute: bool):
        self._close_geometry()
        self._write_view()
        self.compiling.target.ops.append(("call", function, _copied(args), kwargs))
        if attribute:  # runs on the list's view: later vertices of the list carry its values
            return function(gl, *args, **kwargs)
        return None

    def call_inside(self, names, offset_by_base: bool = False) -> None:
        """glCallList (one name) or glCallLists (names offset by glListBase's base at playback) while
        compiling: recorded by name; what the lists leave current is unknown."""
        self._close_geometry()
        self._write_view()
        self.compiling.target.ops.append(("lists", names) if offset_by_base else ("list", names))
        self._load(self._unknown_view())
        self.compiling.view = self._unknown_view()

    def forget_current(self) -> None:
        """While compiling: what is current after the command just recorded is unknown to the list
        (a glPopAttrib may restore any of it), as after a nested glCallList."""
        self._load(self._unknown_view())
        self.compiling.view = self._unknown_view()

    @contextmanager
    def _outside(self, gl):
        """The state as it is outside the list being compiled (with GL_COMPILE_AND_EXECUTE, after
        the list so far has run)."""
        compiling = self.compiling
        self._close_geometry()
        self._write_view()
        view = self._values()
        self._load(compiling.real)
        self.compiling = None
        self.suspended = compiling
        self.assembly.sink = self.batch
        try:
            if compiling.mode == GL_COMPILE_AND_EXECUTE:
                self._play_ops(gl, compiling.target, compiling.played)
                compiling.played = len(compiling.target.ops)
            yield
        finally:
            compiling.real = self._values()
            self.batch.flush()
            self._load(view)
            self.compiling = compiling
            self.suspended = None
            self.assembly.sink = self

    def outside_list(self, gl, function, args, kwargs):
        """A command GL executes immediately even while compiling."""
        with self._outside(gl):
            return function(gl, *args, **kwargs)

    # --- the sink's side: primitives from assembly -------------------------------------------
    def layout_for(self, state) -> str:
        """A list records the colour and the texture coordinate whatever the state: it may be played
        back with lighting off or texturing on."""
        return BASIC_MULTI  # every unit's coordinate

    def wants_edge_flags(self, state) -> bool:
        """A list may be played back in line mode: it keeps its polygons' edge flags whatever the mode."""
        return True

    def add(
        self, kind: str, layout: str, vertices: list, indices: np.ndarray, clipped=None, edges=None
    ) -> None:
        compiling = self.compiling
        key = (kind, layout)
        if compiling.geometry_key != key:
            self._close_geometry()
            compiling.geometry_key = key
        # Lists keep each primitive's vertices once and its triangles as indices, as the batch does,
        # so playback lights every vertex once (a 32-strip sphere: 2112 vertices instead of 6144).
        # Smooth quads take the 1–3 diagonal, as Mesa's compiled lists have them whether or not the
        # draw is clipped (measured: immediate mode's 0–2 split differs inside the view).
        chosen = indices if clipped is None else clipped
        rows = vertices if isinstance(vertices, np.ndarray) else to_array([vertices], layout)
        compiling.geometry.append((rows, chosen, indices))
        flags = None if edges is None else edges[0 if clipped is None else 1]
        unclipped_flags = None if edges is None else edges[0]
        compiling.edge_flags.append((len(chosen), flags, unclipped_flags))
        compiling.modes.append((self.assembly.last_mode, len(chosen)))

    def _close_geometry(self) -> None:
        compiling = self.compiling
        if compiling is None or not compiling.geometry:
            return
        kind, layout = compiling.geometry_key
        parts = compiling.geometry
        vertices = np.ascontiguousarray(np.concatenate([p[0] for p in parts]), dtype=np.float32)
        offsets = np.cumsum([0] + [len(p[0]) for p in parts[:-1]])
        dtype = index_dtype(len(vertices))
        indices, unclipped = (
            np.ascontiguousarray(
                np.concatenate([p[which].astype(np.int64) + o for p, o in zip(parts, offsets, strict=True)]),
                dtype=dtype,
            )
            for which in (1, 2)
        )
        inherited = np.isnan(vertices)
        inherited[:, :4] = False  # positions are the program's own
        flags, unclipped_flags = (
            _corner_flags([(e[0], e[which]) for e in compiling.edge_flags]) for which in (1, 2)
        )
        run = ListDraw(kind, layout, vertices, indices, inherited if inherited.any() else None, flags)
        if _in_part(inherited) and not np.array_equal(indices, unclipped):
            run.unclipped = (unclipped, unclipped_flags)
        run.drawn = vertices
        run.modes = tuple(compiling.modes)
        target = compiling.target
        run.buffer = self.ctx.buffer(vertices.tobytes())
        run.index_buffers = (self.ctx.buffer(indices.tobytes()),)
        if run.unclipped is not None:
            run.index_buffers += (self.ctx.buffer(unclipped.tobytes()),)
        target.buffers += [run.buffer, *run.index_buffers]
        target.ops.append(("draw", run))
        compiling.geometry, compiling.geometry_key, compiling.edge_flags = [], None, []
        compiling.modes = []

    # --- playback -------------------------------------------------------------------------
    def play(self, gl, name: int) -> None:
        display_list = self.lists.get(name)
        if display_list is None or self.depth >= MAX_LIST_NESTING:
            return
        self._play_ops(gl, display_list, 0)

    def _play_ops(self, gl, display_list: DisplayList, start: int) -> None:
        self.depth += 1
        try:
            for index in range(start, len(display_list.ops)):
                op = display_list.ops[index]
                what = op[0]
                if what == "call":
                    op[1](gl, *op[2], **op[3])
                elif what == "draw":
                    self._play_draw(display_list, index, op[1])
                elif what == "current":
                    self._play_current(*op[1:])
                elif what == "list":
                    self.play(gl, op[1])
                elif what == "lists":
                    for offset in op[1]:
                        self.play(gl, self.base + offset)
        finally:
            self.depth -= 1

    def _current_row(self, layout: str) -> np.ndarray:
        """A whole vertex of `layout` holding the current values (the position is never used)."""
        lit = self.state.lighting
        current = self.state.current
        row = (0.0, 0.0, 0.0, 0.0) + current.color + current.normal
        if layout in MATERIAL_LAYOUTS:
            row += lit.front.values() + lit.back.values()
        if layout in TEXCOORD_UNITS:
            row += sum(current.texcoords[: TEXCOORD_UNITS[layout]], ())
        return np.array(row, dtype=np.float32)

    def _play_draw(self, display_list: DisplayList, index: int, run: ListDraw) -> None:
        self.batch.flush()
        if run.inherited is not None:
            run.bring_up_to_date(self._current_row(run.layout))
        if stipple_on(self.state) and (run.kind == LINES or GL_LINE in self.state.polygon_mode):
            drawn = run.drawn if run.drawn is not None else run.vertices
            outline = False if run.kind == LINES else run.edge_flags
            return self.batch.draw_stippled(run.layout, drawn, run.indices, outline)
        which, indices, flags = 0, run.indices, run.edge_flags
        if self.divert is not None:
            edges = None if flags is None else flags.reshape(-1, 3) > 0.5
            return self.divert.primitives(run.kind, run.layout, run.drawn, indices, edges, run.modes)
        if run.unclipped is not None and not takes_pipeline(run.drawn, self.state):
            which, (indices, flags) = 1, run.unclipped
        hiding = self.meshes is not None and self.meshes.hide_back_faces
        front = run.front_faces.front(run, indices, self.state) if hiding else None
        shape = run.shape(self.state, indices)
        program = self.draw.program(shape)
        if front is not None:  # filled faces only (hidden_faces.state_allows): no outlines to draw
            vao = run.front_faces.vertex_array(self.ctx, program, run, front)
            return self.draw.draw(run.kind, vao, front.size)
        vao = display_list.arrays.get((index, which, program.glo))
        if vao is None:
            vao = display_list.arrays[(index, which, program.glo)] = vertex_array(
                self.ctx, program, run.buffer, run.layout, run.index_buffers[which], indices.itemsize
            )
        outlines = None
        if flags is not None:

            def outlines():
                corners = self.ctx.buffer(run.drawn[indices])
                return self.draw.outlines(shape, run.layout, corners, flags)

        self.draw.draw(run.kind, vao, len(indices), outlines)

    def _play_current(self, color, normal, materials, texcoords=None) -> None:
        current = self.state.current
        current.load(color or current.color, normal or current.normal)
        for unit, texcoord in enumerate(texcoords or ()):
            if texcoord is not None:
                current.set_texcoord(texcoord, unit)
        if materials is not None:
            lit = self.state.lighting
            for played, live in zip(materials, (lit.front, lit.back), strict=True):
                for name in (*MATERIAL_PROPERTIES, "shininess"):
                    value = getattr(played, name)
                    if _known(value if name != "shininess" else (value,)):
                        setattr(live, name, value)
            lit.touch_material()


def _copied(args: tuple) -> tuple:
    """The arguments as they are now: GL copies what a command reads when the list is compiled, so
    a caller's array changed afterwards does not change the list."""
    out = []
    for arg in args:
        if isinstance(arg, np.ndarray):
            arg = arg.copy()
        elif isinstance(arg, (list, bytearray)):
            arg = type(arg)(arg)
        elif isinstance(arg, ctypes.Array):
            arg = type(arg).from_buffer_copy(arg)
        out.append(arg)
    return tuple(out)


def _corner_flags(per_primitive: list) -> np.ndarray | None:
    """One float per triangle corner for a run's primitives, (corners, flags or None) each; None
    where every edge is a boundary edge."""
    if all(flags is None for _, flags in per_primitive):
        return None
    return np.concatenate(
        [
            np.ones(corners, np.float32) if flags is None else corner_flags(flags)
            for corners, flags in per_primitive
        ]
    )


def _in_part(inherited: np.ndarray) -> bool:
    """Whether some attribute is left to the caller by some of the run's vertices but not all."""
    column_any, column_all = inherited.any(axis=0), inherited.all(axis=0)
    return bool(np.any(column_any & ~column_all))
