"""`render-all SOURCE…`: a folder of GLUT programs and scene files (and a helper module beside
them) into one folder with its contact sheet; each picture is the one `render` makes of it."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from PIL import Image

from app.cli.main import main
from app.programs.catalog import find_scene
from app.programs.frames import render_frames

GLUT = Path(__file__).parents[1] / "programs" / "glut"
SCENE_FILE = """
from app.scene.base import Scene


class Square(Scene):
    name = "square"
    size = (32, 32)

    def display(self, gl):
        gl.glClearColor(0.0, 0.0, 1.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
"""


def test_a_folder_of_programs_and_scene_files_renders_into_one_folder_with_its_sheet(tmp_path, capsys):
    folder = tmp_path / "class"
    folder.mkdir()
    shutil.copy(GLUT / "hello.py", folder / "hello.py")
    shutil.copy(GLUT / "keys.py", folder / "keys.py")
    (folder / "square.py").write_text(SCENE_FILE)
    (folder / "helpers.py").write_text("SIZE = 3\n")  # no scene: passed over
    out = tmp_path / "out"
    assert main(["render-all", str(folder), "-o", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["hello.png", "index.png", "keys.png", "square.png"]
    for name in ("hello", "keys"):
        cls = find_scene(str(folder / f"{name}.py"))
        assert np.array_equal(np.asarray(Image.open(out / f"{name}.png")), render_frames(cls(), cls.size))
    square = np.asarray(Image.open(out / "square.png"))
    assert square.shape[:2] == (32, 32) and (square[..., :3] == (0, 0, 255)).all()
    assert "wrote 3 scenes" in capsys.readouterr().out


def test_a_program_that_fails_leaves_the_folder_as_it_was(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "index.png").write_bytes(b"old sheet")
    assert main(["render-all", str(GLUT / "hello.py"), str(GLUT / "missing.py"), "-o", str(out)]) == 2
    error = capsys.readouterr().err.strip().splitlines()[-1]  # after hello.png's progress line
    assert error.startswith("datorgrafik: error: glClearAccum (missing.py:9) is not emulated yet")
    assert sorted(p.name for p in out.iterdir()) == ["index.png"]


def test_a_folder_with_nothing_to_render_is_refused_in_one_line(tmp_path, capsys):
    (tmp_path / "notes.py").write_text("X = 1\n")
    assert main(["render-all", str(tmp_path), "-o", str(tmp_path / "out")]) == 2
    assert "holds no scene file or GLUT program" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
