"""freeglut's bitmap fonts as the emulation reads them: every glyph's width and every font's height
are freeglut's own answers, and string arguments are taken or refused as PyOpenGL's GLUT does."""

from __future__ import annotations

import ctypes

import pytest

from app.glut import fonts
from app.oracle import native_glut

FONT_NAMES = [
    "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_9_BY_15",
    "GLUT_BITMAP_TIMES_ROMAN_10",
    "GLUT_BITMAP_TIMES_ROMAN_24",
    "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12",
    "GLUT_BITMAP_HELVETICA_18",
]


@pytest.mark.parametrize("font_name", FONT_NAMES)
def test_widths_and_heights_are_freegluts(xvfb, font_name):
    from OpenGL import GLUT

    font = getattr(GLUT, font_name)
    real_width = native_glut.function("glutBitmapWidth")
    for code in range(1, 256):
        assert fonts.bitmap_width(font, code) == real_width(font, code), (font_name, code)
    assert fonts.font(font).height == native_glut.function("glutBitmapHeight")(font)
    text = (ctypes.c_ubyte * 12).from_buffer_copy(b"Hello\nWorld\0")
    assert fonts.bitmap_length(font, text) == native_glut.function("glutBitmapLength")(font, text)


def test_string_arguments_are_taken_as_pyopengl_takes_them():
    assert fonts.text_argument("glutBitmapString", b"ab\0cd") == b"ab"
    with pytest.raises(ctypes.ArgumentError, match="wrong type"):
        fonts.text_argument("glutBitmapString", (ctypes.c_ubyte * 2)(65, 0))
    with pytest.raises(ctypes.ArgumentError, match="LP_c_ubyte"):
        fonts.text_argument("glutBitmapLength", b"ab")


def test_a_glyph_unpacks_most_significant_bit_first_bottom_row_first():
    rows = bytes([0b10000000, 0b00000000, 0b01000000, 0b10000000])  # 9 pixels wide: 2 bytes a row
    unpacked = fonts.bits(9, 2, rows)
    assert unpacked.shape == (2, 9)
    assert unpacked[0].tolist() == [True] + [False] * 8
    assert unpacked[1].tolist() == [False, True] + [False] * 6 + [True]


@pytest.mark.parametrize("font_name", ["GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN"])
def test_strokes_drawn_with_gl_calls_are_freegluts_own(xvfb, font_name):
    """The emulation's strokes are GL calls; on Mesa the same calls give freeglut's very pixels."""
    import numpy as np
    from OpenGL import GLUT

    import app
    from app.glut import stroke_fonts

    font = getattr(GLUT, font_name)
    text = bytes(range(32, 127))[:40] + b"\n" + bytes(range(72, 127))
    pictures = []
    for ours in (False, True):
        with app.headless((200, 60), fixed_function="native") as gl:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glOrtho(0, 4000, 0, 1200, -1, 1)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glTranslatef(10, 1000, 0)
            if ours:
                stroke_fonts.stroke_string(gl, font, text)
            else:
                gl.glutStrokeString(font, text)
            pictures.append(gl.read_image())
    assert pictures[0][..., :3].max() > 0 and np.array_equal(pictures[0], pictures[1])
    for code in range(256):
        assert int(stroke_fonts.stroke_width(font, code) + 0.5) == native_glut.function("glutStrokeWidth")(
            font, code
        )
    assert stroke_fonts.font(font).height == pytest.approx(native_glut.function("glutStrokeHeight")(font))
    array = (ctypes.c_ubyte * (len(text) + 1)).from_buffer_copy(text + b"\0")
    ours = int(stroke_fonts.stroke_length(font, text) + 0.5)
    assert ours == native_glut.function("glutStrokeLength")(font, array)
