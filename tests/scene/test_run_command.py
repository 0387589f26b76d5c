"""`run`'s bad input: one line naming what was wrong and what is accepted, exit 2, no window."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest


def run(*args, display=":0", cwd=None):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    if display:
        env["DISPLAY"] = display
    return subprocess.run(
        [sys.executable, "-m", "app", "run", *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=cwd,
        timeout=60,
    )


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["no-such-scene"], "unknown scene 'no-such-scene'; accepted: "),
        (["missing.py"], "no such program file: missing.py"),
        (["--set", "two_side=on"], "--set needs exactly one scene"),
        (["gl-belys", "--set", "nope=1"], "has no parameter 'nope'"),
        (["gl-belys", "--out", "no/such/folder"], "--out 'no/such/folder' is not a writable folder"),
        (["gl-belys", "--screenshot", "shot.jpg"], "must be a .png file"),
        (["gl-belys", "--record-format", "avi"], "invalid choice: 'avi'"),
    ],
)
def test_bad_input_is_one_line(tmp_path, args, says):
    result = run(*args, cwd=tmp_path)
    assert result.returncode == 2
    assert says in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert list(tmp_path.iterdir()) == []


def test_without_a_display_run_says_so_in_one_line(tmp_path):
    result = run("gl-belys", display=None, cwd=tmp_path)
    assert result.returncode == 2
    assert (
        result.stderr.strip()
        == "datorgrafik: error: no display: set DISPLAY (or use `render` for headless pictures)"
    )


def test_a_scene_whose_class_cannot_be_made_is_one_line(private_display, tmp_path):
    (tmp_path / "broken.py").write_text(
        "from app.scene.base import Scene\n\n\nclass Broken(Scene):\n    name = 'broken'\n\n"
        "    def __init__(self, **values):\n        raise RuntimeError('no')\n"
    )
    result = run("broken.py", display=private_display, cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.strip() == "datorgrafik: error: broken: RuntimeError: no (broken.py:8)"
