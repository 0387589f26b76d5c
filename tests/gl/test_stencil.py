"""The stencil buffer (8 bits, app/gl/framebuffer.py) and glStencilFunc/Op/Mask, glClearStencil
against Mesa: stencil results are exact, so the pictures must be identical."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches

OPS = ("KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP")


def square(gl, x0, y0, x1, y1, color) -> None:
    gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def masked(gl, op: str, func: str = "EQUAL", ref: int = 1) -> None:
    """Three overlapping squares write the stencil with `op` (each passing everywhere), then a full
    square is drawn where the stencil compares `func` against `ref`."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClearStencil(2)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 5, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, getattr(gl, f"GL_{op}"))
    square(gl, -0.8, -0.8, 0.3, 0.3, (0.8, 0.2, 0.2))
    square(gl, -0.3, -0.3, 0.8, 0.8, (0.2, 0.8, 0.2))
    gl.glStencilMask(0x0F)
    square(gl, -0.5, 0.1, 0.5, 0.9, (0.2, 0.2, 0.8))
    gl.glStencilMask(0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glStencilFunc(getattr(gl, f"GL_{func}"), ref, 0x07)
    square(gl, -1.0, -1.0, 1.0, 1.0, (0.9, 0.9, 0.2))


@pytest.mark.parametrize("op", OPS)
def test_every_stencil_op(op):
    for ref in (0, 1, 2, 3, 4, 5):
        assert_matches(
            lambda gl, ref=ref: masked(gl, op, "EQUAL", ref), (32, 32), at_least=1.0, lit_pixels=False
        )


@pytest.mark.parametrize("func", ["NEVER", "LESS", "LEQUAL", "GREATER", "GEQUAL", "NOTEQUAL", "ALWAYS"])
def test_every_stencil_function(func):
    assert_matches(lambda gl: masked(gl, "INCR", func, 3), (32, 32), at_least=1.0)


def test_depth_fail_and_a_scissored_stencil_clear():
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 16, 32)
        gl.glClearStencil(1)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glEnable(gl.GL_DEPTH_TEST)
        square(gl, -0.6, -0.6, 0.6, 0.6, (0.5, 0.5, 0.5))
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_KEEP)  # behind the grey square: counted
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(1.0, 0.0, 0.0)
        for x, y in ((-0.9, -0.2), (0.9, -0.2), (0.9, 0.2), (-0.9, 0.2)):
            gl.glVertex3f(x, y, 0.5)
        gl.glEnd()
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 2, 0xFF)
        square(gl, -1.0, -1.0, 1.0, 1.0, (0.1, 0.9, 0.9))

    assert_matches(program, (32, 32), at_least=1.0)


def test_queries_and_bad_arguments():
    with app.headless((8, 8)) as gl:
        gl.glStencilFunc(gl.GL_LESS, 3, 0x0F)
        gl.glStencilOp(gl.GL_ZERO, gl.GL_INCR, gl.GL_REPLACE)
        gl.glClearStencil(7)
        assert gl.glGetIntegerv(gl.GL_STENCIL_FUNC) == gl.GL_LESS and gl.glGetIntegerv(gl.GL_STENCIL_REF) == 3
        assert gl.glGetIntegerv(gl.GL_STENCIL_PASS_DEPTH_PASS) == gl.GL_REPLACE
        assert gl.glGetIntegerv(gl.GL_STENCIL_CLEAR_VALUE) == 7 and gl.glGetIntegerv(gl.GL_STENCIL_BITS) == 8
        assert gl.glGetError() == 0
        gl.glStencilOp(gl.GL_KEEP, gl.GL_LINE, gl.GL_KEEP)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glStencilFunc(gl.GL_LINE, 0, 0)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert np.all(gl.read_image() == 0)


def show_where(gl, ref: int) -> None:
    """A full square where the stencil equals `ref`, the depth test off, drawn over black."""
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glStencilFunc(gl.GL_EQUAL, ref, 0xFF)
    square(gl, -1.0, -1.0, 1.0, 1.0, (0.9, 0.9, 0.2))


def counted_then_depth_cleared(gl) -> None:
    """Stencil written by a draw, then a clear of colour and depth only: the counts must stay."""
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    square(gl, -0.8, -0.8, 0.3, 0.3, (0.8, 0.2, 0.2))
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    show_where(gl, 1)


def cleared_to_five_then_depth_cleared(gl) -> None:
    gl.glClearStencil(5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    for _ in range(2):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    show_where(gl, 5)


def scissored_stencil_then_depth_cleared(gl) -> None:
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 4, 12, 20)
    gl.glClearStencil(3)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    show_where(gl, 3)


@pytest.mark.parametrize(
    "program",
    [counted_then_depth_cleared, cleared_to_five_then_depth_cleared, scissored_stencil_then_depth_cleared],
)
def test_a_depth_clear_keeps_the_stencil_as_mesa_does(program):
    """The depth is cleared together with the stencil while the stencil holds one known value
    (app/gl/framebuffer.py); whatever the stencil holds survives a clear of depth and colour."""
    assert_matches(program, (32, 32), at_least=1.0)


def test_the_stencil_s_one_value_is_known_until_a_stencil_tested_draw():
    with app.headless((16, 16)) as gl:
        framebuffer = gl.framebuffer
        assert framebuffer.stencil_value == 0  # a new buffer, cleared
        gl.glClearStencil(7)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        assert framebuffer.stencil_value == 7
        square(gl, -0.5, -0.5, 0.5, 0.5, (1.0, 1.0, 1.0))  # no stencil test: nothing written
        gl.glFinish()
        assert framebuffer.stencil_value == 7
        gl.glEnable(gl.GL_STENCIL_TEST)
        square(gl, -0.5, -0.5, 0.5, 0.5, (1.0, 1.0, 1.0))
        gl.glFinish()
        assert framebuffer.stencil_value is None
        gl.glStencilMask(0x0F)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)  # part of each value: still unknown
        assert framebuffer.stencil_value is None
        gl.glStencilMask(0xFF)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        assert framebuffer.stencil_value == 7
