"""Vertex specification (GL 1.x §2.7): the current colour and normal, and while a glMaterial inside
glBegin/glEnd is in effect both faces' materials, kept as the one tuple of floats that every
glVertex appends after its position, rebuilt whenever one of them changes; and, while a primitive
is open, its vertices so far, which primitive assembly (app/gl/assembly.py) takes at glEnd.

The vertices are kept here, beside the attributes, because glVertex is the hottest call there is
(the lecture's immediate sphere makes 2112 a frame): each is two list extends on this one object.
A flat list packs in one pass at the flush, twice as fast as a list of per-vertex tuples (measured:
0.09 against 0.18 ms for 2112 vertices), for about 13 ns more per glVertex.

With lighting on and GL_COLOR_MATERIAL off no shader variant reads the current colour, so the
primitive's vertices leave it out (the LIT layout: 7 floats instead of 11): `carry_color(False)`.
glColor still sets the current colour.

The texture coordinates (glTexCoord, glMultiTexCoord: one per texture unit) are current like the
colour; vertices carry unit 0's, or all units', only while texturing is on at glBegin (and all
units' always while a display list compiles): `start(..., carry_texcoords)`.
It is kept with the material tail in one tuple (`_tail`), so glColor and glNormal cost what they did.

The hot spellings (glColor3f, glColor4f, glNormal3f: `color3`, `color4`, `normal3`) keep the
caller's numbers as they are: numpy converts them at the flush, so a per-call float() would only
cost time. The other spellings convert through `set_color` / `set_normal`
(app/gl/entry_points.py)."""

from __future__ import annotations

from app.gl.texture_units import START_TEXCOORD, UNITS

WHITE = (1.0, 1.0, 1.0, 1.0)
# Integer colour and normal components map to [-1, 1] or [0, 1] as Mesa's compatibility profile
# maps them: unsigned c / (2^b - 1); signed (2c + 1) / (2^b - 1), GL 2.1's table 2.9, so that
# -128 is -1 and 127 is 1 (not c / 127: measured, glColor3b(100, -50, 25) reads back
# 0.7882, -0.3882, 0.2 from Mesa, tests/gl/test_entry_points.py).
SIGNED_SCALE = {"b": 255.0, "s": 65535.0, "i": 4294967295.0}
UNSIGNED_SCALE = {"ub": 255.0, "us": 65535.0, "ui": 4294967295.0}


def normalised(values, suffix: str) -> tuple[float, ...]:
    """A colour's or normal's components as floats, integers mapped as GL maps them."""
    if suffix in SIGNED_SCALE:
        scale = SIGNED_SCALE[suffix]
        return tuple((2.0 * float(v) + 1.0) / scale for v in values)
    if suffix in UNSIGNED_SCALE:
        scale = UNSIGNED_SCALE[suffix]
        return tuple(float(v) / scale for v in values)
    return tuple(float(v) for v in values)


