"""`docs --tables`: gl-ljus's outline-aspect table is written where a file has its block, and only
between the markers; a file without the block is left alone."""

from __future__ import annotations

from app.cli.docs import outline_aspect_files, write_outline_aspects


def test_the_table_goes_between_the_markers_only(tmp_path):
    with_block = tmp_path / "page.md"
    with_block.write_text(
        "before\n<!-- begin:outline-aspects -->\nstale\n<!-- end:outline-aspects -->\nafter\n"
    )
    without = tmp_path / "other.md"
    without.write_text("no block here\n")
    table = write_outline_aspects([with_block, without, tmp_path / "missing.md"])
    text = with_block.read_text()
    assert text.startswith("before\n<!-- begin:outline-aspects -->\n| distance (radii) |")
    assert text.endswith("<!-- end:outline-aspects -->\nafter\n") and "stale" not in text
    assert table in text and table.count("\n") == 6  # header, rule and the five distances
    assert without.read_text() == "no block here\n" and not (tmp_path / "missing.md").exists()


def test_the_table_lives_in_the_scene_its_page_and_the_readme():
    assert [p.name for p in outline_aspect_files()] == ["gl_ljus.py", "scenes.md", "README.md"]
    assert all("<!-- begin:outline-aspects -->" in p.read_text() for p in outline_aspect_files())


def test_docs_outside_a_checkout_is_one_line_and_writes_nothing(tmp_path):
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "app", "docs", "--tables", "--folder", str(tmp_path / "docs")],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=120,
    )
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "README" in done.stderr
    assert list(tmp_path.iterdir()) == []
