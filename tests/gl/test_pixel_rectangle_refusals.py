"""Pixel rectangles (glBitmap, glDrawPixels, glCopyPixels) under per-fragment state their quad
does not apply: GL textures their fragments with the raster position's texture coordinate and
alpha-tests a bitmap's; the emulation refuses those states by name (app/gl/raster.py,
app/gl/bitmap_calls.py) instead of drawing them untextured or untested, and draws as GL does
where the state has no effect (an incomplete texture)."""

from __future__ import annotations

import pytest

import app
from tests.gl.attribute_scene import BITMAP, CHECKER
from tests.lighting_harness import assert_matches


@pytest.mark.parametrize("call", ["glBitmap", "glDrawPixels", "glCopyPixels"])
def test_pixel_rectangles_under_texturing_are_refused(call):
    """GL textures a pixel rectangle's fragments with the raster position's texture coordinate
    (Mesa does: a checkered texture shows through a bitmap); the pixel-rectangle quad does not,
    so a complete texture enabled is refused by name, and an incomplete one draws as GL does."""

    def draw(gl):
        gl.glRasterPos2f(-0.5, -0.5)
        if call == "glBitmap":
            gl.glBitmap(8, 8, 0.0, 0.0, 9.0, 0.0, BITMAP)
        elif call == "glDrawPixels":
            gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, CHECKER[:16])
        else:
            gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR)

    def incomplete(gl):
        gl.glClearColor(0.3, 0.3, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)  # no image: texturing is as if off
        gl.glEnable(gl.GL_TEXTURE_2D)
        draw(gl)

    assert_matches(incomplete, (16, 16), at_least=1.0)
    with app.headless((16, 16), backend="auto") as gl:
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, CHECKER)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        with pytest.raises(NotImplementedError, match=f"{call}: GL_TEXTURE_2D enabled"):
            draw(gl)


def test_a_bitmap_under_the_alpha_test_is_refused():
    with app.headless((16, 16), backend="auto") as gl:
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glRasterPos2f(-0.5, -0.5)
        with pytest.raises(NotImplementedError, match="glBitmap: GL_ALPHA_TEST enabled"):
            gl.glBitmap(8, 8, 0.0, 0.0, 9.0, 0.0, BITMAP)
        gl.glBitmap(0, 0, 0.0, 0.0, 9.0, 0.0, b"")  # an empty one only moves the raster position
        assert gl.glGetError() == 0
