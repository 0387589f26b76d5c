"""The report folder: every failure's pictures and one index.html showing them side by side."""

from __future__ import annotations

import re

import numpy as np
from PIL import Image

from app.snapshot.report import Report


def picture(value):
    return np.full((6, 8, 4), value, np.uint8)


def test_every_failure_is_a_row_of_pictures(tmp_path):
    report = Report(tmp_path / "report")
    reference, rendered = picture(10), picture(10)
    rendered[2, 3] = (200, 10, 10, 255)
    report.add("test_a.py::test_one · one", "99 % matched", rendered, reference, 2, (3, 2))
    report.add("test_a.py::test_two · two", "no reference yet", picture(50))
    index = report.finish()
    assert index == tmp_path / "report" / "index.html"
    page = index.read_text()
    assert "2 failing snapshots" in page
    assert page.index("test_one") < page.index("test_two")
    linked = re.findall(r'src="([^"]+)"', page)
    assert len(linked) == 4  # reference, rendered, difference; rendered alone for a missing reference
    for name in linked:
        assert (index.parent / name).is_file()
    first = [name for name in linked if "test_one" in name]
    assert [name.split(".")[-2] for name in first] == ["reference", "rendered", "difference"]
    difference = np.asarray(Image.open(index.parent / first[2]))
    assert tuple(difference[2, 3]) == (255, 255, 0)  # the one differing pixel, at full strength
    assert tuple(difference[0, 0]) == (2, 2, 2)  # the reference dimmed: 10 → a quarter
    assert tuple(difference[2, 7]) == (255, 255, 255)  # the ring round the worst pixel


def test_a_later_run_removes_what_an_earlier_one_wrote_and_nothing_else(tmp_path):
    folder = tmp_path / "report"
    folder.mkdir()
    (folder / "notes.txt").write_text("the user's own file")
    first = Report(folder)
    first.add("old failure", "message", picture(1))
    assert len(list(folder.glob("*.png"))) == 1
    second = Report(folder)
    assert second.finish() is None
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]


def test_a_clean_run_leaves_no_report_folder(tmp_path):
    Report(tmp_path / "report").add("failure", "message", picture(1))
    assert Report(tmp_path / "report").finish() is None
    assert not (tmp_path / "report").exists()


def test_titles_become_distinct_file_names(tmp_path):
    report = Report(tmp_path)
    report.add("a/b::c[x y]", "m", picture(1))
    report.add("a/b::c[x y]", "m", picture(2))
    names = sorted(p.name for p in tmp_path.glob("*.png"))
    assert names == ["a-b-c-x-y-2.rendered.png", "a-b-c-x-y.rendered.png"]
