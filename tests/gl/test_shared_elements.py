"""glDrawElements over a mesh whose corners are shared (a lit sphere grid: 33 × 17 vertices, each in
up to six triangles): the emulation reads and lights each element once and indexes it, and the
picture must be Mesa's, for triangles and smooth or flat quads, in immediate mode and in a list."""

from __future__ import annotations

import numpy as np
import pytest

from tests.lighting_harness import assert_matches, camera


def sphere_grid(slices: int = 32, stacks: int = 16):
    lat = np.linspace(-np.pi / 2, np.pi / 2, stacks + 1)
    lon = np.linspace(0.0, 2 * np.pi, slices + 1)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    points = np.stack([np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)], axis=-1)
    points = points.reshape(-1, 3).astype(np.float32)
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    at = lambda a, b: (a * (slices + 1) + b).reshape(-1)  # noqa: E731
    quads = np.stack([at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)], axis=1)
    triangles = quads[:, [0, 1, 2, 0, 2, 3]]
    return points, quads.reshape(-1).astype(np.uint16), triangles.reshape(-1).astype(np.uint16)


@pytest.mark.parametrize("mode", ["GL_TRIANGLES", "GL_QUADS"])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("listed", [False, True])
def test_shared_elements_match_native(mode, shade, listed):
    points, quads, triangles = sphere_grid()
    indices = quads if mode == "GL_QUADS" else triangles

    def program(gl):
        camera(gl, 3.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glShadeModel(getattr(gl, shade))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
        gl.glNormalPointer(gl.GL_FLOAT, 0, points)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, np.abs(points))
        if listed:
            name = gl.glGenLists(1)
            gl.glNewList(name, gl.GL_COMPILE)
        gl.glDrawElements(getattr(gl, mode), len(indices), gl.GL_UNSIGNED_SHORT, indices)
        if listed:
            gl.glEndList()
            gl.glCallList(name)
            gl.glDeleteLists(name, 1)
        for array in (gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_VERTEX_ARRAY):
            gl.glDisableClientState(array)

    assert_matches(program, (32, 32))