class CurrentAttributes:
    def __init__(self) -> None:
        self.color: tuple = WHITE
        self.normal: tuple = (0.0, 0.0, 1.0)
        self._carry_color = True
        self._color_part: tuple = self.color  # the colour as vertices carry it: () in the LIT layout
        self.material_tail: tuple = ()  # both faces' materials, after a glMaterial inside glBegin
        # Each texture unit's coordinate (s, t, r, q), and as vertices carry them, all units' in unit
        # order: () unless texturing is on at glBegin (app/gl/texturing.py), so untextured vertices
        # stay as small as before.
        self.texcoords: list = [START_TEXCOORD] * UNITS
        self._carry_units = 0  # how many units' coordinates vertices carry
        self._other_units: tuple = ()  # units 1 and up, as vertices carry them
        self._carry_texcoord = False
        self._tex_part: tuple = ()
        self._tail: tuple = ()  # the material tail and the texture part: what follows the normal
        self.values: tuple = self.color + self.normal  # what a glVertex appends to its position
        self.open = False  # between glBegin and glEnd
        self.floats: list = []  # the open primitive's vertices, floats in a row

    def start(self, carry_color: bool, carry_texcoords: int = 0) -> None:
        """glBegin: a new primitive, whose vertices carry the colour or not, and the texture
        coordinates of the first `carry_texcoords` units (app/gl/batch.py's layouts)."""
        self.open = True
        self.floats = []
        self._carry_texcoord = carry_texcoords > 0
        self._carry_units = carry_texcoords
        texcoords = self.texcoords
        self._other_units = sum(texcoords[1:carry_texcoords], ())
        self._tex_part = texcoords[0] + self._other_units if carry_texcoords else ()
        self._tail = self.material_tail + self._tex_part
        self.carry_color(carry_color)

    def take(self) -> list:
        """glEnd: the primitive's vertices."""
        floats, self.floats, self.open = self.floats, [], False
        return floats

    # --- glVertex: the hot path --------------------------------------------------------
    def vertex2(self, x, y) -> None:
        if self.open:
            floats = self.floats
            floats += (x, y, 0.0, 1.0)
            floats += self.values

    def vertex3(self, x, y, z) -> None:
        if self.open:
            floats = self.floats
            floats += (x, y, z, 1.0)
            floats += self.values

    def vertex4(self, x, y, z, w) -> None:
        if self.open:
            floats = self.floats
            floats += (x, y, z, w)
            floats += self.values

    def carry_color(self, on: bool) -> None:
        """Whether vertices carry the colour (chosen at glBegin)."""
        self._carry_color = on
        self._color_part = self.color if on else ()
        self.values = self._color_part + self.normal + self._tail

    def set_material_tail(self, values: tuple) -> None:
        self.material_tail = values
        self._tail = values + self._tex_part
        self.values = self._color_part + self.normal + self._tail

    def load(self, color: tuple, normal: tuple) -> None:
        """Both at once, as a display list's playback or its compilation sets them."""
        self.color, self.normal = color, normal
        self._color_part = color if self._carry_color else ()
        self.values = self._color_part + normal + self._tail

    def set_color(self, rgba: tuple) -> None:
        self.color = rgba
        if self._carry_color:
            self._color_part = rgba
        self.values = self._color_part + self.normal + self._tail

    def set_normal(self, xyz: tuple) -> None:
        self.normal = xyz
        self.values = self._color_part + xyz + self._tail

    # --- the hot spellings, inlined --------------------------------------------------------
    def color3(self, r, g, b) -> None:
        color = (r, g, b, 1.0)
        self.color = color
        if self._carry_color:
            self._color_part = color
        self.values = self._color_part + self.normal + self._tail

    def color4(self, r, g, b, a) -> None:
        color = (r, g, b, a)
        self.color = color
        if self._carry_color:
            self._color_part = color
        self.values = self._color_part + self.normal + self._tail

    def normal3(self, x, y, z) -> None:
        normal = (x, y, z)
        self.normal = normal
        self.values = self._color_part + normal + self._tail

    @property
    def texcoord(self) -> tuple:
        """Texture unit 0's coordinate (glTexCoord's)."""
        return self.texcoords[0]

    def set_texcoord(self, strq: tuple, unit: int = 0) -> None:
        """glTexCoord (unit 0) and glMultiTexCoord (`unit`)."""
        texcoords = self.texcoords
        texcoords[unit] = strq
        if self._carry_texcoord:
            if unit:
                self._other_units = sum(texcoords[1 : self._carry_units], ())
            self._tex_part = texcoords[0] + self._other_units
            self._tail = self.material_tail + self._tex_part
            self.values = self._color_part + self.normal + self._tail

    def texcoord2(self, s, t) -> None:
        strq = (s, t, 0.0, 1.0)
        self.texcoords[0] = strq
        if self._carry_texcoord:  # set_texcoord inlined: glTexCoord2f is per vertex
            self._tex_part = strq + self._other_units
            self._tail = self.material_tail + self._tex_part
            self.values = self._color_part + self.normal + self._tail
