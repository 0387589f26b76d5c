"""Driving the real window under Xvfb with xdotool, as a person would: start it, wait for it,
press keys, drag the mouse, take the F12 screenshot, close it."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image


class ServerResetting(Exception):
    """The window could not connect to the X server (it was resetting)."""


def xdotool(*args: str) -> str:
    return subprocess.run(["xdotool", *args], capture_output=True, text=True, timeout=30).stdout.strip()


class RunningWindow:
    """`python -m app run ARGS… --screenshot SHOT`; `title` is what the window's title starts with."""

    def __init__(
        self,
        scene: str | None,
        screenshot: Path | None,
        *extra: str,
        title: str | None = None,
        cwd=None,
        env=None,
    ):
        self.screenshot = Path(screenshot) if screenshot is not None else None
        scenes = [] if not scene else list(scene) if isinstance(scene, list) else [scene]
        shot = ["--screenshot", str(self.screenshot)] if screenshot is not None else []
        command = [sys.executable, "-m", "app", "run", *scenes, *shot, *extra]
        for attempt in range(3):
            self.process = subprocess.Popen(
                command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd, env=env
            )
            try:
                self.window = self._wait_for_window(title or Path(scenes[0]).stem)
                return
            except ServerResetting:
                # Xvfb resets when its last client leaves (the window before this one), and a
                # client connecting during the reset is refused: only that refusal is tried again.
                time.sleep(0.5 * (attempt + 1))
        raise AssertionError("the X server refused the window three times")

    def _wait_for_window(self, title: str, timeout: float = 40.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                errors = self.process.stderr.read()
                if "X11: Failed to open display" in errors:
                    raise ServerResetting(errors)
                raise AssertionError(f"the window process ended: {errors}")
            found = xdotool("search", "--onlyvisible", "--name", title).split()
            if found:
                time.sleep(0.5)  # let the first frames reach the screen
                return found[0]
            time.sleep(0.2)
        raise AssertionError(f"no window titled {title!r} appeared within {timeout} s")

    def title(self) -> str:
        return xdotool("getwindowname", self.window)

    def wait_for_title(self, start: str, timeout: float = 15.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            title = self.title()
            if title.startswith(start):
                return title
            time.sleep(0.1)
        raise AssertionError(f"the title never started with {start!r}; it is {self.title()!r}")

    def key(self, name: str, pause: float = 0.0) -> None:
        xdotool("key", "--window", self.window, name)
        if pause:
            time.sleep(pause)

    def type(self, text: str) -> None:
        xdotool("type", "--window", self.window, "--delay", "30", text)

    def click(self, x: int, y: int, button: int = 1) -> None:
        xdotool("windowactivate", "--sync", self.window)
        xdotool("mousemove", "--window", self.window, str(x), str(y))
        time.sleep(0.1)
        xdotool("click", str(button))
        time.sleep(0.2)

    def drag(self, points: list[tuple[int, int]], button: int = 1, holding: str | None = None) -> None:
        """Press at the first point, move through the rest in steps, release at the last; with
        `holding` (an xdotool key name such as "shift") that key is held down throughout."""
        xdotool("windowactivate", "--sync", self.window)
        x0, y0 = points[0]
        xdotool("mousemove", "--window", self.window, str(x0), str(y0))
        time.sleep(0.1)
        if holding:
            xdotool("keydown", holding)
        xdotool("mousedown", str(button))
        for x, y in points[1:]:
            time.sleep(0.05)
            xdotool("mousemove", "--window", self.window, str(x), str(y))
        time.sleep(0.1)
        xdotool("mouseup", str(button))
        if holding:
            xdotool("keyup", holding)
        time.sleep(0.2)

    def take_screenshot(self, timeout: float = 20.0) -> Path:
        if self.screenshot.exists():
            self.screenshot.unlink()
        self.key("F12")
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.screenshot.exists():
                time.sleep(0.05)  # written by rename: complete once it is there
                return self.screenshot
            time.sleep(0.05)
        raise AssertionError("F12 wrote no screenshot")

    def shot(self, shape=None, timeout: float = 10.0) -> np.ndarray:
        """The F12 screenshot as an array; with `shape`, retaken until a pending resize arrived."""
        deadline = time.monotonic() + timeout
        while True:
            image = np.asarray(Image.open(self.take_screenshot()))
            if shape is None or image.shape[:2] == tuple(shape) or time.monotonic() > deadline:
                return image
            time.sleep(0.2)

    def alive(self) -> bool:
        return self.process.poll() is None

    def close(self) -> int:
        self.key("Escape")
        try:
            return self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            raise AssertionError("Esc did not close the window") from None
