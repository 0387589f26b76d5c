"""A GLUT program acting on the real window under Xvfb (xdotool): its passive motion callback,
its own title, glutFullScreen, its exit closing the window, its menu in F1's help, and a broken
display keeping the last good frame until the fixed file is reloaded (F5 or by saving it)."""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import numpy as np
from window_driver import RunningWindow, xdotool

PROGRAM = Path(__file__).parent / "glut" / "window_acts.py"
RED, GREEN, BLUE = (255, 0, 0), (0, 255, 0), (0, 0, 255)


def share(shot: np.ndarray, colour) -> float:
    return float(np.all(shot[..., :3] == colour, axis=-1).mean())


def wait_for_exit(window: RunningWindow, timeout: float = 15.0) -> int | None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if window.process.poll() is not None:
            return window.process.returncode
        time.sleep(0.1)
    return None


def test_passive_motion_title_menu_help_and_exit_act_on_the_window(private_display, tmp_path):
    window = RunningWindow(str(PROGRAM), tmp_path / "shot.png")
    try:
        assert share(window.shot(), RED) == 1.0
        xdotool("windowactivate", "--sync", window.window)
        xdotool("mousemove", "--window", window.window, "20", "10")  # no button held
        time.sleep(0.2)
        xdotool("mousemove", "--window", window.window, "30", "12")
        time.sleep(0.4)
        assert share(window.shot(), GREEN) == 1.0
        window.key("t")
        window.wait_for_title("renamed by the program")
        window.key("F1", pause=0.5)
        window.key("q")
        status = wait_for_exit(window)  # sys.exit in the program: the window closes by itself
    finally:
        if window.alive():
            window.process.kill()
            window.process.wait()
    output = window.process.stdout.read()
    assert status == 0, window.process.stderr.read()
    assert "passive 30 12" in output.splitlines()
    assert any("menu" in line and "1 Nothing at all" in line for line in output.splitlines())


def test_glut_full_screen_fills_the_screen(private_display, tmp_path):
    window = RunningWindow(str(PROGRAM), tmp_path / "shot.png")
    try:
        assert window.shot().shape[:2] == (48, 64)
        screen = tuple(int(n) for n in xdotool("getdisplaygeometry").split())
        window.key("f")
        window.shot(shape=(screen[1], screen[0]))
        time.sleep(0.5)  # the resize reaches the program (its reshape, then a display)
        shot = window.shot()
    finally:
        status = window.close()
    assert status == 0, window.process.stderr.read()
    assert shot.shape[:2] == (screen[1], screen[0])
    # The program's clear fills the screen (green once the pointer, now inside, counts as moved).
    assert share(shot, RED) + share(shot, GREEN) == 1.0


def test_a_broken_display_keeps_the_last_frame_until_the_fixed_file_is_reloaded(private_display, tmp_path):
    program = tmp_path / "acts.py"
    shutil.copy(PROGRAM, program)
    window = RunningWindow(str(program), tmp_path / "shot.png", "--size", "320x120", title="window_acts")
    try:
        window.key("x", pause=0.5)  # the display raises from now on
        broken = window.shot()
        assert 0.5 < share(broken, RED) < 1.0  # the last good frame, the error written over it
        window.key("F5", pause=1.0)  # a fresh start of the program: its display works again
        assert share(window.shot(), RED) == 1.0
        program.write_text(
            program.read_text().replace("colour = (1.0, 0.0, 0.0)", "colour = (0.0, 0.0, 1.0)")
        )
        deadline = time.monotonic() + 10
        while share(shot := window.shot(), BLUE) < 1.0 and time.monotonic() < deadline:
            time.sleep(0.3)  # the window looks at the file every half second
    finally:
        status = window.close()
    errors = window.process.stderr.read()
    assert status == 0, errors
    assert "ZeroDivisionError: the display broke on purpose" in errors
    assert "reloaded acts (F5)" in errors and "reloaded acts (changed on disk)" in errors
    assert share(shot, BLUE) == 1.0


def test_what_the_program_asks_of_its_window_is_read_from_the_scene_headless():
    from app.programs.catalog import find_scene
    from app.programs.events import parse_events
    from app.programs.frames import render_frames

    scene = find_scene(str(PROGRAM))()
    render_frames(scene, scene.size, events=parse_events("t f"))
    assert scene.window_title == "renamed by the program"
    assert scene.fullscreen
    scene.runtime.glutFullScreenToggle()
    assert not scene.fullscreen
    render_frames(scene := find_scene(str(PROGRAM))(), scene.size, events=parse_events("q"))
    assert scene.exited


def test_in_the_browser_a_program_that_exits_leaves_the_other_scenes(private_display, tmp_path):
    window = RunningWindow([str(PROGRAM), str(PROGRAM.parent / "keys.py")], tmp_path / "shot.png")
    try:
        window.key("q", pause=0.8)
        assert window.alive()
        window.key("Tab")
        window.wait_for_title("keys [2/2")
    finally:
        status = window.close()
    errors = window.process.stderr.read()
    assert status == 0, errors
    assert "window_acts exited: Tab for the next scene, F5 to start it again" in errors
