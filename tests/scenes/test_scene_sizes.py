"""Every scene at the extreme sizes the CLI accepts (1..8192 a side): a picture, never a traceback.

A window too small for a scene's layout keeps the parts that still have pixels (the empty viewports
are skipped); the picture must still be the size asked for, and at a modest size it must show more
than the background."""

from __future__ import annotations

import numpy as np
import pytest

from app.oracle.compare import compare_images
from app.scene.headless import render_scene
from app.scene.viewport_grid import columns_for, grid
from scenes import all_scenes

TINY = [(1, 1), (2, 2), (1, 400), (400, 1), (3, 1), (1, 3), (7, 5), (1, 8192), (8192, 1)]
NAMES = sorted(all_scenes())


@pytest.mark.parametrize("size", TINY, ids=lambda s: f"{s[0]}x{s[1]}")
@pytest.mark.parametrize("name", NAMES)
def test_every_scene_renders_at_extreme_sizes(name, size):
    image = render_scene(all_scenes()[name](), size)
    assert image.shape == (size[1], size[0], 4)


@pytest.mark.parametrize("name", NAMES)
def test_a_narrow_window_still_shows_the_scene(name):
    """40 pixels wide and 300 high: every layout squeezed, and still more than one colour."""
    image = render_scene(all_scenes()[name](), (40, 300))
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 1


def native_draws_defaults(name: str) -> bool:
    cls = all_scenes()[name]
    return cls.native_can_draw({k: p.default for k, p in cls.params.items()})


@pytest.mark.parametrize("name", [n for n in NAMES if native_draws_defaults(n)])
@pytest.mark.parametrize(
    "size", [(1, 1), (2, 2), (400, 1), (1, 400), (40, 300)], ids=lambda s: f"{s[0]}x{s[1]}"
)
def test_mesa_draws_the_same_at_tiny_sizes(name, size, xvfb):
    """The same scene code on Mesa's own pipeline where layouts collapse: the same picture, as the
    differential tests count it (99.5 % of pixels within 2/255)."""
    cls = all_scenes()[name]
    emulated = render_scene(cls(), size)
    native = render_scene(cls(), size, fixed_function="native")
    assert compare_images(emulated, native)["match"] >= 0.995


def test_grid_cells_of_a_window_too_small_are_empty_not_negative():
    cells = grid(6, 2, 2, columns=3, top=18)
    assert all(w >= 0 and h >= 0 for _x, _y, w, h in cells)
    assert sum(w * h for *_xy, w, h in cells) == 0  # the band takes every row
    assert columns_for(6, 0, 10) == 1  # nothing fits: one column, no log of 0
    assert columns_for(4, 200, 200) == 2
