"""The README's picture of the window (app/scene/window_picture.py), composed headless by the
window's own pieces: the scene's frame unchanged outside the panel and the status line."""

from __future__ import annotations

import numpy as np

from app.scene.headless import render_scene
from app.scene.text_size import pixels_for
from scenes import scene_class


def test_the_window_picture_is_the_frame_with_the_panel_top_right_and_the_status_line_below():
    from app.scene.window_picture import window_picture

    size = (480, 360)
    picture = window_picture(scene_class("gl-belys")(two_side=True), size)
    frame = render_scene(scene_class("gl-belys")(two_side=True), size)
    assert picture.shape == frame.shape and (picture[..., 3] == 255).all()
    line = int(round(pixels_for(360) * 1.35)) + 2 * max(pixels_for(360) // 4, 1)
    changed = (picture != frame).any(axis=2)
    rows = changed.any(axis=1)
    assert rows[-line:].all()  # the status line, every row of it
    above = changed[: 360 - line]
    ys, xs = np.nonzero(above)
    margin = pixels_for(360) // 2
    assert xs.max() == 480 - margin - 1 and ys.min() == margin  # the panel, top right
    inside = np.zeros_like(above)
    inside[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1] = True
    assert above[inside].mean() > 0.95  # an opaque-ish rectangle: nearly all its pixels differ
    assert not above[~inside].any()  # and the scene's own pixels everywhere else


def test_the_whole_zoom_is_the_largest_that_fits_and_never_below_one():
    from app.scene.compositor import integer_zoom

    assert integer_zoom((400, 300), (1280, 1024)) == 3
    assert integer_zoom((400, 300), (1920, 1080)) == 3  # the height binds: 3 x 300 = 900
    assert integer_zoom((400, 300), (799, 2000)) == 1
    assert integer_zoom((400, 300), (100, 100)) == 1  # too small for the picture: shown at 1, cut
