"""Emulated against native: the metrics of app/oracle/metrics.py, and the picture `compare` writes."""

from __future__ import annotations

import numpy as np

from app.oracle.metrics import compare, diff_image
from app.pictures.sheets import labelled_strip


def compare_images(emulated: np.ndarray, native: np.ndarray) -> dict:
    metrics = compare(native, emulated, flip=False)
    metrics["max"] = int(metrics["max_abs"])
    return metrics


def side_by_side(
    reference: np.ndarray, image: np.ndarray, gain: float = 8, labels=("native (Mesa)", "emulated")
):
    """reference | image | amplified difference, labelled."""
    return labelled_strip(
        [reference, image, diff_image(reference, image, gain)], [*labels, f"difference x{gain:g}"]
    )
