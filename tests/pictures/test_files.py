"""No partial file, ever: a failure, Ctrl+C or SIGTERM while a picture or a folder of pictures is
being written leaves what was there before, and no temporary file or folder."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from app.cli.main import Terminated, _terminate, main
from app.pictures.files import WriteError, folder_written_atomically, save_png, write_atomically


def test_a_failing_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "picture.png"
    target.write_bytes(b"old")

    def half_then_fail(stream):
        stream.write(b"half")
        raise RuntimeError("the encoder failed")

    with pytest.raises(RuntimeError):
        write_atomically(str(target), half_then_fail)
    assert target.read_bytes() == b"old" and sorted(os.listdir(tmp_path)) == ["picture.png"]


def test_sigterm_in_the_middle_of_a_write_removes_the_temporary(tmp_path):
    """The handler main() installs turns SIGTERM into an exception where the program is."""
    target = tmp_path / "picture.png"
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:

        def half_then_signalled(stream):
            stream.write(b"half")
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(1.0)  # the handler raises before this ends
            stream.write(b"never")

        with pytest.raises(Terminated):
            write_atomically(str(target), half_then_signalled)
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert os.listdir(tmp_path) == []


SLOW_WRITER = textwrap.dedent(
    """
    import signal, sys, time
    from app.cli.main import _terminate
    from app.pictures.files import write_atomically
    signal.signal(signal.SIGTERM, _terminate)

    def slow(stream):
        for _ in range(600):
            stream.write(b"x" * 1000)
            stream.flush()
            time.sleep(0.01)

    try:
        write_atomically(sys.argv[1], slow)
    except BaseException as exc:  # Terminated and KeyboardInterrupt are BaseExceptions
        print(type(exc).__name__)
        sys.exit(3)
    """
)


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_from_outside_during_a_write_leaves_nothing_partial(tmp_path, signum):
    target = tmp_path / "big.png"
    target.write_bytes(b"old")
    writer = subprocess.Popen(
        [sys.executable, "-c", SLOW_WRITER, str(target)], stdout=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 60
    while not any(name.endswith(".partial") for name in os.listdir(tmp_path)):
        assert writer.poll() is None and time.monotonic() < deadline, "the writer never started"
        time.sleep(0.01)
    writer.send_signal(signum)
    out, _ = writer.communicate(timeout=60)
    assert writer.returncode == 3 and out.strip() in ("Terminated", "KeyboardInterrupt")
    assert sorted(os.listdir(tmp_path)) == ["big.png"] and target.read_bytes() == b"old"


def test_sigterm_during_a_large_render_exits_with_one_line_and_no_file(tmp_path):
    out = tmp_path / "big.png"
    render = subprocess.Popen(
        [sys.executable, "-m", "app", "render", "raster-copy", "--size", "8192x8192", "-o", str(out)],
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(1.5)  # past start-up, inside the render or the PNG encoder
    render.send_signal(signal.SIGTERM)
    _, err = render.communicate(timeout=120)
    files = os.listdir(tmp_path)
    assert not any(name.endswith(".partial") for name in files)
    if render.returncode == 0:  # the machine was quick: then the whole picture is there
        assert files == ["big.png"]
    else:
        assert render.returncode == 128 + signal.SIGTERM and files == []
        assert err.strip().splitlines() == ["datorgrafik: terminated"]


def test_a_folder_is_filled_only_when_every_picture_is_written(tmp_path):
    target = tmp_path / "all"
    target.mkdir()
    (target / "a.png").write_bytes(b"old a")
    (target / "notes.txt").write_bytes(b"the user's")
    with pytest.raises(RuntimeError):
        with folder_written_atomically(str(target)) as temporary:
            save_png(np.zeros((2, 2, 4), np.uint8), os.path.join(temporary, "a.png"))
            raise RuntimeError("the second scene failed")
    assert sorted(os.listdir(tmp_path)) == ["all"]
    assert sorted(os.listdir(target)) == ["a.png", "notes.txt"]  # the temporary inside is gone
    assert (target / "a.png").read_bytes() == b"old a"
    with folder_written_atomically(str(target)) as temporary:
        save_png(np.zeros((2, 2, 4), np.uint8), os.path.join(temporary, "a.png"))
    assert (target / "a.png").read_bytes().startswith(b"\x89PNG")
    assert (target / "notes.txt").read_bytes() == b"the user's"  # other files stay
    assert sorted(os.listdir(tmp_path)) == ["all"]


def test_a_new_folder_appears_whole_or_not_at_all(tmp_path):
    with folder_written_atomically(str(tmp_path / "new")) as temporary:
        assert not (tmp_path / "new").exists()
        save_png(np.zeros((2, 2, 4), np.uint8), os.path.join(temporary, "x.png"))
    assert os.listdir(tmp_path / "new") == ["x.png"]
    with pytest.raises(WriteError, match="it is a file"):
        with folder_written_atomically(str(tmp_path / "new" / "x.png")):
            pass


def test_render_all_that_fails_half_way_leaves_the_old_folder(capsys, tmp_path, monkeypatch):
    """A full disk at the third scene: the old pictures stay, no temporary folder, one line."""
    import app.programs.frames as frames

    target = tmp_path / "out"
    target.mkdir()
    (target / "index.png").write_bytes(b"old sheet")
    real = frames.render_frames
    calls = []

    def third_fails(*args, **kwargs):
        calls.append(1)
        if len(calls) == 3:
            raise WriteError("cannot write 'gl-belys.png': No space left on device")
        return real(*args, **kwargs)

    monkeypatch.setattr(frames, "render_frames", third_fails)
    assert main(["render-all", "-o", str(target)]) == 2
    assert "No space left on device" in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["out"] and os.listdir(target) == ["index.png"]
    assert (target / "index.png").read_bytes() == b"old sheet"


def test_sigterm_during_render_all_leaves_no_folder_and_no_temporary(tmp_path):
    render_all = subprocess.Popen(
        [sys.executable, "-m", "app", "render-all", "-o", str(tmp_path / "out")],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while not any(name.endswith(".partial") for name in os.listdir(tmp_path)):
        assert render_all.poll() is None and time.monotonic() < deadline, "render-all never started"
        time.sleep(0.01)
    time.sleep(0.5)  # a picture or two into the temporary folder
    render_all.send_signal(signal.SIGTERM)
    _, err = render_all.communicate(timeout=120)
    if render_all.returncode == 0:  # it finished first: then the whole folder is there
        assert sorted(os.listdir(tmp_path)) == ["out"] and "index.png" in os.listdir(tmp_path / "out")
    else:
        assert render_all.returncode == 128 + signal.SIGTERM, err
        assert os.listdir(tmp_path) == [] and err.strip().splitlines()[-1] == "datorgrafik: terminated"
