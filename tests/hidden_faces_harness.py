"""What the hidden-face tests share (app/gl/hidden_faces.py and the solids that use it): a lit,
two-sided, depth-tested view of a sphere at a distance with a near plane, the stencil counts made
visible, and a render with the saving switched on or off."""

from __future__ import annotations

import app


def sphere_view_state(gl, distance: float, near: float) -> None:
    """A frustum whose near plane is `near`, the eye `distance` from the origin, one light,
    two-sided lighting and the depth test: back faces, where drawn, are lit and can be seen."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5 * near, 0.5 * near, -0.5 * near, 0.5 * near, near, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -distance)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)


def show_stencil_count(gl) -> None:
    """After a draw that incremented the stencil per face: green where exactly one face was drawn,
    so a left-out back face shows as a changed pixel."""
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRectf(-1.0, -1.0, 1.0, 1.0)


def render_hiding(program, hide: bool, size=(48, 48)):
    """The emulation's picture of `program` with the hidden-face saving on (`hide`) or off."""
    with app.headless(size, fixed_function="emulated") as gl:
        gl.hide_back_faces = hide
        program(gl)
        image = gl.read_image()
        assert gl.glGetError() == 0
        return image
