"""Several frames headless (app/scene/frames.py, `render --frames`): the virtual clock, drags spread
over the frames, and the files written — an animation, each frame, or the last one."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.scene.frames import events_per_frame, render_frames, resample
from app.scene.headless import Drag, render_scene
from app.scene.recorder import mp4_available
from scenes import scene_class

SIZE = (96, 64)
DRAG = Drag(((40.0, 30.0), (60.0, 26.0), (80.0, 20.0)))


def cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "app", *args], capture_output=True, text=True, cwd=cwd, timeout=300
    )


def test_frame_i_is_the_scene_at_time_i_over_fps():
    frames = list(render_frames(scene_class("gl-anim")(), SIZE, frames=4, fps=2.0))
    for index, frame in enumerate(frames):
        assert np.array_equal(frame, render_scene(scene_class("gl-anim")(), SIZE, time=index / 2.0))
    assert not np.array_equal(frames[0], frames[1])  # it turns: the clock did advance


def test_a_drag_spread_over_the_frames_ends_where_the_whole_drag_does():
    frames = list(render_frames(scene_class("arcball")(), SIZE, frames=6, fps=30.0, drags=[DRAG]))
    # Shoemake's ball is path-independent: the resampled path ends in the same orientation.
    whole = render_scene(scene_class("arcball")(), SIZE, drags=[DRAG])
    assert np.abs(frames[-1].astype(int) - whole).max() <= 1
    assert len({frame.tobytes() for frame in frames}) >= 4  # it turned a little at a time


def test_resampling_keeps_the_ends_and_spaces_points_evenly():
    path = resample([(0, 0), (10, 0), (10, 10)], 5)
    assert path[0] == (0.0, 0.0) and path[-1] == (10.0, 10.0)
    assert path[2] == (10.0, 0.0)
    assert resample([(0, 0), (1, 1)], 1) == [(0.0, 0.0), (1.0, 1.0)]


def test_every_event_of_every_drag_lands_on_some_frame_in_order():
    plan = events_per_frame([DRAG, DRAG], 7)
    assert len(plan) == 7 and sum(len(events) for events in plan) >= 2 * 3
    assert all(plan)  # no frame without an event when there are more events than frames


def test_render_frames_writes_a_gif_each_frame_and_their_order(tmp_path):
    gif, folder = tmp_path / "anim.gif", tmp_path / "frames"
    result = cli(
        "render",
        "gl-anim",
        "--frames",
        "5",
        "--fps",
        "4",
        "--size",
        "96x64",
        "-o",
        str(gif),
        "--frames-dir",
        str(folder),
    )
    assert result.returncode == 0, result.stderr
    animation = Image.open(gif)
    assert animation.n_frames == 5 and animation.info["duration"] == 250
    files = sorted(folder.iterdir())
    assert [f.name for f in files] == [f"frame-{i:04d}.png" for i in range(1, 6)]
    for index, file in enumerate(files):
        expected = render_scene(scene_class("gl-anim")(), SIZE, time=index / 4.0)
        assert np.array_equal(np.asarray(Image.open(file)), expected)
        animation.seek(index)
        colours = np.asarray(animation.convert("RGB")).astype(int)
        assert np.abs(colours - expected[..., :3]).mean() < 4  # a GIF's palette is close, not exact


def test_render_frames_to_a_png_writes_the_last_frame(tmp_path):
    out = tmp_path / "last.png"
    result = cli("render", "gl-anim", "--frames", "3", "--fps", "2", "--size", "96x64", "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert "the last of 3 frames" in result.stdout
    expected = render_scene(scene_class("gl-anim")(), SIZE, time=1.0)
    assert np.array_equal(np.asarray(Image.open(out)), expected)


@pytest.mark.skipif(not mp4_available(), reason="imageio-ffmpeg is not installed")
def test_render_frames_writes_an_mp4_of_every_frame(tmp_path):
    import imageio_ffmpeg

    out = tmp_path / "anim.mp4"
    result = cli("render", "gl-anim", "--frames", "6", "--fps", "3", "--size", "95x63", "-o", str(out))
    assert result.returncode == 0, result.stderr
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (96, 64) and meta["fps"] == 3
    assert sum(1 for _ in reader) == 6


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--frames", "0"], "--frames 0 is out of range"),
        (["--frames", "2", "--fps", "0"], "--fps 0 is out of range"),
        (["--frames", "2", "-o", "anim.webm"], "must be a .png (the last frame), .gif or .mp4"),
        (["--frames", "2", "-o", "no/such/folder/a.gif"], "is not a writable folder"),
        (["--frames-dir", "no/such/folder/frames"], "does not exist"),
    ],
)
def test_bad_frame_arguments_are_one_line_and_write_nothing(tmp_path, args, says):
    if "-o" not in args:
        args = [*args, "-o", "anim.gif"]
    result = cli("render", "gl-anim", "--size", "32x32", *args, cwd=tmp_path)
    assert result.returncode == 2
    assert says in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_a_missing_ray_tracing_file_is_one_line_and_writes_nothing(tmp_path):
    result = cli(
        "render", "raytrace", "--set", "file=nope.toml", "--frames", "2", "-o", "a.gif", cwd=tmp_path
    )
    assert result.returncode == 2
    assert result.stderr.strip() == (
        "datorgrafik: error: nope.toml: cannot read the scene file: No such file or directory"
    )
    assert list(tmp_path.iterdir()) == []


def test_a_long_render_draws_a_progress_bar_on_a_terminal(tmp_path):
    import os
    import pty

    leader, follower = pty.openpty()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "app",
            "render",
            "gl-anim",
            "--frames",
            "12",
            "--size",
            "32x32",
            "-o",
            "a.gif",
        ],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=follower,
        cwd=tmp_path,
    )
    os.close(follower)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the terminal closed with the process
            break
        if not chunk:
            break
        seen += chunk
    assert process.wait(timeout=120) == 0
    text = seen.decode(errors="replace")
    assert "rendering gl-anim [" in text and "100.0%" in text and "\r" in text
