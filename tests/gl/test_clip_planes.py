"""glClipPlane (app/gl/clip_planes.py, the CLIP_PLANES block of shaders/fixed_function.glsl) against
Mesa: planes given under different modelviews (GL keeps them in eye space as of the call), several
at once, lit, on lines and polygon outlines, and the raster position they clip."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches, camera, sphere


def scene(gl) -> None:
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera(gl)


@pytest.mark.parametrize("planes", [1, 2, 6])
def test_planes_given_under_a_rotation_clip_a_lit_sphere(planes):
    def program(gl):
        scene(gl)
        gl.glPushMatrix()
        gl.glRotatef(35.0, 0.3, 1.0, 0.2)  # the planes are taken to eye space under this rotation
        equations = [
            (1, 0, 0, 0.2),
            (0, 1, 0, 0.4),
            (-1, 0.5, 0, 0.9),
            (0, -1, 0, 0.8),
            (0, 0, 1, 0.7),
            (1, 1, 1, 1),
        ]
        for i in range(planes):
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, equations[i])
            gl.glEnable(gl.GL_CLIP_PLANE0 + i)
        gl.glPopMatrix()
        gl.glRotatef(-20.0, 1.0, 0.0, 0.0)  # drawn under another modelview: the planes stay
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        sphere(gl, 1.2)

    assert_matches(program, (32, 32))


def test_a_later_plane_alone_on_lines_and_triangles_in_line_mode():
    def program(gl):
        scene(gl)
        gl.glClipPlane(gl.GL_CLIP_PLANE4, (1.0, -0.5, 0.0, 0.1))
        gl.glEnable(gl.GL_CLIP_PLANE4)
        gl.glColor3f(0.9, 0.6, 0.2)
        gl.glBegin(gl.GL_LINES)
        for i in range(6):
            gl.glVertex3f(-1.5, -1.5 + 0.5 * i, 0.0)
            gl.glVertex3f(1.5, -1.0 + 0.5 * i, 0.0)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (0.2, 1)):
            gl.glVertex3f(0.8 * x, 0.8 * y, 0.0)
        gl.glEnd()

    assert_matches(program, (32, 32))


def test_quads_in_line_mode_under_a_clip_plane_are_refused():
    with app.headless((8, 8)) as gl:
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        with pytest.raises(NotImplementedError, match="glPolygonMode: GL_LINE on quads"):
            gl.finish()
        assert gl.glGetError() == 0


def test_fog_and_a_plane_together():
    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_FOG)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.3)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.0, 1.0, 0.3, 0.2))
        gl.glEnable(gl.GL_CLIP_PLANE1)
        gl.glColor3f(0.9, 0.2, 0.3)
        sphere(gl, 1.2)

    assert_matches(program, (32, 32))


def test_the_raster_position_is_clipped_and_the_plane_queried():
    with app.headless((8, 8)) as gl:
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0))  # x >= 0 in object space: x >= 1 in eye
        np.testing.assert_allclose(gl.glGetClipPlane(gl.GL_CLIP_PLANE2), (1.0, 0.0, 0.0, -1.0))
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_CLIP_PLANE2)
        gl.glRasterPos2f(0.5, 0.0)
        assert not gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)
        gl.glDisable(gl.GL_CLIP_PLANE2)
        gl.glRasterPos2f(0.5, 0.0)
        assert gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)
        assert gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES) == 6
        assert gl.glGetError() == 0
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, (1, 0, 0, 0))
        assert gl.glGetError() == gl.GL_INVALID_ENUM


@pytest.mark.parametrize("cut", [True, False])
def test_smooth_quads_split_as_mesa_splits_them_under_a_plane(cut):
    """A plane that cuts a vertex off sends Mesa's draw through its clipping stage, which splits
    quads along the other diagonal; a plane that keeps every vertex does not."""

    def program(gl):
        scene(gl)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.2, 0.0, 0.8 if cut else 5.0))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glBegin(gl.GL_QUADS)
        for (x, y), color in zip(
            ((-1, -1), (1, -1), (1, 1), (-1, 1)), ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)), strict=True
        ):
            gl.glColor3f(*color)
            gl.glVertex3f(1.3 * x, 1.3 * y, 0.0)
        gl.glEnd()

    assert_matches(program, (32, 32))
