"""Texgen on one coordinate only: the variant then reads one plane of each plane array, which the
GLSL compiler may cut to that one element, and the planes' upload must fit it (found by
tests/gl/test_texture_fuzz.py: "invalid uniform size" at the draw)."""

from __future__ import annotations

import pytest

from tests.lighting_harness import assert_matches


@pytest.mark.parametrize("coord", ["GL_S", "GL_T"])
@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_texgen_on_one_coordinate_matches_native(coord, mode):
    def program(gl):
        texels = bytes([250, 30, 30, 30, 250, 30, 30, 30, 250, 240, 240, 30])
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, texels)
        for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        plane = gl.GL_OBJECT_PLANE if mode == "GL_OBJECT_LINEAR" else gl.GL_EYE_PLANE
        gl.glTexGeni(getattr(gl, coord), gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        gl.glTexGenfv(getattr(gl, coord), plane, (0.7, 0.2, 0.0, 0.5))
        gl.glEnable(gl.GL_TEXTURE_GEN_S if coord == "GL_S" else gl.GL_TEXTURE_GEN_T)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
            gl.glTexCoord2f(0.3 * (x + 1), 0.4 * (y + 1))
            gl.glVertex2f(x, y)
        gl.glEnd()

    assert_matches(program, (32, 32))
