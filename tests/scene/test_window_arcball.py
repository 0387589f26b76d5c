"""The arcball viewer and the scene browser in a real window under Xvfb, driven with xdotool as a
person would: what the `s` key saves equals the headless render of the same input (drag, wheel,
help key, resize, F11), and Tab / Shift+Tab / number keys switch scenes in the browser."""

from __future__ import annotations

import subprocess
import sys
import time

import numpy as np
from PIL import Image
from window_driver import RunningWindow, xdotool

import app
from app.oracle.compare import compare_images
from app.scene.headless import Drag, render_scene, replay_drag
from app.scene.overlay import PANEL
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
    """The `s` screenshot; with `shape`, retaken until a pending resize has reached the window."""
    deadline = time.monotonic() + timeout
    while True:
        image = np.asarray(Image.open(window.take_screenshot()))
        if shape is None or image.shape[:2] == shape or time.monotonic() > deadline:
            return image
        time.sleep(0.2)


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
    printed = window.process.stdout.read()
    assert "arcball:" in printed and "two-sided" in printed  # h printed the keys to the terminal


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


class Browser(RunningWindow):
    """`python -m app run` without a scene: every scene in one window."""

    def __init__(self, screenshot, first: str):
        self.screenshot = screenshot
        self.process = subprocess.Popen(
            [sys.executable, "-m", "app", "run", "--screenshot", str(screenshot)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.window = self._wait_for_window(first)

    def title(self) -> str:
        return xdotool("getwindowname", self.window)

    def wait_for_title(self, name: str, timeout: float = 10.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            title = self.title()
            if title.startswith(f"{name} ["):
                return title
            time.sleep(0.1)
        raise AssertionError(f"the title never showed {name!r}; it is {self.title()!r}")


def test_browser_switches_scenes_with_tab_shift_tab_and_numbers(xvfb, private_display, tmp_path):
    names = list(all_scenes())
    assert names[0] == "arcball" and "raster-copy" in names
    number = str(names.index("raster-copy") + 1)
    assert number in "13456789"  # a key arcball does not claim for itself (its 2 is two-sided)
    window = Browser(tmp_path / "shot.png", names[0])
    try:
        title = window.wait_for_title(names[0])
        assert f"[1/{len(names)}" in title and "ms/frame" in title and "h: help" in title
        window.key("Tab")
        window.wait_for_title(names[1])
        window.key("shift+Tab")
        window.wait_for_title(names[0])
        window.key(number)
        window.wait_for_title("raster-copy")
        # A fresh context per scene: arcball's lighting and depth test would show in the triangle.
        expected = render_scene(all_scenes()["raster-copy"]())
        assert np.array_equal(shot(window, expected.shape[:2]), expected)
        window.key("h")  # raster-copy has no overlay of its own: the window draws one
        time.sleep(0.3)
        with_help = shot(window)
        assert not np.array_equal(with_help, expected)
        assert tuple(with_help[20, 20, :3]) == PANEL[:3]  # the panel's colour, top left
        window.key("h")
        time.sleep(0.3)
        assert np.array_equal(shot(window), expected)
        window.key("shift+Tab")
        window.wait_for_title(names[names.index("raster-copy") - 1])
    finally:
        status = window.close()
    assert status == 0
