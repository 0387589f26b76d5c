"""What a draw keeps from the draw before it (app/gl/fragment_ops.py: the fragment state, line width
and polygon mode set only when they change; app/gl/vertex_stream.py: a read-only array the buffer
already holds is not uploaded again) must never keep a stale value: after clears that reset the
framebuffer's masks, a pixel rectangle between line-mode draws, and a quadric drawn again under other
matrices and colours with other draws between, the picture is Mesa's."""

from __future__ import annotations

import numpy as np

import app
from tests.lighting_harness import assert_matches, camera

SIZE = (32, 32)


def quad(gl, x0: float, x1: float, y0: float = -0.8, y1: float = 0.8, z: float = 0.0) -> None:
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def masks_after_clears(gl) -> None:
    camera(gl, 2.0)
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glColorMask(0, 1, 1, 1)  # red never written, by draws or clears
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1.0, 1.0, 1.0)
    quad(gl, -0.8, -0.1)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)  # a depth-only clear masks every colour for itself
    quad(gl, 0.1, 0.8, 0.1, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # and a colour clear leaves the framebuffer's masks full
    quad(gl, 0.1, 0.8, -0.8, -0.1)
    gl.glColorMask(1, 1, 1, 1)


def triangle(gl, x0: float, x1: float) -> None:
    """Triangles in line mode are the driver's glPolygonMode (quads' outlines are a geometry stage)."""
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((x0, -0.8), (x1, -0.8), (x1, 0.8)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def lines_around_a_pixel_rectangle(gl) -> None:
    camera(gl, 2.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(3.0)
    gl.glColor3f(1.0, 0.8, 0.2)
    triangle(gl, -0.8, -0.1)
    gl.glRasterPos3f(-0.05, -0.05, 0.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_BLEND)  # (GL_ONE, GL_ZERO): the rectangle is drawn, in fill mode, not copied
    gl.glDrawPixels(4, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([40, 200, 90] * 16))
    gl.glDisable(gl.GL_BLEND)
    triangle(gl, 0.1, 0.8)  # still outlines, three pixels wide
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glLineWidth(1.0)


def a_quadric_again_and_again(gl) -> None:
    camera(gl, 4.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    q = gl.gluNewQuadric()
    for k, (x, y) in enumerate(((-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0))):
        gl.glColor3f(0.3 + 0.2 * k, 1.0 - 0.2 * k, 0.5)  # a new colour: other rows, same indices
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        gl.gluSphere(q, 0.6, 12, 8)
        gl.glPopMatrix()
        if k == 1:
            quad(gl, -0.3, 0.3, -0.3, 0.3, 0.5)  # another draw through the same buffers between
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, 1.0)
    gl.gluSphere(q, 0.6, 12, 8)  # the last colour again: the very rows and indices kept
    gl.glPopMatrix()
    gl.gluDeleteQuadric(q)
    gl.glDisable(gl.GL_DEPTH_TEST)


def _emulated(program) -> np.ndarray:
    with app.headless(SIZE, fixed_function="emulated") as gl:
        program(gl)
        image = gl.read_image()
        assert gl.glGetError() == 0
        return image


def test_the_write_masks_hold_after_clears_reset_the_framebuffers():
    assert_matches(masks_after_clears, SIZE, at_least=1.0)
    assert not _emulated(masks_after_clears)[..., 0].any(), "red was written through glColorMask(0, ...)"


def test_line_mode_and_width_hold_around_a_pixel_rectangle():
    assert_matches(lines_around_a_pixel_rectangle, SIZE, at_least=1.0)


def test_a_quadric_drawn_again_under_other_matrices_and_colours_is_mesas():
    assert_matches(a_quadric_again_and_again, SIZE)
