"""The camera the geometry and fragment benchmarks share: a square frustum from the near plane at 1
(half-width 0.5 there) to `far`, the viewport the whole frame, the eye `distance` back along z."""

from __future__ import annotations


def frustum_camera(gl, size: tuple[int, int], far: float, distance: float = 0.0) -> None:
    width, height = size
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if distance:
        gl.glTranslatef(0.0, 0.0, -distance)
