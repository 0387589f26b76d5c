"""bench lighting at a tiny size: every row in app/bench/harness.py's schema, emulated against native, and the
shader row with the variants' compile times (a smoke test; benchmarks are not tests)."""

from __future__ import annotations

import pytest

from app.bench.lighting import bench_lighting


def test_rows_follow_the_schema(xvfb):
    rows = bench_lighting(size=(16, 16), repeats=2, warmup=1, cold=False)
    scene_rows, shaders = rows[:-1], rows[-1]
    assert [r["name"] for r in scene_rows] == [
        "glutSolidSphere 64×64",
        "glutSolidSphere 64×64, every face drawn",
        "immediate quad-strip sphere 32×32",
        "the same sphere from a display list",
        "immediate quad-strip sphere 32×32, 64 px",
        "1 light, 9 spheres",
        "3 lights, 9 spheres",
        "8 lights, 9 spheres",
        "1 light, 9 spheres, every face drawn",
        "1 light, 9 fogged spheres (GL_EXP2)",
        "1 light, 9 blended spheres",
    ]
    for r in scene_rows:
        assert r["reference"] == "native"
        assert set(r["ms"]) == set(r["ms_min"]) == set(r["ms_max"]) == {"emulated", "native"}
        assert r["ratio"] == pytest.approx(r["ms"]["emulated"] / r["ms"]["native"])
        assert r["variants"] >= 1
    assert shaders["variants"] == len(shaders["compile_ms"]) >= 3
    assert all(ms > 0 for ms in shaders["compile_ms"].values())
