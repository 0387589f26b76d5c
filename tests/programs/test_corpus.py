"""`corpus DIR`: every GLUT program of a folder on both pipelines, the table of what runs and
matches, and the README block it rewrites. On programs of our own (the CI has no pyopengl-demo)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

PROGRAMS = Path(__file__).parent / "glut"


def test_corpus_tables_what_runs_what_matches_and_what_is_missing(tmp_path):
    folder = tmp_path / "programs"
    folder.mkdir()
    for name in ("hello.py", "missing.py"):
        shutil.copy(PROGRAMS / name, folder / name)
    (folder / "not_a_program.py").write_text("print('no GLUT here')\n")
    readme = tmp_path / "README.md"
    readme.write_text("before\n<!-- begin:corpus -->\nold\n<!-- end:corpus -->\nafter\n")
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "app",
            "corpus",
            str(folder),
            "--out",
            str(tmp_path / "out"),
            "--readme",
            str(readme),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr
    rows = {row["program"]: row for row in json.loads((tmp_path / "out" / "corpus.json").read_text())["rows"]}
    assert sorted(rows) == ["hello.py", "missing.py"]
    assert (
        rows["hello.py"]["runs_emulated"] and rows["hello.py"]["frame1"] == rows["hello.py"]["frame30"] == 1.0
    )
    assert not rows["missing.py"]["runs_emulated"]
    assert rows["missing.py"]["emulated_missing"].startswith(
        "glClearAccum (missing.py:9) is not emulated yet"
    )
    table = (tmp_path / "out" / "corpus.md").read_text()
    assert "| `hello.py` | yes | ✓ 100.00% | ✓ 100.00% |  |" in table
    assert "1 of 2 run on the emulation; 1 match Mesa on frames 1 and 30" in table
    text = readme.read_text()
    assert text.startswith("before\n<!-- begin:corpus -->\n") and text.endswith(
        "<!-- end:corpus -->\nafter\n"
    )
    assert "old" not in text and "| `missing.py` | no | — | — | glClearAccum (missing.py:9)" in text


def test_corpus_needs_a_folder_or_download(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "app", "corpus"], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 2 and "FOLDER or --download" in result.stderr


def test_gl_calls_lists_what_the_emulation_has():
    result = subprocess.run(
        [sys.executable, "-m", "app", "gl-calls", "--grep", "glBegin"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 0 and "glBegin" in result.stdout and "glRectf" not in result.stdout
