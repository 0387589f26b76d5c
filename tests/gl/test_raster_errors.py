"""Errors of the raster calls: data too short -> ValueError naming needed and given bytes; bad
enums and values -> GL errors through glGetError, as native Mesa reports them."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import render

import app


@pytest.mark.parametrize(
    "store,width,height,needed",
    (
        ((), 5, 3, 2 * 16 + 15),  # RGB rows of 15 bytes padded to 16 at the default alignment 4
        ((("GL_UNPACK_ALIGNMENT", 1),), 5, 3, 45),
        ((("GL_UNPACK_ROW_LENGTH", 8), ("GL_UNPACK_SKIP_ROWS", 2)), 5, 3, 4 * 24 + 15),
        ((("GL_UNPACK_SKIP_PIXELS", 3),), 5, 3, 2 * 16 + 24),
    ),
)
def test_draw_pixels_data_too_short(store, width, height, needed):
    with app.headless((16, 16)) as gl:
        for pname, value in store:
            gl.glPixelStorei(getattr(gl, pname), value)
        gl.glDrawPixels(width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.zeros(needed, np.uint8))
        with pytest.raises(ValueError, match=f"has {needed - 1} bytes, the call needs {needed}"):
            gl.glDrawPixels(width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.zeros(needed - 1, np.uint8))
        assert gl.glGetError() == 0


def test_read_pixels_array_too_short():
    with app.headless((16, 16)) as gl:
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
        needed = 2 * 16 + 15  # 15-byte rows padded to 16
        gl.glReadPixels(0, 0, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.zeros(needed, np.uint8))
        with pytest.raises(ValueError, match=f"has {needed - 1} bytes, the call needs {needed}"):
            gl.glReadPixels(0, 0, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.zeros(needed - 1, np.uint8))
        with pytest.raises(ValueError, match="needs 188"):
            gl.glReadPixels(0, 0, 5, 3, gl.GL_RGB, gl.GL_FLOAT, np.zeros(14, np.float32))


BAD_CALLS = {
    "draw bad format": lambda gl: gl.glDrawPixels(2, 2, gl.GL_TRIANGLES, gl.GL_UNSIGNED_BYTE, bytes(64)),
    "draw negative size": lambda gl: gl.glDrawPixels(-1, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(64)),
    "read bad format": lambda gl: gl.glReadPixels(
        0, 0, 2, 2, gl.GL_TRIANGLES, gl.GL_UNSIGNED_BYTE, bytearray(64)
    ),
    "read negative size": lambda gl: gl.glReadPixels(
        0, 0, 2, -2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytearray(64)
    ),
    "copy bad type": lambda gl: gl.glCopyPixels(0, 0, 2, 2, gl.GL_TRIANGLES),
    "copy negative size": lambda gl: gl.glCopyPixels(0, 0, -2, 2, gl.GL_COLOR),
    "alignment 3": lambda gl: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 3),
    "negative row length": lambda gl: gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, -1),
    "bad pixel-store name": lambda gl: gl.glPixelStorei(gl.GL_TRIANGLES, 1),
}


def gl_error_of(call, fixed_function: str) -> int:
    """The error GL reports for `call`: glGetError emulated; PyOpenGL raises it natively."""
    from OpenGL.error import GLError

    def program(gl):
        try:
            call(gl)
        except GLError as exc:
            return exc.err
        return gl.glGetError()

    return render(program, fixed_function).result


@pytest.mark.parametrize("case", BAD_CALLS)
def test_bad_arguments_set_the_gl_error_native_sets(case):
    emulated = gl_error_of(BAD_CALLS[case], "emulated")
    native = gl_error_of(BAD_CALLS[case], "native")
    assert emulated != 0
    assert emulated == native


def test_bad_type_is_invalid_enum():
    """PyOpenGL refuses an unknown type before Mesa sees it, so here the spec is the reference."""

    def program(gl):
        gl.glDrawPixels(2, 2, gl.GL_RGB, gl.GL_TRIANGLES, bytes(64))
        return gl.glGetError()

    assert render(program, "emulated").result == app_gl_invalid_enum()


def app_gl_invalid_enum() -> int:
    from app.enums import GL

    return GL["GL_INVALID_ENUM"]
