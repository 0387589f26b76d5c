"""glBitmap against Mesa: the bits at the raster position in the raster colour, the advance, the
GL_UNPACK_* state, the depth test, display lists (the bits as compiled) and an invalid position."""

from __future__ import annotations

import numpy as np
import pytest
from lighting_harness import assert_matches

import app

RNG = np.random.default_rng(13)
BITS = RNG.integers(0, 256, 64, dtype=np.uint8)  # 8 rows of up to 64 bits: enough for every case


def window(gl) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 32, 0, 32, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


@pytest.mark.parametrize(
    ("width", "height", "store"),
    [
        (8, 8, {}),
        (13, 7, {}),
        (13, 5, {"GL_UNPACK_ALIGNMENT": 1}),
        (10, 4, {"GL_UNPACK_ALIGNMENT": 2, "GL_UNPACK_ROW_LENGTH": 20}),
        (9, 4, {"GL_UNPACK_ALIGNMENT": 1, "GL_UNPACK_SKIP_PIXELS": 3, "GL_UNPACK_SKIP_ROWS": 2}),
        (5, 6, {"GL_UNPACK_ALIGNMENT": 8}),
    ],
)
@pytest.mark.parametrize("source", ["numpy", "bytes", "list"])
def test_bitmap_matches_native(width, height, store, source):
    data = {"numpy": BITS, "bytes": BITS.tobytes(), "list": [int(b) for b in BITS]}[source]

    def program(gl):
        window(gl)
        for name, value in store.items():
            gl.glPixelStorei(getattr(gl, name), value)
        gl.glColor3f(1.0, 0.8, 0.2)
        gl.glRasterPos2f(3.3, 4.7)
        gl.glColor3f(0.0, 0.0, 1.0)  # after glRasterPos: the bitmap keeps the raster colour
        gl.glBitmap(width, height, 1.5, -2.0, width + 1.25, 0.5, data)
        gl.glBitmap(width, height, 0.0, 0.0, 0.0, height + 1, data)  # at the advanced position
        gl.glBitmap(width, height, 0.0, 0.0, 0.0, 0.0, data)
        for name in store:
            gl.glPixelStorei(getattr(gl, name), 4 if name == "GL_UNPACK_ALIGNMENT" else 0)

    assert_matches(program, (32, 32))


def test_bitmap_of_size_zero_only_moves_the_raster_position():
    def program(gl):
        window(gl)
        gl.glRasterPos2i(2, 2)
        gl.glBitmap(0, 0, 0, 0, 17.5, 9.25, None)
        gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)

    assert_matches(program, (32, 32))


def test_bitmap_meets_the_depth_test_at_the_raster_depth():
    def program(gl):
        window(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glColor3f(0.5, 0.5, 0.5)
        gl.glRectf(0, 0, 16, 32)  # at z 0: in front of a bitmap at z -0.5 (depth 0.75)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glRasterPos3f(4.0, 4.0, 0.5)
        gl.glBitmap(24, 8, 0, 0, 0, 10, BITS)
        gl.glRasterPos3f(4.0, 20.0, -0.5)
        gl.glBitmap(24, 8, 0, 0, 0, 0, BITS)

    assert_matches(program, (32, 32))


def test_display_list_keeps_the_bits_and_unpack_state_it_was_compiled_with():
    def program(gl):
        window(gl)
        data = BITS.copy()
        name = gl.glGenLists(1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glBitmap(11, 6, 0, 0, 12, 0, data)
        gl.glEndList()
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        data[:] = 0xFF  # after compiling: the list drew what was compiled
        gl.glColor3f(0.2, 1.0, 0.4)
        gl.glRasterPos2i(1, 3)
        gl.glCallList(name)
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    assert_matches(program, (32, 32))


def test_invalid_raster_position_draws_nothing_and_does_not_advance():
    def program(gl):
        window(gl)
        gl.glRasterPos2i(40, 40)  # outside the view volume
        gl.glBitmap(8, 8, 0, 0, -30, -30, BITS)
        gl.glWindowPos2i(5, 5)
        gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)

    assert_matches(program, (32, 32))


def test_errors():
    with app.headless((16, 16), backend="auto") as gl:
        gl.glBitmap(-1, 2, 0, 0, 0, 0, BITS)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glBegin(gl.GL_POINTS)
        gl.glBitmap(8, 1, 0, 0, 0, 0, BITS)
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        with pytest.raises(ValueError, match="glBitmap: 16x8 bits with this unpack state read 30 bytes"):
            gl.glBitmap(16, 8, 0, 0, 0, 0, BITS[:10])
        assert gl.glGetError() == gl.GL_NO_ERROR


def test_a_lit_raster_colour_is_refused_not_drawn_unlit():
    # GL lights the raster colour when glRasterPos runs with GL_LIGHTING on; the emulation does not
    # compute it, so a bitmap there is refused by name (Mesa draws it in the lit colour).
    with app.headless((16, 16), backend="auto") as gl:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glRasterPos2f(0.0, 0.0)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBitmap(0, 0, 0, 0, 1, 0, None)  # a move only: no colour needed
        with pytest.raises(NotImplementedError, match="glBitmap: a raster position set with GL_LIGHTING on"):
            gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
        gl.glRasterPos2f(0.0, 0.0)  # lighting off now: drawn
        gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
        assert gl.glGetError() == gl.GL_NO_ERROR
