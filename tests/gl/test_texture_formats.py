"""Texture images in every pixel type glDrawPixels takes and in every internal format of GL 1.1, against
Mesa's fixed-function pipeline: each case is a small texture drawn 1:1 with GL_NEAREST into one cell
of a grid, so a picture compares many textures texel by texel, exactly."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, both, pixel_data

SIZE = (32, 32)
CELLS = 4  # a 4×4 grid of 8×8-pixel cells, each a 4×4 texture
TEXELS = 4
COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_ALPHA": 1}
TYPES = [
    "GL_UNSIGNED_BYTE",
    "GL_BYTE",
    "GL_UNSIGNED_SHORT",
    "GL_SHORT",
    "GL_UNSIGNED_INT",
    "GL_INT",
    "GL_FLOAT",
]


def draw_grid(gl, cases, env="GL_MODULATE") -> None:
    """Each case (internal format, format, type, seed) as a texture in its own cell, modulated by a
    colour that is not white so that the texels' precision shows."""
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for index, (internal, fmt, gl_type, seed) in enumerate(cases):
        gl.glBindTexture(gl.GL_TEXTURE_2D, index + 1)
        data = pixel_data(TEXELS * TEXELS * COMPONENTS[fmt], gl_type, seed)
        internal = getattr(gl, internal) if isinstance(internal, str) else internal
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, internal, TEXELS, TEXELS, 0, getattr(gl, fmt), getattr(gl, gl_type), data
        )
        for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, pname), gl.GL_NEAREST)
        x, y = 8 * (index % CELLS), 8 * (index // CELLS)
        gl.glColor4f(0.9, 0.7, 0.55, 0.8)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(x + 8 * s, y + 8 * t)
        gl.glEnd()


def assert_grid_exact(cases, env="GL_MODULATE") -> None:
    emulated, native = both(lambda gl: draw_grid(gl, cases, env), SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0
    assert len(np.unique(native.image.reshape(-1, 4), axis=0)) > 16, "the textures are not visible"


@pytest.mark.parametrize("gl_type", TYPES)
def test_every_pixel_type_into_every_base_format(gl_type):
    cases = [
        (internal, fmt, gl_type, seed)
        for seed, (internal, fmt) in enumerate(
            [
                ("GL_RGBA", "GL_RGBA"),
                ("GL_RGB", "GL_RGB"),
                ("GL_LUMINANCE", "GL_LUMINANCE"),
                ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA"),
                ("GL_ALPHA", "GL_ALPHA"),
                ("GL_INTENSITY", "GL_LUMINANCE"),
                ("GL_RGBA", "GL_LUMINANCE"),
                ("GL_LUMINANCE", "GL_RGBA"),
                (4, "GL_RGB"),
                ("GL_RGBA8", "GL_RGBA"),
            ]
        )
    ]
    assert_grid_exact(cases)


SIZED = {
    "rgb": ["GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8", "GL_RGB10", "GL_RGB12", "GL_RGB16"],
    "rgba": ["GL_RGBA2", "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2", "GL_RGBA12", "GL_RGBA16"],
    "luminance, alpha, intensity": [
        "GL_ALPHA4",
        "GL_ALPHA8",
        "GL_ALPHA12",
        "GL_ALPHA16",
        "GL_LUMINANCE4",
        "GL_LUMINANCE8",
        "GL_LUMINANCE12",
        "GL_LUMINANCE16",
        "GL_INTENSITY4",
        "GL_INTENSITY8",
        "GL_INTENSITY12",
        "GL_INTENSITY16",
    ],
    "luminance alpha": [
        "GL_LUMINANCE4_ALPHA4",
        "GL_LUMINANCE6_ALPHA2",
        "GL_LUMINANCE8_ALPHA8",
        "GL_LUMINANCE12_ALPHA4",
        "GL_LUMINANCE12_ALPHA12",
        "GL_LUMINANCE16_ALPHA16",
    ],
}
UNEVEN = ["GL_R3_G3_B2", "GL_RGB5_A1", "GL_RGB10_A2"]  # components of different sizes


@pytest.mark.parametrize("gl_type", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT"])
@pytest.mark.parametrize("group", list(SIZED))
def test_sized_internal_formats_quantise_as_mesa_stores_them(group, gl_type):
    fmt = "GL_LUMINANCE_ALPHA" if group == "luminance alpha" else "GL_RGBA"
    cases = [(internal, fmt, gl_type, seed) for seed, internal in enumerate(SIZED[group])]
    even = [name for name in SIZED[group] if name not in UNEVEN]
    cases += [(internal, "GL_LUMINANCE", gl_type, 20 + seed) for seed, internal in enumerate(even[:3])]
    cases += [(even[0], "GL_ALPHA", gl_type, 30), (even[-1], "GL_LUMINANCE_ALPHA", gl_type, 31)]
    assert_grid_exact(cases)


@pytest.mark.parametrize("internal", UNEVEN)
def test_uneven_formats_from_moved_components_are_refused(internal):
    import app

    with app.headless(SIZE) as gl:
        with pytest.raises(NotImplementedError, match="from GL_RGB, GL_RGBA or GL_RED pixels"):
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D,
                0,
                getattr(gl, internal),
                1,
                1,
                0,
                gl.GL_LUMINANCE,
                gl.GL_UNSIGNED_BYTE,
                b"\0",
            )
        assert gl.glGetError() == 0


def test_sub_images_in_other_types_than_the_image():
    def program(gl):
        draw_grid(gl, [("GL_RGBA4", "GL_RGBA", "GL_UNSIGNED_BYTE", 1), ("GL_RGB", "GL_RGB", "GL_FLOAT", 2)])
        for name, fmt, count in ((1, "GL_RGBA", 4), (2, "GL_RGB", 3)):
            gl.glBindTexture(gl.GL_TEXTURE_2D, name)
            patch = pixel_data(2 * 3 * count, "GL_SHORT", name)
            gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 3, getattr(gl, fmt), gl.GL_SHORT, patch)
        draw_grid(gl, [])
        for index in (0, 1):
            gl.glBindTexture(gl.GL_TEXTURE_2D, index + 1)
            x = 8 * index
            gl.glBegin(gl.GL_QUADS)
            for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
                gl.glTexCoord2f(s, t)
                gl.glVertex2f(x + 8 * s, 16 + 8 * t)
            gl.glEnd()

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_a_packed_type_is_refused_by_name():
    import app

    with app.headless(SIZE) as gl:
        with pytest.raises(NotImplementedError, match="glTexImage2D: type"):
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 1, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, b"\0\0"
            )
        assert gl.glGetError() == 0
