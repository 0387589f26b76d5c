"""The draw batch: primitives of one kind and vertex layout under one state, drawn as a single call
when state that the shaders need changes, or at read-back and end of frame.

The batch keeps each primitive's vertices as glVertex made them (a flat list of floats) and the
primitive's indices into them (app/gl/primitives.py: provoking vertex last), offset by the vertices
batched before it. A flush converts all vertices to float32 in one pass and draws them indexed, so
every vertex is transformed and lit once however many triangles share it (a quad strip's vertex is
in up to six), and no per-primitive numpy work happens beyond one small index add.

Vertex layouts (float32 throughout):
  BASIC          position (4), colour (4), normal (3) — 11 floats
  LIT            position (4), normal (3) — 7 floats; lighting on and GL_COLOR_MATERIAL off, where
                 no shader variant reads the current colour (app/gl/draw_batch.py, `layout_for`)
  WITH_MATERIAL  BASIC, then the front and back materials (ambient, diffuse, specular, emission,
                 shininess each: 17 floats a face) — 45 floats; only for glMaterial inside glBegin
  BASIC_TEX, LIT_TEX, MATERIAL_TEX   BASIC, LIT or WITH_MATERIAL, then texture unit 0's
                 coordinate (s, t, r, q): with GL_TEXTURE_2D on at glBegin on unit 0 only
  BASIC_MULTI, LIT_MULTI, MATERIAL_MULTI   the same with every unit's coordinate, in unit order:
                 with GL_TEXTURE_2D on at glBegin on another unit, and always in display lists
                 (vertices that carry unit 0's alone keep glTexCoord's per-vertex cost as it was)
"""

from __future__ import annotations

import struct
from itertools import chain

import moderngl
import numpy as np

from app.gl.argument_types import vertex_type_error
from app.gl.primitives import LINES, POINTS, TRIANGLES
from app.gl.texture_units import UNITS

BASIC, LIT, WITH_MATERIAL = "basic", "lit", "material"
BASIC_TEX, LIT_TEX, MATERIAL_TEX = "basic+tex", "lit+tex", "material+tex"  # unit 0's coordinate
BASIC_MULTI, LIT_MULTI, MATERIAL_MULTI = "basic+tex2", "lit+tex2", "material+tex2"  # every unit's
# The layouts whose vertices carry texture coordinates, and of how many units.
TEXCOORD_UNITS = {
    BASIC_TEX: 1,
    LIT_TEX: 1,
    MATERIAL_TEX: 1,
    BASIC_MULTI: UNITS,
    LIT_MULTI: UNITS,
    MATERIAL_MULTI: UNITS,
}
TEXTURED = tuple(TEXCOORD_UNITS)
LIT_LAYOUTS = (LIT, LIT_TEX, LIT_MULTI)  # no colour
MATERIAL_LAYOUTS = (WITH_MATERIAL, MATERIAL_TEX, MATERIAL_MULTI)
# The layout with a colour (for a glMaterial inside glBegin) and with the materials added.
WITH_COLOR = {LIT: BASIC, LIT_TEX: BASIC_TEX, LIT_MULTI: BASIC_MULTI}
MATERIAL_OF = {BASIC: WITH_MATERIAL, BASIC_TEX: MATERIAL_TEX, BASIC_MULTI: MATERIAL_MULTI}
VERTEX_FLOATS = 11
MODES = {TRIANGLES: moderngl.TRIANGLES, LINES: moderngl.LINES, POINTS: moderngl.POINTS}
_MATERIAL = [
    (f"in_{face}_{name}", n)
    for face in ("front", "back")
    for name, n in (("ambient", 4), ("diffuse", 4), ("specular", 4), ("emission", 4), ("shininess", 1))
]
LAYOUTS = {
    BASIC: [("in_position", 4), ("in_color", 4), ("in_normal", 3)],
    LIT: [("in_position", 4), ("in_normal", 3)],
    WITH_MATERIAL: [("in_position", 4), ("in_color", 4), ("in_normal", 3), *_MATERIAL],
}
# Each texture unit's coordinate: in_texcoord0, in_texcoord1, ... (app/gl/texture_units.py).
TEXCOORDS = [(f"in_texcoord{unit}", 4) for unit in range(UNITS)]
for _plain, _one, _all in (
    (BASIC, BASIC_TEX, BASIC_MULTI),
    (LIT, LIT_TEX, LIT_MULTI),
    (WITH_MATERIAL, MATERIAL_TEX, MATERIAL_MULTI),
):
    LAYOUTS[_one] = [*LAYOUTS[_plain], TEXCOORDS[0]]
    LAYOUTS[_all] = [*LAYOUTS[_plain], *TEXCOORDS]
FLOATS = {name: sum(n for _, n in attributes) for name, attributes in LAYOUTS.items()}


def texcoord_columns(layout: str, unit: int = 0) -> slice:
    """Where unit `unit`'s s, t, r, q are in a vertex of a textured layout: the units' coordinates
    are the last 4 floats each, in unit order."""
    start = FLOATS[layout] - 4 * (TEXCOORD_UNITS[layout] - unit)
    return slice(start, start + 4)


def index_dtype(vertex_count: int) -> type:
    """16-bit indices where they reach every vertex: llvmpipe's draw module splits and fetches
    them faster than 32-bit ones (about 5% of a 1000-vertex sphere's draw, measured)."""
    return np.uint16 if vertex_count <= 0xFFFF else np.uint32


