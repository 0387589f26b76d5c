"""Mipmapped texturing's level of detail against Mesa's. Mesa's OSMesa framebuffer is upside down
and llvmpipe takes each 2x2 quad's x derivative from the quad's first row in memory, the other row
there: drawn with its implicit LOD, a texture whose s changes fastest along x (a wide one, a 1D one)
blended its levels up to 37/255 apart from Mesa. The emulation drawn upside down (`flip`, the
projection mirrored and the picture read back mirrored) matched exactly, which pinned the cause;
the TEXTURE_LOD block of shaders/fixed_function.glsl now moves the LOD onto
the one Mesa's quads give."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.scene.window_coordinates import window_coordinates

SIZE = (32, 32)
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]


def floor(gl, width: int, height: int, flip: bool, min_filter: str = "GL_LINEAR_MIPMAP_LINEAR") -> None:
    """A level of one colour per level, minified on a receding floor."""
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    level = 0
    while True:
        image = np.tile(np.array(COLOURS[level], np.uint8), (height, width, 1))
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, level, gl.GL_RGB, width, height, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image
        )
        if width == height == 1:
            break
        width, height, level = max(1, width // 2), max(1, height // 2), level + 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(6.0, 6.0, 1.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if flip:
        gl.glScalef(1.0, -1.0, 1.0)
    gl.gluPerspective(60.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.0, -1.0)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(
        [(-2, -1), (2, -1), (2, 6), (-2, 6)], [(0, 0), (2, 0), (2, 4), (0, 4)], strict=True
    ):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def render(
    fixed_function: str, width: int, height: int, flip=False, min_filter="GL_LINEAR_MIPMAP_LINEAR", size=SIZE
):
    with app.headless(size, fixed_function=fixed_function) as gl:
        window_coordinates(gl, *size)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        floor(gl, width, height, flip, min_filter)
        image = gl.read_image()
        assert gl.glGetError() == 0
    return image[::-1] if flip else image


SHAPES = [(16, 4), (16, 16), (4, 16), (32, 1), (1, 32), (8, 2)]
FILTERS = ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR"]


@pytest.mark.parametrize("min_filter", FILTERS)
@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_levels_blend_as_mesa_blends_them(shape, min_filter):
    assert np.array_equal(
        render("emulated", *shape, min_filter=min_filter), render("native", *shape, min_filter=min_filter)
    )


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_nearest_mipmap_linear_within_one(shape):
    """A biased lookup takes another path in llvmpipe, whose blend of the two levels' texels rounds
    apart by 1/255 where the bias is not 0 (README, "Known difference")."""
    emulated = render("emulated", *shape, min_filter="GL_NEAREST_MIPMAP_LINEAR")
    native = render("native", *shape, min_filter="GL_NEAREST_MIPMAP_LINEAR")
    assert np.abs(emulated.astype(int) - native.astype(int)).max() <= 1


def test_in_a_window_of_odd_height_the_levels_differ():
    """Known difference (README): Mesa's upside-down rows pair into quads as (2k + 1, 2k + 2) there,
    which no swap of the emulation's quad rows gives; when it is fixed this test says so."""
    emulated = render("emulated", 16, 16, size=(32, 31))
    native = render("native", 16, 16, size=(32, 31))
    assert np.abs(emulated.astype(int) - native.astype(int)).max() > 2


@pytest.mark.parametrize("shape", [(16, 16), (4, 16), (1, 32)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_nearest_mipmap_linear_exact_where_the_rows_agree(shape):
    """Under GL_NEAREST_MIPMAP_LINEAR these floors need no bias, and the lookup is the sampler's own:
    Mesa's pixels exactly (a lookup at an explicit LOD would round 1/255 apart on every quad;
    app/gl/texturing.py keeps the biased path for this filter)."""
    assert np.array_equal(
        render("emulated", *shape, min_filter="GL_NEAREST_MIPMAP_LINEAR"),
        render("native", *shape, min_filter="GL_NEAREST_MIPMAP_LINEAR"),
    )
