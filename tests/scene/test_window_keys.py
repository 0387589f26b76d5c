"""Which key is whose (app/scene/window_keys.py): the window's keys are never a scene's."""

from __future__ import annotations

import glfw
import pytest

from app.scene.text_size import TextSize, pixels_for
from app.scene.window_keys import app_action, help_character
from scenes import all_scenes


@pytest.mark.parametrize(
    ("key", "mods", "action"),
    [
        (glfw.KEY_F1, 0, "help"),
        (glfw.KEY_F2, 0, "panel"),
        (glfw.KEY_F5, 0, "reload"),
        (glfw.KEY_F11, 0, "fullscreen"),
        (glfw.KEY_F12, 0, "screenshot"),
        (glfw.KEY_R, glfw.MOD_CONTROL, "record"),
        (glfw.KEY_TAB, 0, "next"),
        (glfw.KEY_TAB, glfw.MOD_SHIFT, "previous"),
        (glfw.KEY_3, glfw.MOD_CONTROL, "scene:3"),
        (glfw.KEY_ESCAPE, 0, "quit"),
        (glfw.KEY_EQUAL, glfw.MOD_CONTROL, "text_larger"),
        (glfw.KEY_MINUS, glfw.MOD_CONTROL, "text_smaller"),
    ],
)
def test_the_window_keys(key, mods, action):
    assert app_action(key, mods) == action


@pytest.mark.parametrize(
    "key", [glfw.KEY_S, glfw.KEY_R, glfw.KEY_2, glfw.KEY_SPACE, glfw.KEY_LEFT, glfw.KEY_H]
)
def test_letters_digits_space_and_arrows_are_the_scenes(key):
    assert app_action(key, 0) is None
    assert app_action(key, glfw.MOD_SHIFT) is None


def test_no_scene_lists_a_key_the_window_takes():
    reserved = {"tab", "esc", "escape", "ctrl"} | {f"f{n}" for n in range(1, 13)}
    for name, cls in all_scenes().items():
        for label in cls.keys:
            assert not any(part.lower() in reserved for part in label.replace("+", " ").split()), (
                name,
                label,
            )


def test_h_and_question_mark_are_help_unless_the_scene_uses_them():
    assert help_character("h", {}) and help_character("?", {"s": "x"})
    assert not help_character("h", {"h": "help overlay"})
    assert not help_character("s", {})


def test_text_is_two_percent_of_a_1080_line_screen_and_the_keys_scale_it():
    assert pixels_for(1080) >= 0.02 * 1080
    assert pixels_for(300) == 12  # never smaller than readable
    size = TextSize()
    size.grow()
    assert size.pixels(1080) > pixels_for(1080)
    for _ in range(20):
        size.shrink()
    assert size.pixels(1080) >= 6
