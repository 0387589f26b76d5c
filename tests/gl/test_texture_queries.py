"""What glGetTexLevelParameter, glGetTexParameter, glGetTexEnv, glGetTexImage, the proxy targets,
glAreTexturesResident and glPrioritizeTextures answer, compared with Mesa's answers value by value."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_same, both, pixel_data

SIZE = (16, 16)
LEVEL_PNAMES = [
    "GL_TEXTURE_WIDTH",
    "GL_TEXTURE_HEIGHT",
    "GL_TEXTURE_INTERNAL_FORMAT",
    "GL_TEXTURE_BORDER",
    "GL_TEXTURE_RED_SIZE",
    "GL_TEXTURE_GREEN_SIZE",
    "GL_TEXTURE_BLUE_SIZE",
    "GL_TEXTURE_ALPHA_SIZE",
    "GL_TEXTURE_LUMINANCE_SIZE",
    "GL_TEXTURE_INTENSITY_SIZE",
]
INTERNALS = [
    ("GL_RGBA", "GL_RGBA", "GL_UNSIGNED_BYTE"),
    ("GL_RGBA", "GL_RGBA", "GL_UNSIGNED_SHORT"),
    ("GL_RGB", "GL_LUMINANCE", "GL_UNSIGNED_BYTE"),
    ("GL_LUMINANCE", "GL_LUMINANCE", "GL_UNSIGNED_SHORT"),
    ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA", "GL_FLOAT"),
    ("GL_ALPHA", "GL_ALPHA", "GL_BYTE"),
    ("GL_INTENSITY", "GL_RGBA", "GL_UNSIGNED_BYTE"),
    ("GL_RGBA4", "GL_RGBA", "GL_UNSIGNED_BYTE"),
    ("GL_R3_G3_B2", "GL_RGB", "GL_UNSIGNED_BYTE"),
    ("GL_LUMINANCE4_ALPHA4", "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE"),
    ("GL_INTENSITY16", "GL_LUMINANCE", "GL_UNSIGNED_SHORT"),
    (3, "GL_RGB", "GL_UNSIGNED_BYTE"),
]
COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_ALPHA": 1}
READS = [
    ("GL_RGBA", "GL_UNSIGNED_BYTE"),
    ("GL_RGB", "GL_FLOAT"),
    ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"),
    ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_SHORT"),
    ("GL_ALPHA", "GL_BYTE"),
    ("GL_RED", "GL_INT"),
    ("GL_GREEN", "GL_UNSIGNED_BYTE"),
]


def define(gl, internal, fmt, gl_type, width=4, height=2, seed=3, level=0):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    data = pixel_data(width * height * COMPONENTS[fmt], gl_type, seed)
    internal = getattr(gl, internal) if isinstance(internal, str) else internal
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, level, internal, width, height, 0, getattr(gl, fmt), getattr(gl, gl_type), data
    )


def level_parameters(gl, target="GL_TEXTURE_2D", level=0) -> dict:
    return {
        p: int(gl.glGetTexLevelParameteriv(getattr(gl, target), level, getattr(gl, p))) for p in LEVEL_PNAMES
    }


@pytest.mark.parametrize(
    ("internal", "fmt", "gl_type"), INTERNALS, ids=[str(i[0]) + "-" + i[2] for i in INTERNALS]
)
def test_level_parameters_and_the_image_read_back(internal, fmt, gl_type):
    def program(gl):
        define(gl, internal, fmt, gl_type)
        out = {"level 0": level_parameters(gl), "level 1 (never defined)": level_parameters(gl, level=1)}
        out["float"] = float(gl.glGetTexLevelParameterfv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH))
        for read_format, read_type in READS:
            image = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, getattr(gl, read_format), getattr(gl, read_type))
            out[read_format + " " + read_type] = (
                np.frombuffer(image, np.uint8) if isinstance(image, bytes) else image
            )
        return out

    assert_same(*both(program, SIZE))


def test_a_mipmap_level_and_the_pack_state():
    def program(gl):
        define(gl, "GL_RGB", "GL_RGB", "GL_UNSIGNED_BYTE", 8, 4)
        define(gl, "GL_RGB", "GL_RGB", "GL_UNSIGNED_BYTE", 4, 2, seed=9, level=1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
        gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 7)
        out = np.full(7 * 3 * 2 + 16, 0xA5, np.uint8)
        gl.glGetTexImage(gl.GL_TEXTURE_2D, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, out)
        return {"level 1": level_parameters(gl, level=1), "bytes": out}

    assert_same(*both(program, SIZE))


def test_proxies_answer_whether_an_image_fits():
    def program(gl):
        out = {"never asked": level_parameters_of_proxy(gl)}
        gl.glTexImage2D(
            gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA4, 64, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None
        )
        out["fits"] = level_parameters_of_proxy(gl)
        gl.glTexImage2D(
            gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 1 << 15, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None
        )
        out["too wide"] = level_parameters_of_proxy(gl)
        gl.glTexImage2D(
            gl.GL_PROXY_TEXTURE_2D, 3, gl.GL_RGB, 4096, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None
        )
        out["level 3"] = level_parameters_of_proxy(gl, 3)
        out["the real texture is untouched"] = level_parameters(gl)
        return out

    assert_same(*both(program, SIZE))


def level_parameters_of_proxy(gl, level=0) -> dict:
    pnames = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT")
    return {
        p: int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_2D, level, getattr(gl, p))) for p in pnames
    }


def test_parameters_environment_priorities_and_residence():
    def program(gl):
        names = gl.glGenTextures(2)
        gl.glBindTexture(gl.GL_TEXTURE_2D, int(names[1]))
        out = {}

        def parameters(label):
            out[label] = {
                p: gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, p))
                for p in (
                    "GL_TEXTURE_MIN_FILTER",
                    "GL_TEXTURE_MAG_FILTER",
                    "GL_TEXTURE_WRAP_S",
                    "GL_TEXTURE_WRAP_T",
                    "GL_TEXTURE_RESIDENT",
                )
            }
            out[label]["border f"] = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
            out[label]["border i"] = gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
            out[label]["priority"] = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
            out[label]["env mode"] = gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
            out[label]["env colour f"] = gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)
            out[label]["env colour i"] = gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)

        parameters("defaults")
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_BORDER)
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1.5, -0.5, 0.25, 0.75))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.5, 0.25, 1.0, 0.0))
        gl.glPrioritizeTextures(2, names, [0.5, 2.0])
        parameters("set")
        gl.glBindTexture(gl.GL_TEXTURE_2D, int(names[0]))
        out["priority of the first"] = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
        out["resident"] = gl.glAreTexturesResident(names)
        return out

    assert_same(*both(program, SIZE))


def test_sub_images_and_copies_into_mipmap_levels():
    levels = [RNG_LEVELS.integers(0, 256, (size, size, 4), dtype=np.uint8) for size in (8, 4, 2, 1)]
    patch = RNG_LEVELS.integers(0, 256, (2, 3, 4), dtype=np.uint8)

    def program(gl):
        paint = pixel_data(16 * 16 * 4, "GL_UNSIGNED_BYTE", 5)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, paint)
        for level, image in enumerate(levels):
            size = len(image)
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
            )
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 1, 1, 2, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 2, 1, 0, 5, 6, 1, 2)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 3, gl.GL_RGBA, 9, 3, 1, 1, 0)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        out = {}
        for level in range(4):
            out[level] = np.frombuffer(
                gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8
            )
        return out

    assert_same(*both(program, SIZE))


RNG_LEVELS = np.random.default_rng(41)
