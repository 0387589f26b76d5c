"""Stability rows 7, 8 and 9 (app/stability/raster.py) for the raster operations, each pinned against Mesa."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_same, both, paint_pattern, pixel_data


def test_row7_raster_position_outside_the_window_draws_nothing_and_window_pos_is_the_remedy():
    data = pixel_data(30 * 20 * 4, "GL_UNSIGNED_BYTE", 5)

    def program(gl):
        gl.glRasterPos2i(40, 50)  # above the 48 x 40 window: invalid
        valid_outside = bool(gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID))
        gl.glDrawPixels(30, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        before = gl.read_image().copy()
        gl.glWindowPos2i(40, 30)  # the same kind of place, but glWindowPos is always valid
        gl.glDrawPixels(30, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)  # clipped, not dropped
        return valid_outside, before

    emulated, native = both(program)
    valid_outside, before = emulated.result
    assert valid_outside is False
    assert (before == before[0, 0]).all()  # nothing at all was drawn
    assert not (emulated.image == emulated.image[0, 0]).all()
    assert_same(emulated, native)


def test_row8_alignment_4_writer_vs_alignment_1_reader_skews_the_image():
    """50 RGB pixels per row: 150 bytes, padded to 152 at alignment 4. Read at 4, drawn at 1,
    row r starts 2r bytes late: the picture shears; drawn at 4 it is exact."""

    def program(gl):
        paint_pattern(gl)
        minne = np.zeros(152 * 30, np.uint8)
        gl.glReadPixels(0, 0, 50, 30, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, minne)  # GL_PACK_ALIGNMENT 4
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(50, 30, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, minne)  # clipped at 48
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        return minne

    emulated, native = both(program)
    assert_same(emulated, native)
    minne = emulated.result.reshape(30, 152)
    assert (minne[:, 150:] == 0).all()  # the padding GL skipped
    # Row r of the skewed picture (from the bottom) starts at byte 150 r, 2r bytes before the
    # 152 r where the reader's row r really begins.
    skewed = emulated.image[::-1]
    flat = minne.reshape(-1)
    for r in (1, 7, 29):
        expected = flat[150 * r : 150 * r + 48 * 3].reshape(48, 3)
        assert np.array_equal(skewed[r, :, :3], expected)


BYTE_VALUES = (0.0, 0.25, 0.5, 0.75, 1.0, 1 / 255, 127 / 255, 128 / 255, 254 / 255)


@pytest.mark.parametrize("value", BYTE_VALUES)
def test_row9_gl_byte_read_back_is_mesas(value):
    """A framebuffer value read as GL_BYTE: Mesa maps the 8-bit unorm u to round(u * 127 / 255)
    (0.5 is stored as 128 and reads back as 64); the emulation's bytes are Mesa's own."""

    def program(gl):
        gl.glClearColor(value, value, value, value)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        out = np.zeros(4, np.int8)
        gl.glReadPixels(3, 3, 1, 1, gl.GL_RGBA, gl.GL_BYTE, out)
        return out

    emulated, native = both(program)
    assert_same(emulated, native)
    stored = round(value * 255)
    assert emulated.result[0] == round(stored * 127 / 255)


@pytest.mark.parametrize("byte", (-128, -127, -1, 0, 1, 63, 64, 126, 127))
def test_row9_gl_byte_drawn_is_mesas(byte):
    """GL_BYTE drawn: c / 127 (clamped at -1, then to 0 by the framebuffer), so 127 is full."""

    def program(gl):
        data = np.full(16 * 3, byte, np.int8)
        gl.glWindowPos2i(2, 2)
        gl.glDrawPixels(4, 4, gl.GL_RGB, gl.GL_BYTE, data)

    emulated, native = both(program)
    assert_same(emulated, native)
    assert emulated.image[-3, 2, 0] == round(max(byte, 0) / 127 * 255)
