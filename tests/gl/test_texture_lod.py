"""The one known difference of mipmapped texturing, pinned with its cause: under *_MIPMAP_LINEAR a
texture whose s changes fastest along x blends its levels apart from Mesa, because Mesa's OSMesa
framebuffer is upside down and llvmpipe takes each 2x2 quad's x derivative from the quad's first
row in memory, the other row there. Drawn upside down (the projection flipped) and read back
flipped, the emulation matches Mesa exactly."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.scene.window_coordinates import window_coordinates

SIZE = (32, 32)
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]


def floor(gl, width: int, height: int, flip: bool) -> None:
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
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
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


def render(fixed_function: str, width: int, height: int, flip: bool = False) -> np.ndarray:
    with app.headless(SIZE, fixed_function=fixed_function) as gl:
        window_coordinates(gl, *SIZE)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        floor(gl, width, height, flip)
        image = gl.read_image()
        assert gl.glGetError() == 0
    return image[::-1] if flip else image


@pytest.mark.parametrize("shape", [(16, 4), (16, 16), (4, 16), (32, 1)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_drawn_upside_down_the_emulation_blends_the_levels_as_mesa(shape):
    native = render("native", *shape)
    assert np.array_equal(render("emulated", *shape, flip=True), native)


def test_drawn_upright_a_wide_texture_blends_apart_from_mesa():
    """The difference README's "Known difference" states; when it is fixed this test says so."""
    native = render("native", 16, 4)
    difference = np.abs(render("emulated", 16, 4).astype(int) - native.astype(int)).max()
    assert 2 < difference <= 37
