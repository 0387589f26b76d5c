"""Unzoomed RGB / RGBA bytes, signed or not, without the depth test go straight into the colour buffer
(app/gl/raster.py, `_draws_pixels_directly`): byte-identical to Mesa's glDrawPixels wherever the
image lands — clipped at every window edge, with every unpack parameter — and the depth-tested,
zoomed or other-typed draws that keep the textured quad still agree."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, both

RNG = np.random.default_rng(7)
WIDTH, HEIGHT = 29, 21  # drawn; the data has room for every unpack parameter below
IMAGES = {
    "RGB": RNG.integers(0, 256, 64 * 32 * 3, dtype=np.uint8),
    "RGBA": RNG.integers(0, 256, 64 * 32 * 4, dtype=np.uint8),
}
TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8}  # the same bytes, read signed or not

# lower-left corners: inside, and over each edge and corner of the 48×40 window
POSITIONS = [(5, 6), (-10, 4), (30, 3), (4, -9), (6, 30), (-12, -7), (28, 31), (-40, -30), (47, 39)]
STORES = {
    "default": (),
    "row_length + skips + alignment 8": (
        ("ROW_LENGTH", 41),
        ("SKIP_PIXELS", 2),
        ("SKIP_ROWS", 1),
        ("ALIGNMENT", 8),
    ),
    "alignment 1": (("ALIGNMENT", 1),),
}


def draw(fmt, position, store, depth_test=False, zoom=(1.0, 1.0), gl_type="GL_UNSIGNED_BYTE"):
    image = IMAGES[fmt].view(TYPES[gl_type])

    def program(gl):
        for name, value in store:
            gl.glPixelStorei(getattr(gl, f"GL_UNPACK_{name}"), value)
        if depth_test:
            gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glPixelZoom(*zoom)
        gl.glWindowPos2i(*position)
        gl.glDrawPixels(WIDTH, HEIGHT, getattr(gl, f"GL_{fmt}"), getattr(gl, gl_type), image)

    return program


@pytest.mark.parametrize("gl_type", TYPES)
@pytest.mark.parametrize("store", STORES)
@pytest.mark.parametrize("position", POSITIONS)
@pytest.mark.parametrize("fmt", IMAGES)
def test_direct_draw_matches_mesa(fmt, position, store, gl_type):
    emulated, native = both(draw(fmt, position, STORES[store], gl_type=gl_type))
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


@pytest.mark.parametrize("depth_test,zoom", [(True, (1.0, 1.0)), (False, (2.0, 1.0)), (False, (1.0, -1.0))])
def test_the_textured_quad_still_draws_the_rest(depth_test, zoom):
    emulated, native = both(draw("RGBA", (9, 20), (), depth_test, zoom))
    assert_images_equal(emulated.image, native.image)
    assert (emulated.image != emulated.image[0, 0]).any()  # something was drawn
