"""Display lists against Mesa's own, and the raster-state calls (polygon modes, culling, depth)."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches, camera, sphere


def lit_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_display_list_with_state_and_geometry(mode):
    def program(gl):
        lit_scene(gl)
        name = gl.glGenLists(2)
        gl.glNewList(name, getattr(gl, mode))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.3, 0.2, 1.0))
        gl.glPushMatrix()
        gl.glTranslatef(-0.5, 0.0, 0.0)
        sphere(gl, 0.45, 12, 8)
        gl.glPopMatrix()
        gl.glEndList()
        gl.glNewList(name + 1, gl.GL_COMPILE)
        gl.glCallList(name)
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glCallList(name)
        gl.glEndList()
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.3, -4.0)
        gl.glCallList(name + 1)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, -0.6, -4.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.3, 0.9, 1.0))  # the list sets it back
        gl.glCallLists([name + 1])
        assert gl.glIsList(name) and not gl.glIsList(name + 5)
        gl.glDeleteLists(name, 2)

    assert_matches(program)


def test_compile_leaves_current_state_untouched():
    with app.headless((16, 16)) as gl:
        gl.glColor3f(0.1, 0.2, 0.3)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glColor3f(0.9, 0.9, 0.9)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
        gl.glEndList()
        assert tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR)[:3].round(3)) == (0.1, 0.2, 0.3)
        assert not gl.glIsEnabled(gl.GL_LIGHTING)
        assert tuple(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE).round(3)) == (0.8, 0.8, 0.8, 1.0)
        gl.glCallList(name)
        assert gl.glIsEnabled(gl.GL_LIGHTING)
        assert tuple(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)) == (1.0, 0.0, 0.0, 1.0)
        assert gl.glGetError() == 0


def test_list_geometry_is_uploaded_once():
    with app.headless((16, 16)) as gl:
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        sphere(gl, 0.5, 8, 6)
        gl.glEndList()
        compiled = gl.lists.lists[name]
        assert len(compiled.buffers) == 2  # all quad strips merged: one vertex and one index buffer
        vertices, indices = (buffer.size for buffer in compiled.buffers)
        # each strip's vertices once (19 floats: with both texture units' coordinates), not per triangle
        assert vertices == 6 * 18 * 19 * 4
        assert indices == 6 * 16 * 3 * 2  # two triangles a quad, 16-bit indices
        for _ in range(3):
            gl.glCallList(name)
        gl.finish()
        assert len(compiled.buffers) == 2 and len(compiled.arrays) == 1
        assert gl.glGetError() == 0


def test_errors_of_list_calls():
    with app.headless((8, 8)) as gl:
        gl.glNewList(0, gl.GL_COMPILE)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glEndList()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 120.0)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        assert gl.glGetError() == 0


@pytest.mark.parametrize(
    "front,back",
    [("GL_LINE", "GL_LINE"), ("GL_POINT", "GL_POINT"), ("GL_FILL", "GL_LINE"), ("GL_LINE", "GL_FILL")],
)
def test_polygon_modes(front, back):
    def program(gl):
        lit_scene(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        gl.glBegin(gl.GL_TRIANGLES)  # GL_TRIANGLES: no interior edges to hide
        gl.glNormal3f(0.0, 0.0, 1.0)
        for x0, x1 in ((-1.0, -0.1), (1.0, 0.1)):
            gl.glVertex3f(x0, -0.9, 0.0)
            gl.glVertex3f(x1, -0.9, 0.0)
            gl.glVertex3f((x0 + x1) / 2, 0.9, 0.0)
        gl.glEnd()

    assert_matches(program, at_least=0.99)


@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
def test_culling(cull, front_face):
    def program(gl):
        lit_scene(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
        gl.glFrontFace(getattr(gl, front_face))
        gl.glRotatef(35.0, 1.0, 1.0, 0.0)
        sphere(gl, 1.0, 12, 8)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_POINTS)  # something always visible
        gl.glVertex3f(0.0, 0.0, 1.5)
        gl.glEnd()

    assert_matches(program)


@pytest.mark.parametrize("func", ["GL_LESS", "GL_GREATER", "GL_LEQUAL", "GL_ALWAYS", "GL_NOTEQUAL"])
def test_depth_test(func):
    def program(gl):
        gl.glClearDepth(0.8 if func != "GL_GREATER" else 0.2)
        lit_scene(gl)
        gl.glDepthFunc(getattr(gl, func))
        sphere(gl, 1.0, 12, 8)
        gl.glTranslatef(0.5, 0.0, 0.6)
        sphere(gl, 0.6, 12, 8)

    assert_matches(program)


def test_a_list_keeps_its_arguments_as_they_were_when_compiled():
    def program(gl):
        lit_scene(gl)
        position = np.array([1.0, 1.0, 1.0, 0.0])
        diffuse = [0.9, 0.3, 0.2, 1.0]
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, diffuse)
        sphere(gl, 0.8, 12, 8)
        gl.glEndList()
        position[:] = (-1.0, 0.0, 0.2, 0.0)  # changed after compiling: the list has its own copy
        diffuse[1] = 1.0
        gl.glCallList(name)

    assert_matches(program)
