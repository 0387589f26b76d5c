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


@pytest.mark.parametrize("view", list(VIEWS))
def test_a_large_sphere_without_its_hidden_back_faces_is_mesas_picture(view, monkeypatch):
    distance, near, orientation, some_left_out = VIEWS[view]
    program = sphere_view(distance, near, orientation)
    assert_matches(program, (48, 48))
    assert np.array_equal(render_hiding(program, True), render_hiding(program, False))
    import app.gl.glu_quadric_calls as calls

    shares = []
    original = calls.GluQuadricCalls._front_of

    def counted(self, joined, indices):
        kept = original(self, joined, indices)
        shares.append(1.0 - len(kept) / len(indices))
        return kept

    monkeypatch.setattr(calls.GluQuadricCalls, "_front_of", counted)
    render_hiding(program, True)
    assert (shares[0] > 0.3) if some_left_out else (shares[0] == 0.0), shares
