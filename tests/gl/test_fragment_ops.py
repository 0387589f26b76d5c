"""The per-fragment operations (app/gl/fragment_ops*.py, the ALPHA_TEST block of
shaders/fixed_function.glsl) against Mesa's fixed-function pipeline: blending with every factor and
equation, the blend colour, the alpha test, the scissor box, the colour and depth masks and polygon
offset. Blending and masks are exact in GL's arithmetic on 8-bit buffers, so the pictures must be
identical."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches, camera

FACTORS = (
    "ZERO",
    "ONE",
    "SRC_COLOR",
    "ONE_MINUS_SRC_COLOR",
    "DST_COLOR",
    "ONE_MINUS_DST_COLOR",
    "SRC_ALPHA",
    "ONE_MINUS_SRC_ALPHA",
    "DST_ALPHA",
    "ONE_MINUS_DST_ALPHA",
    "CONSTANT_COLOR",
    "ONE_MINUS_CONSTANT_COLOR",
    "CONSTANT_ALPHA",
    "ONE_MINUS_CONSTANT_ALPHA",
    "SRC_ALPHA_SATURATE",
)
EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")


def quad(gl, x0, y0, x1, y1, colors) -> None:
    gl.glBegin(gl.GL_QUADS)
    for (x, y), color in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), colors, strict=True):
        gl.glColor4f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()


def background(gl) -> None:
    """A smooth quad under everything, so that the destination colour and alpha vary."""
    gl.glClearColor(0.2, 0.3, 0.4, 0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    quad(gl, -0.9, -0.9, 0.9, 0.9, ((1, 0, 0, 0.2), (0, 1, 0, 0.9), (0, 0, 1, 0.6), (1, 1, 1, 0.0)))


def overlay(gl) -> None:
    quad(
        gl,
        -0.6,
        -1.0,
        1.0,
        0.7,
        ((0.9, 0.8, 0.1, 0.7), (0.1, 0.4, 0.9, 0.3), (0.5, 0.5, 0.5, 1.0), (0, 0.7, 0.3, 0.1)),
    )


def assert_identical(program, size=(32, 32)) -> None:
    assert_matches(program, size, at_least=1.0)


@pytest.mark.parametrize("src", FACTORS)
def test_every_source_factor(src):
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendColor(0.3, 0.6, 0.9, 0.4)
        gl.glBlendFunc(getattr(gl, f"GL_{src}"), gl.GL_ONE_MINUS_SRC_ALPHA)
        overlay(gl)

    assert_identical(program)


@pytest.mark.parametrize("dst", FACTORS)
def test_every_destination_factor(dst):
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendColor(0.3, 0.6, 0.9, 0.4)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, getattr(gl, f"GL_{dst}"))
        overlay(gl)

    assert_identical(program)


@pytest.mark.parametrize("equation", EQUATIONS)
def test_every_equation(equation):
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
        gl.glBlendEquation(getattr(gl, f"GL_{equation}"))
        overlay(gl)

    assert_identical(program)


def test_separate_functions_and_equations():
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO)
        gl.glBlendEquationSeparate(gl.GL_FUNC_ADD, gl.GL_MAX)
        overlay(gl)

    assert_identical(program)


@pytest.mark.parametrize(
    "func", ["NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"]
)
def test_alpha_test(func):
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(getattr(gl, f"GL_{func}"), 0.5 if func != "EQUAL" else 1.0)
        overlay(gl)

    assert_matches(program, (32, 32))


def test_scissor_masks_and_a_scissored_clear():
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(4, 6, 20, 14)
        gl.glClearColor(0.9, 0.1, 0.1, 1.0)
        gl.glColorMask(True, False, True, True)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(8, 2, 18, 24)
        gl.glColorMask(False, True, True, False)
        overlay(gl)

    assert_identical(program)


def test_depth_mask():
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthMask(False)  # the near quad writes no depth: the far one, drawn next, covers it
        quad(gl, -0.8, -0.8, 0.5, 0.5, ((1, 0, 0, 1),) * 4)
        gl.glDepthMask(True)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.0, 0.0, 1.0)
        for x, y in ((-0.5, -0.5), (0.9, -0.5), (0.9, 0.9), (-0.5, 0.9)):
            gl.glVertex3f(x, y, 0.5)
        gl.glEnd()
        gl.glDepthMask(False)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)  # masked: the depth stays
        quad(gl, -0.9, -0.9, 0.9, 0.9, ((0, 1, 0, 1),) * 4)  # z = 0 is in front of 0.5: drawn

    assert_identical(program)


@pytest.mark.parametrize("factor,units", [(0.0, 0.0), (1.0, 1.0), (-1.0, -2.0), (2.0, 0.0)])
def test_polygon_offset_against_z_fighting(factor, units):
    """A tilted square, then its outline in line mode and a second filled copy at the same depths:
    without offset they fight; with it the first (offset) one wins or loses everywhere."""

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        camera(gl)
        gl.glRotatef(50.0, 1.0, 0.3, 0.0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(factor, units)
        square = ((-1, -1), (1, -1), (1, 1), (-1, 1))
        gl.glColor3f(0.8, 0.3, 0.2)
        gl.glBegin(gl.GL_QUADS)
        for x, y in square:
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glColor3f(0.2, 0.9, 0.3)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in square:
            gl.glVertex3f(x * 0.5, y * 0.5, 0.0)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glColor3f(0.2, 0.3, 0.9)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (1, 1)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    assert_matches(program, (32, 32))


def test_queries_and_bad_arguments():
    with app.headless((8, 8)) as gl:
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glAlphaFunc(gl.GL_GREATER, 1.5)
        gl.glScissor(1, 2, 3, 4)
        gl.glColorMask(True, False, True, False)
        gl.glDepthMask(False)
        gl.glPolygonOffset(1.5, 2.0)
        assert gl.glGetIntegerv(gl.GL_BLEND_SRC_RGB) == gl.GL_SRC_ALPHA
        assert gl.glGetIntegerv(gl.GL_BLEND_DST_ALPHA) == gl.GL_ONE_MINUS_SRC_ALPHA
        assert gl.glGetIntegerv(gl.GL_ALPHA_TEST_FUNC) == gl.GL_GREATER
        assert gl.glGetFloatv(gl.GL_ALPHA_TEST_REF) == 1.0
        np.testing.assert_array_equal(gl.glGetIntegerv(gl.GL_SCISSOR_BOX), (1, 2, 3, 4))
        np.testing.assert_array_equal(gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK), (1, 0, 1, 0))
        assert not gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
        assert gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS) == 2.0
        for cap in ("GL_BLEND", "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_POLYGON_OFFSET_FILL"):
            gl.glEnable(getattr(gl, cap))
            assert gl.glIsEnabled(getattr(gl, cap))
        assert gl.glGetError() == 0
        gl.glBlendFunc(gl.GL_LINE, gl.GL_ONE)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glBlendEquation(gl.GL_ONE)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glScissor(0, 0, -1, 1)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        with pytest.raises(NotImplementedError, match="glDrawPixels: GL_ALPHA_TEST"):
            gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
        assert gl.glGetError() == 0


def test_blended_pixel_rectangle():
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 20, 32)
        pixels = (np.arange(16 * 16 * 4, dtype=np.uint32) * 37 % 256).astype(np.uint8)
        gl.glRasterPos2f(-0.5, -0.5)
        gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)

    assert_identical(program)


def test_copy_pixels_after_a_scissored_draw():
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 10, 10)
        overlay(gl)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glRasterPos2f(0.0, 0.0)
        gl.glCopyPixels(0, 0, 16, 16, gl.GL_COLOR)

    assert_identical(program)


def checker_rows(seed: int) -> bytes:
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, 128, dtype=np.uint8).tobytes()


def test_polygon_stipple_on_polygons_only():
    """Filled polygons are stippled in window coordinates; lines and points drawn with the stipple
    enabled are not."""

    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(checker_rows(7))
        overlay(gl)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-0.9, 0.8)
        gl.glVertex2f(0.9, 0.85)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        quad(gl, -0.5, -0.5, 0.5, 0.5, ((0, 1, 1, 1),) * 4)

    assert_identical(program, (48, 40))


def test_polygon_stipple_refusals_and_default():
    def program(gl):
        background(gl)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)  # the default pattern is solid
        overlay(gl)

    assert_identical(program)
    with app.headless((8, 8)) as gl:
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        quad(gl, -0.5, -0.5, 0.5, 0.5, ((0, 1, 1, 1),) * 4)
        with pytest.raises(NotImplementedError, match="GL_POLYGON_STIPPLE"):
            gl.finish()
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
        with pytest.raises(NotImplementedError, match="glPolygonStipple"):
            gl.glPolygonStipple(bytes(128))
        assert gl.glGetError() == 0


LOGIC_OPS = ("CLEAR", "AND", "AND_REVERSE", "COPY", "AND_INVERTED", "NOOP", "XOR", "OR", "NOR", "EQUIV")
LOGIC_OPS += ("INVERT", "OR_REVERSE", "COPY_INVERTED", "OR_INVERTED", "NAND", "SET")


@pytest.mark.parametrize("op", LOGIC_OPS)
def test_every_logic_op_and_that_it_replaces_blending(op):
    """Flat colours: a logic op turns a one-step difference of an interpolated colour into any
    other, so the operands are kept exact."""

    def program(gl):
        gl.glClearColor(0.2, 0.3, 0.4, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        quad(gl, -0.9, -0.9, 0.5, 0.5, ((0.6, 0.25, 0.9, 0.7),) * 4)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(getattr(gl, f"GL_{op}"))
        quad(gl, -0.5, -0.5, 0.9, 0.9, ((0.35, 0.8, 0.55, 0.4),) * 4)
        gl.glDisable(gl.GL_COLOR_LOGIC_OP)
        quad(gl, -0.2, -0.2, 0.3, 0.3, ((0.3, 0.2, 0.1, 0.5),) * 4)  # blended again

    assert_identical(program)


def test_finish_leaves_the_driver_clean_and_drawing_goes_on():
    """After `finish` (the window composes then) no scissor, mask, logic op, stencil or clip
    distance is left on in the driver; the next draw sets them again."""

    def program(gl):
        gl.glClearColor(0.2, 0.3, 0.4, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(2, 2, 20, 20)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(gl.GL_XOR)
        gl.glColorMask(True, False, True, True)
        quad(gl, -0.5, -0.5, 0.9, 0.9, ((0.35, 0.8, 0.55, 0.4),) * 4)
        if hasattr(gl, "draw"):
            import ctypes

            gl.finish()
            is_enabled = ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)(
                gl.core.get_proc_address("glIsEnabled")
            )
            assert not is_enabled(gl.GL_SCISSOR_TEST) and not is_enabled(gl.GL_COLOR_LOGIC_OP)
        quad(gl, -0.9, -0.9, 0.0, 0.0, ((0.6, 0.25, 0.9, 0.7),) * 4)

    assert_identical(program)
