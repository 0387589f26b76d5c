"""Primitive assembly: between glBegin and glEnd the vertices collect in vertex specification
(app/gl/current.py) — each its position followed by the current attributes, on one flat list of
floats — and glEnd hands the primitive, with its (cached) indices, to the sink: the draw batch in
immediate mode (app/gl/draw_batch.py), the list being compiled while glNewList is in effect
(app/gl/display_lists.py). Both take primitives through the same three calls (`layout_for`,
`wants_edge_flags`, `add`).

Per-vertex Python work is two list extends — the position, then the current attributes; glEnd
does no per-vertex work at all.

glMaterial between glBegin and glEnd (GL allows it, and lights each vertex with the material
current at that vertex): from the first such call on, every vertex also carries both faces'
materials (34 floats); at glEnd the vertices before it (`_material_start` floats, BASIC ones) are
padded with the material current at glBegin, and the primitive goes to the sink in the "material"
layout, which selects the MATERIAL_PER_VERTEX shader variant. Primitives without glMaterial inside
never pay for it."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.batch import BASIC, FLOATS, LIT_LAYOUTS, MATERIAL_OF, TEXCOORD_UNITS, WITH_COLOR
from app.gl.polygon_edges import POLYGON_PRIMITIVES
from app.gl.primitives import ASSEMBLY, TRIANGLES, IndexCache

GL_QUADS, GL_FLAT = GL["GL_QUADS"], GL["GL_FLAT"]
REMAP_MEMO = 16  # as many as the array-draw cache keeps (app/gl/array_draw_cache.py)


class PrimitiveAssembly:
    def __init__(self, state, current, errors) -> None:
        self.state = state
        self.current = current
        self.errors = errors
        self.indices = IndexCache()
        self.sink = None  # set by the composition (app/gl/emulator.py), switched by display lists
        self.mode: int | None = None  # the glBegin mode while a primitive is open
        self.last_mode: int | None = None  # the glBegin mode of the primitive last handed to the sink
        self.layout = BASIC  # the primitive's vertex layout, chosen at glBegin
        self._material_start: int | None = None  # where the first vertex after a glMaterial starts
        self._material_pad: tuple = ()
        # `_remapped`'s arguments (by id, kept alive here) and results, for the few array draws a
        # frame repeats
        self._remap_memo: dict[tuple[int, int, int], tuple] = {}

    # --- glBegin / glEnd ---------------------------------------------------------------
    def begin(self, mode) -> None:
        if self.mode is not None:
            return self.errors.record("GL_INVALID_OPERATION", "glBegin inside glBegin")
        if mode not in ASSEMBLY:
            return self.errors.record("GL_INVALID_ENUM", f"glBegin({mode})")
        self.mode = int(mode)
        self._material_start = None
        self.layout = self.sink.layout_for(self.state)
        self.current.start(self.layout not in LIT_LAYOUTS, TEXCOORD_UNITS.get(self.layout, 0))

    def end(self, split_as_clipped: bool = False, vertices=None, remap=None, visible=None) -> None:
        """`split_as_clipped`: smooth GL_QUADS take the clipped draw's diagonal whether or not the
        draw is clipped, as Mesa splits glDrawElements' quads; `vertices`: the primitive's vertices
        as one (n, floats of the layout) float32 array instead of the glVertex calls' list (both from
        the vertex-array draws, app/gl/vertex_array_calls.py); `remap`: with `vertices`, the row of
        each of the primitive's vertices in them (an indexed draw's elements, each stored once);
        `visible(indices) -> indices`: the triangles to draw of the filled triangles' `indices` (an
        array draw's front faces, app/gl/array_solids.py)."""
        if self.mode is None:
            return self.errors.record("GL_INVALID_OPERATION", "glEnd without glBegin")
        mode, taken = self.mode, self.current.take()
        self.last_mode = mode
        if vertices is None:
            vertices = taken
        self.mode = None
        layout = self.layout
        if self._material_start is not None:
            vertices = _padded(
                vertices, self._material_start, FLOATS[layout], FLOATS[BASIC], self._material_pad
            )
            self._material_start = None
            self.current.set_material_tail(())
            layout = MATERIAL_OF[layout]
        if not len(vertices):
            return
        if remap is not None:
            count = len(remap)
        elif isinstance(vertices, np.ndarray):
            count = len(vertices)
        else:
            count = len(vertices) // FLOATS[layout]
        shade_model = self.state.shade_model
        kind, indices = self.indices.get(mode, count, shade_model)
        if indices.size:
            clipped = self._clipped_indices(mode, count, shade_model)
            edges = self._edge_flags(mode, count, shade_model, clipped is not None)
            if split_as_clipped and clipped is not None:
                indices, clipped = clipped, None
                edges = None if edges is None else (edges[1], None)
            if remap is not None:  # positions in the primitive -> rows of the stored elements
                indices, clipped = self._remapped(remap, indices, clipped)
            if visible is not None and kind == TRIANGLES and clipped is None and edges is None:
                indices = visible(indices)
            self.sink.add(kind, layout, vertices, indices, clipped, edges)

    def _remapped(self, remap: np.ndarray, indices: np.ndarray, clipped):
        """remap[indices] and remap[clipped], read-only: the same arrays again while an unchanged array
        draw hands the same remap (app/gl/array_draw_cache.py), so the vertex stream sees the same
        objects and keeps its buffers (app/gl/vertex_stream.py)."""
        memo = self._remap_memo
        key = (id(remap), id(indices), id(clipped))
        found = memo.get(key)
        if found is not None and found[0] is remap and found[1] is indices and found[2] is clipped:
            return found[3], found[4]
        mapped = remap[indices]
        mapped_clipped = None if clipped is None else remap[clipped]
        for array in (mapped, mapped_clipped):
            if array is not None:
                array.flags.writeable = False
        if len(memo) >= REMAP_MEMO:
            memo.clear()
        memo[key] = (remap, indices, clipped, mapped, mapped_clipped)
        return mapped, mapped_clipped

    def _edge_flags(self, mode: int, count: int, shade_model: int, has_clipped: bool):
        """The polygon's edge flags for its triangles (and for the clipped ones), only where the sink
        will read them (app/gl/polygon_edges.py); None otherwise."""
        if mode not in POLYGON_PRIMITIVES or not self.sink.wants_edge_flags(self.state):
            return None
        cache = self.indices
        clipped = cache.edges(mode, count, GL_FLAT) if has_clipped else None
        return cache.edges(mode, count, shade_model), clipped

    def _clipped_indices(self, mode: int, count: int, shade_model: int):
        """Smooth GL_QUADS take the other diagonal when Mesa clips the draw (app/gl/primitives.py)."""
        if mode == GL_QUADS and shade_model != GL_FLAT:
            return self.indices.get(mode, count, GL_FLAT)[1]
        return None

    # --- glMaterial inside glBegin/glEnd -------------------------------------------------
    def _materials(self) -> tuple[float, ...]:
        lit = self.state.lighting
        return lit.front.values() + lit.back.values()

    def before_material_change(self) -> None:
        """Called before a glMaterial changes the materials while a primitive is open."""
        if self._material_start is not None:
            return
        if self.layout in LIT_LAYOUTS:  # the material layout extends BASIC: give the vertices a colour
            color = self.current.color  # read by no variant here (lighting on, no colour material)
            flat, basic, width = self.current.floats, [], FLOATS[self.layout]
            for i in range(0, len(flat), width):
                basic += flat[i : i + 4]
                basic += color
                basic += flat[i + 4 : i + width]
            self.current.floats = basic
            self.layout = WITH_COLOR[self.layout]
            self.current.carry_color(True)
        self._material_start = len(self.current.floats)
        self._material_pad = self._materials()

    def after_material_change(self) -> None:
        """From here on the primitive's vertices carry the materials as they now are."""
        self.current.set_material_tail(self._materials())


def _padded(flat: list, start: int, width: int, at: int, pad: tuple) -> list:
    """`flat` with `pad` inserted `at` floats into each `width`-float vertex of its first `start`
    floats (after the BASIC part: before a texture coordinate)."""
    out: list = []
    for i in range(0, start, width):
        out += flat[i : i + at]
        out += pad
        out += flat[i + at : i + width]
    out += flat[start:]
    return out
