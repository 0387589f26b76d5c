"""GLUT's bitmap fonts, freeglut's own glyphs: read from the freeglut library's font tables
(fgFontHelvetica18 …, fg_font_data.c) and drawn as freeglut's glutBitmapCharacter draws them
(fg_font.c): one glBitmap per character at the raster position, in the raster colour, with the
pixel-unpack state at its defaults, advancing the raster position by the glyph's width. On Mesa,
freeglut itself draws them (app/glut/session.py), which makes it the oracle for what follows.

On the emulation a glyph is drawn the same way, through the emulation's own glBitmap
(app/gl/bitmap_calls.py), with the unpack state freeglut sets around it (alignment 1, no row length,
no skips) and put back afterwards, as freeglut's glPushClientAttrib/glPopClientAttrib do."""

from __future__ import annotations

import ctypes
import ctypes.util
import math
from dataclasses import dataclass
from functools import cache

import numpy as np

# GLUT's font handles (PyOpenGL's GLUT_BITMAP_* constants are the addresses of these variables)
# and the freeglut tables behind them.
FONTS = {
    "glutBitmap8By13": "fgFontFixed8x13",
    "glutBitmap9By15": "fgFontFixed9x15",
    "glutBitmapTimesRoman10": "fgFontTimesRoman10",
    "glutBitmapTimesRoman24": "fgFontTimesRoman24",
    "glutBitmapHelvetica10": "fgFontHelvetica10",
    "glutBitmapHelvetica12": "fgFontHelvetica12",
    "glutBitmapHelvetica18": "fgFontHelvetica18",
}


class _SFGFont(ctypes.Structure):  # freeglut's SFG_Font (fg_internal.h)
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("quantity", ctypes.c_int),
        ("height", ctypes.c_int),
        ("characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
        ("xorig", ctypes.c_float),
        ("yorig", ctypes.c_float),
    ]


@dataclass(frozen=True)
class Font:
    name: str
    height: int
    xorig: float
    yorig: float
    glyphs: tuple  # code -> (width, packed rows bottom-up, bytes) for codes 0..quantity-1


@cache
def _library():
    path = ctypes.util.find_library("glut")
    if path is None:
        raise NotImplementedError("GLUT bitmap fonts need freeglut's library (Debian: libglut3.12)")
    return ctypes.CDLL(path)


@cache
def fonts_by_handle() -> dict[int, Font]:
    library = _library()
    found = {}
    for handle_name, table_name in FONTS.items():
        handle = ctypes.addressof(ctypes.c_void_p.in_dll(library, handle_name))
        table = _SFGFont.in_dll(library, table_name)
        glyphs = []
        for code in range(table.quantity):
            face = table.characters[code]
            width = face[0]
            size = math.ceil(width / 8) * table.height
            glyphs.append((width, bytes(face[1 : 1 + size])))
        found[handle] = Font(table.name.decode(), table.height, table.xorig, table.yorig, tuple(glyphs))
    return found


def font(handle) -> Font:
    value = handle.value if isinstance(handle, ctypes.c_void_p) else handle
    fonts = fonts_by_handle()
    if value not in fonts:
        raise ValueError(f"{handle!r} is not a GLUT bitmap font; accepted: the GLUT_BITMAP_* constants")
    return fonts[value]


def glyph(handle, character) -> tuple[Font, int, bytes] | None:
    """freeglut draws nothing for a code outside 1..255."""
    code = ord(character) if isinstance(character, (str, bytes)) else int(character)
    chosen = font(handle)
    if not 1 <= code < min(256, len(chosen.glyphs)):
        return None
    width, rows = chosen.glyphs[code]
    return chosen, width, rows


def bitmap_width(handle, character) -> int:
    found = glyph(handle, character)
    return found[1] if found else 0


def bitmap_length(handle, text) -> int:
    """freeglut's glutBitmapLength: the widest line of `text`."""
    longest = line = 0
    for code in text_argument("glutBitmapLength", text):
        if code == ord("\n"):
            longest, line = max(longest, line), 0
        else:
            line += bitmap_width(handle, code)
    return max(longest, line)


def text_argument(name: str, text) -> bytes:
    """A string argument as PyOpenGL's GLUT takes it: checked by the ctypes type PyOpenGL declares
    (glutBitmapString: c_char_p, so bytes; glutBitmapLength: an unsigned-byte array, so not bytes),
    with ctypes' own error where PyOpenGL refuses; then read up to the first NUL."""
    from app.glut.late_binding import pyopengl_module

    declared = getattr(pyopengl_module("OpenGL.GLUT"), name).argtypes[1]
    try:
        declared.from_param(text)
    except TypeError as exc:
        raise ctypes.ArgumentError(f"argument 2: TypeError: {exc}") from None
    if isinstance(text, bytes):
        data = text
    elif isinstance(text, ctypes.Array):
        data = ctypes.string_at(ctypes.addressof(text), ctypes.sizeof(text))
    elif isinstance(text, ctypes._Pointer | ctypes.c_char_p):
        return ctypes.string_at(ctypes.cast(text, ctypes.c_void_p).value)
    else:
        data = np.asarray(text).astype(np.uint8).tobytes()
    return data.split(b"\0", 1)[0]


def bits(width: int, height: int, rows: bytes) -> np.ndarray:
    """(height, width) booleans, row 0 at the bottom, as glBitmap unpacks them (MSB first)."""
    if width == 0 or height == 0:
        return np.zeros((height, width), bool)
    packed = np.frombuffer(rows, np.uint8).reshape(height, -1)
    return np.unpackbits(packed, axis=1)[:, :width].astype(bool)


UNPACK = ("GL_UNPACK_ALIGNMENT", "GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS")


def draw_emulated(gl, chosen: Font, width: int, rows: bytes, xmove: float, ymove: float) -> None:
    """One glyph as freeglut's glutBitmapCharacter draws it: glBitmap under freeglut's unpack state."""
    unpack = {name: int(gl.glGetIntegerv(getattr(gl, name))) for name in UNPACK}
    for name in UNPACK:
        gl.glPixelStorei(getattr(gl, name), 1 if name == "GL_UNPACK_ALIGNMENT" else 0)
    gl.glBitmap(width, chosen.height, chosen.xorig, chosen.yorig, xmove, ymove, rows or None)
    for name, value in unpack.items():
        gl.glPixelStorei(getattr(gl, name), value)
