"""Vertex arrays lit and textured at once (the lit+tex layout: position, normal, texture
coordinate, no colour): glDrawArrays and glDrawElements with normal and texture-coordinate arrays,
with and without a colour array (GL_COLOR_MATERIAL on or off), against Mesa."""

from __future__ import annotations

import numpy as np
import pytest

from tests.lighting_harness import assert_matches, camera

TEXELS = bytes([250, 40, 40, 40, 250, 40, 40, 40, 250, 240, 240, 40])


def grid(n: int = 6):
    u, v = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1), indexing="ij")
    angle = (u - 0.5) * 2.0
    points = np.stack([np.sin(angle), v * 2 - 1, np.cos(angle) - 1.5], axis=-1).reshape(-1, 3)
    normals = np.stack([np.sin(angle), 0 * v, np.cos(angle)], axis=-1).reshape(-1, 3)
    texcoords = np.stack([2 * u, 2 * v], axis=-1).reshape(-1, 2)
    colors = np.stack([u, v, 1 - u], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    at = lambda a, b: (a * (n + 1) + b).reshape(-1)  # noqa: E731
    quads = np.stack([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)], axis=1).reshape(-1)
    return [a.astype(np.float32) for a in (points, normals, texcoords, colors)], quads.astype(np.uint16)


@pytest.mark.parametrize("call", ["glDrawArrays", "glDrawElements"])
@pytest.mark.parametrize("color_material", [False, True])
def test_lit_textured_arrays_match_native(call, color_material):
    (points, normals, texcoords, colors), quads = grid()

    def program(gl):
        camera(gl, 1.5)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, TEXELS)
        for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.5, 1.0, 0.0))
        if color_material:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
            gl.glEnableClientState(array)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, texcoords)
        if call == "glDrawArrays":
            gl.glDrawArrays(gl.GL_QUADS, 0, len(points) - len(points) % 4)
        else:
            gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, quads)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY, gl.GL_COLOR_ARRAY):
            gl.glDisableClientState(array)

    assert_matches(program, (32, 32))
