"""Display lists (GL 1.x §5.4): glGenLists, glNewList, glEndList, glCallList(s), glDeleteLists, glIsList.

Compiling records what GL records: state commands as (function, arguments) replayed on glCallList,
and geometry — glBegin/glEnd primitives, already assembled into triangles, lines or points — merged
into one vertex buffer and one index buffer per run of consecutive primitives of one kind and
uploaded once at glEndList.
Playback draws those buffers through the same shader-variant path as immediate mode, so lighting
and every other state apply at call time, as in GL.

While a list compiles, the recordable entry points are shadowed on the instance by recorders
(installed at glNewList, removed at glEndList), so immediate mode pays nothing for lists.
Colour, normal and material calls also execute in GL_COMPILE mode — the vertices need them — and
glEndList puts the current colour, normal and materials back as they were at glNewList.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.gl.batch import BASIC, FLOATS, WITH_MATERIAL, index_dtype, to_array, vertex_array
from app.gl.commands import command
from app.gl.polygon_edges import corner_flags

GL_COMPILE, GL_COMPILE_AND_EXECUTE = 0x1300, 0x1301
# Executed immediately and never compiled (GL 1.x §5.4 lists them), plus the list calls themselves.
NOT_COMPILED = {
    "glGenLists", "glNewList", "glEndList", "glDeleteLists", "glIsList", "glGetError", "glReadPixels",
    "glFinish", "glFlush", "glPixelStorei", "glPixelStoref", "glIsEnabled", "glBegin", "glEnd",
    "gluProject", "gluUnProject", "glCallList", "glCallLists", "generated_shaders", "glListBase",
}  # fmt: skip
# Calls that shape vertex data, so they run even in GL_COMPILE mode (restored at glEndList).
ATTRIBUTE_PREFIXES = ("glColor", "glNormal", "glMaterial")


@dataclass
class DisplayList:
    ops: list = field(default_factory=list)
    buffers: list = field(default_factory=list)
    arrays: dict = field(default_factory=dict)  # (buffer index, program glo) -> vertex array

    def release(self) -> None:
        for vao in self.arrays.values():
            vao.release()
        for buffer in self.buffers:
            buffer.release()


@dataclass
class Compiling:
    name: int
    mode: int
    target: DisplayList
    saved: tuple
    geometry_key: tuple | None = None
    geometry: list = field(default_factory=list)
    edge_flags: list = field(default_factory=list)  # per primitive: (corners, flags or None)
    inside: bool = False  # executing a recorded call


class DisplayLists:
    def __init__(self) -> None:
        self.lists: dict[int, DisplayList] = {}
        self.compiling: Compiling | None = None
        self.base = 0
        self.depth = 0  # glCallList nesting, limited as GL limits it (GL_MAX_LIST_NESTING = 64)

    def release(self) -> None:
        """Every list's buffers and vertex arrays (the context is going away)."""
        for display_list in self.lists.values():
            display_list.release()
        self.lists.clear()
        if self.compiling is not None:
            self.compiling.target.release()
            self.compiling = None


def _recordable(cls) -> list[str]:
    """GL and GLUT entry points; GLU's are not recorded themselves — the glMultMatrix they issue is."""
    return [
        name
        for name in dir(cls)
        if name.startswith("gl") and (not name.startswith("glu") or name.startswith("glut"))
        and callable(getattr(cls, name, None))
        and name not in NOT_COMPILED and not name.startswith(("glGet", "glVertex", "glIs"))
    ]  # fmt: skip


