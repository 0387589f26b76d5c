"""GLUT's stroke fonts, freeglut's own strokes: read from the library's tables (fgStrokeRoman,
fgStrokeMonoRoman; fg_stroke_roman.c) and drawn as freeglut's glutStrokeCharacter draws them
(fg_stroke.c, the compatibility-profile path): one GL_LINE_STRIP of glVertex2f per stroke, then
glTranslatef by the character's advance. These are calls the emulation has, so the emulated and
Mesa's pictures come from the same calls; on Mesa freeglut itself draws (app/glut/session.py)."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from functools import cache

import numpy as np

from app.glut.fonts import _library

FONTS = {"glutStrokeRoman": "fgStrokeRoman", "glutStrokeMonoRoman": "fgStrokeMonoRoman"}


class _Vertex(ctypes.Structure):  # SFG_StrokeVertex
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float)]


class _Strip(ctypes.Structure):  # SFG_StrokeStrip
    _fields_ = [("number", ctypes.c_int), ("vertices", ctypes.POINTER(_Vertex))]


class _Char(ctypes.Structure):  # SFG_StrokeChar
    _fields_ = [("right", ctypes.c_float), ("number", ctypes.c_int), ("strips", ctypes.POINTER(_Strip))]


class _Font(ctypes.Structure):  # SFG_StrokeFont
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("quantity", ctypes.c_int),
        ("height", ctypes.c_float),
        ("characters", ctypes.POINTER(ctypes.POINTER(_Char))),
    ]


@dataclass(frozen=True)
class StrokeFont:
    name: str
    height: float
    glyphs: tuple  # code -> (advance, strips of (x, y) float32 pairs) or None where freeglut has none


@cache
def fonts_by_handle() -> dict[int, StrokeFont]:
    library = _library()
    found = {}
    for handle_name, table_name in FONTS.items():
        handle = ctypes.addressof(ctypes.c_void_p.in_dll(library, handle_name))
        table = _Font.in_dll(library, table_name)
        glyphs = []
        for code in range(table.quantity):
            pointer = table.characters[code]
            if not pointer:
                glyphs.append(None)
                continue
            char = pointer.contents
            strips = tuple(
                tuple(
                    (char.strips[i].vertices[j].x, char.strips[i].vertices[j].y)
                    for j in range(char.strips[i].number)
                )
                for i in range(char.number)
            )
            glyphs.append((char.right, strips))
        found[handle] = StrokeFont(table.name.decode(), table.height, tuple(glyphs))
    return found


def font(handle) -> StrokeFont:
    value = handle.value if isinstance(handle, ctypes.c_void_p) else handle
    fonts = fonts_by_handle()
    if value not in fonts:
        raise ValueError(
            f"{handle!r} is not a GLUT stroke font; accepted: GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN"
        )
    return fonts[value]


def glyph(chosen: StrokeFont, code: int):
    return chosen.glyphs[code] if 0 <= code < len(chosen.glyphs) else None


def draw_strips(gl, strips) -> None:
    for strip in strips:
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(x, y)
        gl.glEnd()


def stroke_character(gl, handle, character) -> None:
    found = glyph(font(handle), int(character))
    if found is not None:
        advance, strips = found
        draw_strips(gl, strips)
        gl.glTranslatef(advance, 0.0, 0.0)


def stroke_string(gl, handle, text: bytes) -> None:
    chosen = font(handle)
    length = np.float32(0.0)  # freeglut sums the advances in a C float: the newline's step back is that sum
    for code in text:
        if code >= len(chosen.glyphs):
            continue
        if code == ord("\n"):
            gl.glTranslatef(float(-length), -chosen.height, 0.0)
            length = np.float32(0.0)
            continue
        found = glyph(chosen, code)
        if found is not None:
            advance, strips = found
            draw_strips(gl, strips)
            length = np.float32(length + np.float32(advance))
            gl.glTranslatef(advance, 0.0, 0.0)


def stroke_width(handle, character) -> float:
    found = glyph(font(handle), int(character))
    return found[0] if found is not None else 0.0


def stroke_length(handle, text: bytes) -> float:
    """freeglut's glutStrokeLengthf: the widest line, summed in C floats."""
    chosen = font(handle)
    longest = line = np.float32(0.0)
    for code in text:
        if code >= len(chosen.glyphs):
            continue
        if code == ord("\n"):
            longest, line = max(longest, line), np.float32(0.0)
        elif glyph(chosen, code) is not None:
            line = np.float32(line + np.float32(glyph(chosen, code)[0]))
    return float(max(longest, line))
