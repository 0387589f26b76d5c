"""GL_COMBINE (GL 1.3 §3.8.13) against Mesa's fixed-function pipeline: every RGB and alpha function,
every source and operand, the scales, and a combiner on each of two units. GL_NEAREST fetches
are compared exactly."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, both
from test_multitexture import SIZE, quad, unit_texture

FUNCTIONS = [
    "GL_REPLACE",
    "GL_MODULATE",
    "GL_ADD",
    "GL_ADD_SIGNED",
    "GL_INTERPOLATE",
    "GL_SUBTRACT",
    "GL_DOT3_RGB",
    "GL_DOT3_RGBA",
]
ENV_COLOR = (0.9, 0.2, 0.6, 0.3)


def combine(gl, **pnames) -> None:
    """glTexEnv(GL_TEXTURE_ENV, pname, value) on the active unit, GL_COMBINE first."""
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
    for pname, value in pnames.items():
        if isinstance(value, float):
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, getattr(gl, pname), value)
        else:
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, pname), getattr(gl, value))


def assert_exact(program, off_by_one: int = 0):
    """Exact, but for at most `off_by_one` pixels 1/255 apart."""
    emulated, native = both(program, SIZE)
    diff = np.abs(emulated.image.astype(np.int16) - native.image.astype(np.int16)).max(axis=-1)
    if off_by_one and diff.max() <= 1 and np.count_nonzero(diff) <= off_by_one:
        emulated.image = native.image
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0
    assert len(np.unique(native.image.reshape(-1, 4), axis=0)) > 4, "the combiner's result does not vary"


@pytest.mark.parametrize("function", FUNCTIONS)
def test_every_rgb_function(function):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        combine(gl, GL_COMBINE_RGB=function, GL_SOURCE1_RGB="GL_PRIMARY_COLOR", GL_SOURCE2_RGB="GL_CONSTANT")
        quad(gl, units=(0,))

    assert_exact(program)


@pytest.mark.parametrize("function", FUNCTIONS[:6])
def test_every_alpha_function(function):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        combine(
            gl,
            GL_COMBINE_RGB="GL_REPLACE",
            GL_SOURCE0_RGB="GL_PREVIOUS",
            GL_COMBINE_ALPHA=function,
            GL_SOURCE1_ALPHA="GL_PRIMARY_COLOR",
            GL_SOURCE2_ALPHA="GL_TEXTURE",
            GL_OPERAND2_ALPHA="GL_ONE_MINUS_SRC_ALPHA",
        )
        gl.glEnable(gl.GL_BLEND)  # the alpha shows through blending over the clear colour
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        quad(gl, units=(0,))

    assert_exact(program)


@pytest.mark.parametrize(
    "operand", ["GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"]
)
@pytest.mark.parametrize("source", ["GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS"])
def test_every_source_and_operand(source, operand):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        combine(
            gl,
            GL_COMBINE_RGB="GL_INTERPOLATE",
            GL_SOURCE0_RGB="GL_TEXTURE",
            GL_SOURCE1_RGB="GL_PRIMARY_COLOR",
            GL_SOURCE2_RGB=source,
            GL_OPERAND2_RGB=operand,
        )
        quad(gl, units=(0,))

    # Interpolating by 1 - the primary colour: one edge pixel of 1024 rounds 1/255 apart from Mesa.
    assert_exact(program, off_by_one=2 if operand == "GL_ONE_MINUS_SRC_COLOR" else 0)


@pytest.mark.parametrize(("rgb_scale", "alpha_scale"), [(1.0, 2.0), (2.0, 1.0), (4.0, 4.0)])
def test_scales(rgb_scale, alpha_scale):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        combine(gl, GL_RGB_SCALE=rgb_scale, GL_ALPHA_SCALE=alpha_scale)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        quad(gl, units=(0,))

    assert_exact(program)


def test_a_combiner_on_each_unit_takes_the_previous_one():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        combine(gl, GL_COMBINE_RGB="GL_INTERPOLATE", GL_SOURCE2_RGB="GL_PRIMARY_COLOR")
        unit_texture(gl, 1, "GL_MODULATE")
        combine(gl, GL_COMBINE_RGB="GL_ADD_SIGNED", GL_RGB_SCALE=2.0, GL_COMBINE_ALPHA="GL_SUBTRACT")
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.7, 0.4, 0.8))
        quad(gl)

    assert_exact(program)


def test_a_combiner_after_a_classic_environment():
    def program(gl):
        unit_texture(gl, 0, "GL_DECAL")
        unit_texture(gl, 1, "GL_MODULATE")
        combine(gl, GL_COMBINE_RGB="GL_DOT3_RGB", GL_SOURCE1_RGB="GL_PREVIOUS")
        quad(gl)

    assert_exact(program)


def test_refused_values_and_the_crossbar():
    import app

    with app.headless(SIZE) as gl:
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 3.0)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_ALPHA, gl.GL_SRC_COLOR)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        with pytest.raises(NotImplementedError, match="GL_TEXTUREn"):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE1)
        assert gl.glGetError() == 0
    with app.headless(SIZE, fixed_function="native") as gl:  # Mesa refuses the same values
        for pname, value, error in (
            (gl.GL_RGB_SCALE, 3.0, gl.GL_INVALID_VALUE),
            (gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB, gl.GL_INVALID_ENUM),
            (gl.GL_OPERAND0_ALPHA, gl.GL_SRC_COLOR, gl.GL_INVALID_ENUM),
        ):
            try:  # PyOpenGL raises GL's errors
                gl.glTexEnvf(gl.GL_TEXTURE_ENV, pname, float(value))
                found = gl.glGetError()
            except Exception as raised:  # noqa: BLE001 - PyOpenGL's GLError
                found = raised.err
            assert found == error
