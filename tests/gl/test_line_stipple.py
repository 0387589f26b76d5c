"""glLineStipple (app/gl/line_stipple.py) against Mesa's llvmpipe, whose draw module cuts stippled
lines into pieces: GL_LINES (the counter reset at every segment), strips and loops (reset once),
widths 1 to 5, factors 1 to 4, colours smooth and flat, perspective, clipped lines, display lists."""

from __future__ import annotations

import math

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches, camera

PATTERNS = (0x0101, 0x00FF, 0x1C47, 0xAAAA, 0x3F07)


def ortho(gl, size=32) -> None:
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, size, 0.0, size, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def star(gl, mode, n=7, center=(16.3, 15.7), radius=14.2) -> None:
    """Spokes of a star, or its rim as a strip or loop: every slope, fractional ends."""
    gl.glBegin(mode)
    for i in range(n):
        angle = 2 * math.pi * i / n + 0.3
        gl.glColor3f(0.2 + 0.8 * (i % 2), 0.1 * i, 1.0 - 0.1 * i)
        if mode == gl.GL_LINES:
            gl.glVertex2f(*center)
        gl.glVertex2f(center[0] + radius * math.cos(angle), center[1] + radius * math.sin(angle))
    gl.glEnd()


@pytest.mark.parametrize("width", [1.0, 2.0, 3.0, 5.0])
@pytest.mark.parametrize("factor", [1, 2, 3, 4])
@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
def test_modes_widths_and_factors(mode, factor, width):
    def program(gl):
        ortho(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, PATTERNS[(factor + int(width)) % len(PATTERNS)])
        gl.glLineWidth(width)
        star(gl, getattr(gl, mode))

    assert assert_matches(program, (32, 32)) >= 0.995


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
def test_the_counter_runs_on_along_a_strip_and_restarts_at_glbegin(shade):
    def program(gl):
        ortho(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x1C47)
        for y in (4.0, 10.5, 17.25):
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(6):
                gl.glColor3f(i / 5, 1.0 - i / 5, 0.5)
                gl.glVertex2f(1.0 + i * 5.5, y + (i % 2) * 3.0)
            gl.glEnd()
        gl.glBegin(gl.GL_LINES)  # independent segments: each restarts the pattern
        for i in range(5):
            gl.glVertex2f(1.0 + i * 6.0, 27.0)
            gl.glVertex2f(7.0 + i * 6.0, 27.0)
        gl.glEnd()

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_perspective_and_clipped_lines():
    """Lines leaving the view: Mesa stipples the clipped line, counting from where it enters."""

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        gl.glRotatef(50.0, 1.0, 0.3, 0.0)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x0F3F)
        gl.glLineWidth(2.0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(9):
            gl.glColor3f(1.0, i / 8, 0.3)
            gl.glVertex3f(-2.5 + i * 0.6, math.sin(i) * 1.5, math.cos(i) * 1.2)
        gl.glEnd()

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_in_a_display_list():
    def program(gl):
        ortho(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(3, 0x00FF)
        gl.glNewList(1, gl.GL_COMPILE)
        star(gl, gl.GL_LINE_LOOP, n=5, radius=12.0)
        gl.glEndList()
        gl.glCallList(1)
        gl.glLineStipple(1, 0x0F0F)  # the list keeps no stipple of its own: the current one applies
        gl.glTranslatef(1.5, 0.5, 0.0)
        gl.glCallList(1)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_state_queries_and_default():
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        assert not gl.glIsEnabled(gl.GL_LINE_STIPPLE)
        assert int(gl.glGetIntegerv(gl.GL_LINE_STIPPLE_PATTERN)) == 0xFFFF
        assert int(gl.glGetIntegerv(gl.GL_LINE_STIPPLE_REPEAT)) == 1
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(300, 0x12345)
        assert gl.glIsEnabled(gl.GL_LINE_STIPPLE)
        assert int(gl.glGetIntegerv(gl.GL_LINE_STIPPLE_PATTERN)) == 0x2345
        assert int(gl.glGetIntegerv(gl.GL_LINE_STIPPLE_REPEAT)) == 256
        assert gl.glGetError() == gl.GL_NO_ERROR


def test_what_is_refused_is_named():
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x00FF)
        gl.glEnable(gl.GL_LIGHTING)
        with pytest.raises(NotImplementedError, match="GL_LINE_STIPPLE on lines drawn with GL_LIGHTING"):
            gl.glBegin(gl.GL_LINES)
            gl.glVertex2f(0.0, 0.0)
            gl.glVertex2f(1.0, 1.0)
            gl.glEnd()
            gl.glFinish()
        gl.glDisable(gl.GL_LIGHTING)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        with pytest.raises(
            NotImplementedError, match="front and back in different modes with GL_LINE_STIPPLE"
        ):
            gl.glRectf(-0.5, -0.5, 0.5, 0.5)
            gl.glFinish()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        with pytest.raises(NotImplementedError, match="GL_LINE_STIPPLE on polygons in GL_LINE mode crossing"):
            gl.glRectf(-2.0, -0.5, 0.5, 0.5)
            gl.glFinish()
        gl.glGetError()


@pytest.mark.parametrize("cull", [False, True])
@pytest.mark.parametrize(
    "mode",
    ["GL_QUADS", "GL_POLYGON", "GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_QUAD_STRIP", "GL_TRIANGLE_FAN"],
)
def test_polygons_in_line_mode(mode, cull):
    """Outlines stippled as Mesa's unfilled stage emits them: edge by edge, v2→v0 first, the counter
    reset at each primitive's first triangle (every triangle of independent triangles, strips, fans)."""

    def program(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):  # both strips below wind clockwise
                gl.glCullFace(gl.GL_FRONT)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x1C47)
        gl.glLineWidth(2.0)
        for dx, dy, flip in ((0.3, 0.6, False), (15.6, 15.2, True)):
            points = [(1.0, 1.0), (14.0, 2.5), (12.5, 13.0), (2.0, 14.0), (0.5, 7.0)]
            if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):
                points = [(1.0, 1.0), (1.5, 13.0), (7.0, 2.0), (7.5, 14.0), (13.0, 1.5), (14.0, 13.5)]
            if flip:
                points = points[::-1]
            gl.glBegin(getattr(gl, mode))
            for i, (x, y) in enumerate(points):
                gl.glColor3f(1.0, 0.2 * i, 1.0 - 0.2 * i)
                gl.glVertex2f(x + dx, y + dy)
            gl.glEnd()

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_polygon_outlines_in_a_display_list_and_glrect():
    def program(gl):
        ortho(gl)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x0F0F)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POLYGON)
        for i in range(6):
            angle = 2 * math.pi * i / 6
            gl.glColor3f(i / 5, 1.0, 0.3)
            gl.glVertex2f(16.0 + 11.0 * math.cos(angle), 16.0 + 11.0 * math.sin(angle))
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(1)
        gl.glRectf(3.3, 3.6, 28.6, 28.3)  # off the pixel centres, where Mesa breaks ties the other way

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_the_stipple_adds_no_shader_code():
    """The pieces are plain lines: the same program draws them as draws the unstippled line."""
    keys = []
    for on in (False, True):
        with app.headless(size=(16, 16), fixed_function="emulated") as gl:
            ortho(gl, 16)
            if on:
                gl.glEnable(gl.GL_LINE_STIPPLE)
                gl.glLineStipple(1, 0x0F0F)
            gl.glBegin(gl.GL_LINES)
            gl.glVertex2f(1.3, 2.2)
            gl.glVertex2f(14.1, 12.7)
            gl.glEnd()
            keys.append([key for key, *_ in gl.generated_shaders()])
    assert keys[0] == keys[1] and len(keys[0]) == 1


