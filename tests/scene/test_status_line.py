"""The status line's words (app/scene/status_line.py): what the back row needs to know."""

from __future__ import annotations

from app.scene.status_line import changed_values, status_picture, status_text
from scenes import scene_class


def test_the_status_line_names_scene_page_changed_values_speed_pipeline_and_driver():
    scene = scene_class("shading")(specular="reflect", slices=24)
    text = status_text(scene, 12.5, "emulated", "llvmpipe")
    for part in (
        "shading",
        "page 97, 98",
        "specular=reflect",
        "slices=24",
        "80 fps 12.5 ms",
        "emulated",
        "llvmpipe",
    ):
        assert part in text, (part, text)
    assert "stacks=" not in text  # only what differs from the defaults


def test_defaults_zoom_and_recording_are_said_in_words():
    scene = scene_class("raster-copy")()
    assert changed_values(scene) == "defaults"
    text = status_text(scene, 0.0, "emulated", "NVIDIA H100", zoom=3, extra="REC a.gif")
    assert text.startswith("REC a.gif") and "zoom 3x" in text and "0 fps" in text


def test_the_strip_is_as_wide_as_the_window_and_as_tall_as_its_text_asks():
    small, large = status_picture("x", 640, 12), status_picture("x", 1920, 24)
    assert small.shape[1] == 640 and large.shape[1] == 1920
    assert large.shape[0] >= 24 * 1.35 and small.shape[0] < large.shape[0]
    assert status_picture("x", 1, 12).shape[1] == 1  # a window one pixel wide still gets a strip
