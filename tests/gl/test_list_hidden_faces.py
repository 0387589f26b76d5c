"""A display list's closed convex solid leaves out the back faces no pixel can show
(app/gl/list_front_faces.py), from its second playback: the picture is Mesa's and, pixel for pixel,
the emulation's own with every face drawn; an open surface and a state that could reveal a back
face keep every face."""

from __future__ import annotations

import numpy as np
import pytest

from app.gl import list_front_faces
from tests.hidden_faces_harness import render_hiding, sphere_view_state
from tests.lighting_harness import assert_matches, sphere


def listed_sphere(calls: int, stencil: bool = False, stacks_drawn: int | None = None, grid=(24, 16)):
    """A program compiling a quad-strip sphere of `grid` slices and stacks (its first `stacks_drawn`
    strips only: an open bowl) into a list and calling it `calls` times, a frame each."""

    def program(gl):
        sphere_view_state(gl, 4.0, 1.0)
        gl.glRotatef(35.0, 1.0, 0.3, 0.0)
        if stencil:
            gl.glEnable(gl.GL_STENCIL_TEST)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glNewList(1, gl.GL_COMPILE)
        sphere(gl, 1.0, *grid, stacks_drawn=stacks_drawn)
        gl.glEndList()
        for _ in range(calls):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
            gl.glCallList(1)

    return program


def left_out(program, monkeypatch) -> list[float]:
    """The share of triangles each list draw of `program` left out."""
    shares = []
    original = list_front_faces.ListFrontFaces.front

    def counted(self, run, indices, state):
        front = original(self, run, indices, state)
        shares.append(0.0 if front is None else 1.0 - front.size / indices.size)
        return front

    monkeypatch.setattr(list_front_faces.ListFrontFaces, "front", counted)
    render_hiding(program, True)
    monkeypatch.undo()
    return shares


@pytest.mark.parametrize(
    "grid, first",
    [((24, 16), 2), ((32, 32), 1)],
    ids=["768 triangles: from the third call", "2,048 triangles: from the second"],
)
def test_a_listed_sphere_without_its_hidden_back_faces_is_mesas_picture(grid, first, monkeypatch):
    """A list played once pays nothing; a solid under MIN_TRIANGLES is tested when the view comes
    back (app/gl/hidden_faces.py), a larger one at the first draw that may test it."""
    program = listed_sphere(4, grid=grid)
    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))
    shares = left_out(program, monkeypatch)
    assert shares[:first] == [0.0] * first
    assert all(share > 0.3 for share in shares[first:]), shares


def test_a_state_that_could_show_a_back_face_keeps_them_all(monkeypatch):
    program = listed_sphere(3, stencil=True)  # the stencil counts every face drawn
    assert left_out(program, monkeypatch) == [0.0, 0.0, 0.0]
    assert_matches(program, (48, 48))


def test_an_open_surface_keeps_every_face(monkeypatch):
    bowl = listed_sphere(3, stacks_drawn=10)
    assert left_out(bowl, monkeypatch) == [0.0, 0.0, 0.0]
    assert_matches(bowl, (48, 48))
