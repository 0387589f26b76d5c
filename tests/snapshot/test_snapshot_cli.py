"""`datorgrafik snapshot PATH…`: the plugin's checks without a test; exit 0 all match, 1 a mismatch or
a missing reference, 2 bad input (and then nothing is written)."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image
from planet_program import BLUE, PLANET, planet_pixel

from app.cli.main import main


@pytest.fixture
def students(tmp_path, monkeypatch):
    for student in ("anna", "bo"):
        (tmp_path / student).mkdir()
        (tmp_path / student / "planet.py").write_text(PLANET)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_update_then_match(students, capsys):
    assert main(["snapshot", "anna/planet.py", "bo/planet.py"]) == 1
    out = capsys.readouterr().out
    assert "MISSING    anna/planet.py: no reference anna/snapshots/planet.png; make it with: " in out
    assert "datorgrafik snapshot anna/planet.py --update" in out
    assert out.splitlines()[-1] == "0 of 2 snapshots passed; report: snapshot-report/index.html"
    assert main(["snapshot", "anna/planet.py", "bo/planet.py", "--update"]) == 0
    out = capsys.readouterr().out
    assert "new        anna/planet.py: wrote anna/snapshots/planet.png" in out
    written = np.asarray(Image.open(students / "bo" / "snapshots" / "planet.png"))
    assert tuple(written[planet_pixel(0)[::-1]]) == BLUE
    assert main(["snapshot", "anna/planet.py", "bo/planet.py"]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "2 of 2 snapshots passed"
    assert not (students / "snapshot-report").exists(), "the report of the first run is gone"


def test_a_mismatch_exits_1_with_the_report(students, capsys):
    main(["snapshot", "anna/planet.py", "--update"])
    (students / "anna" / "planet.py").write_text(PLANET.replace('"d"', '"x"'))
    assert main(["snapshot", "anna/planet.py", "--keys", "d", "--report", "pictures"]) == 0, (
        "'d' does nothing now"
    )
    assert main(["snapshot", "bo/planet.py", "anna/planet.py", "--update"]) == 0
    assert main(["snapshot", "anna/planet.py", "--frames", "4", "--report", "pictures"]) == 1
    out = capsys.readouterr().out
    assert "DIFFERS    anna/planet.py: anna/snapshots/planet.png differs: " in out
    assert "worst pixel x=" in out
    pictures = sorted(p.name for p in (students / "pictures").glob("*.png"))
    assert pictures == [f"anna-planet.py.{kind}.png" for kind in ("difference", "reference", "rendered")]
    assert (students / "pictures" / "index.html").is_file()


def test_a_file_with_several_scenes_has_a_reference_for_each(students, capsys):
    (students / "two.py").write_text(PLANET + "\n\nclass Moon(Planet):\n    name = 'moon'\n")
    assert main(["snapshot", "two.py", "--update"]) == 0
    assert sorted(p.name for p in (students / "snapshots").iterdir()) == ["two-moon.png", "two-planet.png"]
    assert main(["snapshot", "two.py:moon"]) == 0
    assert "ok         two.py:moon: snapshots/two-moon.png" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["notes.txt"], "notes.txt is not a program; accepted: a .py scene file or GLUT program"),
        (["anna/planet.py", "nothing.py"], "no such program file: nothing.py"),
        (["anna/planet.py", "no-such-scene"], "unknown scene 'no-such-scene'; accepted: arcball,"),
        (["anna/planet.py", "--frames", "0"], "--frames 0 must be at least 1"),
        (["anna/planet.py", "--min-match", "lots"], "--min-match = 'lots' is not a fraction 0..1"),
        (["anna/planet.py", "--report", "notes.txt"], "--report 'notes.txt' is a file, not a folder"),
        (["anna/planet.py", "--backend", "vulkan"], "argument --backend: invalid choice: 'vulkan'"),
    ],
)
def test_bad_input_exits_2_with_one_line_and_writes_nothing(students, capsys, argv, message):
    (students / "notes.txt").write_text("notes")
    assert main(["snapshot", *argv, "--update"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.count("\n") == 1 and message in captured.err
    assert not (students / "anna" / "snapshots").exists()


def test_an_error_in_the_program_is_its_own_line_and_exit_2(students, capsys):
    broken = PLANET.replace("gl.glEnd()", "gl.glEnd()\n        1 / 0")
    (students / "bo" / "planet.py").write_text(broken)
    line = broken.splitlines().index("        1 / 0") + 1
    assert main(["snapshot", "anna/planet.py", "bo/planet.py", "--update"]) == 2
    captured = capsys.readouterr()
    assert "new        anna/planet.py" in captured.out, "the other programs are still checked"
    assert f"bo/planet.py:{line}: ZeroDivisionError: division by zero" in captured.err
