"""glBegin/glEnd and the vertex attributes: vertices are collected with the current colour and
normal, and glEnd hands the primitive's vertex floats and its (cached) indices to the draw batch,
which converts and draws them at the next flush (app/gl/batch.py).

Per-vertex Python work is two list extends — the position, then the current attributes, onto one
flat list of floats per primitive; glEnd does no per-vertex work at all. A flat list packs in one
pass at the flush, twice as fast as a list of per-vertex tuples (measured: 0.09 against 0.18 ms
for 2112 vertices), for about 13 ns more per glVertex.

With lighting on and GL_COLOR_MATERIAL off no shader variant reads the current colour, so from
glBegin on vertices leave it out (the LIT layout: 7 floats instead of 11, less to build, pack and
upload); glColor still sets the current colour. Display lists always record the colour, since
they may be played back with lighting off (app/gl/display_lists.py overrides `_begin_layout`).

glMaterial between glBegin and glEnd (GL allows it, and lights each vertex with the material
current at that vertex): from the first such call on, every vertex also carries both faces'
materials (34 floats); at glEnd the vertices before it (`_material_start` floats, BASIC ones) are
padded with the material current at glBegin, and the primitive goes to the batch in the "material" layout, which selects the
MATERIAL_PER_VERTEX shader variant. Primitives without glMaterial inside never pay for it."""

from __future__ import annotations

from app.enums import GL
from app.gl.batch import BASIC, FLOATS, LIT, WITH_MATERIAL
from app.gl.polygon_edges import POLYGON_MODES
from app.gl.primitives import ASSEMBLY

# Integer colour and normal components map to [-1, 1] or [0, 1] as Mesa maps them
# (signed: c / (2^(b-1) - 1), with the most negative value clamped to -1).
SIGNED_SCALE = {"b": 127.0, "s": 32767.0, "i": 2147483647.0}
UNSIGNED_SCALE = {"ub": 255.0, "us": 65535.0, "ui": 4294967295.0}


def _normalised(values, suffix: str) -> tuple[float, ...]:
    if suffix in SIGNED_SCALE:
        scale = SIGNED_SCALE[suffix]
        return tuple(max(float(v) / scale, -1.0) for v in values)
    if suffix in UNSIGNED_SCALE:
        scale = UNSIGNED_SCALE[suffix]
        return tuple(float(v) / scale for v in values)
    return tuple(float(v) for v in values)


