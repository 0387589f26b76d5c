"""A GLUT program in the real window under Xvfb: a key sent with xdotool reaches its keyboard
callback as bytes, and the frame it then draws is the headless render's with that key scripted."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image
from window_driver import RunningWindow

from app.programs.catalog import find_scene
from app.programs.events import parse_events
from app.programs.frames import render_frames

PROGRAM = Path(__file__).parent / "glut" / "keys.py"


class ProgramWindow(RunningWindow):
    def __init__(self, program: Path, screenshot: Path, *extra: str):
        self.screenshot = screenshot
        self.process = subprocess.Popen(
            [sys.executable, "-m", "app", "run", str(program), "--screenshot", str(screenshot), *extra],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.window = self._wait_for_window(program.stem)


def test_a_key_sent_to_the_window_reaches_the_programs_keyboard_callback(private_display, tmp_path):
    window = ProgramWindow(PROGRAM, tmp_path / "shot.png")
    try:
        window.key("k")
        time.sleep(0.5)
        shot = np.asarray(Image.open(window.take_screenshot()))
    finally:
        status = window.close()
    output = window.process.stdout.read()
    assert status == 0, window.process.stderr.read()
    assert "keyboard b'k'" in output.splitlines()
    cls = find_scene(str(PROGRAM))
    headless = render_frames(cls(), cls.size, events=parse_events("k"))
    assert shot.shape == headless.shape
    assert np.array_equal(shot, headless)
    assert tuple(shot[4, 4, :3]) == (0, 0, 255)


def test_the_window_on_mesas_pipeline_shows_the_native_render(private_display, tmp_path):
    window = ProgramWindow(PROGRAM, tmp_path / "shot.png", "--fixed-function", "native")
    try:
        window.key("k")
        time.sleep(0.5)
        shot = np.asarray(Image.open(window.take_screenshot()))
    finally:
        status = window.close()
    assert status == 0, window.process.stderr.read()
    cls = find_scene(str(PROGRAM))
    headless = render_frames(cls(), cls.size, fixed_function="native", events=parse_events("k"))
    assert np.array_equal(shot, headless)
    assert tuple(shot[4, 4, :3]) == (0, 0, 255)


def test_a_menu_opens_on_its_button_and_a_digit_picks_the_entry(private_display, tmp_path):
    from window_driver import xdotool

    window = ProgramWindow(Path(__file__).parent / "glut" / "spinning.py", tmp_path / "shot.png")
    try:
        xdotool("windowactivate", "--sync", window.window)
        xdotool("mousemove", "--window", window.window, "30", "20")
        xdotool("click", "3")  # the right button: the menu glutAttachMenu gave it
        time.sleep(0.3)
        window.key("2")  # its second entry, "Blue"
        time.sleep(0.5)
        shot = np.asarray(Image.open(window.take_screenshot())).astype(int)
    finally:
        status = window.close()
    output = window.process.stdout.read()
    assert status == 0, window.process.stderr.read()
    assert "  menu 1: Red" in output.splitlines() and "  menu 2: Blue" in output.splitlines()
    assert ((shot[..., 2] - shot[..., 0]) > 40).sum() > 100 and (
        (shot[..., 0] - shot[..., 2]) > 40
    ).sum() == 0
