"""bench shading at a small size: rows in app/bench/harness.py's schema, emulated = Mesa for flat and Gouraud,
Phong better than Gouraud on the face highlight; the error-driven tessellation choice measured on
real renders meets its target and the next cheaper rung does not; the bench CLI's registry."""

from __future__ import annotations

import pytest

from app.bench.shading import bench_shading, errors_of, render_once
from app.models.lod import slices_for_error
from app.stability import shading_cases as sc


@pytest.fixture(scope="module")
def rows():
    return bench_shading(
        size=(64, 64), kinds=["sphere", "face-highlight"], ladder=(5, 9), repeats=2, warmup=1
    )


def test_rows_follow_the_schema(rows):
    shading_rows = [r for r in rows if "kind" in r]
    assert len(shading_rows) == 4
    for r in shading_rows:
        assert r["reference"] == "gouraud"
        assert set(r["ms"]) == {"phong", "gouraud", "flat", "native gouraud", "native flat"}
        assert r["ratio"] == pytest.approx(r["ms"]["phong"] / r["ms"]["gouraud"])
        for method, error in r["error"].items():
            assert set(error) == {"rmse", "flip", "silhouette", "match"}, method
    shaders = rows[-1]
    assert shaders["variants"] >= 3 and all(v > 0 for v in shaders["compile_ms"].values())


def test_emulated_equals_mesa_and_phong_finds_the_highlight(rows):
    for r in rows:
        if "kind" not in r:
            continue
        for shading in ("flat", "gouraud"):
            assert r["error"][shading]["rmse"] == pytest.approx(
                r["error"][f"native {shading}"]["rmse"], abs=0.05
            )
        if r["kind"] == "face-highlight":
            assert r["error"]["phong"]["rmse"] < 0.5 * r["error"]["gouraud"]["rmse"]


def test_error_driven_tessellation_on_real_renders():
    """Model no more than the scene needs: Gouraud on the face-highlight scene, RMSE target 6."""
    import app

    case = sc.cases()["face-highlight"]
    size = (64, 64)
    reference = sc.analytic(case, size)
    measured = {}
    with app.headless(size) as gl:

        def error(n):
            measured[n] = errors_of(reference, render_once(gl, case, size, "gouraud", n), flip=False)["rmse"]
            return measured[n]

        n = slices_for_error(error, 6.0, ladder=case.ladder)
    assert measured[n] <= 6.0
    cheaper = [k for k in case.ladder if k < n]
    assert cheaper and measured[max(cheaper)] > 6.0


def test_silhouette_choice_on_a_real_render():
    """The outline tolerance choice: at n the rendered outline is within τ of the exact one (binary
    masks resolve a pixel, so 1 px); far fewer slices (n/4) are visibly off."""
    import app
    from app.oracle.metrics import silhouette_error

    case = sc.cases()["sphere"]
    size = (128, 128)
    n = sc.sphere_slices(case, size, 1.0)
    reference = sc.analytic(case, size)
    with app.headless(size) as gl:
        at_n = silhouette_error(reference.mask, sc.mask_of(render_once(gl, case, size, "gouraud", n)))
        coarse = silhouette_error(
            reference.mask, sc.mask_of(render_once(gl, case, size, "gouraud", max(3, n // 4)))
        )
    assert at_n <= 1.0 < coarse


def test_bench_registry_reports_missing_suites_in_one_line(capsys, tmp_path, monkeypatch):
    import argparse

    from app.bench import suites
    from app.cli.commands import bench

    monkeypatch.setitem(suites.SUITES, "absent", "app.no_such_suite_module:bench_absent")
    with pytest.raises(suites.Unavailable, match="does not exist yet"):
        suites.load("absent")
    assert bench.run(argparse.Namespace(suite="absent", output=str(tmp_path))) == 1
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and "absent" in out and "Traceback" not in out


@pytest.mark.parametrize("fixed_function", ["emulated", "native"])
def test_sphere_tessellation_reads_the_current_gl_state(fixed_function):
    """What a scene calls in display(): the same answer as slices_for_sphere on the case's own
    matrices, on both pipelines, and a glScale of 2 asks for what a sphere twice as large needs."""
    import app
    from app.models.lod import slices_for_sphere, sphere_tessellation

    case = sc.cases()["sphere"]
    size = (128, 128)
    with app.headless(size, fixed_function=fixed_function) as gl:
        sc.setup(gl, case, size, "gouraud")
        got = sphere_tessellation(gl, 1.0, 0.5)
        gl.glScaled(2.0, 2.0, 2.0)
        scaled = sphere_tessellation(gl, 1.0, 0.5)
    centre = case.modelview @ [0.0, 0.0, 0.0, 1.0]
    assert got == slices_for_sphere(centre[:3], 1.0, case.projection(size), (0, 0, *size), 0.5)
    assert scaled == slices_for_sphere(centre[:3], 2.0, case.projection(size), (0, 0, *size), 0.5)
    assert scaled[0] > got[0]
