"""Recordings, window sizes and long work in a real window under Xvfb: F12 numbered screenshots,
Ctrl+R animations, switching scenes and F11 keeping the window's size, a 1-pixel-wide window, a
pixel-exact scene at a whole zoom, and ray tracing at 1920x1080 that never freezes the window."""

from __future__ import annotations

import os
import subprocess
import time

import numpy as np
import pytest
from PIL import Image
from window_driver import RunningWindow, xdotool

from app.scene.headless import render_scene
from app.scene.recorder import mp4_available
from scenes import scene_class


def wait_for(path, timeout: float = 30.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if os.path.exists(path):
            time.sleep(0.2)
            return path
        time.sleep(0.1)
    raise AssertionError(f"{path} was never written")


def test_f12_writes_numbered_screenshots_into_the_out_folder(private_display, tmp_path):
    out = tmp_path / "slides"
    out.mkdir()
    window = RunningWindow("gl-belys", None, "--out", str(out), cwd=tmp_path)
    try:
        window.key("F12", pause=0.5)
        window.key("t", pause=0.3)
        window.key("F12")
        second = wait_for(out / "datorgrafik-gl-belys-002.png")
    finally:
        assert window.close() == 0
    first = np.asarray(Image.open(out / "datorgrafik-gl-belys-001.png"))
    assert np.array_equal(first, render_scene(scene_class("gl-belys")()))
    assert np.array_equal(
        np.asarray(Image.open(second)), render_scene(scene_class("gl-belys")(two_side=True))
    )
    assert sorted(os.listdir(out)) == ["datorgrafik-gl-belys-001.png", "datorgrafik-gl-belys-002.png"]


@pytest.mark.parametrize("kind", ["gif", "mp4"])
def test_ctrl_r_records_the_window_until_pressed_again(private_display, tmp_path, kind):
    if kind == "mp4" and not mp4_available():
        pytest.skip("imageio-ffmpeg is not installed")
    window = RunningWindow("gl-anim", None, "--out", str(tmp_path), "--record-format", kind, cwd=tmp_path)
    try:
        window.key("ctrl+r", pause=2.0)
        window.key("ctrl+r")
        path = wait_for(tmp_path / f"datorgrafik-gl-anim-001.{kind}")
    finally:
        assert window.close() == 0
    if kind == "gif":
        gif = Image.open(path)
        assert gif.size == (640, 400) and 5 <= gif.n_frames <= 60
        firsts = []
        for index in (0, gif.n_frames - 1):
            gif.seek(index)
            firsts.append(np.asarray(gif.convert("RGB")))
        assert not np.array_equal(*firsts)  # the spheres turned while it recorded
    else:
        import imageio_ffmpeg

        reader = imageio_ffmpeg.read_frames(str(path))
        assert next(reader)["size"] == (640, 400)
        assert 10 <= sum(1 for _ in reader) <= 120
    assert "wrote" in window.process.stderr.read()


def test_switching_and_fullscreen_keep_the_size_the_window_has(private_display, tmp_path):
    window = RunningWindow(["arcball", "gl-belys"], tmp_path / "shot.png", title="arcball", cwd=tmp_path)
    try:
        xdotool("windowsize", window.window, "500", "400")
        assert window.shot((400, 500)).shape[:2] == (400, 500)
        window.key("Tab")
        window.wait_for_title("gl-belys [2/2")
        shown = window.shot((400, 500))
        assert np.array_equal(shown, render_scene(scene_class("gl-belys")(), (500, 400)))
        window.key("F11")
        assert window.shot((1024, 1280)).shape[:2] == (1024, 1280)
        window.key("shift+Tab")
        window.wait_for_title("arcball [1/2")
        window.key("F11")  # back to the window it was, whichever scene is showing now
        assert window.shot((400, 500)).shape[:2] == (400, 500)
        window.key("Tab")
        window.wait_for_title("gl-belys [2/2")
        assert window.shot((400, 500)).shape[:2] == (400, 500)
    finally:
        assert window.close() == 0


def test_a_window_one_pixel_wide_keeps_running_and_recovers(private_display, tmp_path):
    window = RunningWindow("lighting-terms", tmp_path / "shot.png", "--status", "--panel", cwd=tmp_path)
    try:
        for width, height in (("1", "300"), ("300", "1"), ("1", "1")):
            xdotool("windowsize", window.window, width, height)
            time.sleep(0.8)
            assert window.alive(), window.process.stderr.read()
        xdotool("windowsize", window.window, "300", "200")
        assert window.shot((200, 300)).shape[:2] == (200, 300)
    finally:
        assert window.close() == 0
    assert "Traceback" not in window.process.stderr.read()


def test_a_pixel_exact_scene_is_shown_at_a_whole_zoom_centred(private_display, tmp_path):
    window = RunningWindow("raster-copy", tmp_path / "shot.png", "--size", "1280x1024", cwd=tmp_path)
    expected = render_scene(scene_class("raster-copy")())
    try:
        zoomed = window.shot((1024, 1280))
        assert " — zoom 3x — " in window.title()  # the zoom is stated
        window.key("F4", pause=0.3)  # fill the window instead: the scene reshapes to it
        filled = window.shot()
    finally:
        assert window.close() == 0
    big = np.repeat(np.repeat(expected, 3, axis=0), 3, axis=1)  # 1280 // 400 = 3, 1024 // 300 = 3
    top, left = (1024 - 900) // 2, (1280 - 1200) // 2
    assert np.array_equal(zoomed[top : top + 900, left : left + 1200], big)
    assert np.array_equal(filled, render_scene(scene_class("raster-copy")(), (1280, 1024)))


@pytest.fixture
def full_hd_display(monkeypatch):
    """An Xvfb with a 1920x1080 screen, the size of a classroom projector."""
    from app.oracle.virtual_display import _free_display_number

    number = _free_display_number(161, 220)
    server = subprocess.Popen(
        ["Xvfb", f":{number}", "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    for _ in range(200):
        if os.path.exists(f"/tmp/.X11-unix/X{number}"):
            break
        time.sleep(0.05)
    monkeypatch.setenv("DISPLAY", f":{number}")  # for the window and for xdotool alike
    try:
        yield f":{number}"
    finally:
        server.terminate()
        server.wait(timeout=10)


def test_ray_tracing_at_1920x1080_shows_progress_and_answers_keys(full_hd_display, tmp_path):
    window = RunningWindow("raytrace", tmp_path / "shot.png", "--size", "1920x1080", cwd=tmp_path)
    try:
        started = time.monotonic()
        partial = window.shot()  # F12 is answered while the picture is being traced
        assert time.monotonic() - started < 10
        assert partial.shape[:2] == (1080, 1920)
        assert (partial[-40:, :, :3] == 0).all()  # the bottom is not traced yet
        assert partial[:40, :, :3].any()  # the top is (and the progress label is on it)
        started = time.monotonic()
        status = window.close()  # Esc, mid-trace
        assert time.monotonic() - started < 10
    finally:
        if window.alive():
            window.process.kill()
    assert status == 0


def test_the_display_going_away_ends_the_window_with_one_line(full_hd_display, tmp_path):
    window = RunningWindow("gl-belys", tmp_path / "shot.png", cwd=tmp_path)
    window.shot()
    number = full_hd_display.lstrip(":")
    lock = f"/tmp/.X{number}-lock"
    with open(lock) as handle:
        server = int(handle.read().strip())
    os.kill(server, 15)  # the X server stops under the running window
    try:
        status = window.process.wait(timeout=20)
    except subprocess.TimeoutExpired:
        window.process.kill()
        raise AssertionError("the window did not end when its display went away") from None
    errors = window.process.stderr.read().strip().splitlines()
    assert status == 1
    assert errors[-1] == f"datorgrafik: the display ({full_hd_display}) went away; the window has closed"
    assert not any("Traceback" in line or "XIO" in line for line in errors)
