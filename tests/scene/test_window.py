"""The real window under Xvfb: what F12 saves is what a headless render produces."""

from __future__ import annotations

import numpy as np
from PIL import Image
from window_driver import RunningWindow

from app.scene.headless import render_scene
from scenes import scene_class


def test_window_screenshot_equals_headless_render(private_display, tmp_path):
    window = RunningWindow("raster-copy", tmp_path / "shot.png")
    try:
        shot = np.asarray(Image.open(window.take_screenshot()))
    finally:
        status = window.close()
    assert status == 0
    headless = render_scene(scene_class("raster-copy")())
    assert shot.shape == headless.shape
    assert np.array_equal(shot, headless)


def test_esc_closes_the_window(private_display, tmp_path):
    window = RunningWindow("raster-copy", tmp_path / "unused.png")
    assert window.close() == 0
