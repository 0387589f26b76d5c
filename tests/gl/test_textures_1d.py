"""1D textures against Mesa's fixed-function pipeline: glTexImage1D in every filter and wrap mode,
glTexCoord1*, GL_TEXTURE_2D winning over GL_TEXTURE_1D, sub-images, copies from the framebuffer,
mipmaps (given and from gluBuild1DMipmaps), queries, and errors."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_same, both
from test_textures import SIZE, assert_close, assert_exact, image_data, perspective_floor, textured_quad

RNG = np.random.default_rng(31)
ROW = RNG.integers(0, 256, (1, 8, 4), dtype=np.uint8)
# the window's halves, 16 pixels wide for 8 or 4 texels: no pixel centre on a texel edge
LEFT, RIGHT = [(0, 0), (16, 0), (16, 32), (0, 32)], [(16, 0), (32, 0), (32, 32), (16, 32)]
UNIT = [(0, 0), (1, 0), (1, 1), (0, 1)]
WHITE = [(1.0, 1.0, 1.0, 1.0)] * 4


def load_1d(gl, fmt="GL_RGBA", internal="GL_RGBA", filt="GL_NEAREST", wrap="GL_REPEAT", row=ROW) -> None:
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage1D(
        gl.GL_TEXTURE_1D,
        0,
        getattr(gl, internal),
        row.shape[1],
        0,
        getattr(gl, fmt),
        gl.GL_UNSIGNED_BYTE,
        image_data(fmt, row),
    )
    for pname, value in (
        ("GL_TEXTURE_MIN_FILTER", filt),
        ("GL_TEXTURE_MAG_FILTER", filt),
        ("GL_TEXTURE_WRAP_S", wrap),
    ):
        gl.glTexParameteri(gl.GL_TEXTURE_1D, getattr(gl, pname), getattr(gl, value))


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER"])
def test_nearest_fetches_are_exact(wrap):
    def program(gl):
        load_1d(gl, wrap=wrap)
        gl.glTexParameterfv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 1.0))
        gl.glEnable(gl.GL_TEXTURE_1D)
        textured_quad(gl)  # t runs from -0.2 to 1.2 too: a 1D texture ignores it

    assert_exact(program)


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
@pytest.mark.parametrize(
    ("fmt", "internal"), [("GL_RGBA", "GL_RGBA"), ("GL_LUMINANCE", "GL_LUMINANCE"), ("GL_RGB", "GL_RGB5")]
)
def test_linear_filtering(wrap, fmt, internal):
    def program(gl):
        load_1d(gl, fmt, internal, filt="GL_LINEAR", wrap=wrap)
        gl.glEnable(gl.GL_TEXTURE_1D)
        textured_quad(gl)

    assert_close(program)


def test_tex_coord_1_and_the_texture_matrix():
    def program(gl):
        load_1d(gl)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(20.0, 0.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_QUADS)
        for (x, y), s in zip([(2, 2), (30, 3), (29, 29), (3, 30)], [-0.3, 1.2, 1.4, 0.1], strict=True):
            gl.glTexCoord1f(s)
            gl.glVertex2f(x, y)
        gl.glEnd()

    assert_exact(program)


def test_2d_wins_over_1d_and_1d_draws_once_2d_is_off():
    square = RNG.integers(0, 256, (4, 4, 3), dtype=np.uint8)

    def program(gl):
        gl.glBindTexture(gl.GL_TEXTURE_1D, 3)
        load_1d(gl)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 4)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, square)
        for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, pname), gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl, corners=LEFT, texcoords=UNIT, colors=WHITE)
        gl.glDisable(gl.GL_TEXTURE_2D)
        textured_quad(gl, corners=RIGHT, texcoords=UNIT, colors=WHITE)
        return [int(gl.glGetIntegerv(getattr(gl, f"GL_TEXTURE_BINDING_{d}"))) for d in ("1D", "2D")]

    emulated, native = both(program, SIZE)
    assert_same(emulated, native)


def test_sub_image_and_copies_from_the_framebuffer():
    patch = RNG.integers(0, 256, 12, dtype=np.uint8)

    def program(gl):
        gl.glBegin(gl.GL_QUADS)  # something to copy
        for (x, y), color in zip(
            [(0, 0), (32, 0), (32, 32), (0, 32)], [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)], strict=True
        ):
            gl.glColor3f(*color)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glColor3f(1.0, 1.0, 1.0)
        load_1d(gl)
        gl.glTexSubImage1D(
            gl.GL_TEXTURE_1D,
            0,
            2,
            3,
            gl.GL_RGBA,
            gl.GL_UNSIGNED_BYTE,
            patch,
        )
        gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 5, 3, 7, 3)
        gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
        gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 4, 20, 16, 0)
        for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
            gl.glTexParameteri(gl.GL_TEXTURE_1D, getattr(gl, pname), gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_1D)
        textured_quad(gl, corners=LEFT, texcoords=UNIT, colors=WHITE)
        gl.glBindTexture(gl.GL_TEXTURE_1D, 0)
        textured_quad(gl, corners=RIGHT, texcoords=UNIT, colors=WHITE)

    assert_exact(program)


def minified(gl, min_filter) -> None:
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(6.0, 6.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    perspective_floor(gl)


MIPMAP_FILTERS = [
    "GL_NEAREST_MIPMAP_NEAREST",
    "GL_LINEAR_MIPMAP_NEAREST",
    "GL_NEAREST_MIPMAP_LINEAR",
    "GL_LINEAR_MIPMAP_LINEAR",
]


@pytest.mark.parametrize("min_filter", MIPMAP_FILTERS)
def test_mipmap_levels_given_one_by_one(min_filter):
    rows = [RNG.integers(0, 256, (1, size, 3), dtype=np.uint8) for size in (16, 8, 4, 2, 1)]

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for level, row in enumerate(rows):
            gl.glTexImage1D(
                gl.GL_TEXTURE_1D, level, gl.GL_RGB, row.shape[1], 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, row
            )
        minified(gl, min_filter)

    assert_close(program)


@pytest.mark.parametrize("width", [16, 13, 6, 1])
@pytest.mark.parametrize("fmt", ["GL_RGBA", "GL_LUMINANCE"])
def test_glu_build_1d_mipmaps_as_libglu(width, fmt):
    row = RNG.integers(0, 256, (1, width, 4), dtype=np.uint8)

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        result = int(
            gl.gluBuild1DMipmaps(
                gl.GL_TEXTURE_1D,
                gl.GL_RGBA,
                width,
                getattr(gl, fmt),
                gl.GL_UNSIGNED_BYTE,
                image_data(fmt, row),
            )
        )
        levels = {}
        for level in range(6):
            size = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, level, gl.GL_TEXTURE_WIDTH))
            image = (
                gl.glGetTexImage(gl.GL_TEXTURE_1D, level, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT) if size else None
            )
            levels[level] = (size, None if image is None else np.asarray(image).reshape(-1))
        return {"result": result, "levels": levels}

    assert_same(*both(program, (8, 8)))


def test_queries_and_errors():
    def program(gl):
        out = {
            "binding": int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D)),
            "enabled": bool(gl.glIsEnabled(gl.GL_TEXTURE_1D)),
        }
        gl.glBindTexture(gl.GL_TEXTURE_1D, 7)
        load_1d(gl, "GL_RGB", "GL_RGB")
        gl.glTexImage1D(gl.GL_PROXY_TEXTURE_1D, 0, gl.GL_RGBA, 64, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        out["level"] = [
            int(gl.glGetTexLevelParameteriv(target, 0, getattr(gl, p)))
            for target in (gl.GL_TEXTURE_1D, gl.GL_PROXY_TEXTURE_1D)
            for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT")
        ]
        out["parameters"] = [
            int(gl.glGetTexParameteriv(gl.GL_TEXTURE_1D, getattr(gl, p)))
            for p in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_WRAP_S")
        ]
        out["image"] = np.frombuffer(
            gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8
        )
        out["binding after"] = [
            int(gl.glGetIntegerv(getattr(gl, f"GL_TEXTURE_BINDING_{d}"))) for d in ("1D", "2D")
        ]
        return out

    assert_same(*both(program, (8, 8)))


def test_errors_are_the_ones_gl_names():
    import app

    # PyOpenGL raises on the native pipeline's errors (see tests/gl/test_textures.py): the codes
    # are GL 1.1's.
    with app.headless((8, 8)) as gl:
        gl.glBindTexture(gl.GL_TEXTURE_1D, 7)
        load_1d(gl, "GL_RGB", "GL_RGB")
        errors = []
        gl.glBindTexture(gl.GL_TEXTURE_2D, 7)  # a 1D texture's name
        errors.append(gl.glGetError())
        gl.glTexImage1D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None)
        errors.append(gl.glGetError())
        gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 6, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(12))
        errors.append(gl.glGetError())
        gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None)
        errors.append(gl.glGetError())
        assert int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)) == 0
        assert gl.glGetError() == 0
    assert errors == [0x0502, 0x0500, 0x0501, 0x0500]