class ImmediateCalls:
    _begin_mode: int | None
    _vertices: list
    _material_start: int | None = None  # where in _vertices the first vertex after a glMaterial starts
    _material_pad: tuple = ()
    _material_tail: tuple = ()  # both faces' materials, appended to each vertex after that call
    _layout: str = BASIC  # the primitive's vertex layout, chosen at glBegin
    _color_part: tuple = ()  # the current colour as vertices carry it: () in the LIT layout

    def glBegin(self, mode) -> None:
        if self._begin_mode is not None:
            return self._errors.record("GL_INVALID_OPERATION", "glBegin inside glBegin")
        if mode not in ASSEMBLY:
            return self._errors.record("GL_INVALID_ENUM", f"glBegin({mode})")
        self._begin_state_check()
        self._begin_mode = int(mode)
        self._vertices = []
        self._material_start = None
        self._layout = self._begin_layout()
        self._color_part = () if self._layout == LIT else self.state.color
        self._attributes = self._color_part + self.state.normal

    def glEnd(self) -> None:
        if self._begin_mode is None:
            return self._errors.record("GL_INVALID_OPERATION", "glEnd without glBegin")
        mode, vertices = self._begin_mode, self._vertices
        self._begin_mode, self._vertices = None, []
        layout = self._layout
        if self._material_start is not None:
            vertices = _padded(vertices, self._material_start, FLOATS[BASIC], self._material_pad)
            self._material_start, self._material_tail = None, ()
            self._attributes = self.state.color + self.state.normal
            layout = WITH_MATERIAL
        if not vertices:
            return
        count = len(vertices) // FLOATS[layout]
        kind, indices = self._index_cache.get(mode, count, self.state.shade_model)
        if indices.size:
            clipped = self._clipped_indices(mode, count)
            edges = self._edge_flags(mode, count, clipped is not None)
            self._primitive_done(kind, layout, vertices, indices, clipped, edges)

    def _edge_flags(self, mode: int, count: int, has_clipped: bool):
        """The polygon's edge flags for its triangles (and for the clipped ones), only where line
        mode will read them (app/gl/polygon_edges.py); None otherwise."""
        if mode not in POLYGON_MODES or not self._outlines_wanted():
            return None
        cache = self._index_cache
        clipped = cache.edges(mode, count, GL["GL_FLAT"]) if has_clipped else None
        return cache.edges(mode, count, self.state.shade_model), clipped

    def _outlines_wanted(self) -> bool:
        """Line mode on either face: polygons are then drawn as their outlines."""
        return GL["GL_LINE"] in self.state.polygon_mode

    def _clipped_indices(self, mode: int, count: int):
        """Smooth GL_QUADS take the other diagonal when Mesa clips the draw (app/gl/primitives.py)."""
        if mode == GL["GL_QUADS"] and self.state.shade_model != GL["GL_FLAT"]:
            return self._index_cache.get(mode, count, GL["GL_FLAT"])[1]
        return None

    def _primitive_done(
        self, kind: str, layout: str, vertices: list, indices, clipped=None, edges=None
    ) -> None:
        """Where glEnd's primitive goes: the batch (display lists divert it while compiling)."""
        self._batch_add(kind, vertices, indices, layout, clipped, edges)

    def _begin_state_check(self) -> None:
        """Hook for state that must be settled before a primitive starts (lighting uses it)."""

    def _begin_layout(self) -> str:
        """LIT where the colour is read by no variant: lit, and no colour material."""
        enabled = self.state.enabled
        if GL["GL_LIGHTING"] in enabled and GL["GL_COLOR_MATERIAL"] not in enabled:
            return LIT
        return BASIC

    def _material_values(self) -> tuple[float, ...]:
        lit = self.state.lighting
        return lit.front.values() + lit.back.values()

    def _before_material_in_begin(self) -> None:
        if self._material_start is None:
            if self._layout == LIT:  # the material layout extends BASIC: give the vertices a colour
                color = self.state.color  # read by no variant here (lighting on, no colour material)
                flat, basic = self._vertices, []
                for i in range(0, len(flat), FLOATS[LIT]):
                    basic += flat[i : i + 4]
                    basic += color
                    basic += flat[i + 4 : i + FLOATS[LIT]]
                self._vertices = basic
                self._layout, self._color_part = BASIC, color
            self._material_start = len(self._vertices)
            self._material_pad = self._material_values()

    def _material_in_begin(self) -> None:
        self._material_tail = self._material_values()
        self._attributes = self._color_part + self.state.normal + self._material_tail

    # --- vertices ------------------------------------------------------------------
    def _vertex(self, x, y, z, w) -> None:
        if self._begin_mode is not None:
            vertices = self._vertices
            vertices += (x, y, z, w)
            vertices += self._attributes

    def glVertex2f(self, x, y) -> None:
        if self._begin_mode is not None:
            vertices = self._vertices
            vertices += (x, y, 0.0, 1.0)
            vertices += self._attributes

    def glVertex3f(self, x, y, z) -> None:
        if self._begin_mode is not None:
            vertices = self._vertices
            vertices += (x, y, z, 1.0)
            vertices += self._attributes

    def glVertex4f(self, x, y, z, w) -> None:
        self._vertex(x, y, z, w)

    # --- current colour and normal -------------------------------------------------
    def _set_color(self, rgba: tuple[float, float, float, float]) -> None:
        self.state.color = rgba
        if self._layout != LIT:
            self._color_part = rgba
        self._attributes = self._color_part + self.state.normal + self._material_tail

    def _set_normal(self, xyz: tuple[float, float, float]) -> None:
        self.state.normal = xyz
        self._attributes = self._color_part + xyz + self._material_tail

    # The hot spellings are inlined, and keep the caller's numbers as they are: numpy converts them
    # at glEnd, so a per-vertex float() would only cost time.
    def glColor3f(self, r, g, b) -> None:
        color = (r, g, b, 1.0)
        self.state.color = color
        if self._layout != LIT:
            self._color_part = color
        self._attributes = self._color_part + self.state.normal + self._material_tail

    def glColor4f(self, r, g, b, a) -> None:
        color = (r, g, b, a)
        self.state.color = color
        if self._layout != LIT:
            self._color_part = color
        self._attributes = self._color_part + self.state.normal + self._material_tail

    def glNormal3f(self, x, y, z) -> None:
        normal = (x, y, z)
        self.state.normal = normal
        self._attributes = self._color_part + normal + self._material_tail


def _padded(flat: list, start: int, width: int, pad: tuple) -> list:
    """`flat` with `pad` after each `width`-float vertex of its first `start` floats."""
    out: list = []
    for i in range(0, start, width):
        out += flat[i : i + width]
        out += pad
    out += flat[start:]
    return out


def _vertex_variant(n: int, vector: bool):
    def call(self, *args):
        values = args[0] if vector else args
        if len(values) != n:
            raise TypeError(f"glVertex{n}: {n} components, not {len(values)}")
        padded = tuple(float(v) for v in values) + (0.0, 1.0)[n - 2 :] if n < 4 else tuple(map(float, values))
        self._vertex(*padded[:4])

    return call


def _color_variant(n: int, suffix: str, vector: bool):
    def call(self, *args):
        values = args[0] if vector else args
        rgba = _normalised(values, suffix)
        self._set_color(rgba + (1.0,) if n == 3 else rgba)

    return call


def _normal_variant(suffix: str, vector: bool):
    def call(self, *args):
        self._set_normal(_normalised(args[0] if vector else args, suffix))

    return call


def _install_variants() -> None:
    """The whole glVertex / glColor / glNormal family, each spelling PyOpenGL offers."""
    for n in (2, 3, 4):
        for suffix in ("s", "i", "f", "d"):
            for vector in (False, True):
                name = f"glVertex{n}{suffix}{'v' if vector else ''}"
                if not hasattr(ImmediateCalls, name):
                    setattr(ImmediateCalls, name, _vertex_variant(n, vector))
    for n in (3, 4):
        for suffix in ("b", "ub", "s", "us", "i", "ui", "f", "d"):
            for vector in (False, True):
                name = f"glColor{n}{suffix}{'v' if vector else ''}"
                if not hasattr(ImmediateCalls, name):
                    setattr(ImmediateCalls, name, _color_variant(n, suffix, vector))
    for suffix in ("b", "s", "i", "f", "d"):
        for vector in (False, True):
            name = f"glNormal3{suffix}{'v' if vector else ''}"
            if not hasattr(ImmediateCalls, name):
                setattr(ImmediateCalls, name, _normal_variant(suffix, vector))


_install_variants()
