"""Non-finite arguments behave as Mesa's: an infinite or NaN rotation angle makes the matrix NaN
(no exception, no error, and a quad drawn with it shows the same pixels as Mesa's: none), and a NaN
spot exponent, spot cutoff or shininess is stored, not refused — Mesa writes its range checks as
`value < low || value > high`, which a NaN passes. Mesa's matrix product skips the terms an affine
matrix has as 0 or 1, so its NaN reaches fewer entries than a full product's: the rotation cases
compare where NaN appears only as "somewhere in both"."""

from __future__ import annotations

import math

import numpy as np
import pytest

import app

CALLS = {
    "glRotated(inf)": lambda gl: gl.glRotated(math.inf, 0.0, 0.0, 1.0),
    "glRotated(nan)": lambda gl: gl.glRotated(math.nan, 1.0, 0.0, 0.0),
    "glRotatef(-inf)": lambda gl: gl.glRotatef(-math.inf, 0.0, 1.0, 0.0),
    "glScaled(nan)": lambda gl: gl.glScaled(math.nan, 1.0, 1.0),
    "shininess nan": lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, math.nan),
    "spot exponent nan": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, math.nan),
    "spot cutoff nan": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, math.nan),
}


def outcome(fixed_function: str, call) -> tuple[int, np.ndarray, np.ndarray]:
    with app.headless((8, 8), fixed_function=fixed_function) as gl:
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        call(gl)
        code = int(gl.glGetError())
        matrix = np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), dtype=np.float64).reshape(4, 4)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        return code, matrix, gl.read_image()


@pytest.mark.parametrize("name", list(CALLS))
def test_the_same_code_and_matrix_as_mesa(name):
    emulated_code, emulated, emulated_image = outcome("emulated", CALLS[name])
    native_code, native, native_image = outcome("native", CALLS[name])
    assert emulated_code == native_code == 0
    np.testing.assert_array_equal(emulated_image, native_image)
    if name.startswith("glRotate"):
        assert np.isnan(emulated).any() and np.isnan(native).any()
        return
    np.testing.assert_array_equal(np.isnan(emulated), np.isnan(native))
    finite = ~np.isnan(native)
    np.testing.assert_allclose(emulated[finite], native[finite], atol=1e-6)
