"""The arcball viewer and the scene browser in a real window under Xvfb, driven with xdotool as a
person would: what F12 saves equals the headless render of the same input (drag, wheel, help key,
resize, F11), and Tab / Shift+Tab / Ctrl+number switch scenes in the browser."""

from __future__ import annotations

import time

import numpy as np
from window_driver import RunningWindow, xdotool

import app
from app.oracle.compare import compare_images
from app.scene.compositor import BACKGROUND as SURROUND
from app.scene.headless import Drag, render_scene, replay_drag
from app.scene.help_picture import BACKGROUND as HELP_BACKGROUND
from scenes import all_scenes

MIN_MATCH = 0.995  # pixels within 2/255 on every channel
DRAG = [(320, 240), (335, 236), (355, 230), (380, 220), (405, 208), (430, 196)]


def headless(name: str, size, actions, **values) -> np.ndarray:
    """The scene after `actions(scene, gl)`, rendered at `size`: the window's history replayed."""
    scene = all_scenes()[name](**values)
    with app.headless(size) as gl:
        scene.init(gl)
        scene.reshape(gl, *scene.size)  # the window opens at the scene's own size
        actions(scene, gl)
        scene.reshape(gl, *size)
        scene.display(gl)
        return gl.read_image()


def shot(window: RunningWindow, shape=None, timeout: float = 10.0) -> np.ndarray:
    """The F12 screenshot; with `shape`, retaken until a pending resize has reached the window."""
    return window.shot(shape, timeout)


def assert_same(window_image: np.ndarray, headless_image: np.ndarray, what: str) -> None:
    assert window_image.shape == headless_image.shape, (
        f"{what}: {window_image.shape} vs {headless_image.shape}"
    )
    metrics = compare_images(window_image, headless_image)
    assert metrics["match"] >= MIN_MATCH, f"{what}: match {metrics['match']:.4%}, max {metrics['max']}"


def test_arcball_window_equals_headless_after_drag_wheel_help_and_resize(xvfb, private_display, tmp_path):
    window = RunningWindow("arcball", tmp_path / "shot.png")
    history = []

    def replay(scene, gl):
        for step in history:
            step(scene, gl)

    try:
        window.drag(DRAG)
        history.append(lambda s, gl: replay_drag(s, DRAG))
        image = shot(window)
        assert_same(image, headless("arcball", (640, 480), replay), "drag")
        assert not np.array_equal(image, render_scene(all_scenes()["arcball"]()))  # the drag did turn it

        xdotool("mousemove", "--window", window.window, "320", "240")
        xdotool("click", "4")  # wheel up, one notch: nearer
        time.sleep(0.3)
        history.append(lambda s, gl: s.scroll(1.0))
        assert_same(shot(window), headless("arcball", (640, 480), replay), "wheel")

        window.key("h")
        time.sleep(0.3)
        history.append(lambda s, gl: s.key("h"))
        assert_same(shot(window), headless("arcball", (640, 480), replay), "help overlay")

        xdotool("windowsize", window.window, "500", "400")
        assert_same(shot(window, (400, 500)), headless("arcball", (500, 400), replay), "resized")

        window.key("F11")  # fullscreen on the (only) monitor: Xvfb's 1280x1024 screen
        assert_same(shot(window, (1024, 1280)), headless("arcball", (1280, 1024), replay), "fullscreen")
        window.key("F11")
        assert shot(window, (400, 500)).shape[:2] == (400, 500)  # back to the window it was
    finally:
        status = window.close()
    assert status == 0


def test_shift_drag_in_the_window_is_the_constrained_headless_drag(xvfb, private_display, tmp_path):
    window = RunningWindow("arcball", tmp_path / "shot.png")
    try:
        window.drag(DRAG, holding="shift")
        image = shot(window)
    finally:
        assert window.close() == 0
    constrained = headless(
        "arcball", (640, 480), lambda s, gl: replay_drag(s, Drag(tuple(DRAG), frozenset({"shift"})))
    )
    free = headless("arcball", (640, 480), lambda s, gl: replay_drag(s, DRAG))
    assert_same(image, constrained, "shift-drag")
    assert compare_images(image, free)["match"] < MIN_MATCH  # the constraint changed the turn


def Browser(screenshot, first: str) -> RunningWindow:
    """`python -m app run` without a scene: every scene in one window."""
    return RunningWindow(None, screenshot, title=first)


def test_browser_switches_scenes_with_tab_shift_tab_and_numbers(xvfb, private_display, tmp_path):
    names = list(all_scenes())
    assert names[0] == "arcball" and "raster-copy" in names
    number = str(names.index("raster-copy") + 1)
    assert number in "13456789"  # a key arcball does not claim for itself (its 2 is two-sided)
    window = Browser(tmp_path / "shot.png", names[0])
    try:
        title = window.wait_for_title(f"{names[0]} [")
        assert f"[1/{len(names)}" in title and "ms/frame" in title and "F1: help" in title
        window.key("Tab")
        window.wait_for_title(f"{names[1]} [")
        window.key("shift+Tab")
        window.wait_for_title(f"{names[0]} [")
        window.key(number)  # a plain digit is the scene's (arcball's 2 is two-sided) ...
        time.sleep(0.5)
        window.wait_for_title(f"{names[0]} [")
        window.key(f"ctrl+{number}")  # ... Ctrl+digit is the window's
        window.wait_for_title("raster-copy [")
        # The window keeps its size (arcball's 640x480); the pixel-exact triangle is centred at a
        # whole zoom (1 here). A fresh context per scene: arcball's lighting and depth test would show.
        expected = render_scene(all_scenes()["raster-copy"]())
        image = shot(window, (480, 640))
        assert image.shape[:2] == (480, 640)
        assert np.array_equal(image[90:390, 120:520], expected)
        surround = np.round(np.array(SURROUND) * 255)
        assert (image[:90, :, :3] == surround).all()  # the dark surround, above it
        window.key("h")  # raster-copy does not use h: the window's help opens
        time.sleep(0.3)
        with_help = shot(window)
        assert not np.array_equal(with_help, image)
        # The help's dark panel over the white picture (blended, so nearly its colour).
        assert np.abs(with_help[120, 140, :3].astype(int) - HELP_BACKGROUND[:3]).max() <= 40
        window.key("h")
        time.sleep(0.3)
        assert np.array_equal(shot(window), image)
        window.key("shift+Tab")
        window.wait_for_title(f"{names[names.index('raster-copy') - 1]} [")
    finally:
        status = window.close()
    assert status == 0
