"""The window's help (app/scene/help_picture.py): every key, inside the window, as large as fits."""

from __future__ import annotations

import pytest

from app.scene.help_picture import WINDOW_KEYS, help_layout, help_picture
from scenes import all_scenes


@pytest.mark.parametrize("name", sorted(all_scenes()))
def test_the_help_lists_every_key_and_fits_any_window(name):
    cls = all_scenes()[name]
    heading = f"{name}: {cls.summary()}"
    for width, height in ((1920, 1080), (640, 480), (360, 360), (60, 40), (1, 1)):
        image = help_picture(heading, cls.keys, width, height, browsing=True)
        assert image.shape[0] <= height and image.shape[1] <= width
    layout = help_layout(heading, cls.keys, 1920, 1080, browsing=True)
    listed = [key for column in layout.columns for key, _ in column]
    assert set(cls.keys) <= set(listed) and {k for k, _ in WINDOW_KEYS} <= set(listed)
    assert layout.size >= 0.02 * 1080  # readable from the back row on a projector
    assert help_layout(heading, cls.keys, 640, 480, browsing=True).size >= 12


def test_one_column_when_it_gives_the_larger_text():
    keys = {str(n): f"key {n}" for n in range(3)}
    tall = help_layout("a scene", keys, 300, 900, browsing=False)
    wide = help_layout("a scene", keys, 1600, 500, browsing=False)
    assert len(tall.columns) == 1 and len(wide.columns) == 2
    assert all(key != "Tab" for column in wide.columns for key, _ in column)  # one scene: no Tab


def test_the_text_size_keys_shrink_the_help_and_grow_it_where_there_is_room():
    keys = {"t": "toggle"}
    sizes = [
        help_layout("a scene", keys, 1920, 1080, browsing=False, scale=s).size for s in (0.5, 0.75, 1.0, 2.0)
    ]
    assert sizes[0] < sizes[1] < sizes[2]
    assert sizes[3] == sizes[2]  # already as large as the window's height allows: no larger
