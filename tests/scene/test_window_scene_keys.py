"""Keys that tell the truth: every key every scene lists, pressed in a real window under Xvfb
(xdotool), changes what the window shows — the picture, or the value in the parameter panel that
the key's help names. A listed key that does nothing fails here.

Each window runs from a folder outside the repository (as a student's would), with the parameter
panel open, so a key that changes only state (arcball's constraint) shows as a changed value. The
arrows belong to the panel while it is open, so arrow keys are pressed with the panel closed and
must change the picture itself. Space ("stop / start turning") must start or stop the motion.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from window_driver import RunningWindow

from scenes import all_scenes

XDOTOOL_NAMES = {
    "+": "plus",
    "-": "minus",
    "space": "space",
    "left": "Left",
    "right": "Right",
    "up": "Up",
    "down": "Down",
    "?": "question",
}
# A key that undoes something needs something to undo first.
PREPARE = {("arcball", "r"): ["plus"]}
SETTLE_S = 0.4


def key_names(label: str) -> list[str]:
    """The xdotool keys a help label names: "+/-" is two keys, "left/right" two arrows."""
    parts = label.split("/") if "/" in label and len(label) > 1 else [label]
    return [XDOTOOL_NAMES.get(part.strip(), part.strip()) for part in parts]


def test_labels_become_the_keys_a_person_presses():
    assert key_names("+/-") == ["plus", "minus"]
    assert key_names("left/right") == ["Left", "Right"]
    assert key_names("space") == ["space"] and key_names("m") == ["m"] and key_names("2") == ["2"]


def still_shot(window: RunningWindow) -> np.ndarray:
    time.sleep(SETTLE_S)
    return window.shot()


def assert_moving(window: RunningWindow, moving: bool, what: str) -> None:
    first = still_shot(window)
    second = still_shot(window)
    assert (not np.array_equal(first, second)) == moving, f"{what}: {'still' if moving else 'moving'}"


@pytest.mark.parametrize("name", sorted(all_scenes()))
def test_every_listed_key_changes_what_the_window_shows(name, private_display, tmp_path):
    cls = all_scenes()[name]
    extra = ["--panel"]
    if "period" in cls.params:
        extra += ["--set", "period=0"]  # still at first: space must start it turning
    window = RunningWindow(name, tmp_path / "shot.png", *extra, cwd=tmp_path)
    try:
        # The settled picture before the next key: the last key's settled "after" while nothing
        # else has happened since (None: take a fresh one), which saves a settle and a shot a key.
        settled = still_shot(window)
        assert window.alive()
        for label in cls.keys:
            for key in key_names(label):
                if key == "space":
                    assert_moving(window, False, f"{name} before space")
                    window.key("space")
                    assert_moving(window, True, f"{name} after space")
                    window.key("space")
                    assert_moving(window, False, f"{name} after space again")
                    settled = None
                    continue
                arrow = key in ("Left", "Right", "Up", "Down")
                prepare = PREPARE.get((name, label), [])
                for step in prepare:
                    window.key(step)
                if arrow:
                    window.key("F2")  # the panel takes the arrows while it is open
                before = settled if settled is not None and not prepare and not arrow else still_shot(window)
                window.key(key)
                after = still_shot(window)
                assert not np.array_equal(before, after), (
                    f"{name}: key {key!r} ({cls.keys[label]}) changed nothing"
                )
                settled = after
                if arrow:
                    window.key("F2")
                    settled = None
        assert window.alive()
    finally:
        status = window.close()
    assert status == 0, window.process.stderr.read()
    errors = window.process.stderr.read()
    assert "Traceback" not in errors and "Error" not in errors, errors


def test_the_browser_shows_every_scene_in_turn_without_an_error(private_display, tmp_path):
    names = sorted(all_scenes())
    window = RunningWindow(None, tmp_path / "shot.png", "--status", title=names[0], cwd=tmp_path)
    try:
        for index, name in enumerate(names):
            window.wait_for_title(f"{name} [{index + 1}/{len(names)}")
            assert window.shot().shape[:2] == (480, 640)  # arcball's size, kept for every scene
            window.key("Tab")
        window.wait_for_title(f"{names[0]} [1/")  # round again
    finally:
        assert window.close() == 0
    errors = window.process.stderr.read()
    assert "Error" not in errors and "Traceback" not in errors, errors
