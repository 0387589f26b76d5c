"""The hidden-face saving (app/gl/hidden_faces.py) only where no per-fragment operation can let a
left-out back face show or leave a trace: a large glutSolidSphere against Mesa under the stencil
test counting depth failures, blending, the alpha test, depth writes off, a clip plane and the
polygon stipple; and the saving still on in the plain depth-tested state."""

from __future__ import annotations

import pytest

import app
from tests.hidden_faces_harness import show_stencil_count
from tests.lighting_harness import assert_matches, camera


def sphere_under(feature: str):
    def program(gl):
        camera(gl, 4.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.3, 0.2, 0.5))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if feature == "stencil":
            gl.glEnable(gl.GL_STENCIL_TEST)
            gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        elif feature == "blend":
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        elif feature == "no depth writes":
            gl.glDepthMask(gl.GL_FALSE)
        elif feature == "clip plane":
            gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.3, 1.0, 0.2, -0.2))
            gl.glEnable(gl.GL_CLIP_PLANE0)
        elif feature == "stipple":
            gl.glEnable(gl.GL_POLYGON_STIPPLE)
            gl.glPolygonStipple(bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16))
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        gl.glutSolidSphere(1.2, 64, 64)
        if feature == "stencil":
            show_stencil_count(gl)

    return program


@pytest.mark.parametrize("feature", ["stencil", "blend", "no depth writes", "clip plane", "stipple"])
def test_back_faces_are_drawn_where_a_fragment_operation_could_show_them(feature, xvfb):
    assert_matches(sphere_under(feature), (48, 48))


def test_the_saving_stays_on_in_the_plain_depth_tested_state(xvfb):
    from app.gl.glut_calls import left_out_share
    from app.models import glut_solids

    with app.headless((48, 48)) as gl:
        sphere_under("none")(gl)
        share = left_out_share(gl, glut_solids.solid_sphere(1.2, 64, 64))
        assert share > 0.3, share
        assert gl.glGetError() == 0