def vertex_array(
    ctx, program, buffer, layout: str, index_buffer=None, index_size: int = 4, extra=()
) -> moderngl.VertexArray:
    """A vertex array reading `buffer` in `layout`, skipping attributes the program does not use;
    `index_size` is the index buffer's element size in bytes (2 or 4); `extra`: more (buffer,
    format, names...) entries, such as outlines' edge flags."""
    parts, names = [], []
    for name, n in LAYOUTS[layout]:
        if name in program:
            parts.append(f"{n}f")
            names.append(name)
        else:
            parts.append(f"{4 * n}x")
    content = [(buffer, " ".join(parts), *names)] if names else []
    content += list(extra)
    return ctx.vertex_array(program, content, index_buffer=index_buffer, index_element_size=index_size)


def to_array(vertex_lists: list[list[float]], layout: str) -> np.ndarray:
    """(n, floats of `layout`) float32 from flat lists of floats, in one pass. struct.pack
    converts a flat argument list to float32 about twice as fast as np.fromiter or np.array
    (measured: 0.25 against 0.47–0.58 ms for 2112 vertices), and every glBegin/glEnd vertex goes
    through here; one list unpacks fastest (0.09 ms for 2112 lit vertices, against 0.14 through
    a chain of 32 and 0.19 from per-vertex tuples), hence the batch's single list."""
    values = vertex_lists[0] if len(vertex_lists) == 1 else list(chain.from_iterable(vertex_lists))
    width = FLOATS[layout]
    count = len(values) // width
    try:
        packed = struct.pack(f"{count * width}f", *values)
    except struct.error:  # a glVertex3f("a"): named here, not checked per call (argument_types.py)
        raise vertex_type_error(values, LAYOUTS[layout]) from None  # widths alone are ambiguous
    return np.frombuffer(packed, dtype=np.float32).reshape(count, width)


class Batch:
    """Primitives waiting for one draw. Each primitive's indices (shared, read-only arrays from the
    IndexCache) are kept with the offset of its first vertex, and `take` offsets them all in one
    numpy pass: a 32-strip sphere otherwise pays 32 small array additions per frame."""

    def __init__(self) -> None:
        self.key: tuple[str, str] | None = None
        self.values: list[float] = []  # every batched vertex, floats in a row (one list extend each)
        self.index_parts: list[np.ndarray] = []
        # Where a primitive's triangulation depends on whether Mesa clips the draw (smooth GL_QUADS,
        # app/gl/primitives.py), the indices for the clipped case; None where it does not.
        self.clipped_parts: list[np.ndarray | None] = []
        self.offsets: list[int] = []  # each part's first vertex in the batch
        self.count = 0  # vertices batched so far: the next primitive's index offset
        # Whether the batch may be drawn in several pieces: not while it holds primitives whose
        # triangulation Mesa chooses per draw (the clipped case above), since the pieces could choose apart.
        self.divisible = True
        # Edge flags (app/gl/polygon_edges.py) of each part's triangles, kept only while line mode
        # needs them: (flags, flags of the clipped indices) or None where every edge is drawn.
        self.edge_parts: list[tuple | None] = []
        # Vertex-array draws' vertices, already float32 (n, floats of the layout): they are batched
        # apart from glVertex lists, so their arrays go to the draw as they are (joined when several).
        self.arrays: list[np.ndarray] = []

    def add(
        self, key: tuple[str, str], vertices: list[float], indices: np.ndarray, clipped=None, edges=None
    ) -> bool:
        """Append; False when the kind or layout differs, or an array meets a list of vertices (the
        caller flushes and adds again). `vertices`: a flat list, or one draw's float32 array."""
        is_array = isinstance(vertices, np.ndarray)
        if self.key is not None and (key != self.key or is_array != bool(self.arrays)):
            return False
        self.key = key
        if is_array:
            self.arrays.append(vertices)
        else:
            self.values += vertices
        self.index_parts.append(indices)
        self.clipped_parts.append(clipped)
        self.edge_parts.append(edges)
        if clipped is not None:
            self.divisible = False
        self.offsets.append(self.count)
        self.count += len(vertices) if is_array else len(vertices) // FLOATS[key[1]]
        return True

    def take(
        self, is_clipped=None
    ) -> tuple[tuple[str, str], np.ndarray, np.ndarray, np.ndarray | None] | None:
        """(key, vertices (n, floats of the layout) float32, uint32 indices, edge flags (m, 3) or
        None), and the batch is empty.

        `is_clipped(vertices) -> bool` is asked only when a primitive's indices depend on it, as
        Mesa decides once per draw whether the draw goes through its clipping pipeline."""
        if not self.index_parts:
            return None
        key = self.key
        if self.arrays:
            vertices = self.arrays[0] if len(self.arrays) == 1 else np.concatenate(self.arrays)
        else:
            try:
                vertices = to_array([self.values], key[1])
            except TypeError:
                self._empty()  # the refused vertices are dropped, so later draws and the close work
                raise
        parts = self.index_parts
        clipped = (
            is_clipped is not None and any(c is not None for c in self.clipped_parts) and is_clipped(vertices)
        )
        if clipped:
            parts = [p if c is None else c for p, c in zip(parts, self.clipped_parts, strict=True)]
        if len(parts) == 1:
            indices = parts[0]
        else:
            sizes = [len(part) for part in parts]
            indices = np.concatenate(parts)
            indices += np.repeat(np.array(self.offsets, dtype=np.uint32), sizes)
        edges = None
        if any(e is not None for e in self.edge_parts):
            edges = np.concatenate(
                [
                    np.ones((len(p) // 3, 3), bool)
                    if e is None
                    else e[1 if clipped and e[1] is not None else 0]
                    for p, e in zip(parts, self.edge_parts, strict=True)
                ]
            )
        self._empty()
        return key, vertices, indices, edges

    def _empty(self) -> None:
        self.key, self.values, self.index_parts, self.clipped_parts = None, [], [], []
        self.offsets, self.count, self.divisible, self.edge_parts = [], 0, True, []
        self.arrays = []
