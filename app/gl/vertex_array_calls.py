"""Vertex arrays (GL 1.1 §2.8): the glXxxPointer calls and glEnable/DisableClientState set client
state (app/gl/client_arrays.py), which display lists do not record (GL 1.x §5.4); the draws read the
arrays into primitive assembly (app/gl/assembly.py), as glBegin/glEnd would with one glVertex per
element, so a display list being compiled copies the data then, as GL says it does.

glDrawArrays, glDrawElements and glDrawRangeElements read every array with numpy in one pass and hand
assembly all vertices at once, in the layout glBegin chose: no Python work per vertex. glArrayElement
is a vertex of an open glBegin/glEnd, and goes through the current attributes like glColor, glNormal
and glVertex. Where an array is disabled, its attribute is the current one (or, while a list
compiles, the list's view of it, filled in at playback)."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl import hidden_faces
from app.gl.array_draw_cache import Built
from app.gl.array_solids import closed_convex_solid
from app.gl.batch import LIT_LAYOUTS, TEXCOORD_UNITS
from app.gl.client_arrays import (
    ARRAYS,
    COLOR_ARRAY,
    NORMAL_ARRAY,
    TEXTURE_COORD_ARRAY,
    TYPES,
    UNSUPPORTED_ARRAYS,
    VERTEX_ARRAY,
    Pointer,
    slot,
)
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.interleaved_formats import INTERLEAVED
from app.gl.line_stipple import stipple_on
from app.gl.texture_units import UNITS

BYTE, SHORT, INT = GL["GL_BYTE"], GL["GL_SHORT"], GL["GL_INT"]
FLOAT, DOUBLE = GL["GL_FLOAT"], GL["GL_DOUBLE"]
INDEX_TYPES = {GL["GL_UNSIGNED_BYTE"], GL["GL_UNSIGNED_SHORT"], GL["GL_UNSIGNED_INT"]}
# glXxxPointer: (the sizes GL accepts, the types GL accepts) for each array.
ACCEPTED = {
    VERTEX_ARRAY: ((2, 3, 4), {SHORT, INT, FLOAT, DOUBLE}),
    NORMAL_ARRAY: ((3,), {BYTE, SHORT, INT, FLOAT, DOUBLE}),
    COLOR_ARRAY: ((3, 4), set(TYPES)),
    TEXTURE_COORD_ARRAY: ((1, 2, 3, 4), {SHORT, INT, FLOAT, DOUBLE}),
}


class VertexArrayCalls:
    # --- client state --------------------------------------------------------------------
    def _client_state(self, function: str, array, on: bool) -> None:
        if array in UNSUPPORTED_ARRAYS:
            raise unsupported(function, UNSUPPORTED_ARRAYS[array])
        if array not in ARRAYS:
            return self.errors.record("GL_INVALID_ENUM", f"{function}({array})")
        key = slot(int(array), self.state.textures.client_active)
        (self.client_arrays.enabled.add if on else self.client_arrays.enabled.discard)(key)

    @command(flush=False, compiled=IMMEDIATE)
    def glEnableClientState(self, array) -> None:
        self._client_state("glEnableClientState", array, True)

    @command(flush=False, compiled=IMMEDIATE)
    def glDisableClientState(self, array) -> None:
        self._client_state("glDisableClientState", array, False)

    def _pointer(self, function: str, array: int, size, type_, stride, pointer) -> None:
        sizes, types = ACCEPTED[array]
        if size not in sizes or stride < 0:
            return self.errors.record("GL_INVALID_VALUE", f"{function}: size {size}, stride {stride}")
        if type_ not in types:
            return self.errors.record("GL_INVALID_ENUM", f"{function}: type {type_}")
        if pointer is None or isinstance(pointer, int):
            raise unsupported(function, "a buffer-object offset as the pointer")
        key = slot(array, self.state.textures.client_active)
        self.client_arrays.pointers[key] = Pointer(int(size), int(type_), int(stride), pointer)

    @command(flush=False, compiled=IMMEDIATE)
    def glVertexPointer(self, size, type, stride, pointer) -> None:  # noqa: A002 - GL's names
        self._pointer("glVertexPointer", VERTEX_ARRAY, size, type, stride, pointer)

    @command(flush=False, compiled=IMMEDIATE)
    def glNormalPointer(self, type, stride, pointer) -> None:  # noqa: A002
        self._pointer("glNormalPointer", NORMAL_ARRAY, 3, type, stride, pointer)

    @command(flush=False, compiled=IMMEDIATE)
    def glColorPointer(self, size, type, stride, pointer) -> None:  # noqa: A002
        self._pointer("glColorPointer", COLOR_ARRAY, size, type, stride, pointer)

    @command(flush=False, compiled=IMMEDIATE)
    def glTexCoordPointer(self, size, type, stride, pointer) -> None:  # noqa: A002
        # glClientActiveTexture's unit's array (app/gl/client_arrays.py, `slot`).
        self._pointer("glTexCoordPointer", TEXTURE_COORD_ARRAY, size, type, stride, pointer)

    @command(flush=False, compiled=IMMEDIATE)
    def glInterleavedArrays(self, format, stride, pointer) -> None:  # noqa: A002
        layout = INTERLEAVED.get(format)
        if layout is None:
            return self.errors.record("GL_INVALID_ENUM", f"glInterleavedArrays: format {format}")
        if stride < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glInterleavedArrays: stride {stride}")
        if pointer is None or isinstance(pointer, int):
            raise unsupported("glInterleavedArrays", "a buffer-object offset as the pointer")
        texture, color, normal, (vertex_size, vertex_offset), record = layout
        stride = int(stride) or record
        arrays = self.client_arrays
        # GL 1.1: the format enables exactly its arrays, and disables the others.
        unit = self.state.textures.client_active  # its texture coordinates are this unit's
        arrays.enabled.difference_update(slot(array, unit) for array in ARRAYS)
        parts = {VERTEX_ARRAY: (vertex_size, FLOAT, vertex_offset)}
        if texture is not None:
            parts[TEXTURE_COORD_ARRAY] = (texture[0], FLOAT, texture[1])
        if color is not None:
            parts[COLOR_ARRAY] = color
        if normal is not None:
            parts[NORMAL_ARRAY] = (3, FLOAT, normal)
        for array, (size, type_, offset) in parts.items():
            key = slot(array, unit)
            arrays.pointers[key] = Pointer(size, type_, stride, pointer, offset, as_bytes=True)
            arrays.enabled.add(key)

    # --- the draws: geometry through primitive assembly ----------------------------------
    def _outside_begin(self, function: str) -> bool:
        if self.assembly.mode is not None:
            self.errors.record("GL_INVALID_OPERATION", f"{function} between glBegin and glEnd")
            return False
        return True

    def _draw_elements_of(
        self, function: str, mode, indices: np.ndarray | range, indexed: bool = False
    ) -> None:
        """One primitive of `mode` whose vertices are the arrays' elements at `indices`. `indexed`
        (glDrawElements, glDrawRangeElements): Mesa splits their smooth quads along the 1–3
        diagonal even where the draw is not clipped, unlike glDrawArrays' 0–2 (measured with
        corner-coloured quads, tests/gl/test_vertex_arrays.py)."""
        vertex = self.client_arrays.active(VERTEX_ARRAY)
        assembly = self.assembly
        assembly.begin(mode)
        if assembly.mode is None:  # refused: an invalid mode
            return
        built = None
        try:
            if vertex is not None and len(indices):
                built = self._built(function, vertex, indices, indexed)
        finally:  # an array too short raises with the primitive closed and empty
            if built is None:
                assembly.end(split_as_clipped=indexed)
            else:
                visible = self._front_faces(built)
                assembly.end(indexed, built.vertices, built.remap, visible)

    def _front_faces(self, built: Built):
        """Where the draw's triangles may lose the back faces the depth test must hide
        (app/gl/array_solids.py): a function from its triangles' indices to those it must keep;
        None where every face is drawn: a content not yet found unchanged twice, hidden-face removal
        switched off (`hide_back_faces`), a display list compiling, selection or feedback, or
        fragment state under which a hidden face could show."""
        if (
            built.hits < 2
            or not self.meshes.hide_back_faces
            or self.assembly.sink is not self.batch
            or self.batch.divert is not None
            or not hidden_faces.state_allows(self.state)
        ):
            return None
        state = self.state

        def visible(indices: np.ndarray) -> np.ndarray:
            kept = built.solids.get(id(indices))
            if kept is None or kept[0] is not indices:
                vertices = built.vertices
                homogeneous = bool((vertices[:, 3] == 1.0).all())  # positions with w = 1 only
                triangles = indices.reshape(-1, 3)
                solid = closed_convex_solid(vertices[:, :3], triangles) if homogeneous else None
                if len(built.solids) >= 4:  # one list a shade model: a few at most
                    built.solids.clear()
                kept = built.solids[id(indices)] = (indices, solid)
            solid = kept[1]
            if solid is None:
                return indices
            front = hidden_faces.front_triangles(solid, state.clip_from_object(), state.depth_range)
            return indices if front is None else front

        return visible

    def _built(self, function: str, vertex: Pointer, indices: np.ndarray | range, indexed: bool) -> Built:
        """The vertices and remap (or None) for `assembly.end`, both read-only: as the last draw with
        the same arrays' bytes, indices and current attributes built them
        (app/gl/array_draw_cache.py), or read now."""
        layout = self.assembly.layout
        pointers = self._pointers_read(layout)
        unique = indexed and not stipple_on(self.state)
        span = isinstance(indices, range)
        key = (
            layout,
            self.assembly.mode,  # not read here, but each mode's triangles have their own solid
            unique,
            (indices.start, indices.stop) if span else len(indices),
            tuple(self.current.values),
            tuple((k, p.size, p.type, p.stride, p.offset, p.as_bytes) for k, p in pointers),
        )
        sources = [p.raw() for _, p in pointers]
        if not span:
            sources.append(indices.view(np.uint8))
        cache = self.client_arrays.built
        found = cache.find(key, sources)
        if found is not None:
            return found
        elements, remap = indices, None
        if unique and int(indices.max()) + 1 < indices.size:
            # Elements repeat (a mesh's shared corners): each is read, transformed and lit once, and
            # the triangles index them, as Mesa's index buffer does (not under the line stipple,
            # which tells a GL_LINES segment from a strip's next one by whether their indices
            # repeat: app/gl/line_stipple.py)
            elements, remap = np.unique(indices, return_inverse=True)
            remap = remap.reshape(-1).astype(np.uint32)
            remap.flags.writeable = False
        vertices = self._vertices(function, vertex, elements)
        vertices.flags.writeable = False
        built = Built(vertices, remap)
        cache.store(key, sources, built)
        return built

    def _pointers_read(self, layout: str) -> list[tuple[object, Pointer]]:
        """The enabled arrays a draw in `layout` reads, with their `slot` keys."""
        arrays = self.client_arrays
        keys = [VERTEX_ARRAY, NORMAL_ARRAY]
        if layout not in LIT_LAYOUTS:
            keys.append(COLOR_ARRAY)
        keys += [slot(TEXTURE_COORD_ARRAY, unit) for unit in range(TEXCOORD_UNITS.get(layout, 0))]
        return [(k, p) for k in keys if (p := arrays.active(k)) is not None]

    def _vertices(self, function: str, vertex: Pointer, indices: np.ndarray | range) -> np.ndarray:
        """(n, floats of the layout): position, then the current attributes with the enabled
        arrays' values in their place. Each column is written once (a 6144-vertex lit draw: about
        half the time of filling the current attributes first and the arrays over them)."""
        values = self.current.values  # (colour,) normal, texture coordinate: as the layout carries them
        layout = self.assembly.layout
        out = np.empty((len(indices), 4 + len(values)), np.float32)
        out[:, : vertex.size] = vertex.read(indices, function)
        if vertex.size < 4:  # z 0, w 1 where the array gives fewer
            out[:, vertex.size : 4] = (0.0, 1.0)[vertex.size - 2 :]
        at = 4
        if layout not in LIT_LAYOUTS:  # the vertices carry the colour
            color = self.client_arrays.active(COLOR_ARRAY)
            if color is None:
                out[:, 4:8] = values[:4]
            else:
                out[:, 4 : 4 + color.size] = color.normalised(indices, function)
                if color.size == 3:
                    out[:, 7] = 1.0
            at = 8
        normal = self.client_arrays.active(NORMAL_ARRAY)
        at_values = at - 4  # where the normal starts in `values`
        if normal is None:
            out[:, at : at + 3] = values[at_values : at_values + 3]
        else:
            out[:, at : at + 3] = normal.normalised(indices, function)
        units = TEXCOORD_UNITS.get(layout, 0)  # each unit's s, t, r, q: the last floats
        texcoords_at = out.shape[1] - 4 * units
        if texcoords_at > at + 3:  # a material between (the layouts of glMaterial in glBegin)
            out[:, at + 3 : texcoords_at] = values[at_values + 3 : texcoords_at - 4]
        for unit in range(units):
            at = texcoords_at + 4 * unit
            texcoord = self.client_arrays.active(slot(TEXTURE_COORD_ARRAY, unit))
            if texcoord is None:
                out[:, at : at + 4] = values[at - 4 : at]
            else:
                out[:, at : at + 4] = (0.0, 0.0, 0.0, 1.0)
                out[:, at : at + texcoord.size] = texcoord.read(indices, function)
        return out

    def glDrawArrays(self, mode, first, count) -> None:
        if not self._outside_begin("glDrawArrays"):
            return
        if first < 0 or count < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glDrawArrays: first {first}, count {count}")
        self._draw_elements_of("glDrawArrays", mode, range(int(first), int(first) + int(count)))

    def _indices(self, function: str, count, type_, indices) -> np.ndarray | None:
        if count < 0:
            self.errors.record("GL_INVALID_VALUE", f"{function}: count {count}")
            return None
        if type_ not in INDEX_TYPES:
            self.errors.record("GL_INVALID_ENUM", f"{function}: type {type_}")
            return None
        if indices is None or isinstance(indices, int):
            raise unsupported(function, "a buffer-object offset as the indices")
        read = Pointer(1, int(type_), 0, indices).read(range(int(count)), function)  # one slice
        return read[:, 0].astype(np.int64)

    def glDrawElements(self, mode, count, type, indices) -> None:  # noqa: A002
        if not self._outside_begin("glDrawElements"):
            return
        chosen = self._indices("glDrawElements", count, type, indices)
        if chosen is not None:
            self._draw_elements_of("glDrawElements", mode, chosen, indexed=True)

    def glDrawRangeElements(self, mode, start, end, count, type, indices) -> None:  # noqa: A002
        if not self._outside_begin("glDrawRangeElements"):
            return
        if end < start:
            return self.errors.record("GL_INVALID_VALUE", f"glDrawRangeElements: end {end} < start {start}")
        chosen = self._indices("glDrawRangeElements", count, type, indices)
        if chosen is not None:
            self._draw_elements_of("glDrawRangeElements", mode, chosen, indexed=True)

    def glArrayElement(self, i) -> None:
        """One vertex of the open primitive from the arrays' element `i`: the colour and normal
        become current, as glColor and glNormal would make them, then the position is a glVertex."""
        arrays, current, at = self.client_arrays, self.current, np.array([int(i)])
        color = arrays.active(COLOR_ARRAY)
        if color is not None:
            rgba = tuple(float(v) for v in color.normalised(at, "glArrayElement")[0])
            current.set_color(rgba + (1.0,) if color.size == 3 else rgba)
        normal = arrays.active(NORMAL_ARRAY)
        if normal is not None:
            current.set_normal(tuple(float(v) for v in normal.normalised(at, "glArrayElement")[0]))
        for unit in range(UNITS):
            texcoord = arrays.active(slot(TEXTURE_COORD_ARRAY, unit))
            if texcoord is not None:
                strq = tuple(float(v) for v in texcoord.read(at, "glArrayElement")[0])
                current.set_texcoord(strq + (0.0, 0.0, 0.0, 1.0)[len(strq) :], unit)
        vertex = arrays.active(VERTEX_ARRAY)
        if vertex is not None:
            position = tuple(float(v) for v in vertex.read(at, "glArrayElement")[0])
            current.vertex4(*(position + (0.0, 1.0)[vertex.size - 2 :] if vertex.size < 4 else position))


# PyOpenGL's typed spellings: glVertexPointerd(array) and the like take the size from the array's last
# dimension and the type from the suffix; glDrawElementsui(mode, indices) counts the indices.
SUFFIX_TYPES = {
    "b": GL["GL_BYTE"],
    "ub": GL["GL_UNSIGNED_BYTE"],
    "s": GL["GL_SHORT"],
    "us": GL["GL_UNSIGNED_SHORT"],
    "i": GL["GL_INT"],
    "ui": GL["GL_UNSIGNED_INT"],
    "f": GL["GL_FLOAT"],
    "d": GL["GL_DOUBLE"],
}
TYPED_POINTERS = {  # glIndexPointer and glEdgeFlagPointer are not emulated: no index or edge-flag arrays
    "glVertexPointer": ("b", "s", "i", "f", "d"),
    "glNormalPointer": ("b", "s", "i", "f", "d"),
    "glColorPointer": ("b", "ub", "s", "us", "i", "ui", "f", "d"),
    "glTexCoordPointer": ("b", "s", "i", "f", "d"),
}


def _typed_pointer(base: str, suffix: str):
    gl_type = SUFFIX_TYPES[suffix]
    dtype = TYPES[gl_type][0]

    def call(self, pointer) -> None:
        array = np.asarray(pointer, dtype=dtype)
        if base == "glNormalPointer":
            return self.glNormalPointer(gl_type, 0, array)
        size = array.shape[-1] if array.ndim > 1 else 1
        return getattr(self, base)(size, gl_type, 0, array)

    call.__name__ = call.__qualname__ = base + suffix
    return call


def _typed_elements(suffix: str):
    gl_type = SUFFIX_TYPES[suffix]
    dtype = TYPES[gl_type][0]

    def call(self, mode, indices) -> None:
        array = np.asarray(indices, dtype=dtype).reshape(-1)
        return self.glDrawElements(mode, array.size, gl_type, array)

    call.__name__ = call.__qualname__ = "glDrawElements" + suffix
    return call


for _base, _suffixes in TYPED_POINTERS.items():
    for _suffix in _suffixes:
        setattr(VertexArrayCalls, _base + _suffix, _typed_pointer(_base, _suffix))
for _suffix in ("ub", "us", "ui"):
    setattr(VertexArrayCalls, "glDrawElements" + _suffix, _typed_elements(_suffix))
