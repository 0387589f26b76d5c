"""Labels (app/scene/labels.py): pillow's text as a pixel rectangle, made once per text and style."""

from __future__ import annotations

import numpy as np
import pytest

from app.scene.labels import text_pixels


def test_a_label_is_its_text_on_its_background_bottom_row_first():
    pixels = text_pixels("Tg", color=(255, 0, 0), background=(0, 0, 40))
    assert pixels.dtype == np.uint8 and pixels.shape[2] == 4
    assert tuple(pixels[0, 0]) == (0, 0, 40, 255)  # the padding, in the background colour
    reds = pixels[..., 0] > 128
    assert reds.any()
    # "g" descends below the baseline, "T" rises to the top: ink reaches low rows (row 0 at the bottom)
    assert reds[: pixels.shape[0] // 3].any() and reds[-pixels.shape[0] // 3 :].any()


def test_the_same_label_is_made_once_and_cannot_be_changed():
    first = text_pixels("ljus", color=[255, 255, 255], background=np.array([0, 0, 0]))
    again = text_pixels("ljus", color=(255, 255, 255), background=(0, 0, 0))
    assert again is first  # lists, arrays and tuples of the same colour share the cached picture
    with pytest.raises(ValueError):
        first[0, 0, 0] = 1
    assert text_pixels("ljus", color=(255, 255, 0)) is not first
