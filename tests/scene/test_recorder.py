"""Recordings (app/scene/recorder.py): numbered names that never overwrite, GIF and MP4 files."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from app.pictures.files import WriteError
from app.scene.recorder import Animation, mp4_available, numbered_path


def test_numbers_go_on_after_the_highest_used_and_name_the_scene(tmp_path):
    assert numbered_path(str(tmp_path), "gl-anim") == str(tmp_path / "datorgrafik-gl-anim-001.png")
    (tmp_path / "datorgrafik-gl-anim-001.png").write_bytes(b"")
    (tmp_path / "datorgrafik-gl-anim-007.gif").write_bytes(b"")
    (tmp_path / "datorgrafik-arcball-020.png").write_bytes(b"")
    assert numbered_path(str(tmp_path), "gl-anim") == str(tmp_path / "datorgrafik-gl-anim-008.png")
    assert numbered_path(str(tmp_path), "my scene/x", ".gif").endswith("datorgrafik-my-scene-x-001.gif")


def frames(count=3, size=(8, 6)):
    out = []
    for index in range(count):
        frame = np.zeros((size[1], size[0], 4), np.uint8)
        frame[..., index % 3] = 255
        frame[..., 3] = 255
        out.append(frame)
    return out


def test_a_gif_holds_every_frame_at_the_rate_asked(tmp_path):
    path = tmp_path / "a.gif"
    animation = Animation(str(path), 20.0)
    for frame in frames():
        animation.add(frame)
    animation.close()
    gif = Image.open(path)
    assert gif.n_frames == 3 and gif.info["duration"] == 50
    gif.seek(1)
    assert tuple(np.asarray(gif.convert("RGB"))[0, 0]) == (0, 255, 0)


def test_a_frame_of_another_size_is_fitted_to_the_first(tmp_path):
    animation = Animation(str(tmp_path / "a.gif"), 10.0)
    animation.add(frames(1, (8, 6))[0])
    animation.add(frames(1, (10, 4))[0])
    animation.close()
    gif = Image.open(tmp_path / "a.gif")
    gif.seek(1)
    assert gif.size == (8, 6)


def test_an_empty_recording_writes_nothing_and_a_bad_name_is_refused(tmp_path):
    Animation(str(tmp_path / "a.gif"), 10.0).close()
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(WriteError, match="a .gif or an .mp4"):
        Animation(str(tmp_path / "a.avi"), 10.0)


@pytest.mark.skipif(not mp4_available(), reason="imageio-ffmpeg is not installed")
def test_an_mp4_of_odd_size_is_written_with_every_frame(tmp_path):
    import imageio_ffmpeg

    path = tmp_path / "a.mp4"
    animation = Animation(str(path), 10.0)
    for frame in frames(4, (9, 7)):
        animation.add(frame)
    animation.close()
    reader = imageio_ffmpeg.read_frames(str(path))
    assert next(reader)["size"] == (10, 8)
    assert sum(1 for _ in reader) == 4
    assert [p.name for p in tmp_path.iterdir()] == ["a.mp4"]  # the partial file was renamed
