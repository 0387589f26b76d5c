"""GL_POINTS as GL 1.x places them (§3.4): a non-antialiased point of odd size centred on the pixel
whose square holds it, of even size on the nearest pixel corner — the "set a pixel" idiom,
glVertex2i under a pixel-exact glOrtho, included, where a core-profile sprite of size 1 would sit
exactly on four pixels' shared corner and take the wrong one."""

from __future__ import annotations

import pytest
from raster_harness import assert_images_equal, both

POSITIONS = {
    "pixel corners (glVertex2i)": [(5, 5), (10, 30), (0, 0), (47, 39), (23, 17)],
    "pixel centres": [(5.5, 5.5), (10.5, 30.5), (23.5, 17.5)],
    "anywhere": [(5.25, 5.75), (10.75, 30.25), (23.01, 17.99), (31.5, 8.0), (8.0, 31.5)],
}


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0])
@pytest.mark.parametrize("where", POSITIONS)
def test_points_land_where_mesa_puts_them(where, size):
    def program(gl):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i, (x, y) in enumerate(POSITIONS[where]):
            gl.glColor3f(1.0, 0.2 * i, 1.0 - 0.2 * i)
            gl.glVertex2f(x, y)
        gl.glEnd()

    emulated, native = both(program)
    assert_images_equal(emulated.image, native.image)
    assert (native.image != native.image[0, 1]).any()  # the points were drawn


@pytest.mark.parametrize("size", [1.0, 3.0])
def test_polygons_in_point_mode_take_the_point_size(size):
    """Polygons in GL_POINT mode are drawn as triangles whose corners the rasteriser makes points:
    the fixed-function shader writes no gl_PointSize for them (only GL_POINTS need it), so their
    size is glPointSize's, set on the context (app/gl/drawing.py)."""

    def program(gl):
        gl.glPointSize(size)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.5, 0.2)
        for x, y in ((4.5, 4.5), (20.5, 6.5), (12.5, 25.5)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)

    emulated, native = both(program)
    assert_images_equal(emulated.image, native.image)
    lit = (native.image != native.image[0, 1]).any(axis=-1).sum()
    assert lit == 3 * size * size  # three points of the size asked, nothing of the triangle between
