"""gluBuild2DMipmaps' levels as libGLU makes them (mipmap.c): each level halves the one before,
a 2×2 box averaged with rounding, (a + b + c + d + 2) / 4, or where one side is already 1 a pair,
(a + b) / 2; down to 1×1 (floats: (a + b + c + d) / 4 and (a + b) / 2, summed in single
precision in that order). Images whose sides are not powers of two libGLU first rescales to the nearest powers
of two (app/gl/glu_scaling.py)."""

from __future__ import annotations

import numpy as np


def unpacked(data, width: int, height: int, components: int, store, dtype=np.uint8) -> np.ndarray:
    """(height, width, components) of `dtype` from the caller's bytes under the GL_UNPACK_* state."""
    raw = np.frombuffer(memoryview(np.ascontiguousarray(data)).cast("B"), dtype=np.uint8)
    size = np.dtype(dtype).itemsize
    group = components * size
    row_bytes = (store.row_length or width) * group
    stride = -(-row_bytes // store.alignment) * store.alignment
    start = store.skip_rows * stride + store.skip_pixels * group
    rows = [raw[start + y * stride : start + y * stride + width * group] for y in range(height)]
    return np.stack(rows).view(dtype).reshape(height, width, components)


def halved(image: np.ndarray) -> np.ndarray:
    """The next level of `image` ((h, w, c) uint8), as libGLU's halveImage_ubyte and
    halve1Dimage_ubyte compute it."""
    height, width = image.shape[:2]
    if image.dtype == np.float32:
        if width > 1 and height > 1:
            return (
                (image[0::2, 0::2] + image[0::2, 1::2]) + image[1::2, 0::2] + image[1::2, 1::2]
            ) / np.float32(4)
        pair = (image[:, 0::2], image[:, 1::2]) if width > 1 else (image[0::2], image[1::2])
        return (pair[0] + pair[1]) / np.float32(2)
    wide = image.astype(np.uint32)
    if width > 1 and height > 1:
        box = wide[0::2, 0::2] + wide[0::2, 1::2] + wide[1::2, 0::2] + wide[1::2, 1::2]
        return ((box + 2) // 4).astype(image.dtype)
    if width > 1:
        return ((wide[:, 0::2] + wide[:, 1::2]) // 2).astype(image.dtype)
    return ((wide[0::2] + wide[1::2]) // 2).astype(image.dtype)


def glu_levels(image: np.ndarray) -> list[np.ndarray]:
    """Levels 1, 2, … down to 1×1 of a level-0 image whose sides are powers of two."""
    levels = []
    while image.shape[0] > 1 or image.shape[1] > 1:
        image = halved(image)
        levels.append(np.ascontiguousarray(image))
    return levels


def is_power_of_two(n: int) -> bool:
    return n > 0 and n & (n - 1) == 0
