"""Charts draw from benchmark JSON (a small synthetic one here), the Pareto front is right, and the
automatic choice is the cheapest rung meeting the target."""

from __future__ import annotations

import json

import numpy as np

from app.charts import pareto, shading


def test_pareto_front():
    points = [(1.0, 10.0), (2.0, 5.0), (3.0, 7.0), (4.0, 1.0), (0.5, 20.0), (4.0, 0.5)]
    assert pareto.front(points) == [4, 0, 1, 5]


def _document():
    rows = []
    for n in (4, 8, 16, 32):
        error = {m: {"rmse": 64.0 / n * k, "flip": 0.4 / n * k, "silhouette": 1.0, "match": 0.5}
                 for m, k in (("flat", 2.0), ("gouraud", 1.0), ("phong", 0.8))}  # fmt: skip
        ms = {"phong": 0.3 * n, "gouraud": 0.1 * n, "flat": 0.1 * n}
        rows.append({"name": f"sphere n={n}", "kind": "sphere", "n": n, "size": [64, 64], "reference": "gouraud",
                     "ms": ms, "ms_min": ms, "ms_max": ms, "ratio": 3.0, "error": error})  # fmt: skip
    return {"machine": {"renderer": "test"}, "rows": rows}


def test_automatic_choice_meets_target_and_the_cheaper_rung_does_not():
    rows = _document()["rows"]
    n, _ms, error = shading.automatic_choice(rows, "sphere", "gouraud", "rmse", 4.0)
    assert n == 16 and error <= 4.0
    cheaper = dict((k, e) for k, _, e in shading.series(rows, "sphere", "gouraud", "rmse"))[8]
    assert cheaper > 4.0
    assert shading.automatic_choice(rows, "sphere", "flat", "rmse", 0.1) is None


def test_shading_chart_is_written(tmp_path):
    (tmp_path / "bench-shading.json").write_text(json.dumps(_document()))
    made = shading.charts(str(tmp_path / "charts"), None, str(tmp_path))
    assert list(made) == ["shading-sphere"]
    (path,) = made["shading-sphere"]
    assert path.endswith(".png") and (tmp_path / "charts" / "shading-sphere.png").stat().st_size > 10_000


def test_raytrace_chart_skipped_without_its_json(tmp_path):
    from app.charts import raytrace

    made = raytrace.charts(str(tmp_path / "charts"), None, str(tmp_path))
    assert "does not exist" in made["raytrace"]


def test_raytrace_accuracy_chart_finds_the_documented_epsilon_best(core_context):
    from app.charts import raytrace_accuracy

    data = raytrace_accuracy.measure(core_context)
    by_factor = {r["factor"]: r["rmse"] for r in data["epsilon"]}
    assert min(by_factor, key=by_factor.get) == 1.0  # the documented offset beats both neighbours
    assert by_factor[0.0] > 10 * by_factor[1.0]  # ε = 0: acne
    depth = [r["rmse"] for r in data["depth"]]
    assert depth[0] > depth[-1] and depth[-1] < 1.0  # deeper recursion converges on the reference
    assert all(np.isfinite(r["ms"]) and r["ms"] > 0 for r in data["depth"] + data["epsilon"])


def test_lighting_chart_marks_each_row_against_its_target(tmp_path):
    from app.charts import lighting

    def bench_row(name, ours, theirs):
        ms = {"emulated": ours, "native": theirs}
        return {
            "name": name,
            "reference": "native",
            "ms": ms,
            "ms_min": ms,
            "ms_max": ms,
            "ratio": ours / theirs,
        }

    rows = [
        bench_row("glutSolidSphere 64×64", 2.0, 4.0),
        bench_row("glutSolidSphere 64×64, every face drawn", 3.5, 4.0),
        bench_row("immediate quad-strip sphere 32×32", 2.5, 5.0),
        {"name": "shader variants (4)", "reference": "compile", "ms": {"compile": 5.0}, "ratio": 1.0},
    ]
    assert [lighting.target(r["name"]) for r in rows[:3]] == [1.0, None, 0.35]
    texts = [t.get_text() for t in lighting.chart({"rows": rows}).axes[0].texts]
    assert texts == ["0.50 ✓", "0.88", "0.50 ✗ (target ≤ 0.35)"]  # the shader row has no ms to draw
    (tmp_path / "bench-lighting.json").write_text(json.dumps({"rows": rows}))
    made = lighting.charts(str(tmp_path / "charts"), None, str(tmp_path))
    assert (tmp_path / "charts" / "lighting.png").stat().st_size > 10_000 and len(made["lighting"]) == 1
    assert "does not exist" in lighting.charts(str(tmp_path), None, str(tmp_path / "none"))["lighting"]
