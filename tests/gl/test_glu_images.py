"""gluBuild2DMipmaps of images whose sides are not powers of two and gluScaleImage, against libGLU on
Mesa: every level read back with glGetTexImage, and the scaled bytes, compared exactly."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from raster_harness import assert_same, both
from test_textures import assert_close, minified_floor

SIZE = (16, 16)
RNG = np.random.default_rng(29)
COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2}


def levels_read_back(gl, count: int, fmt: str) -> dict:
    out = {}
    for level in range(count):
        width = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_WIDTH))
        height = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_HEIGHT))
        image = gl.glGetTexImage(gl.GL_TEXTURE_2D, level, getattr(gl, fmt), gl.GL_UNSIGNED_BYTE)
        out[level] = (width, height, np.frombuffer(image, np.uint8) if width else None)
    return out


SHAPES = [(5, 7), (3, 12), (13, 6), (1, 6), (7, 1), (40, 24), (100, 61), (48, 200)]  # (height, width)


@pytest.mark.parametrize("shape", SHAPES, ids=[f"{w}x{h}" for h, w in SHAPES])
@pytest.mark.parametrize("fmt", ["GL_RGBA", "GL_RGB", "GL_LUMINANCE"])
def test_build_2d_mipmaps_scales_to_the_nearest_power_of_two_as_libglu(shape, fmt):
    image = RNG.integers(0, 256, (*shape, COMPONENTS[fmt]), dtype=np.uint8)

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        result = gl.gluBuild2DMipmaps(
            gl.GL_TEXTURE_2D, gl.GL_RGBA, shape[1], shape[0], getattr(gl, fmt), gl.GL_UNSIGNED_BYTE, image
        )
        return {"result": int(result), "levels": levels_read_back(gl, 10, fmt)}

    assert_same(*both(program, SIZE))


def test_build_2d_mipmaps_with_the_callers_row_length_and_skips():
    data = RNG.integers(0, 256, 12 * 9 * 3, dtype=np.uint8)

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 11)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 2)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 6, 5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        for pname in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_SKIP_ROWS"):
            gl.glPixelStorei(getattr(gl, pname), 0)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        return levels_read_back(gl, 4, "GL_RGBA")

    assert_same(*both(program, SIZE))


def test_a_scaled_mipmapped_texture_draws_as_mesa_draws_it():
    image = RNG.integers(0, 256, (24, 20, 4), dtype=np.uint8)

    def program(gl):
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, 20, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        minified_floor(gl, "GL_NEAREST_MIPMAP_NEAREST")

    assert_close(program)


SCALES = [((5, 7), (16, 8)), ((12, 9), (5, 4)), ((3, 3), (10, 1)), ((64, 48), (33, 21)), ((8, 8), (4, 4))]


@pytest.mark.parametrize(
    ("size_in", "size_out"), SCALES, ids=[f"{a[0]}x{a[1]}-to-{b[0]}x{b[1]}" for a, b in SCALES]
)
@pytest.mark.parametrize("fmt", ["GL_RGB", "GL_LUMINANCE_ALPHA"])
def test_glu_scale_image_as_libglu(size_in, size_out, fmt):
    (win, hin), (wout, hout) = size_in, size_out
    components = COMPONENTS[fmt]
    data = RNG.integers(0, 256, win * hin * components, dtype=np.uint8)

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 2)
        out = (ctypes.c_ubyte * (wout * hout * components + hout * 2 + 8))()
        ctypes.memset(out, 0xA5, len(out))
        result = gl.gluScaleImage(
            getattr(gl, fmt), win, hin, gl.GL_UNSIGNED_BYTE, data, wout, hout, gl.GL_UNSIGNED_BYTE, out
        )
        return {"result": int(result), "bytes": np.frombuffer(bytes(out), np.uint8)}

    assert_same(*both(program, SIZE))


@pytest.mark.parametrize("gl_type", ["GL_UNSIGNED_SHORT", "GL_FLOAT"])
@pytest.mark.parametrize("shape", [(8, 8), (4, 16), (1, 8)], ids=lambda s: f"{s[1]}x{s[0]}")
def test_build_2d_mipmaps_halves_shorts_and_floats_as_libglu(shape, gl_type):
    dtype = np.uint16 if gl_type == "GL_UNSIGNED_SHORT" else np.float32
    if dtype == np.float32:
        image = RNG.uniform(0.0, 1.0, (*shape, 4)).astype(np.float32)
    else:
        image = RNG.integers(0, 65536, (*shape, 4), dtype=np.uint16)

    def program(gl):
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        gl.gluBuild2DMipmaps(
            gl.GL_TEXTURE_2D, gl.GL_RGBA, shape[1], shape[0], gl.GL_RGBA, getattr(gl, gl_type), image
        )
        out = {}
        for level in range(5):
            width = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_WIDTH))
            if width:
                out[level] = np.asarray(
                    gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT)
                ).reshape(-1)
        return out

    assert_same(*both(program, SIZE))
