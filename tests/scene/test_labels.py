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


def test_labels_keep_their_size_up_to_the_design_height_and_grow_with_taller_windows(monkeypatch):
    from app.scene import labels

    assert labels.scaled_size(11, 360) == 11 and labels.scaled_size(11, 550) == 11
    assert labels.scaled_size(11, 1080) >= 0.02 * 1080  # 2 % of a projector's height
    assert labels.scaled_size(11, None) == 11  # a gl without a size: as asked
    monkeypatch.setattr(labels, "text_scale", 1.5)  # the window's Ctrl+plus
    assert labels.scaled_size(10, 300) == 15


def test_a_label_drawn_in_a_tall_framebuffer_is_taller(monkeypatch):
    import app
    from app.scene.labels import draw_label

    heights = []
    for height in (400, 1100):
        with app.headless((64, height)) as gl:
            gl.glClearColor(0.0, 0.0, 1.0, 1.0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            heights.append(draw_label(gl, "Tg", 2, 2)[1])
    assert heights[1] >= 1.6 * heights[0]  # twice the font; the padding stays 2 px
