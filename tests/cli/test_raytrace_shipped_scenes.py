"""`raytrace` finds the shipped scene files by name or by their repository path from any folder,
as the README writes them; any other missing file is still refused in one line."""

from __future__ import annotations

from app.cli.main import main


def test_the_shipped_scene_files_are_found_from_any_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    for spec in ("scenes/raytrace/whitted.toml", "whitted", "lecture.toml"):
        assert main(["raytrace", spec, "--check"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 3 and all(": ok (" in line for line in lines)
    assert main(["raytrace", "elsewhere/whitted.toml", "--check"]) == 2
    assert "elsewhere/whitted.toml: cannot read the scene file" in capsys.readouterr().err
