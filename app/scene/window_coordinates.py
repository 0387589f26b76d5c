"""The lecture's myReshape (page 89): one object unit per pixel, origin at the bottom left."""

from __future__ import annotations


def window_coordinates(gl, width: int, height: int) -> None:
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, width, 0.0, height, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
