"""The raster position (transformed, invalid, glWindowPos) and glPixelZoom, emulated against
Mesa's native pipeline: pictures and the raster-position state compared."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_same, assert_same_but_ties, both, pixel_data

DATA = pixel_data(64 * 64 * 4, "GL_UNSIGNED_BYTE", 11)
ZOOMS = (-1.0, -2.5, 0.5, 1.5, 3.0)


def raster_state(gl) -> dict:
    """What GL says about the raster position, as both sides report it."""
    return {
        "valid": bool(gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)),
        "position": np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION), np.float32).reshape(-1),
    }


def assert_raster_state_close(emulated: dict, native: dict) -> None:
    assert emulated["valid"] == native["valid"]
    if native["valid"]:  # GL leaves the old position in place when invalid: not compared
        np.testing.assert_allclose(emulated["position"], native["position"], rtol=1e-5, atol=1e-4)


@pytest.mark.parametrize("zoom_y", ZOOMS)
@pytest.mark.parametrize("zoom_x", ZOOMS)
def test_zoomed_draw_pixels(zoom_x, zoom_y):
    def program(gl):
        gl.glRasterPos2i(22, 19)
        gl.glPixelZoom(zoom_x, zoom_y)
        gl.glDrawPixels(9, 7, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)

    assert_same_but_ties(*both(program), [(22, 19, zoom_x, zoom_y, 9, 7)])


@pytest.mark.parametrize("position", ((10.3, 7.6), (10.5, 7.5), (11.7, 5.2), (0.49, 0.51)))
@pytest.mark.parametrize("zoom", ((1.0, 1.0), (1.5, 3.0), (-2.5, 0.5), (3.0, -1.0)))
def test_fractional_raster_position_with_zoom(position, zoom):
    def program(gl):
        gl.glRasterPos2f(*position)
        gl.glPixelZoom(*zoom)
        gl.glDrawPixels(8, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, DATA)
        return raster_state(gl)["valid"]

    emulated, native = both(program)
    assert emulated.result == native.result
    assert_same_but_ties(emulated, native, [(*position, *zoom, 8, 6)])


def test_zoomed_image_clipped_at_the_window_edge():
    def program(gl):
        gl.glRasterPos2i(40, 30)
        gl.glPixelZoom(3.0, 2.5)
        gl.glDrawPixels(10, 10, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        gl.glRasterPos2i(5, 5)
        gl.glPixelZoom(-2.0, -1.5)
        gl.glDrawPixels(10, 10, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)

    assert_same_but_ties(*both(program), [(40, 30, 3.0, 2.5, 10, 10), (5, 5, -2.0, -1.5, 10, 10)])


TRANSFORMS = {
    "translate": lambda gl: gl.glTranslatef(7.0, 3.0, 0.0),
    "rotate": lambda gl: (gl.glTranslatef(24.0, 20.0, 0.0), gl.glRotatef(30.0, 0.0, 0.0, 1.0)),
    "scale": lambda gl: gl.glScalef(1.5, 0.75, 1.0),
    "perspective": lambda gl: (
        gl.glMatrixMode(gl.GL_PROJECTION),
        gl.glLoadIdentity(),
        gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
        gl.glMatrixMode(gl.GL_MODELVIEW),
        gl.glTranslatef(0.0, 0.0, -3.0),
    ),
}


@pytest.mark.parametrize("transform", TRANSFORMS)
@pytest.mark.parametrize(
    "call,args",
    (
        ("glRasterPos2f", (3.0, 4.0)),
        ("glRasterPos2d", (0.25, -0.5)),
        ("glRasterPos3f", (2.0, 5.0, 0.5)),
        ("glRasterPos4f", (6.0, 8.0, 0.0, 2.0)),
        ("glRasterPos4d", (1.0, 1.5, -0.5, 0.5)),
        ("glRasterPos3fv", ((4.0, 2.0, -0.25),)),
        ("glRasterPos2i", (1, 1)),
    ),
)
def test_transformed_raster_position(transform, call, args):
    def program(gl):
        TRANSFORMS[transform](gl)
        getattr(gl, call)(*args)
        gl.glDrawPixels(6, 5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        return raster_state(gl)

    emulated, native = both(program)
    assert_raster_state_close(emulated.result, native.result)
    emulated.result = native.result = None
    assert_same(emulated, native)


@pytest.mark.parametrize(
    "call,args",
    (
        ("glRasterPos2i", (-1, 10)),  # left of the window
        ("glRasterPos2i", (10, 41)),  # above (the window is 48 x 40)
        ("glRasterPos2f", (48.5, 3.0)),  # right
        ("glRasterPos3f", (10.0, 10.0, 1.5)),  # beyond near
        ("glRasterPos3f", (10.0, 10.0, -1.01)),  # beyond far
        ("glRasterPos4f", (10.0, 10.0, 0.0, -1.0)),  # w < 0
    ),
)
def test_invalid_raster_position_draws_nothing(call, args):
    def program(gl):
        gl.glRasterPos2i(5, 5)
        gl.glDrawPixels(4, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        getattr(gl, call)(*args)
        state = raster_state(gl)
        gl.glDrawPixels(30, 30, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        gl.glCopyPixels(0, 0, 10, 10, gl.GL_COLOR)
        return state["valid"]

    emulated, native = both(program)
    assert emulated.result is False
    assert_same(emulated, native)


def test_clip_w_zero_at_the_origin_is_valid():
    """Mesa's clip test is -w <= x, y, z <= w: (0, 0, 0, 0) passes and lands at the centre."""

    def program(gl):
        gl.glRasterPos4f(0.0, 0.0, 0.0, 0.0)
        state = raster_state(gl)
        gl.glDrawPixels(6, 5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        return state

    emulated, native = both(program)
    assert emulated.result["valid"]
    assert_raster_state_close(emulated.result, native.result)
    emulated.result = native.result = None
    assert_same(emulated, native)


@pytest.mark.parametrize(
    "call,args",
    (
        ("glWindowPos2i", (30, 20)),
        ("glWindowPos2f", (12.5, 3.25)),
        ("glWindowPos2d", (-5.0, -3.0)),  # outside the window, still valid: the visible part is drawn
        ("glWindowPos3f", (44.0, 36.0, 0.5)),
        ("glWindowPos2iv", ((7, 9),)),
        ("glWindowPos3dv", ((1.0, 2.0, 0.25),)),
    ),
)
def test_window_pos(call, args):
    def program(gl):
        gl.glTranslatef(100.0, 0.0, 0.0)  # glWindowPos ignores the matrices
        gl.glRasterPos2i(500, 500)  # and makes an invalid position valid again
        getattr(gl, call)(*args)
        gl.glPixelZoom(1.5, -2.0)
        gl.glDrawPixels(9, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, DATA)
        return raster_state(gl)

    emulated, native = both(program)
    assert emulated.result["valid"]
    assert_raster_state_close(emulated.result, native.result)
    emulated.result = native.result = None
    assert_same_but_ties(emulated, native, [(*window_xy(args), 1.5, -2.0, 9, 8)])


def window_xy(args) -> tuple[float, float]:
    values = args[0] if isinstance(args[0], tuple) else args
    return float(values[0]), float(values[1])
