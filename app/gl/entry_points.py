"""Every spelling of the generated entry-point families — glVertex, glColor, glNormal, glRasterPos,
glWindowPos, glRect — in one table that names each function, and how each one reaches its stage.

The hot spellings (`direct`) are the stage's own method, bound on each namespace as it is made
(app/gl/emulator.py): a call of glVertex3f is then one call into vertex specification, with nothing
in between (the immediate sphere makes 4224 such calls a frame). The other spellings convert their
arguments first — floats, integer colours normalised, vectors unpacked, positions padded — as
PyOpenGL's spellings accept them. The class also gets each name (`install_on_class`), calling the
namespace's own binding, so `EmulatedGL.glVertex3d` exists for whoever looks it up on the class."""

from __future__ import annotations

from dataclasses import dataclass

from app.gl.argument_types import checked_numbers
from app.gl.current import normalised


@dataclass(frozen=True)
class Spelling:
    family: str  # "vertex", "color", "normal", "texcoord", "raster_pos", "window_pos", "rect"
    components: int
    suffix: str  # the GL type suffix: s, i, f, d, b, ub, us, ui
    vector: bool = False  # the ...v form: one sequence argument
    direct: tuple[str, str] | None = None  # (stage, method) bound as it is


ENTRY_POINTS = {
    # glVertex: the position, padded to (x, y, z, w)
    "glVertex2s": Spelling("vertex", 2, "s"),
    "glVertex2sv": Spelling("vertex", 2, "s", vector=True),
    "glVertex2i": Spelling("vertex", 2, "i"),
    "glVertex2iv": Spelling("vertex", 2, "i", vector=True),
    "glVertex2f": Spelling("vertex", 2, "f", direct=("current", "vertex2")),
    "glVertex2fv": Spelling("vertex", 2, "f", vector=True),
    "glVertex2d": Spelling("vertex", 2, "d"),
    "glVertex2dv": Spelling("vertex", 2, "d", vector=True),
    "glVertex3s": Spelling("vertex", 3, "s"),
    "glVertex3sv": Spelling("vertex", 3, "s", vector=True),
    "glVertex3i": Spelling("vertex", 3, "i"),
    "glVertex3iv": Spelling("vertex", 3, "i", vector=True),
    "glVertex3f": Spelling("vertex", 3, "f", direct=("current", "vertex3")),
    "glVertex3fv": Spelling("vertex", 3, "f", vector=True),
    "glVertex3d": Spelling("vertex", 3, "d"),
    "glVertex3dv": Spelling("vertex", 3, "d", vector=True),
    "glVertex4s": Spelling("vertex", 4, "s"),
    "glVertex4sv": Spelling("vertex", 4, "s", vector=True),
    "glVertex4i": Spelling("vertex", 4, "i"),
    "glVertex4iv": Spelling("vertex", 4, "i", vector=True),
    "glVertex4f": Spelling("vertex", 4, "f", direct=("current", "vertex4")),
    "glVertex4fv": Spelling("vertex", 4, "f", vector=True),
    "glVertex4d": Spelling("vertex", 4, "d"),
    "glVertex4dv": Spelling("vertex", 4, "d", vector=True),
    # glColor: integer components normalised as GL does (app/gl/current.py)
    "glColor3b": Spelling("color", 3, "b"),
    "glColor3bv": Spelling("color", 3, "b", vector=True),
    "glColor3ub": Spelling("color", 3, "ub"),
    "glColor3ubv": Spelling("color", 3, "ub", vector=True),
    "glColor3s": Spelling("color", 3, "s"),
    "glColor3sv": Spelling("color", 3, "s", vector=True),
    "glColor3us": Spelling("color", 3, "us"),
    "glColor3usv": Spelling("color", 3, "us", vector=True),
    "glColor3i": Spelling("color", 3, "i"),
    "glColor3iv": Spelling("color", 3, "i", vector=True),
    "glColor3ui": Spelling("color", 3, "ui"),
    "glColor3uiv": Spelling("color", 3, "ui", vector=True),
    "glColor3f": Spelling("color", 3, "f", direct=("current", "color3")),
    "glColor3fv": Spelling("color", 3, "f", vector=True),
    "glColor3d": Spelling("color", 3, "d"),
    "glColor3dv": Spelling("color", 3, "d", vector=True),
    "glColor4b": Spelling("color", 4, "b"),
    "glColor4bv": Spelling("color", 4, "b", vector=True),
    "glColor4ub": Spelling("color", 4, "ub"),
    "glColor4ubv": Spelling("color", 4, "ub", vector=True),
    "glColor4s": Spelling("color", 4, "s"),
    "glColor4sv": Spelling("color", 4, "s", vector=True),
    "glColor4us": Spelling("color", 4, "us"),
    "glColor4usv": Spelling("color", 4, "us", vector=True),
    "glColor4i": Spelling("color", 4, "i"),
    "glColor4iv": Spelling("color", 4, "i", vector=True),
    "glColor4ui": Spelling("color", 4, "ui"),
    "glColor4uiv": Spelling("color", 4, "ui", vector=True),
    "glColor4f": Spelling("color", 4, "f", direct=("current", "color4")),
    "glColor4fv": Spelling("color", 4, "f", vector=True),
    "glColor4d": Spelling("color", 4, "d"),
    "glColor4dv": Spelling("color", 4, "d", vector=True),
    # glNormal
    "glNormal3b": Spelling("normal", 3, "b"),
    "glNormal3bv": Spelling("normal", 3, "b", vector=True),
    "glNormal3s": Spelling("normal", 3, "s"),
    "glNormal3sv": Spelling("normal", 3, "s", vector=True),
    "glNormal3i": Spelling("normal", 3, "i"),
    "glNormal3iv": Spelling("normal", 3, "i", vector=True),
    "glNormal3f": Spelling("normal", 3, "f", direct=("current", "normal3")),
    "glNormal3fv": Spelling("normal", 3, "f", vector=True),
    "glNormal3d": Spelling("normal", 3, "d"),
    "glNormal3dv": Spelling("normal", 3, "d", vector=True),
    # glTexCoord: (s, t, r, q), padded with 0, 0, 1 as GL pads it; integers are not normalised
    "glTexCoord1s": Spelling("texcoord", 1, "s"),
    "glTexCoord1sv": Spelling("texcoord", 1, "s", vector=True),
    "glTexCoord1i": Spelling("texcoord", 1, "i"),
    "glTexCoord1iv": Spelling("texcoord", 1, "i", vector=True),
    "glTexCoord1f": Spelling("texcoord", 1, "f"),
    "glTexCoord1fv": Spelling("texcoord", 1, "f", vector=True),
    "glTexCoord1d": Spelling("texcoord", 1, "d"),
    "glTexCoord1dv": Spelling("texcoord", 1, "d", vector=True),
    "glTexCoord2s": Spelling("texcoord", 2, "s"),
    "glTexCoord2sv": Spelling("texcoord", 2, "s", vector=True),
    "glTexCoord2i": Spelling("texcoord", 2, "i"),
    "glTexCoord2iv": Spelling("texcoord", 2, "i", vector=True),
    "glTexCoord2f": Spelling("texcoord", 2, "f", direct=("current", "texcoord2")),
    "glTexCoord2fv": Spelling("texcoord", 2, "f", vector=True),
    "glTexCoord2d": Spelling("texcoord", 2, "d"),
    "glTexCoord2dv": Spelling("texcoord", 2, "d", vector=True),
    "glTexCoord3s": Spelling("texcoord", 3, "s"),
    "glTexCoord3sv": Spelling("texcoord", 3, "s", vector=True),
    "glTexCoord3i": Spelling("texcoord", 3, "i"),
    "glTexCoord3iv": Spelling("texcoord", 3, "i", vector=True),
    "glTexCoord3f": Spelling("texcoord", 3, "f"),
    "glTexCoord3fv": Spelling("texcoord", 3, "f", vector=True),
    "glTexCoord3d": Spelling("texcoord", 3, "d"),
    "glTexCoord3dv": Spelling("texcoord", 3, "d", vector=True),
    "glTexCoord4s": Spelling("texcoord", 4, "s"),
    "glTexCoord4sv": Spelling("texcoord", 4, "s", vector=True),
    "glTexCoord4i": Spelling("texcoord", 4, "i"),
    "glTexCoord4iv": Spelling("texcoord", 4, "i", vector=True),
    "glTexCoord4f": Spelling("texcoord", 4, "f"),
    "glTexCoord4fv": Spelling("texcoord", 4, "f", vector=True),
    "glTexCoord4d": Spelling("texcoord", 4, "d"),
    "glTexCoord4dv": Spelling("texcoord", 4, "d", vector=True),
    # glRasterPos: through glRasterPos4d (app/gl/raster.py), a command lists record
    "glRasterPos2s": Spelling("raster_pos", 2, "s"),
    "glRasterPos2sv": Spelling("raster_pos", 2, "s", vector=True),
    "glRasterPos2i": Spelling("raster_pos", 2, "i"),
    "glRasterPos2iv": Spelling("raster_pos", 2, "i", vector=True),
    "glRasterPos2f": Spelling("raster_pos", 2, "f"),
    "glRasterPos2fv": Spelling("raster_pos", 2, "f", vector=True),
    "glRasterPos2d": Spelling("raster_pos", 2, "d"),
    "glRasterPos2dv": Spelling("raster_pos", 2, "d", vector=True),
    "glRasterPos3s": Spelling("raster_pos", 3, "s"),
    "glRasterPos3sv": Spelling("raster_pos", 3, "s", vector=True),
    "glRasterPos3i": Spelling("raster_pos", 3, "i"),
    "glRasterPos3iv": Spelling("raster_pos", 3, "i", vector=True),
    "glRasterPos3f": Spelling("raster_pos", 3, "f"),
    "glRasterPos3fv": Spelling("raster_pos", 3, "f", vector=True),
    "glRasterPos3d": Spelling("raster_pos", 3, "d"),
    "glRasterPos3dv": Spelling("raster_pos", 3, "d", vector=True),
    "glRasterPos4s": Spelling("raster_pos", 4, "s"),
    "glRasterPos4sv": Spelling("raster_pos", 4, "s", vector=True),
    "glRasterPos4i": Spelling("raster_pos", 4, "i"),
    "glRasterPos4iv": Spelling("raster_pos", 4, "i", vector=True),
    "glRasterPos4f": Spelling("raster_pos", 4, "f"),
    "glRasterPos4fv": Spelling("raster_pos", 4, "f", vector=True),
    "glRasterPos4dv": Spelling("raster_pos", 4, "d", vector=True),
    # glWindowPos: through glWindowPos3d (app/gl/raster.py)
    "glWindowPos2s": Spelling("window_pos", 2, "s"),
    "glWindowPos2sv": Spelling("window_pos", 2, "s", vector=True),
    "glWindowPos2i": Spelling("window_pos", 2, "i"),
    "glWindowPos2iv": Spelling("window_pos", 2, "i", vector=True),
    "glWindowPos2f": Spelling("window_pos", 2, "f"),
    "glWindowPos2fv": Spelling("window_pos", 2, "f", vector=True),
    "glWindowPos2d": Spelling("window_pos", 2, "d"),
    "glWindowPos2dv": Spelling("window_pos", 2, "d", vector=True),
    "glWindowPos3s": Spelling("window_pos", 3, "s"),
    "glWindowPos3sv": Spelling("window_pos", 3, "s", vector=True),
    "glWindowPos3i": Spelling("window_pos", 3, "i"),
    "glWindowPos3iv": Spelling("window_pos", 3, "i", vector=True),
    "glWindowPos3f": Spelling("window_pos", 3, "f"),
    "glWindowPos3fv": Spelling("window_pos", 3, "f", vector=True),
    "glWindowPos3dv": Spelling("window_pos", 3, "d", vector=True),
    # glRect: two corners, a polygon through ImmediateCalls.rectangle (app/gl/immediate.py); the
    # vector forms take each corner as one sequence
    "glRects": Spelling("rect", 4, "s"),
    "glRectsv": Spelling("rect", 4, "s", vector=True),
    "glRecti": Spelling("rect", 4, "i"),
    "glRectiv": Spelling("rect", 4, "i", vector=True),
    "glRectf": Spelling("rect", 4, "f"),
    "glRectfv": Spelling("rect", 4, "f", vector=True),
    "glRectd": Spelling("rect", 4, "d"),
    "glRectdv": Spelling("rect", 4, "d", vector=True),
}


