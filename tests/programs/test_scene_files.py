"""Scene files from anywhere: the command line takes a path from any working directory, the file's
mistakes come back as its own file:line, `params` lists its parameters, and the README's example
runs as printed."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

REPO = Path(__file__).resolve().parents[2]

TWO_SCENES = '''
from pathlib import Path

from app.scene.base import Param, Scene


class Flat(Scene):
    """A flat colour read from a data file beside this one."""

    name = "flat"
    size = (16, 12)
    params = {"level": Param(0.5, "grey level", minimum=0.0, maximum=1.0)}

    def display(self, gl):
        red = float(Path("red.txt").read_text())  # relative: found beside the scene file
        gl.glClearColor(red, self["level"], 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)


class Broken(Scene):
    name = "broken"
    size = (8, 8)

    def display(self, gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        raise ValueError("my own mistake")
'''


def cli(*args, cwd, env=None):
    import os

    return subprocess.run(
        [sys.executable, "-m", "app", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
        env={**os.environ, **(env or {})},
    )


def scene_folder(tmp_path) -> tuple[Path, Path]:
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "scenes_of_mine.py").write_text(TWO_SCENES)
    (folder / "red.txt").write_text("1.0")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    return folder / "scenes_of_mine.py", elsewhere


def test_a_scene_file_renders_from_another_folder_with_its_data_file(tmp_path):
    path, elsewhere = scene_folder(tmp_path)
    result = cli("render", f"{path}:flat", "-o", "flat.png", "--set", "level=0.25", cwd=elsewhere)
    assert result.returncode == 0, result.stderr
    picture = np.asarray(Image.open(elsewhere / "flat.png"))
    assert picture.shape[:2] == (12, 16)
    assert tuple(picture[5, 5, :3]) == (255, 64, 0)


def test_a_mistake_in_the_users_display_is_their_file_and_line(tmp_path):
    path, elsewhere = scene_folder(tmp_path)
    result = cli("render", f"{path}:broken", "-o", "b.png", cwd=elsewhere)
    line = TWO_SCENES.splitlines().index('        raise ValueError("my own mistake")') + 1
    assert result.returncode == 2
    assert result.stderr.strip() == f"datorgrafik: error: {path}:{line}: ValueError: my own mistake"
    assert not (elsewhere / "b.png").exists()


def test_a_file_of_two_scenes_needs_a_name_and_says_which(tmp_path):
    path, elsewhere = scene_folder(tmp_path)
    result = cli("render", str(path), "-o", "x.png", cwd=elsewhere)
    assert result.returncode == 2 and "flat, broken" in result.stderr and ":NAME" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_a_syntax_error_is_its_line(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from app.scene.base import Scene\n\nclass A(Scene):\n    def display(self, gl)\n")
    result = cli("params", str(bad), cwd=tmp_path)
    assert result.returncode == 2
    assert re.fullmatch(
        rf"datorgrafik: error: {re.escape(str(bad))}:4: SyntaxError: .*", result.stderr.strip()
    )


def test_params_lists_name_type_default_range_and_help(tmp_path):
    path, elsewhere = scene_folder(tmp_path)
    result = cli("params", f"{path}:flat", cwd=elsewhere)
    assert result.returncode == 0, result.stderr
    row = next(line for line in result.stdout.splitlines() if line.strip().startswith("level"))
    assert row.split()[:5] == ["level", "a", "number", "0.5", "0.0..1.0"] and row.endswith("grey level")


def test_shipped_raytrace_scene_works_from_another_folder(tmp_path):
    result = cli("render", "raytrace", "-o", "rt.png", "--size", "32x24", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert np.asarray(Image.open(tmp_path / "rt.png"))[..., :3].max() > 0


def readme_example() -> str:
    text = (REPO / "README.md").read_text()
    section = text[text.index("### Write your own scene") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_renders_and_matches_mesa(tmp_path):
    (tmp_path / "my_scene.py").write_text(readme_example())
    rendered = cli("render", "my_scene.py", "-o", "my.png", "--set", "radius=0.8", cwd=tmp_path)
    assert rendered.returncode == 0, rendered.stderr
    picture = np.asarray(Image.open(tmp_path / "my.png"))
    assert picture.shape[:2] == (120, 160) and picture[..., 0].max() > 150 and picture[..., 1].max() > 150
    compared = cli("compare", "my_scene.py", "--json", "-o", "c.png", cwd=tmp_path)
    assert compared.returncode == 0, compared.stderr
    assert json.loads(compared.stdout)["match"] >= 0.995


def test_a_glut_program_renders_from_the_command_line_with_scripted_keys(tmp_path):
    program = REPO / "tests" / "programs" / "glut" / "spinning.py"
    result = cli(
        "render",
        str(program),
        "-o",
        "s.png",
        "--frames",
        "3",
        "--keys",
        "@2 c",
        "--frames-dir",
        "f",
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == [
        "frame-0001.png",
        "frame-0002.png",
        "frame-0003.png",
    ]
    last = np.asarray(Image.open(tmp_path / "s.png")).astype(int)
    assert np.array_equal(last, np.asarray(Image.open(tmp_path / "f" / "frame-0003.png")))
    assert ((last[..., 2] - last[..., 0]) > 40).sum() > 100  # b"c" made it blue


def test_bad_keys_are_one_line(tmp_path):
    program = REPO / "tests" / "programs" / "glut" / "hello.py"
    result = cli("render", str(program), "-o", "h.png", "--keys", "menu=x", cwd=tmp_path)
    assert result.returncode == 2 and "--keys token 'menu=x'" in result.stderr
    assert not (tmp_path / "h.png").exists()


def test_the_window_refuses_native_for_a_scene_in_one_line(tmp_path):
    result = cli("run", "gl-anim", "--fixed-function", "native", cwd=tmp_path, env={"DISPLAY": ":0"})
    assert result.returncode == 2 and "the window runs GLUT programs on Mesa's pipeline" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_a_path_that_is_not_there_is_one_line(tmp_path):
    result = cli("compare", "nowhere/my_scene.py", cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.strip() == "datorgrafik: error: no such program file: nowhere/my_scene.py"
