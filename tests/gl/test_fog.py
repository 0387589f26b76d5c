"""Fog (app/gl/fog_state.py, app/gl/fog_calls.py, the FOG block of shaders/fixed_function.glsl)
against Mesa's fixed-function pipeline: every mode, with every GL_FOG_HINT, lit and unlit, on
triangles, lines, points and polygon outlines."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.gl.programs import expanded
from tests.lighting_harness import assert_matches, camera, grid, sphere

MODES = ("GL_LINEAR", "GL_EXP", "GL_EXP2")


def fogged(gl, mode="GL_LINEAR", start=2.5, end=5.5, density=0.3, hint=None) -> None:
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera(gl)
    gl.glRotatef(60.0, 1.0, 0.0, 0.0)  # the far edge is deep in the fog, the near one clear of it
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)
    gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.6, 0.5, 0.4, 1.0))
    if hint is not None:
        gl.glHint(gl.GL_FOG_HINT, getattr(gl, hint))
    gl.glColor3f(0.9, 0.2, 0.1)


@pytest.mark.parametrize("hint", [None, "GL_FASTEST", "GL_NICEST"])
@pytest.mark.parametrize("mode", MODES)
def test_each_mode_and_hint_on_a_coarse_quad(mode, hint):
    """Two quads a side: fog per vertex would show (the exponentials are not linear across a quad,
    and the linear ramp clamps inside it), so an exact match says Mesa fogs per fragment, with
    every hint, and that the emulation does the same."""

    def program(gl):
        fogged(gl, mode, hint=hint)
        grid(gl, 2, size=3.0)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


@pytest.mark.parametrize("mode", MODES)
def test_a_lit_fogged_sphere(mode):
    def program(gl):
        fogged(gl, mode, start=3.0, end=5.0, density=0.4)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
        sphere(gl, 1.2)

    assert_matches(program, (32, 32))


def test_beyond_end_and_before_start_the_linear_ramp_clamps():
    def program(gl):
        fogged(gl, "GL_LINEAR", start=3.6, end=4.2)
        grid(gl, 1, size=3.0)

    assert_matches(program, (32, 32), at_least=1.0)


def test_start_equal_to_end():
    def program(gl):
        fogged(gl, "GL_LINEAR", start=4.0, end=4.0)
        grid(gl, 2, size=3.0)

    assert_matches(program, (32, 32))


def test_lines_points_outlines_and_glut_solids(xvfb):
    def program(gl):
        fogged(gl, "GL_EXP2", density=0.35)
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_POINTS)
        for i in range(5):
            gl.glVertex3f(-1.2 + 0.6 * i, 1.2, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(-1.5, -1.5, 0.0)
        gl.glVertex3f(1.5, 1.5, 0.0)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        grid(gl, 2, size=2.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glutSolidCube(0.8)

    assert_matches(program, (32, 32))


def test_a_display_list_records_fog():
    def program(gl):
        fogged(gl, "GL_LINEAR")
        gl.glDisable(gl.GL_FOG)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.2, 0.7, 0.3, 1.0))
        grid(gl, 2, size=3.0)
        gl.glEndList()
        gl.glCallList(1)

    assert_matches(program, (32, 32))


def test_queries_and_bad_arguments():
    with app.headless((8, 8)) as gl:
        assert gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP and gl.glGetFloatv(gl.GL_FOG_END) == 1.0
        assert gl.glGetIntegerv(gl.GL_FOG_HINT) == gl.GL_DONT_CARE
        gl.glFogf(gl.GL_FOG_DENSITY, 0.25)
        gl.glFogfv(gl.GL_FOG_COLOR, (2.0, 0.5, -1.0, 1.0))
        gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
        gl.glEnable(gl.GL_FOG)
        assert gl.glIsEnabled(gl.GL_FOG) and gl.glGetIntegerv(gl.GL_FOG_HINT) == gl.GL_NICEST
        assert gl.glGetFloatv(gl.GL_FOG_DENSITY) == 0.25
        np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_FOG_COLOR), (1.0, 0.5, 0.0, 1.0))
        assert gl.glGetError() == 0
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE)
        assert gl.glGetError() == gl.GL_INVALID_ENUM and gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP
        gl.glFogf(gl.GL_FOG_DENSITY, -1.0)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glHint(gl.GL_FOG, gl.GL_NICEST)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        with pytest.raises(NotImplementedError, match="glFogi"):
            gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
        assert gl.glGetError() == 0


def test_fog_code_only_with_fog():
    with app.headless((8, 8)) as gl:
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((0, 0), (1, 0), (0, 1)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEnable(gl.GL_FOG)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((0, 0), (1, 0), (0, 1)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        stages = [[expanded(source) for source in stages[1:3]] for stages in gl.generated_shaders()]
        (plain_vertex, plain_fragment), (fog_vertex, fog_fragment) = stages
        assert "v_fog" in fog_vertex and "u_fog" in fog_fragment
        assert "v_fog" not in plain_vertex and "u_fog" not in plain_fragment
        assert gl.glGetError() == 0


def test_pixel_rectangles_under_fog_are_refused():
    with app.headless((8, 8)) as gl:
        gl.glEnable(gl.GL_FOG)
        gl.glRasterPos2f(0.0, 0.0)
        with pytest.raises(NotImplementedError, match="glDrawPixels: GL_FOG"):
            gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
        with pytest.raises(NotImplementedError, match="glCopyPixels: GL_FOG"):
            gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
        assert gl.glGetError() == 0
