"""glRect against Mesa: every spelling draws the same quad with the current colour and normal, lit
and unlit, inside display lists, and refuses to run between glBegin and glEnd."""

from __future__ import annotations

import pytest
from lighting_harness import assert_matches

import app

SPELLINGS = [
    ("glRectf", (-0.6, -0.4, 0.5, 0.7)),
    ("glRectd", (-0.6, -0.4, 0.5, 0.7)),
    ("glRecti", (-1, -1, 1, 0)),
    ("glRects", (0, -1, 1, 1)),
    ("glRectfv", ((-0.6, -0.4), (0.5, 0.7))),
    ("glRectdv", ((0.5, 0.7), (-0.6, -0.4))),  # corners swapped: clockwise, still drawn unculled
    ("glRectiv", ((-1, -1), (1, 0))),
    ("glRectsv", ((0, -1), (1, 1))),
]


def _rect(gl, name, args) -> None:
    fn = getattr(gl, name)
    fn(*args)


@pytest.mark.parametrize(("name", "args"), SPELLINGS, ids=[s[0] for s in SPELLINGS])
def test_rect_spellings_match_native(name, args):
    def program(gl):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glScalef(0.8, 0.8, 1.0)
        gl.glColor3f(0.2, 0.7, 0.4)
        _rect(gl, name, args)

    assert_matches(program, (32, 32))


def lit_view(gl) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, -0.4, 0.6, 1.0))  # positional: per-vertex shades
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glTranslatef(0.0, 0.0, -1.5)
    gl.glNormal3f(0.2, 0.1, 1.0)


def test_lit_rect_uses_current_normal_and_mesas_split():
    # A positional light shades each corner apart, so the quad's diagonal and the normal show.
    def program(gl):
        lit_view(gl)
        gl.glRectf(-0.7, -0.7, 0.7, 0.7)

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_rect_in_a_display_list_matches_native(shade):
    def program(gl):
        lit_view(gl)
        gl.glShadeModel(getattr(gl, shade))
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glRectf(-0.7, -0.7, 0.1, 0.7)
        gl.glEndList()
        gl.glCallList(name)
        gl.glTranslatef(0.6, 0.0, 0.0)
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    assert_matches(program, (32, 32))


def test_rect_between_begin_and_end_is_invalid_operation():
    with app.headless((16, 16), backend="auto") as gl:
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glRectf(0, 0, 1, 1)
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        assert gl.glGetError() == gl.GL_NO_ERROR
