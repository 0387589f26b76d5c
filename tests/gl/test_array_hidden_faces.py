"""Array draws of a closed convex mesh leave out the back faces no pixel can show once the same
content has been drawn unchanged (app/gl/array_solids.py, app/gl/hidden_faces.py): the picture is
Mesa's and, pixel for pixel, the emulation's own with every face drawn — from outside, close up with
the near plane cutting it, and from inside; faces are really left out where the view allows, and
open or dented meshes keep them all."""

from __future__ import annotations

import numpy as np
import pytest

import app
import app.gl.hidden_faces as hidden_faces
from app.bench.geometry import sphere_grid, sphere_triangles
from app.gl.array_solids import closed_convex_solid
from tests.hidden_faces_harness import render_hiding, show_stencil_count, sphere_view_state
from tests.lighting_harness import assert_matches

VIEWS = {  # distance, near plane, whether faces must be left out
    "outside": (4.0, 1.0, True),
    "close, near plane cutting it": (1.3, 0.5, False),
    "from inside": (0.0, 0.1, False),
}
POSITIONS, _ = sphere_triangles()
GRID, GRID_INDICES = sphere_grid()


def sphere_view(distance: float, near: float, call: str, draws: int = 3):
    def program(gl):
        sphere_view_state(gl, distance, near)
        gl.glRotatef(35.0, 1.0, 0.3, 0.0)
        points = GRID if call == "glDrawElements" else POSITIONS
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
        gl.glNormalPointer(gl.GL_FLOAT, 0, points)
        for _ in range(draws):  # the third draw of unchanged arrays is the first to leave faces out
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            if call == "glDrawElements":
                gl.glDrawElements(gl.GL_TRIANGLES, len(GRID_INDICES), gl.GL_UNSIGNED_SHORT, GRID_INDICES)
            else:
                gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(POSITIONS))
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    return program


@pytest.mark.parametrize("call", ["glDrawArrays", "glDrawElements"])
@pytest.mark.parametrize("view", list(VIEWS))
def test_a_sphere_from_arrays_without_its_hidden_back_faces_is_mesas_picture(view, call, monkeypatch):
    distance, near, some_left_out = VIEWS[view]
    program = sphere_view(distance, near, call)
    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))

    shares = []
    original = hidden_faces.visible_triangles

    def counted(solid, clip_from_object, depth_range):
        kept = original(solid, clip_from_object, depth_range)
        shares.append(0.0 if kept is None else 1.0 - len(kept) / len(solid.triangles))
        return kept

    monkeypatch.setattr(hidden_faces, "visible_triangles", counted)
    render_hiding(program, True)
    assert len(shares) == 1, shares  # the third draw only: the first two build and confirm
    assert (shares[0] > 0.3) if some_left_out else (shares[0] == 0.0), shares


def test_only_closed_convex_meshes_count_as_solids():
    triangles = GRID_INDICES.astype(np.int64).reshape(-1, 3)
    assert closed_convex_solid(GRID, triangles) is not None
    assert closed_convex_solid(POSITIONS, np.arange(len(POSITIONS)).reshape(-1, 3)) is not None
    assert closed_convex_solid(GRID, triangles[: len(triangles) // 2]) is None  # open: a bowl
    dented = GRID * (1.0 + 0.05 * np.sin(5.0 * GRID[:, :1]))
    assert closed_convex_solid(dented, triangles) is None
    assert closed_convex_solid(GRID, triangles[:200]) is None  # too few triangles to pay
    twice = np.concatenate([triangles, triangles])  # every edge in four faces
    assert closed_convex_solid(GRID, twice) is None


def test_a_changed_mesh_draws_every_face_again():
    """Dented in place after it was found convex: the next draw checks the new content."""

    def program(gl):
        points = GRID.copy()
        camera = sphere_view(4.0, 1.0, "glDrawElements", draws=0)
        camera(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, GRID)
        for dent in (0.0, 0.0, 0.0, 0.3, 0.3, 0.3):
            points[:] = GRID * (1.0 + dent * np.sin(5.0 * GRID[:, :1]))
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glDrawElements(gl.GL_TRIANGLES, len(GRID_INDICES), gl.GL_UNSIGNED_SHORT, GRID_INDICES)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))


@pytest.mark.parametrize("feature", ["stencil", "blend", "polygon offset"])
def test_back_faces_are_drawn_where_a_fragment_operation_could_show_them(feature):
    """The third unchanged draw under the stencil test counting every face, additive blending, or a
    polygon offset that brings steep back faces forward: the back faces leave their trace as on Mesa."""

    def program(gl):
        sphere_view(4.0, 1.0, "glDrawElements", draws=0)(gl)
        caps = {
            "blend": gl.GL_BLEND,
            "stencil": gl.GL_STENCIL_TEST,
            "polygon offset": gl.GL_POLYGON_OFFSET_FILL,
        }
        gl.glEnable(caps[feature])
        gl.glPolygonOffset(-50.0, 0.0)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, GRID)
        gl.glNormalPointer(gl.GL_FLOAT, 0, GRID)
        for _ in range(3):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
            gl.glDrawElements(gl.GL_TRIANGLES, len(GRID_INDICES), gl.GL_UNSIGNED_SHORT, GRID_INDICES)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        if feature == "stencil":
            show_stencil_count(gl)

    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))


def test_the_solid_is_checked_once_while_draws_of_other_modes_come_between(monkeypatch):
    """The same element array drawn filled and as points in turn, frame after frame: one check."""
    import app.gl.vertex_array_calls as calls

    checks = []
    original = calls.closed_convex_solid

    def counted(positions, triangles):
        checks.append(len(triangles))
        return original(positions, triangles)

    monkeypatch.setattr(calls, "closed_convex_solid", counted)
    with app.headless((32, 32), fixed_function="emulated") as gl:
        sphere_view(4.0, 1.0, "glDrawElements", draws=0)(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, GRID)
        for _ in range(6):
            for mode in (gl.GL_TRIANGLES, gl.GL_POINTS):
                gl.glDrawElements(mode, len(GRID_INDICES), gl.GL_UNSIGNED_SHORT, GRID_INDICES)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glFinish()
        assert gl.glGetError() == 0
    assert checks == [len(GRID_INDICES) // 3]