def _components(name: str, spelling: Spelling, args) -> tuple:
    if spelling.family == "rect" and spelling.vector:
        if len(args) != 2:
            raise TypeError(f"{name}: two corners (x, y), not {len(args)} arguments")
        values = tuple(args[0]) + tuple(args[1])
    else:
        values = args[0] if spelling.vector else args
    if len(values) != spelling.components:
        raise TypeError(f"{name}: {spelling.components} components, not {len(values)}")
    checked_numbers(name, values)  # float("1") would take a string
    return tuple(values)


def bind(gl, name: str, spelling: Spelling):
    """The callable `gl.<name>` is: the stage's method, or a converter in front of it."""
    if spelling.direct is not None:
        stage, method = spelling.direct
        return getattr(getattr(gl, stage), method)
    family, n = spelling.family, spelling.components
    if family == "vertex":
        vertex = gl.current.vertex4
        pad = (0.0, 1.0)[n - 2 :] if n < 4 else ()

        def call(*args):
            vertex(*(tuple(float(v) for v in _components(name, spelling, args)) + pad))

    elif family == "color":
        set_color = gl.current.set_color

        def call(*args):
            rgba = normalised(_components(name, spelling, args), spelling.suffix)
            set_color(rgba + (1.0,) if n == 3 else rgba)

    elif family == "normal":
        set_normal = gl.current.set_normal

        def call(*args):
            set_normal(normalised(_components(name, spelling, args), spelling.suffix))

    elif family == "texcoord":
        set_texcoord = gl.current.set_texcoord
        pad = (0.0, 0.0, 1.0)[n - 1 :] if n < 4 else ()

        def call(*args):
            set_texcoord(tuple(float(v) for v in _components(name, spelling, args)) + pad)

    elif family == "raster_pos":
        pad = (0.0, 1.0)[n - 2 :] if n < 4 else ()

        def call(*args):
            gl.glRasterPos4d(*(tuple(float(v) for v in _components(name, spelling, args)) + pad))

    elif family == "window_pos":
        pad = (0.0,) if n == 2 else ()

        def call(*args):
            gl.glWindowPos3d(*(tuple(float(v) for v in _components(name, spelling, args)) + pad))

    elif family == "rect":

        def call(*args):
            gl.rectangle(*(float(v) for v in _components(name, spelling, args)))

    else:
        raise ValueError(f"{name}: unknown family {family}")
    call.__name__ = call.__qualname__ = name
    return call


def install_on_namespace(gl) -> None:
    for name, spelling in ENTRY_POINTS.items():
        setattr(gl, name, bind(gl, name, spelling))


def install_on_class(cls) -> None:
    for name in ENTRY_POINTS:
        if name not in cls.__dict__:
            setattr(cls, name, _through_namespace(name))


def _through_namespace(name: str):
    def call(self, *args):
        return self.__dict__[name](*args)

    call.__name__ = call.__qualname__ = name
    return call