class DisplayListCalls:
    _recorded_names: list[str] | None = None

    @command(flush=False)
    def glGenLists(self, count) -> int:
        if count < 0:
            self._errors.record("GL_INVALID_VALUE", "glGenLists with a negative range")
            return 0
        if count == 0:
            return 0
        used = self._lists.lists
        first = 1
        while any(first + i in used for i in range(count)):
            first += 1
        for i in range(count):
            used[first + i] = DisplayList()
        return first

    @command(flush=False)
    def glIsList(self, name) -> bool:
        return int(name) in self._lists.lists

    @command()
    def glDeleteLists(self, name, count) -> None:
        if count < 0:
            return self._errors.record("GL_INVALID_VALUE", "glDeleteLists with a negative range")
        for n in range(int(name), int(name) + int(count)):
            dl = self._lists.lists.pop(n, None)
            if dl is not None:
                dl.release()

    @command()
    def glNewList(self, name, mode) -> None:
        if name == 0:
            return self._errors.record("GL_INVALID_VALUE", "glNewList(0)")
        if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            return self._errors.record("GL_INVALID_ENUM", f"glNewList mode {mode}")
        if self._lists.compiling is not None:
            return self._errors.record("GL_INVALID_OPERATION", "glNewList inside glNewList")
        lit = self.state.lighting
        saved = (self.state.color, self.state.normal, lit.front.copy(), lit.back.copy())
        self._lists.compiling = Compiling(int(name), int(mode), DisplayList(), saved)
        cls = type(self)
        if cls._recorded_names is None:
            cls._recorded_names = _recordable(cls)
        for attr in cls._recorded_names:
            setattr(self, attr, self._recorder(attr, getattr(cls, attr)))

    @command()
    def glEndList(self) -> None:
        compiling = self._lists.compiling
        if compiling is None:
            return self._errors.record("GL_INVALID_OPERATION", "glEndList without glNewList")
        self._close_geometry()
        for attr in type(self)._recorded_names:
            self.__dict__.pop(attr, None)
        self._lists.compiling = None
        if compiling.mode == GL_COMPILE:
            color, normal, front, back = compiling.saved
            self.state.color, self.state.normal = color, normal
            self._attributes = color + normal
            self.state.lighting.front, self.state.lighting.back = front, back
            self.state.lighting.touch()
        old = self._lists.lists.get(compiling.name)
        if old is not None:
            old.release()
        self._lists.lists[compiling.name] = compiling.target

    def _recorder(self, name: str, function):
        execute_always = name.startswith(ATTRIBUTE_PREFIXES)

        def record(*args, **kwargs):
            compiling = self._lists.compiling
            if self._begin_mode is not None or compiling.inside:
                # Per-vertex attributes are part of the geometry; a recorded call's own inner calls
                # (glMaterialf -> glMaterialfv) are replayed by replaying it.
                return function(self, *args, **kwargs)
            self._close_geometry()
            compiling.target.ops.append(("call", function, args, kwargs))
            if execute_always or compiling.mode == GL_COMPILE_AND_EXECUTE:
                compiling.inside = True
                try:
                    return function(self, *args, **kwargs)
                finally:
                    compiling.inside = False
            return None

        return record

    # --- geometry -------------------------------------------------------------------------
    def _begin_layout(self) -> str:
        """A list records the colour whatever the state: it may be played back with lighting off."""
        if self._lists.compiling is not None:
            return BASIC
        return super()._begin_layout()

    def _outlines_wanted(self) -> bool:
        """A list may be played back in line mode: it keeps its polygons' edge flags whatever the mode."""
        return self._lists.compiling is not None or super()._outlines_wanted()

    def _primitive_done(
        self, kind: str, layout: str, vertices: list, indices: np.ndarray, clipped=None, edges=None
    ) -> None:
        compiling = self._lists.compiling
        if compiling is None:
            return self._batch_add(kind, vertices, indices, layout, clipped, edges)
        key = (kind, layout)
        if compiling.geometry_key != key:
            self._close_geometry()
            compiling.geometry_key = key
        # Lists keep each primitive's vertices once and its triangles as indices, as the batch does,
        # so playback lights every vertex once (a 32-strip sphere: 2112 vertices instead of 6144).
        # Smooth quads take the 1–3 diagonal, as Mesa's compiled lists have them whether or not the
        # draw is clipped (measured: immediate mode's 0–2 split differs inside the view).
        chosen = indices if clipped is None else clipped
        compiling.geometry.append((to_array([vertices], FLOATS[layout]), chosen))
        flags = None if edges is None else edges[0 if clipped is None else 1]
        compiling.edge_flags.append((len(chosen), flags))
        if compiling.mode == GL_COMPILE_AND_EXECUTE:
            self._batch_add(kind, vertices, indices, layout, clipped, edges)

    def glEnd(self) -> None:
        compiling = self._lists.compiling
        material_changed = compiling is not None and self._material_start is not None
        super().glEnd()
        if compiling is not None:
            # The current colour, normal (and material) after the primitive, as playback leaves them.
            lit = self.state.lighting
            materials = (lit.front.copy(), lit.back.copy()) if material_changed else None
            ops = compiling.target.ops
            if ops and ops[-1][0] == "current":  # only the last primitive's attributes matter
                materials = materials or ops.pop()[3]
            ops.append(("current", self.state.color, self.state.normal, materials))

    def _close_geometry(self) -> None:
        compiling = self._lists.compiling
        if compiling is None or not compiling.geometry:
            return
        kind, layout = compiling.geometry_key
        parts = compiling.geometry
        vertices = np.ascontiguousarray(np.concatenate([v for v, _ in parts]), dtype=np.float32)
        offsets = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
        indices = np.concatenate([i.astype(np.int64) + o for (_, i), o in zip(parts, offsets, strict=True)])
        indices = np.ascontiguousarray(indices, dtype=index_dtype(len(vertices)))
        target = compiling.target
        target.buffers += [self.ctx.buffer(vertices.tobytes()), self.ctx.buffer(indices.tobytes())]
        outline = None  # the polygons' edge flags and their triangles' corners, for line mode
        if any(f is not None for _, f in compiling.edge_flags):
            flags = np.concatenate(
                [
                    np.ones(corners, np.float32) if f is None else corner_flags(f)
                    for corners, f in compiling.edge_flags
                ]
            )
            outline = (flags, vertices[indices])
        buffer = len(target.buffers) - 2
        target.ops.append(("draw", kind, layout, buffer, indices.itemsize, len(indices), outline))
        compiling.geometry, compiling.geometry_key, compiling.edge_flags = [], None, []

    # --- playback -------------------------------------------------------------------------
    @command()
    def glCallList(self, name) -> None:
        if self._lists.compiling is not None:
            self._close_geometry()
            self._lists.compiling.target.ops.append(("list", int(name)))
            if self._lists.compiling.mode == GL_COMPILE:
                return
        self._play(int(name))

    def _play(self, name: int) -> None:
        dl = self._lists.lists.get(name)
        if dl is None or self._lists.depth >= 64:
            return
        self._lists.depth += 1
        try:
            for op in dl.ops:
                self._play_op(dl, op)
        finally:
            self._lists.depth -= 1

    def _play_op(self, dl: DisplayList, op) -> None:
        what = op[0]
        if what == "call":
            op[1](self, *op[2], **op[3])
        elif what == "draw":
            _, kind, layout, index, index_size, count, outline = op
            self._flush()
            per_vertex = layout == WITH_MATERIAL
            program = self._geometry_program(per_vertex, False, kind)
            vao = dl.arrays.get((index, program.glo))
            if vao is None:
                vertices, indices = dl.buffers[index], dl.buffers[index + 1]
                vao = dl.arrays[(index, program.glo)] = vertex_array(
                    self.ctx, program, vertices, layout, indices, index_size
                )
            outlines = None
            if outline is not None:

                def outlines():
                    flags, corners = outline
                    return self._outline_arrays(per_vertex, layout, self.ctx.buffer(corners), flags)

            self._draw(kind, program, vao, count, outlines)
        elif what == "current":
            _, color, normal, materials = op
            self.state.color, self.state.normal = color, normal
            self._attributes = color + normal
            if materials is not None:
                lit = self.state.lighting
                lit.front, lit.back = materials[0].copy(), materials[1].copy()
                lit.touch()
        elif what == "list":
            self._play(op[1])

    @command()
    def glListBase(self, base) -> None:
        self._lists.base = int(base)

    def glCallLists(self, *args) -> None:
        """PyOpenGL's glCallLists(lists) and C's glCallLists(n, type, lists)."""
        lists = args[0] if len(args) == 1 else args[2]
        names = np.asarray(lists).reshape(-1)
        if len(args) == 3:
            names = names[: int(args[0])]
        for name in names:
            self.glCallList(self._lists.base + int(name))
