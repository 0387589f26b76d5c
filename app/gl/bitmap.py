"""glBitmap's data as GL 1.x §3.6.4 and §3.7 unpack it: one bit a pixel, most significant bit first,
rows bottom-up, each row ceil(l / (8a)) · a bytes for l pixels (GL_UNPACK_ROW_LENGTH, or the width)
and alignment a; GL_UNPACK_SKIP_ROWS rows and GL_UNPACK_SKIP_PIXELS bits are skipped first."""

from __future__ import annotations

import ctypes

import numpy as np


def data_bytes(function: str, data) -> np.ndarray:
    """The caller's bitmap as uint8: bytes, bytearrays, numpy arrays, ctypes arrays or lists of ints."""
    if isinstance(data, (bytes, bytearray, memoryview)) or isinstance(data, ctypes.Array):
        return np.frombuffer(data, dtype=np.uint8)
    try:
        return np.asarray(data, dtype=np.uint8).reshape(-1)
    except (TypeError, ValueError):
        raise TypeError(
            f"{function}: the bitmap {type(data).__name__} is not bytes; accepted: bytes, a numpy or "
            "ctypes array, or a list of byte values"
        ) from None


def unpack_bits(function: str, width: int, height: int, data, store) -> np.ndarray:
    """(height, width) booleans, row 0 at the bottom, read from `data` with the unpack `store`."""
    if width == 0 or height == 0:
        return np.zeros((height, width), bool)
    raw = data_bytes(function, data)
    row_pixels = store.row_length or width
    alignment = store.alignment
    row_bytes = -(-row_pixels // (8 * alignment)) * alignment
    first_bit = store.skip_pixels
    needed = (store.skip_rows + height - 1) * row_bytes + -(-(first_bit + width) // 8)
    if raw.size < needed:
        raise ValueError(
            f"{function}: {width}x{height} bits with this unpack state read {needed} bytes, the data "
            f"has {raw.size}; accepted: data of at least {needed} bytes"
        )
    rows = raw[store.skip_rows * row_bytes :]
    rows = (
        np.resize(rows, height * row_bytes) if rows.size < height * row_bytes else rows[: height * row_bytes]
    )
    bits = np.unpackbits(rows.reshape(height, row_bytes), axis=1)
    return bits[:, first_bit : first_bit + width].astype(bool)
