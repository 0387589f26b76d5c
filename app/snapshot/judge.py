"""A rendered picture against its reference under a `Tolerance`: the verdict states the match,
the worst pixel and where it is, so a failure can be judged from its message alone."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.snapshot.tolerance import Tolerance, format_percent


@dataclass(frozen=True)
class Verdict:
    passed: bool
    summary: str  # one line: the match, the worst pixel and where it is
    match: float = 0.0
    worst: tuple[int, int] | None = None  # (x, y) from the top-left corner


def as_rgba(image) -> np.ndarray:
    """An (h, w, 3|4) uint8 image as RGBA (opaque where it had no alpha), or a one-line ValueError."""
    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] not in (3, 4) or image.size == 0:
        raise ValueError(f"an image must be an (h, w, 3|4) uint8 array, not {image.dtype} {image.shape}")
    if image.shape[2] == 3:
        image = np.concatenate([image, np.full(image.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return np.ascontiguousarray(image)


def judge(reference: np.ndarray, rendered: np.ndarray, tolerance: Tolerance) -> Verdict:
    """Both RGBA uint8 (see `as_rgba`)."""
    if reference.shape != rendered.shape:
        (rh, rw), (h, w) = reference.shape[:2], rendered.shape[:2]
        return Verdict(False, f"the reference is {rw}x{rh}, the rendered picture {w}x{h}")
    difference = np.abs(reference.astype(np.int16) - rendered.astype(np.int16)).max(axis=2)
    match = float(np.mean(difference <= tolerance.channel))
    y, x = np.unravel_index(int(np.argmax(difference)), difference.shape)
    worst = int(difference[y, x])
    passed = match >= tolerance.min_match
    text = (
        f"{format_percent(match)} of pixels within {tolerance.channel}/255"
        f" (needs {format_percent(tolerance.min_match)})"
    )
    if worst:
        text += (
            f"; worst pixel x={x}, y={y} (from the top left) is off by {worst}/255:"
            f" reference {tuple(int(v) for v in reference[y, x])}, rendered {tuple(int(v) for v in rendered[y, x])}"
        )
    else:
        text += "; identical"
    return Verdict(passed, text, match, (int(x), int(y)) if worst else None)
