"""Vertex arrays and textures together: a glTexCoordPointer array gives each vertex its coordinate
(as glTexCoord would), exact against Mesa with GL_NEAREST; a GLU quadric asked for texture
coordinates while texturing is on is refused by name (libGLU's coordinates are not generated yet)."""

from __future__ import annotations

import numpy as np
import pytest
from test_textures import CORNERS, SIZE, TEXCOORDS, assert_exact, load_texture

import app


def array_quad(gl, texcoord_size: int) -> None:
    load_texture(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    positions = np.array(CORNERS, np.float32)
    coordinates = np.zeros((4, texcoord_size), np.float32)
    coordinates[:, :2] = TEXCOORDS
    if texcoord_size == 4:
        coordinates[:, 3] = 1.0
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    gl.glTexCoordPointer(texcoord_size, gl.GL_FLOAT, 0, coordinates)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("texcoord_size", [2, 4])
def test_texture_coordinate_arrays_match_mesa(texcoord_size):
    assert_exact(lambda gl: array_quad(gl, texcoord_size))


def test_a_textured_quadric_is_refused_while_texturing_is_on():
    with app.headless(SIZE) as gl:
        load_texture(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        quad = gl.gluNewQuadric()
        gl.gluQuadricTexture(quad, gl.GL_TRUE)
        with pytest.raises(NotImplementedError, match="gluSphere.*gluQuadricTexture"):
            gl.gluSphere(quad, 1.0, 8, 8)
        gl.gluDeleteQuadric(quad)
