"""What a running program's GL, GLU and GLUT calls are bound to: its `gl` namespace (emulated or
native), its GLUT runtime and its bitmap fonts. Stand-ins look each name up here once and keep it."""

from __future__ import annotations

import sys

from app.glut import fonts, stroke_fonts
from app.glut.late_binding import GLFunction, place, pop, push

FREEGLUT_DRAWS = ("glutSolid", "glutWire", "glutBitmap", "glutStroke")
GL_CALLS_HINT = "see `datorgrafik gl-calls` for the calls the emulation has"


class Session:
    def __init__(self, gl, runtime, files: set[str]):
        from app.oracle.native import NativeGL

        self.gl = gl
        self.runtime = runtime
        self.files = files
        self.native = isinstance(gl, NativeGL)
        self.bound: dict[str, object] = {}
        self.found_absent: list[str] = []  # names a program's `if not glX:` found missing, in order

    def __enter__(self):
        push(self)
        return self

    def __exit__(self, *exc):
        pop(self)
        return False

    # --- binding -----------------------------------------------------------------------
    def resolve(self, function: GLFunction):
        name = function.__name__
        target = self.bound.get(name)
        if target is None:
            target = self.bound[name] = self._lookup(name, function.real_name, function.origin)
        return target

    def has(self, function: GLFunction) -> bool:
        try:
            self.resolve(function)
        except NotImplementedError:
            if function.__name__ not in self.found_absent:
                self.found_absent.append(function.__name__)
            return False
        return True

    def _lookup(self, name: str, real_name: str | None, origin: str):
        if name.startswith("glut"):
            if self.native and name.startswith(FREEGLUT_DRAWS):
                target = _attribute(self.gl, name)  # on Mesa, freeglut itself draws its solids and glyphs
            else:
                target = getattr(self, name, None) or getattr(self.runtime, name, None)
            if target is None and name.startswith(("glutSolid", "glutWire")):
                target = _attribute(self.gl, name)
            if target is None:
                raise NotImplementedError(self.missing_message(name, "GLUT"))
            return target
        target = _attribute(self.gl, name)
        if target is None and real_name:
            target = _attribute(self.gl, real_name)
        if target is None and self.native:  # an extension's call: PyOpenGL's own, on Mesa
            target = _attribute(sys.modules.get(origin), name)
        if target is None:
            target = self._by_argument_count(name)
        if target is None:
            raise NotImplementedError(self.missing_message(name))
        return target

    def _by_argument_count(self, name: str):
        """PyOpenGL's suffix-free spellings (glRasterPos(x, y), glVertex(v)): the variant for the
        number of arguments, or for one sequence, as PyOpenGL picks it."""
        if _attribute(self.gl, f"{name}3d") is None and _attribute(self.gl, f"{name}3f") is None:
            return None

        def by_count(*args):
            vector = len(args) == 1 and not isinstance(args[0], (int, float))
            values = tuple(args[0]) if vector else args
            for suffix in ("d", "f"):
                call = _attribute(self.gl, f"{name}{len(values)}{suffix}")
                if call is not None:
                    return call(*values)
            raise NotImplementedError(self.missing_message(f"{name}{len(values)}d"))

        return by_count

    def missing_message(self, name: str, kind: str = "GL") -> str:
        where = place(self.files)
        if self.native or kind == "GLUT":
            return f"{name} ({where}) is not available to programs here ({kind})"
        return f"{name} ({where}) is not emulated yet; {GL_CALLS_HINT}"

    # --- GLUT's bitmap fonts -----------------------------------------------------------
    def glutBitmapCharacter(self, font, character):
        found = fonts.glyph(font, character)
        if found is not None:
            chosen, width, rows = found
            self._bitmap(chosen, width, rows, float(width), 0.0)

    def glutBitmapString(self, font, text):
        chosen = fonts.font(font)
        line = 0.0
        for code in fonts.text_argument("glutBitmapString", text):
            if code == ord("\n"):
                self._bitmap(chosen, 0, b"", -line, -float(chosen.height), height=0)
                line = 0.0
            else:
                found = fonts.glyph(font, code)
                if found is not None:
                    self._bitmap(chosen, found[1], found[2], float(found[1]), 0.0)
                    line += found[1]

    def glutBitmapWidth(self, font, character):
        return fonts.bitmap_width(font, character)

    def glutBitmapLength(self, font, text):
        return fonts.bitmap_length(font, text)

    def glutBitmapHeight(self, font):
        return fonts.font(font).height

    # --- GLUT's stroke fonts ------------------------------------------------------------
    def glutStrokeCharacter(self, font, character):
        stroke_fonts.stroke_character(self.gl, font, character)

    def glutStrokeString(self, font, text):
        stroke_fonts.stroke_string(self.gl, font, fonts.text_argument("glutStrokeString", text))

    def glutStrokeWidth(self, font, character):
        return int(stroke_fonts.stroke_width(font, character) + 0.5)  # freeglut rounds the float

    def glutStrokeWidthf(self, font, character):
        return stroke_fonts.stroke_width(font, character)

    def glutStrokeLength(self, font, text):
        return int(stroke_fonts.stroke_length(font, fonts.text_argument("glutStrokeLength", text)) + 0.5)

    def glutStrokeLengthf(self, font, text):
        return stroke_fonts.stroke_length(font, fonts.text_argument("glutStrokeLength", text))

    def glutStrokeHeight(self, font):
        return stroke_fonts.font(font).height

    def _bitmap(self, chosen, width, rows, xmove, ymove, height=None):
        if height == 0:
            chosen = fonts.Font(chosen.name, 0, 0.0, 0.0, chosen.glyphs)
        fonts.draw_emulated(self.gl, chosen, width, rows, xmove, ymove)


def _attribute(gl, name: str):
    try:
        return getattr(gl, name)
    except AttributeError:
        return None
