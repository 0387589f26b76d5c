"""A large gluSphere leaves out the back faces no pixel can show, as GLUT's solid sphere does
(app/gl/hidden_faces.py): the picture is Mesa's and, pixel for pixel, the emulation's own with every
face drawn — seen from outside, close up with the near plane cutting it, from inside, and under
two-sided lighting with GLU_INSIDE; some faces must really be left out where the view allows."""

from __future__ import annotations

import numpy as np
import pytest

from tests.hidden_faces_harness import render_hiding, sphere_view_state
from tests.lighting_harness import assert_matches

VIEWS = {
    "outside": (4.0, 1.0, "GLU_OUTSIDE", True),
    "close, near plane cutting it": (1.3, 0.5, "GLU_OUTSIDE", False),
    "from inside": (0.0, 0.1, "GLU_INSIDE", False),
    "inside orientation, two-sided": (3.5, 1.0, "GLU_INSIDE", True),
}


def sphere_view(distance: float, near: float, orientation: str):
    def program(gl):
        sphere_view_state(gl, distance, near)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glRotatef(35.0, 1.0, 0.3, 0.0)
        q = gl.gluNewQuadric()
        gl.gluQuadricOrientation(q, getattr(gl, orientation))
        gl.gluSphere(q, 1.0, 40, 32)
        gl.gluDeleteQuadric(q)

    return program


def left_out_shares(program, monkeypatch) -> list[float]:
    """The share of its triangles each gluSphere draw of `program` leaves out, the saving on."""
    import app.gl.glu_quadric_calls as calls

    shares = []
    original = calls.GluQuadricCalls._front_of

    def counted(self, joined, indices):
        kept = original(self, joined, indices)
        shares.append(1.0 - len(kept) / len(indices))
        return kept

    monkeypatch.setattr(calls.GluQuadricCalls, "_front_of", counted)
    try:
        render_hiding(program, True)
    finally:
        monkeypatch.undo()
    return shares


@pytest.mark.parametrize("view", list(VIEWS))
def test_a_large_sphere_without_its_hidden_back_faces_is_mesas_picture(view, monkeypatch):
    distance, near, orientation, some_left_out = VIEWS[view]
    program = sphere_view(distance, near, orientation)
    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))
    shares = left_out_shares(program, monkeypatch)
    assert (shares[0] > 0.3) if some_left_out else (shares[0] == 0.0), shares


def small_sphere_frames(frames: int, angle: float, slices=24, stacks=16):
    """`frames` frames of a 24 × 16 gluSphere (720 triangles, fewer than MIN_TRIANGLES) under one
    still view, turned by `angle` (one no other test uses: a solid's views are remembered for the
    process); each frame's picture and the share of its triangles left out."""
    import app
    import app.gl.glu_quadric_calls as calls

    shares, images = [], []
    original = calls.GluQuadricCalls._front_of

    def counted(self, joined, indices):
        kept = original(self, joined, indices)
        shares.append(1.0 - len(kept) / len(indices))
        return kept

    calls.GluQuadricCalls._front_of = counted
    try:
        with app.headless((48, 48), fixed_function="emulated") as gl:
            q = gl.gluNewQuadric()
            for _ in range(frames):
                sphere_view_state(gl, 4.0, 1.0)
                gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
                gl.glRotatef(angle, 1.0, 0.3, 0.0)
                gl.gluSphere(q, 1.0, slices, stacks)
                images.append(gl.read_image())
    finally:
        calls.GluQuadricCalls._front_of = original
    return shares, images


def test_a_small_sphere_leaves_faces_out_when_its_view_comes_back():
    """Under MIN_TRIANGLES the test costs more than one draw's back faces: a view's first draw keeps
    every face, its later draws (a still camera) the front alone, with the same picture."""
    from app.gl import hidden_faces

    assert 24 * 14 * 2 + 2 * 24 < hidden_faces.MIN_TRIANGLES
    shares, images = small_sphere_frames(3, 37.0)
    assert shares[0] == 0.0 and shares[1] > 0.3 and shares[2] == shares[1], shares
    assert np.array_equal(images[0], images[1]) and np.array_equal(images[1], images[2])


def test_a_view_is_tested_once(monkeypatch):
    from app.gl import hidden_faces

    calls = []
    original = hidden_faces.visible_triangles

    def counted(solid, clip_from_object, depth_range):
        calls.append(len(solid.triangles))
        return original(solid, clip_from_object, depth_range)

    monkeypatch.setattr(hidden_faces, "visible_triangles", counted)
    shares, _ = small_sphere_frames(5, 51.0)
    assert len(calls) == 1 and shares[1:] == [shares[1]] * 4, (calls, shares)
    calls.clear()
    shares, _ = small_sphere_frames(4, 53.0, slices=48, stacks=32)  # 2,976 triangles: tested at once
    assert len(calls) == 1 and shares[0] > 0.3, (calls, shares)


def test_the_views_a_solid_remembers_are_bounded():
    from app.enums import GL
    from app.gl import hidden_faces, transforms
    from app.gl.glu_quadric_calls import joined_arrays
    from app.models import quadrics

    _, positions, _, indices, _ = joined_arrays(
        GL["GL_SMOOTH"], "sphere", 1.0, 24, 16, quadrics.SMOOTH, quadrics.OUTSIDE, False, "fill"
    )
    solid = hidden_faces.convex_solid(positions, indices.reshape(-1, 3))
    camera = transforms.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0) @ transforms.translation(0.0, 0.0, -4.0)
    for step in range(2 * hidden_faces.VIEWS_KEPT):
        view = camera @ transforms.rotation(step * 0.5, 0.0, 1.0, 0.0)
        for _ in range(2):
            front = hidden_faces.front_triangles(solid, view, (0.0, 1.0))
        assert front is not None and not front.flags.writeable
        assert front is hidden_faces.front_triangles(solid, view, (0.0, 1.0))  # the same object again
        memo = solid.views
        assert len(memo.kept) <= hidden_faces.VIEWS_KEPT and memo.bytes <= hidden_faces.VIEW_BYTES


@pytest.mark.parametrize(
    "shift, far", [(0.9, 20.0), (0.0, 4.2)], ids=["beyond the view's edge", "beyond the far plane"]
)
def test_a_sphere_the_side_or_far_plane_trims_still_loses_its_hidden_faces(shift, far, monkeypatch):
    """Only the near plane can uncover a back face: the side and far planes trim both faces alike
    (app/gl/hidden_faces.py), so a sphere half out of the view keeps Mesa's picture without them."""

    def program(gl):
        sphere_view_state(gl, 4.0, 1.0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, far)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glTranslatef(shift * 2.0, 0.0, 0.0)
        gl.glRotatef(35.0, 1.0, 0.3, 0.0)
        q = gl.gluNewQuadric()
        gl.gluSphere(q, 1.0, 40, 32)
        gl.gluDeleteQuadric(q)

    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))
    shares = left_out_shares(program, monkeypatch)
    assert shares[0] > 0.3, shares
