"""Smooth GL_QUADS split along the diagonal Mesa uses, which depends on clipping: a draw whose
vertices all lie inside the view volume takes Mesa's fast path (the 0–2 diagonal), a draw with
any vertex outside it goes through the clipping pipeline (the 1–3 diagonal) — for every quad of
that draw, also the ones entirely inside. A corner-coloured quad shows the diagonal plainly."""

from __future__ import annotations

import pytest
from lighting_harness import assert_matches

INSIDE = [(-0.9, -0.9, -2.0), (-0.1, -0.9, -2.0), (-0.2, -0.1, -2.0), (-0.8, -0.1, -2.0)]
BEYOND_RIGHT = [(0.1, 0.1, -2.0), (3.5, 0.1, -2.0), (3.0, 0.9, -2.0), (0.1, 0.9, -2.0)]
THROUGH_NEAR = [(0.1, 0.1, -2.0), (0.8, 0.1, -0.5), (0.6, 0.9, -0.5), (0.1, 0.9, -2.0)]
# White and red corners make the diagonal visible when smooth; flat, GL colours the whole quad with
# its last corner (black), so a wrong split would show red.
CORNERS = [(1.0, 1.0, 1.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0)]


def set_up_view(gl) -> None:
    gl.glClearColor(0.3, 0.3, 0.3, 1)  # grey, so a black quad is still seen to be drawn
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def quads(gl, points) -> None:
    """glBegin(GL_QUADS) … glEnd, each quad with the CORNERS colours."""
    gl.glBegin(gl.GL_QUADS)
    for quad in points:
        for point, colour in zip(quad, CORNERS, strict=True):
            gl.glColor3f(*colour)
            gl.glVertex3f(*point)
    gl.glEnd()


def assert_matches_native(program) -> None:
    def whole(gl):
        set_up_view(gl)
        program(gl)

    assert_matches(whole, (64, 64))


@pytest.mark.parametrize(
    "quads_per_begin",
    [
        [[INSIDE]],
        [[BEYOND_RIGHT]],
        [[THROUGH_NEAR]],
        [[INSIDE, BEYOND_RIGHT]],
        [[INSIDE], [BEYOND_RIGHT]],
        [[INSIDE], [THROUGH_NEAR]],
    ],
    ids=["inside", "beyond-right", "through-near", "one-begin-both", "two-begins-both", "two-begins-near"],
)
def test_smooth_quads_take_mesas_diagonal(quads_per_begin):
    assert_matches_native(lambda gl: [quads(gl, group) for group in quads_per_begin])


@pytest.mark.parametrize(
    "quad", [INSIDE, BEYOND_RIGHT, THROUGH_NEAR], ids=["inside", "beyond-right", "through-near"]
)
@pytest.mark.parametrize(
    ("compiled", "played"), [("GL_SMOOTH", "GL_SMOOTH"), ("GL_FLAT", "GL_SMOOTH"), ("GL_SMOOTH", "GL_FLAT")]
)
def test_display_list_quads_split_as_mesas_compiled_lists(quad, compiled, played):
    # Mesa's compiled lists split quads along 1–3 whatever the shade model or clipping.
    def program(gl):
        name = gl.glGenLists(1)
        gl.glShadeModel(getattr(gl, compiled))
        gl.glNewList(name, gl.GL_COMPILE)
        quads(gl, [quad])
        gl.glEndList()
        gl.glShadeModel(getattr(gl, played))
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    assert_matches_native(program)
