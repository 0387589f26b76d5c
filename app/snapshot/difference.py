"""The amplified difference a report shows: where the pictures differ, made visible however small.

Over the reference dimmed to a quarter, in grey, every pixel that differs at all is coloured by how
much: beyond the tolerance in red brightening to yellow with the size of the error (so a 3/255
error is as visible as a 255/255 one), within the tolerance in dim blue. The worst pixel is ringed.
"""

from __future__ import annotations

import numpy as np


def amplified_difference(reference: np.ndarray, rendered: np.ndarray, channel_tolerance: int, worst=None):
    """RGB uint8 image of the shape of both inputs (RGBA uint8, same shape)."""
    difference = np.abs(reference.astype(np.int16) - rendered.astype(np.int16)).max(axis=2)
    grey = reference[:, :, :3].astype(np.float32).mean(axis=2) * 0.25
    out = np.repeat(grey[:, :, None], 3, axis=2)
    within = (difference > 0) & (difference <= channel_tolerance)
    out[within] = (40, 60, 160)
    beyond = difference > channel_tolerance
    if beyond.any():
        scale = difference[beyond].astype(np.float32) / max(int(difference.max()), 1)
        out[beyond] = np.stack([np.full_like(scale, 255), 255 * scale, np.zeros_like(scale)], axis=1)
    out = out.astype(np.uint8)
    if worst is not None:  # a ring that stays visible when a large picture is shown small
        ring(out, *worst, radius=max(4, min(out.shape[:2]) // 40))
    return out


def ring(image: np.ndarray, x: int, y: int, radius: int = 4) -> None:
    """A one-pixel white square around (x, y), clipped at the border, the pixel itself untouched."""
    h, w = image.shape[:2]
    for dx in range(-radius, radius + 1):
        for dy in (-radius, radius):
            for px, py in ((x + dx, y + dy), (x + dy, y + dx)):
                if 0 <= px < w and 0 <= py < h:
                    image[py, px] = (255, 255, 255)
