"""Random primitives in random states through GL_FEEDBACK and GL_SELECT, against Mesa: every
primitive kind, both faces' polygon modes, culling, the front face, a user clip plane and lighting,
with vertices well outside the view volume (the cases that found the render-mode pipeline's
outline and point-mode corners, app/gl/render_mode_pipeline.py)."""

from __future__ import annotations

import numpy as np
import pytest

from app.enums import GL
from tests.render_mode_harness import assert_feedback_matches, assert_selection_matches

PRIMITIVES = [
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
    "GL_LINES",
    "GL_LINE_LOOP",
    "GL_POINTS",
]
MODES = ["GL_FILL", "GL_LINE", "GL_POINT"]


def random_program(seed: int):
    rng = np.random.default_rng(seed)
    cull = int(rng.integers(0, 3))
    front_mode, back_mode = rng.choice(MODES), rng.choice(MODES)
    plane, light, clockwise = rng.random() < 0.4, rng.random() < 0.4, rng.random() < 0.3
    primitive = rng.choice(PRIMITIVES)
    vertices = rng.uniform(-1, 1, (int(rng.integers(3, 9)), 3)) * [2.5, 2.5, 3.0]

    def program(gl):
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_FRONT if cull == 1 else gl.GL_BACK)
        if clockwise:
            gl.glFrontFace(gl.GL_CW)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front_mode))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back_mode))
        if plane:
            gl.glClipPlane(gl.GL_CLIP_PLANE3, (0.3, 1.0, -0.2, 0.4))
            gl.glEnable(gl.GL_CLIP_PLANE3)
        if light:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
        gl.glPushName(seed)
        gl.glBegin(getattr(gl, primitive))
        for v in vertices:
            gl.glColor3f(*(np.abs(v) / 3.0))
            gl.glNormal3f(v[1], v[0], 1.0)
            gl.glVertex3f(*v)
        gl.glEnd()

    return program


@pytest.mark.parametrize("seed", [*range(0, 200, 8), 10, 17, 67])  # 10, 17, 67: the cases that failed
def test_random_primitives_and_states_match_mesa(seed):
    program = random_program(seed)
    assert_feedback_matches(program, GL["GL_3D_COLOR"])
    assert_selection_matches(program, depth_slack=1024)
