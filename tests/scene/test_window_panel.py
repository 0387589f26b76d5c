"""The parameter panel, the status line and the text size in a real window under Xvfb: keys,
typing and the mouse change a scene's value, and the scene redraws with it at once; an exception
in the scene's display keeps the last good frame on screen with the error over it."""

from __future__ import annotations

import time

import numpy as np
from window_driver import RunningWindow

from app.scene.panel import ParameterPanel
from app.scene.panel_picture import draw_panel
from app.scene.status_line import BACKGROUND as STATUS_BACKGROUND
from app.scene.text_size import pixels_for

SCENE_FILE = '''
from app.scene.base import Param, Scene


class Square(Scene):
    """A red picture whose red is a parameter; mode b fails in display."""

    name = "square"
    size = (640, 480)
    params = {
        "red": Param(1.0, "red", minimum=0.0, maximum=1.0),
        "mode": Param("a", "b raises in display", ("a", "b")),
    }
    keys = {"d": "darker red"}

    def key(self, k):
        if k == "d":
            self.values["red"] = 0.2

    def display(self, gl):
        gl.glClearColor(self["red"], 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        if self["mode"] == "b":
            raise ZeroDivisionError("the student's bug")
'''
CORNER = (470, 10)  # row, column: bottom left, away from the panel (top right)


def open_square(tmp_path, *extra) -> RunningWindow:
    path = tmp_path / "square.py"
    path.write_text(SCENE_FILE)
    return RunningWindow(str(path), tmp_path / "shot.png", "--panel", *extra, title="square", cwd=tmp_path)


def red_at_corner(window: RunningWindow) -> int:
    time.sleep(0.3)
    return int(window.shot()[CORNER][0])


class FakeSquare:
    """The panel's geometry for the window's 640x480: where the test clicks."""

    name = "square"

    def __init__(self, red=1.0, mode="a"):
        from app.scene.base import Param

        self.params = {
            "red": Param(1.0, "red", minimum=0.0, maximum=1.0),
            "mode": Param("a", "b raises in display", ("a", "b")),
        }
        self.values = {"red": red, "mode": mode}


def panel_places(red=1.0):
    text_px = pixels_for(480)
    picture = draw_panel(ParameterPanel(), FakeSquare(red), 640, 480, text_px)
    origin = (640 - picture.image.shape[1] - max(text_px // 2, 2), max(text_px // 2, 2))
    return picture, origin


def test_panel_keys_typing_and_mouse_change_the_value_the_scene_draws(private_display, tmp_path):
    window = open_square(tmp_path)
    try:
        assert red_at_corner(window) == 255
        window.key("Left")  # red is selected first: one step down (1 / 40 of its range, made 0.02)
        assert red_at_corner(window) == round(0.98 * 255)
        window.key("Return")
        for _ in range(6):
            window.key("BackSpace")
        window.type("0.5")
        window.key("Return")
        assert abs(red_at_corner(window) - 128) <= 1
        window.key("Return")
        window.type("x")  # "0.5x" is no number
        window.key("Return")
        assert abs(red_at_corner(window) - 128) <= 1  # refused: the value stays
        assert window.alive()

        picture, (ox, oy) = panel_places(0.5)
        row = picture.rows[0]
        x0, x1 = row.slider
        y = oy + (row.top + row.bottom) // 2
        window.click(ox + x0, y)  # the slider's left end: red 0
        assert red_at_corner(window) <= 2
        window.drag([(ox + x0, y), (ox + (x0 + x1) // 2, y), (ox + x1 + 40, y)])  # past the right end
        assert red_at_corner(window) == 255

        window.key("d")  # the scene's own key: the panel shows the new value
        time.sleep(0.3)
        shown = window.shot()
        expected_panel, _ = panel_places(0.2)
        ph, pw = expected_panel.image.shape[:2]
        before_panel, _ = panel_places(1.0)
        region = shown[oy : oy + ph, ox : ox + pw].astype(int)

        # The panel drawn for red 0.2 matches what the window shows better than the one for 1.0.
        def distance(p):
            return np.abs(region[..., :3] - p.image[..., :3]).mean()

        assert distance(expected_panel) < distance(before_panel)
    finally:
        assert window.close() == 0


def test_an_error_in_display_keeps_the_last_good_frame_and_the_window_running(private_display, tmp_path):
    window = open_square(tmp_path)
    try:
        good = window.shot()
        picture, (ox, oy) = panel_places()
        row = picture.rows[1]  # mode: click the right arrow of "< a >"
        window.click(ox + row.choice[1] - 3, oy + (row.top + row.bottom) // 2)
        time.sleep(0.5)
        failing = window.shot()
        assert window.alive()
        assert tuple(failing[CORNER[0] - 100, CORNER[1]]) == tuple(
            good[CORNER[0] - 100, CORNER[1]]
        )  # last frame
        error_rows = (np.abs(failing[..., :3].astype(int) - (120, 20, 20)) <= 30).all(axis=2).any(axis=1)
        assert error_rows[-60:].any()  # the error's red strip along the bottom
        window.key("Left")  # the click selected mode: back to a: the scene draws again and the error goes
        time.sleep(0.5)
        assert np.array_equal(window.shot()[300:], good[300:])
    finally:
        assert window.close() == 0
    assert "ZeroDivisionError: the student's bug (square.py:" in window.process.stderr.read()


def test_status_line_toggles_and_the_text_keys_resize_it(private_display, tmp_path):
    window = RunningWindow("gl-belys", tmp_path / "shot.png", "--size", "640x480", cwd=tmp_path)

    def status_rows(image) -> int:
        """How many rows up from the bottom differ from the plain picture: the status line's."""
        same = (image == plain).all(axis=(1, 2))
        return int(same[::-1].argmax())

    try:
        plain = window.shot()
        window.key("F3")
        with_status = window.shot()
        height = status_rows(with_status)
        # Mostly the line's dark background (blended a little with the scene's grey below it).
        strip = with_status[-height:, :, :3].astype(int)
        assert (np.abs(strip - STATUS_BACKGROUND[:3]) <= 12).all(axis=2).mean() > 0.7
        assert height >= pixels_for(480)
        assert np.array_equal(with_status[: 480 - height - 1], plain[: 480 - height - 1])
        window.key("ctrl+plus")
        window.key("ctrl+plus")
        time.sleep(0.6)
        assert status_rows(window.shot()) > height * 1.3
        window.key("ctrl+minus")
        window.key("ctrl+minus")
        window.key("F3")
        time.sleep(0.3)
        assert np.array_equal(window.shot(), plain)
        window.key("F1", pause=0.3)  # the window's help over the scene, and gone again
        assert not np.array_equal(window.shot(), plain)
        window.key("F1", pause=0.3)
        assert np.array_equal(window.shot(), plain)
    finally:
        assert window.close() == 0
