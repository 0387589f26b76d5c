"""A student edits and sees: a scene file opened in the window is loaded again when it changes on
disk (and with F5), keeping the values on screen; a file that does not load, or a scene that fails
in init, leaves the window running with the reason on screen."""

from __future__ import annotations

import os
import time

import numpy as np
from window_driver import RunningWindow

TEMPLATE = '''
from app.scene.base import Param, Scene


class Flag(Scene):
    """A coloured picture: edit COLOUR and save."""

    name = "flag"
    size = (200, 150)
    params = {{"blue": Param(0.0, "blue", minimum=0.0, maximum=1.0)}}

    def display(self, gl):
        gl.glClearColor({red}, {green}, self["blue"], 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
'''


def write(path, text: str) -> None:
    path.write_text(text)
    stamp = time.time() + 1  # a new modification time even within the file system's resolution
    os.utime(path, (stamp, stamp))


def colour(window: RunningWindow, wait: float = 1.5) -> tuple:
    time.sleep(wait)
    return tuple(int(c) for c in window.shot()[75, 100, :3])


def test_saving_the_file_reloads_it_and_a_broken_save_keeps_the_window(private_display, tmp_path):
    path = tmp_path / "flag.py"
    write(path, TEMPLATE.format(red=1.0, green=0.0))
    window = RunningWindow(str(path), tmp_path / "shot.png", "--set", "blue=1", title="flag", cwd=tmp_path)
    try:
        assert colour(window, 0.2) == (255, 0, 255)
        write(path, TEMPLATE.format(red=0.0, green=1.0))
        assert colour(window) == (0, 255, 255)  # reloaded, and blue=1 kept from the window
        write(path, "class Flag(:\n")  # a syntax error mid-edit
        time.sleep(1.5)
        broken = window.shot()
        assert window.alive()
        assert tuple(int(c) for c in broken[20, 100, :3]) == (0, 255, 255)  # the last scene runs on
        assert (np.abs(broken[-30:, :, :3].astype(int) - (120, 20, 20)) <= 30).all(axis=2).any()  # the reason
        write(path, TEMPLATE.format(red=0.0, green=0.0))
        assert colour(window) == (0, 0, 255)
        write(
            path,
            TEMPLATE.format(red=1.0, green=1.0).replace(
                "def display", "def init(self, gl):\n        1 / 0\n\n    def display"
            ),
        )
        time.sleep(1.5)
        assert window.alive()
    finally:
        assert window.close() == 0
    errors = window.process.stderr.read()
    assert "reloaded flag (changed on disk)" in errors
    assert "reload failed: " in errors and "flag.py:1: SyntaxError: invalid syntax" in errors
    assert "init: ZeroDivisionError: division by zero (flag.py:" in errors
    assert "Traceback" not in errors


def test_f5_reloads_a_shipped_scene_keeping_its_values(private_display, tmp_path):
    window = RunningWindow("gl-belys", tmp_path / "shot.png", cwd=tmp_path)
    try:
        window.key("t", pause=0.3)
        two_sided = window.shot()
        window.key("F5", pause=0.5)
        assert np.array_equal(window.shot(), two_sided)
    finally:
        assert window.close() == 0
    assert "reloaded gl-belys (F5)" in window.process.stderr.read()
