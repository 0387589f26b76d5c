"""Every error path of the command line: exit status 2, one line on stderr naming what was wrong and
what is accepted, no traceback, nothing written. Run in-process (app.cli.main.main) for speed: an
exception escaping main would fail the test just as a traceback would."""

from __future__ import annotations

import errno
import os

import pytest

from app.cli.main import main


def refused(capsys, *argv):
    """main(argv) must return 2 with one line on stderr; returns that line."""
    status = main(list(argv))
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert status == 2, err
    assert len(lines) == 1 and lines[0].startswith("datorgrafik: error: "), err
    return lines[0]


@pytest.mark.parametrize(
    ("argv", "says"),
    [
        (["compare", "gl-anim", "--backend", "bogus"], "invalid choice: 'bogus' (choose from 'auto'"),
        (["shader", "gl-anim", "--backend", "bogus"], "invalid choice: 'bogus'"),
        (["render-all", "--backend", "bogus"], "invalid choice: 'bogus'"),
        (["render", "gl-anim", "--time", "inf"], "--time: takes seconds, a finite number"),
        (["render", "gl-anim", "--time", "nan"], "not 'nan'"),
        (["compare", "gl-anim", "--time=-inf"], "not '-inf'"),
        (["render", "gl-anim", "--set", "angle=nan"], "parameter 'angle' takes a finite number"),
        (["render", "gl-anim", "--set", "distance=inf"], "from 1.5 to 64, not inf"),
        (["render", "gl-belys", "--set", "view=nan"], "parameter 'view' takes front, back or an angle"),
        (["render", "gl-ljus", "--set", "light=nan,0,0,0"], "not nan,0,0,0"),
        (["render", "lighting-terms", "--set", "shininess=nan"], "from 0 to 128, not nan"),
        (["render", "lighting-terms", "--set", "shininess=129"], "from 0 to 128, not 129"),
        (["render", "lighting-terms", "--set", "attenuation=-1,0,0"], "each from 0 to 1000, not -1,0,0"),
        (["render", "arcball", "--set", "gain=nan"], "parameter 'gain' takes"),
        (["render", "arcball", "--set", "fov=nan"], "parameter 'fov' takes"),
        (["probe", "lighting-terms", "--size", "1x1", "--at", "0,0"], "is outside the 0x0 pictures"),
        (["render", "gl-anim", "--size", "8193x10"], "each side 1..8192"),
    ],
)
def test_bad_input_is_one_line(capsys, tmp_path, argv, says):
    out = str(tmp_path / "x.png")
    extra = ["-o", out] if argv[0] in ("render", "compare") else []
    if argv[0] == "render-all":
        extra = ["-o", str(tmp_path / "all")]
    assert says in refused(capsys, *argv, *extra)
    assert list(tmp_path.iterdir()) == []


def test_render_all_onto_an_existing_file_is_refused(capsys, tmp_path):
    existing = tmp_path / "pictures"
    existing.write_bytes(b"mine")
    assert "it is a file, not a folder" in refused(capsys, "render-all", "-o", str(existing))
    assert existing.read_bytes() == b"mine"


def test_render_all_where_no_folder_can_be_made_is_refused(capsys):
    # /proc takes no new entries, even from root: the temporary folder fails before any render.
    line = refused(capsys, "render-all", "-o", "/proc/datorgrafik-test")
    assert "cannot write into '/proc/datorgrafik-test'" in line


def test_render_all_under_a_read_only_mount_is_refused(capsys, tmp_path, monkeypatch):
    """A read-only mount refuses even root (EROFS) where os.access says yes: the error comes from
    making the temporary folder, still one line and nothing rendered."""
    import tempfile

    def read_only(*_args, **_kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(tempfile, "mkdtemp", read_only)
    line = refused(capsys, "render-all", "-o", str(tmp_path / "all"))
    assert "Read-only file system" in line
    assert list(tmp_path.iterdir()) == []


def test_native_render_without_a_display_starts_its_own(capsys, tmp_path, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    out = tmp_path / "native.png"
    assert main(["render", "gl-anim", "--size", "32x20", "--fixed-function", "native", "-o", str(out)]) == 0
    assert out.exists() and "DISPLAY" not in os.environ


@pytest.mark.parametrize(
    "argv",
    [["render", "gl-anim", "--fixed-function", "native"], ["compare", "gl-anim"]],
    ids=["render", "compare"],
)
def test_native_without_display_or_xvfb_is_one_line(capsys, tmp_path, monkeypatch, argv):
    import shutil

    monkeypatch.delenv("DISPLAY", raising=False)
    real_which = shutil.which
    monkeypatch.setattr(shutil, "which", lambda name: None if name == "Xvfb" else real_which(name))
    line = refused(capsys, *argv, "-o", str(tmp_path / "n.png"))
    assert "needs an X display" in line and "no Xvfb" in line
    assert list(tmp_path.iterdir()) == []


def test_probe_on_mesa_without_a_display_starts_its_own(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    argv = ["probe", "lighting-terms", "--size", "120x84", "--at", "20,14", "--set", "shading=gouraud"]
    assert main([*argv, "--fixed-function", "native", "--json"]) == 0, capsys.readouterr().err
    assert '"diffuse"' in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [
        ["stability", "-o", "/proc/datorgrafik-test"],
        ["docs", "--folder", "/proc/datorgrafik-test", "--readme", "README-test.md"],
        ["stability", "--stress-frames", "0"],
    ],
    ids=["stability folder", "docs folder", "stress size"],
)
def test_folders_the_system_refuses_are_one_line_before_the_work(capsys, tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)  # docs writes beside the README it is given: nothing here either way
    refused(capsys, *argv)
    assert list(tmp_path.iterdir()) == []


def test_a_bug_of_ours_is_one_line_that_says_where(capsys, tmp_path, monkeypatch):
    import app.programs.frames as frames

    def broken(*_args, **_kwargs):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(frames, "render_frames", broken)
    monkeypatch.delenv("DATORGRAFIK_TRACEBACK", raising=False)
    argv = ["render", "gl-anim", "-o", str(tmp_path / "x.png")]
    assert main(argv) == 1
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "internal error: ZeroDivisionError: float division by zero (at " in lines[0]
    assert list(tmp_path.iterdir()) == []
    monkeypatch.setenv("DATORGRAFIK_TRACEBACK", "1")
    with pytest.raises(ZeroDivisionError):
        main(argv)


def test_list_scene_names_each_parameter_with_what_it_takes(capsys):
    assert main(["list", "lighting-terms"]) == 0
    out = capsys.readouterr().out
    assert "--set shininess=40  GL_SHININESS n; takes a finite number from 0 to 128" in out
    assert "--set object=sphere " in out
    assert "unknown scene 'nope'" in refused(capsys, "list", "nope")
