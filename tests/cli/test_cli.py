"""The command line: what works, and bad input that must end in one clear line, a non-zero exit
and no file written."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.scene.headless import render_scene
from scenes import scene_class


def cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "app", *args], capture_output=True, text=True, cwd=cwd, timeout=120
    )


def test_list_names_every_scene_with_its_page():
    result = cli("list")
    assert result.returncode == 0
    assert "raster-copy" in result.stdout and "89, 91" in result.stdout


def test_render_writes_the_headless_picture(tmp_path):
    out = tmp_path / "raster.png"
    result = cli("render", "raster-copy", "-o", str(out), "--size", "260x180")
    assert result.returncode == 0, result.stderr
    written = np.asarray(Image.open(out))
    assert np.array_equal(written, render_scene(scene_class("raster-copy")(), (260, 180)))


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["render", "no-such-scene"], "unknown scene 'no-such-scene'; accepted: "),
        (["render", "raster-copy", "--size", "640by480"], "is not WIDTHxHEIGHT"),
        (["render", "raster-copy", "--size", "0x10"], "out of range"),
        (["render", "raster-copy", "--set", "nope=1"], "has no parameter 'nope'"),
        (["render", "raster-copy", "--set", "novalue"], "is not name=value"),
    ],
)
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, args, says):
    out = tmp_path / "out.png"
    result = cli(*args, "-o", str(out))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0], result.stderr
    assert "Traceback" not in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_missing_output_folder_is_refused_before_rendering(tmp_path):
    result = cli("render", "raster-copy", "-o", str(tmp_path / "missing" / "x.png"))
    assert result.returncode == 2 and "does not exist" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_unwritable_output_is_one_line_and_leaves_nothing():
    # /proc refuses new files even for root, so this fails at the write itself.
    result = cli("render", "raster-copy", "-o", "/proc/datorgrafik-test.png")
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "cannot write" in lines[0] and "Traceback" not in result.stderr


def test_output_that_is_a_folder_is_refused(tmp_path):
    result = cli("render", "raster-copy", "-o", str(tmp_path))
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1


def test_compare_prints_the_metrics_as_json(tmp_path):
    import json

    result = cli("compare", "raster-copy", "--json", "-o", str(tmp_path / "c.png"))
    assert result.returncode == 0, result.stderr
    metrics = json.loads(result.stdout)
    assert metrics["match"] == 1.0 and metrics["max"] == 0
    assert (tmp_path / "c.png").exists()


def test_unknown_command_is_one_line():
    result = cli("paint")
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1


def test_shader_prints_the_generated_program_with_its_key():
    result = cli("shader", "shading", "--keys")
    assert result.returncode == 0, result.stderr
    assert "3 program(s)" in result.stdout and "shading='phong'" in result.stdout
    full = cli("shader", "shading", "--stage", "fragment")
    assert "#version 330 core" in full.stdout and "key: " in full.stdout
    assert "\n#if" not in full.stdout  # expanded: only the code the state keeps
    source = cli("shader", "shading", "--stage", "fragment", "--form", "source")
    assert "\n#define LIGHTING 1" in source.stdout and "\n#if defined PHONG_SHADING" in source.stdout


def test_probe_prints_each_term_beside_the_formula():
    result = cli("probe", "lighting-terms", "--at", "100,90", "--json")
    assert result.returncode == 0, result.stderr
    assert "diffuse" in result.stdout


def test_native_render_of_an_emulation_only_feature_is_one_line(tmp_path):
    result = cli(
        "render",
        "arcball",
        "--fixed-function",
        "native",
        "--set",
        "shading=phong",
        "-o",
        str(tmp_path / "x.png"),
    )
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "needs the emulation" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_compare_replays_a_drag_on_both_pipelines(tmp_path):
    import json

    result = cli("compare", "arcball", "--drag", "100,100:220,160", "--json", "-o", str(tmp_path / "c.png"))
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["match"] >= 0.995


def test_drag_with_a_modifier_is_a_different_drag(tmp_path):
    free, held = tmp_path / "free.png", tmp_path / "shift.png"
    assert cli("render", "arcball", "--drag", "100,100:220,160", "-o", str(free)).returncode == 0
    assert cli("render", "arcball", "--drag", "shift+100,100:220,160", "-o", str(held)).returncode == 0
    assert not np.array_equal(np.asarray(Image.open(free)), np.asarray(Image.open(held)))
    bad = cli("render", "arcball", "--drag", "meta+1,1:2,2", "-o", str(tmp_path / "x.png"))
    assert bad.returncode == 2 and "not one of shift, ctrl, alt" in bad.stderr


def test_a_backend_that_cannot_start_is_one_line(tmp_path):
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "app",
            "render",
            "raster-copy",
            "--backend",
            "glfw",
            "-o",
            str(tmp_path / "x.png"),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert result.returncode == 1 and len(result.stderr.strip().splitlines()) == 1
    assert "no GL context" in result.stderr and list(tmp_path.iterdir()) == []
