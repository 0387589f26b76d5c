"""glDepthRange on what is drawn (app/gl/fragment_ops.py gives it to the driver for geometry;
pixel rectangles keep the raster position's window z) against Mesa: two overlapping quads whose
order the depth range decides, lines and points, a display list, a pixel rectangle at a raster
position, and the range pushed and popped with GL_VIEWPORT_BIT."""

from __future__ import annotations

import numpy as np
import pytest

from tests.lighting_harness import assert_matches


def quad(gl, color, z, x0=-0.8, y0=-0.8, x1=0.4, y1=0.4) -> None:
    gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def cleared(gl) -> None:
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


@pytest.mark.parametrize("near, far", [(0.6, 1.0), (0.0, 0.3), (1.0, 0.0), (0.5, 0.5)])
def test_the_range_decides_which_quad_is_in_front(near, far):
    def program(gl):
        cleared(gl)
        gl.glDepthRange(near, far)
        quad(gl, (0.9, 0.2, 0.1), 0.0)
        gl.glDepthRange(0.0, 1.0)
        quad(gl, (0.1, 0.9, 0.2), 0.4, -0.4, -0.4, 0.8, 0.8)
        gl.glBegin(gl.GL_LINES)  # lines and points are mapped alike
        gl.glVertex3f(-0.9, 0.0, 0.2)
        gl.glVertex3f(0.9, 0.1, 0.2)
        gl.glEnd()
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.0, -0.3, -0.5)
        gl.glEnd()

    assert_matches(program, (24, 24), at_least=1.0)


def test_a_display_list_and_a_pixel_rectangle_under_a_range():
    pixels = np.full((4, 4, 4), (40, 80, 250, 255), dtype=np.uint8)

    def program(gl):
        cleared(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        quad(gl, (0.8, 0.8, 0.1), 0.0)
        gl.glEndList()
        gl.glDepthRange(0.7, 1.0)
        gl.glCallList(1)
        gl.glRasterPos3f(-0.2, -0.2, -0.2)  # window z 0.82, in front of the quad (0.85)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
        gl.glDepthRange(0.0, 1.0)
        quad(gl, (0.1, 0.9, 0.9), 0.5, 0.0, 0.0, 0.9, 0.9)

    assert_matches(program, (24, 24), at_least=1.0)


def test_pushed_and_popped_with_the_viewport_bit():
    def program(gl):
        cleared(gl)
        gl.glPushAttrib(gl.GL_VIEWPORT_BIT)
        gl.glDepthRange(0.9, 1.0)
        quad(gl, (0.9, 0.2, 0.1), -0.9)  # pushed far back
        gl.glPopAttrib()
        quad(gl, (0.1, 0.9, 0.2), 0.6, -0.4, -0.4, 0.8, 0.8)  # in front of it again

    assert_matches(program, (24, 24), at_least=1.0)
