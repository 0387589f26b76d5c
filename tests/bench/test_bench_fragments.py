"""bench fragments and bench geometry, shrunk: every row in app/bench/harness.py's schema with an
emulated/native pair, and the timed frames drawing what Mesa draws (a smoke test; benchmarks are not
tests)."""

from __future__ import annotations

import pytest

from app.bench.fragments import bench_fragments
from app.bench.geometry import bench_geometry


def test_fragment_rows_follow_the_schema_and_match_mesa():
    rows = bench_fragments(repeats=1, rounds=1)
    assert [r["name"].split(",")[-1].strip() for r in rows[:3]] == [
        "GL_NEAREST",
        "GL_LINEAR",
        "GL_LINEAR_MIPMAP_LINEAR",
    ]
    assert len(rows) == 5
    for r in rows:
        assert set(r["ms"]) == {"emulated", "native"}
        assert r["ratio"] == pytest.approx(r["ms"]["emulated"] / r["ms"]["native"])
        assert r["match"] >= 0.995, r["name"]


def test_geometry_rows_pair_the_pipelines():
    rows = bench_geometry(repeats=1, rounds=1)
    assert len(rows) == 7
    for r in rows[:-1]:
        assert set(r["ms"]) == {"emulated", "native"}
    assert set(rows[-1]["ms"]) == {"emulated", "immediate"}