@pytest.mark.parametrize("solid", ["glutWireCube", "glutWireSphere", "glutWireTorus", "glutWireOctahedron"])
def test_glut_wire_solids(xvfb, solid):
    """freeglut's own draw calls (app/models/mesh.py keeps them): each loop and strip restarts."""
    args = {"glutWireCube": (1.2,), "glutWireSphere": (1.0, 8, 6), "glutWireTorus": (0.3, 0.8, 6, 8)}

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.2)
        gl.glRotatef(30.0, 1.0, 0.7, 0.2)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glColor3f(0.9, 0.8, 0.2)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x3F3F)
        getattr(gl, solid)(*args.get(solid, ()))

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
def test_vertex_arrays_with_shared_indices(mode):
    """glDrawElements naming one vertex twice: GL_LINES still restarts the pattern at every segment."""
    points = np.array([[2.2, 3.1], [29.4, 6.3], [25.2, 28.7], [4.6, 22.9]], dtype=np.float32)
    indices = np.array([0, 1, 1, 2, 2, 3, 3, 0], dtype=np.uint32)

    def program(gl):
        ortho(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x0F3F)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, points)
        count = 8 if mode == "GL_LINES" else 4
        gl.glDrawElements(
            getattr(gl, mode), count, gl.GL_UNSIGNED_INT, indices if count == 8 else indices[::2]
        )
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0
