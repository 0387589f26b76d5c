"""Each stability row (rows 1–13 of app/stability/__init__.py's catalogue) as a test: the method fails the way the lecture says, the
program stays finite, and — for a few rows — a deliberately broken variant shows the metric catches it."""

from __future__ import annotations

import numpy as np
import pytest

from app.stability import (
    arcball,
    hidden_faces,
    lighting_edges,
    normals,
    projection,
    raster,
    raytrace,
    shading,
)


def check(row: dict) -> None:
    assert row["finite"], f"row {row['row']} produced NaN or inf: {row['measured']}"
    assert row["ok"], (
        f"row {row['row']} {row['method']} / {row['case']}: {row['measured']} (expected {row['expected']})"
    )


def test_row1_gouraud_misses_the_highlight_inside_a_face_phong_shows_it():
    check(shading.highlight_row())


def test_row1_broken_phong_is_caught():
    """A 'Phong' that is really Gouraud (the per-fragment path silently dropped) must fail the row."""

    def broken(case, shading_name, n):
        return shading.render(case, "gouraud", n)

    row = shading.highlight_row(render_fn=broken)
    assert not row["ok"]
    assert row["peaks"]["phong"] == row["peaks"]["gouraud"] < row["peaks"]["reference"] - 60


def test_row2_flat_facets_a_smooth_sphere_and_its_error_falls_with_n():
    row = shading.faceting_row()
    check(row)
    assert row["flat_rmse"][0] > 2 * row["flat_rmse"][-1]


def test_row2_metric_sees_no_steps_in_the_exact_image():
    from app.stability import shading_cases as sc

    exact = sc.analytic(sc.cases()["sphere"], (128, 128))
    assert shading.interior_jump(exact.image, exact.mask) < 25


def test_row3_scaled_normals_wrong_without_normalize_exactly_as_mesa():
    check(normals.scale_row())


def test_row4_gl_belys_combinations_match_mesa():
    row = normals.belys_row()
    check(row)
    assert row["colours"]["two-sided cw n−z"][2] > 150  # the blue back, lit through its negated normal


def test_row5_shininess_0_and_128_gate_the_dark_side():
    check(lighting_edges.shininess_row())


def test_row5_metric_catches_an_ungated_specular():
    """0⁰ = 1 without the n·L gate lights the dark side with the full specular colour: the excess
    metric must see that (a synthetic broken image built from the exact one)."""
    case = lighting_edges.shininess_case(0.0)
    exact = lighting_edges.sc.analytic(case, lighting_edges.SIZE)
    broken = exact.image.copy()
    broken[exact.mask, :3] = np.minimum(broken[exact.mask, :3].astype(int) + 178, 255)
    assert lighting_edges.dark_side_excess(broken, exact) > 100
    assert lighting_edges.dark_side_excess(exact.image, exact) == 0


def test_row6_spot_cone_with_a_directional_light_is_all_or_nothing():
    check(lighting_edges.spot_row())


def test_row7_raster_position_outside_draws_nothing_window_pos_draws():
    check(raster.raster_outside_row())


def test_row8_alignment_4_skews_a_50_pixel_rgb_row():
    check(raster.alignment_row())


def test_row9_gl_byte_readback_pinned():
    row = raster.byte_row()
    check(row)
    assert row["bytes"] == [0, 32, 64, 95, 127]  # Mesa's (s − 1)/2 rounding of the stored 8 bits


def test_row10_unproject_error_grows_as_znear_shrinks():
    row = projection.unproject_row()
    check(row)
    assert "singular" in row["zero_near"]


def test_row11_off_axis_sphere_aspect_is_one_over_cos_theta():
    check(projection.wide_fov_row())


def test_row11_metric_catches_a_squashed_outline():
    mask = np.zeros((40, 40), bool)
    mask[10:20, 5:30] = True
    assert projection.outline_aspect(mask) == pytest.approx(2.5)


def test_row12_arcball_rows():
    rows = arcball.rows()
    assert len(rows) >= 9
    for row in rows:
        check(row)


def test_row13_ray_tracer_rows():
    rows = raytrace.rows()
    assert len(rows) == 4
    for row in rows:
        check(row)


def test_row13_metric_catches_the_textbook_far_sphere():
    far = raytrace.far_sphere((1e9,))["1e+09"]
    assert far["textbook"] > 1e-3 > 1e-6 > far["tracer"]


def test_report_table_escapes_cells():
    import importlib

    from app.stability import FAMILIES, markdown

    assert all(callable(importlib.import_module(family).rows) for family in FAMILIES)
    rows = [
        {
            "row": 1,
            "method": "m",
            "case": "c|d",
            "fails": "f",
            "expected": "e",
            "measured": "x",
            "verdict": "ok",
        },
    ]
    assert "c\\|d" in markdown(rows)


def test_row14_hidden_faces_left_out_only_where_provably_hidden():
    row = hidden_faces.hidden_faces_row()
    check(row)
    assert 0.4 < row["left_out"]["ordinary view"] < 0.7


def test_row14_a_method_that_always_leaves_faces_out_is_caught(monkeypatch):
    """Were the margin gone, the hard cases would lose faces and their pictures change: the row fails."""
    from app.gl import hidden_faces as method

    monkeypatch.setattr(method, "DEPTH_MARGIN", -1.0)
    row = hidden_faces.hidden_faces_row()
    assert not row["ok"]
    assert not all(row["identical"].values())
