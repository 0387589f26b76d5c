"""Tessellation from an error target: each choice meets its target and the next cheaper one does not."""

from __future__ import annotations

import math

import pytest

from app.gl.glu import perspective
from app.gl.transforms import ortho
from app.models.lod import (
    SLICE_LADDER,
    projected_radius_px,
    sagitta_px,
    slices_for_error,
    slices_for_silhouette,
    slices_for_sphere,
    sphere_outline_bound_px,
    stacks_for_slices,
)


def test_hand_computed_slice_count():
    # r = 100 px, τ = 0.5 px: cos(π/n) ≥ 0.995 → π/n ≤ 0.10004 → n ≥ 31.4
    assert slices_for_silhouette(100, 0.5) == 32
    assert slices_for_silhouette(0, 0.5) == 3
    assert slices_for_silhouette(0.4, 0.5) == 3


@pytest.mark.parametrize("radius", [1.0, 7.3, 50.0, 100.0, 255.5, 1000.0, 4096.0])
@pytest.mark.parametrize("tolerance", [0.05, 0.25, 0.5, 1.0, 2.0])
def test_silhouette_choice_meets_target_and_one_fewer_does_not(radius, tolerance):
    n = slices_for_silhouette(radius, tolerance)
    assert n >= 3
    assert sagitta_px(radius, n) <= tolerance
    if n > 3:
        assert sagitta_px(radius, n - 1) > tolerance


def test_bad_tolerance_is_a_clear_error():
    with pytest.raises(ValueError, match="tolerance_px"):
        slices_for_silhouette(10, 0)
    with pytest.raises(ValueError, match="inside the sphere"):
        slices_for_silhouette(math.inf, 0.5)


def test_projected_radius_on_axis_perspective():
    projection = perspective(90, 1.0, 0.1, 100)
    radius = projected_radius_px((0, 0, -10), 1.0, projection, (0, 0, 100, 100))
    # The cone from the eye has tan α = 1 / √99; f = 1 maps it to NDC, ×50 to pixels.
    assert radius == pytest.approx(50 / math.sqrt(99), rel=1e-4)


def test_projected_radius_off_axis_is_the_longer_semi_axis():
    projection = perspective(90, 1.0, 0.1, 100)
    theta = math.radians(30)
    centre = (10 * math.sin(theta), 0, -10 * math.cos(theta))
    radius = projected_radius_px(centre, 1.0, projection, (0, 0, 100, 100))
    alpha = math.asin(0.1)
    expected = 50 * (math.tan(theta + alpha) - math.tan(theta - alpha)) / 2
    assert radius == pytest.approx(expected, rel=1e-4)
    on_axis = projected_radius_px((0, 0, -10), 1.0, projection, (0, 0, 100, 100))
    assert radius / on_axis == pytest.approx(1 / math.cos(theta) ** 2, rel=0.02)


def test_projected_radius_orthographic_and_degenerate():
    projection = ortho(-2, 2, -2, 2, -10, 10)
    assert projected_radius_px((1, 0.5, -3), 1.0, projection, (0, 0, 128, 128)) == pytest.approx(32, rel=1e-4)
    perspective_matrix = perspective(60, 1.0, 0.1, 100)
    assert projected_radius_px((0, 0, -0.5), 1.0, perspective_matrix, (0, 0, 64, 64)) == math.inf
    assert projected_radius_px((0, 0, 5), 1.0, perspective_matrix, (0, 0, 64, 64)) == 0.0


def test_sphere_choice_meets_tolerance_on_screen():
    projection = perspective(40, 1.0, 1, 50)
    for tolerance in (0.1, 0.25, 0.5, 1.0, 3.0):
        slices, stacks = slices_for_sphere((0, 0, -5), 1.0, projection, (0, 0, 512, 512), tolerance)
        radius = projected_radius_px((0, 0, -5), 1.0, projection, (0, 0, 512, 512))
        assert sphere_outline_bound_px(radius, slices, stacks) <= tolerance
        assert sphere_outline_bound_px(radius, slices - 1, stacks_for_slices(slices - 1)) > tolerance
        assert stacks == stacks_for_slices(slices) == math.ceil(slices / 2)
        assert slices >= slices_for_silhouette(radius, tolerance)


def test_error_driven_choice_is_the_cheapest_rung_that_meets_the_target():
    measured = []

    def error(n):  # a flat-shading-like error that falls as 1/n²
        measured.append(n)
        return 40.0 / n**2

    n = slices_for_error(error, target=0.02)
    assert error(n) <= 0.02
    cheaper = max(rung for rung in SLICE_LADDER if rung < n)
    assert error(cheaper) > 0.02
    assert measured[: SLICE_LADDER.index(n) + 1] == list(SLICE_LADDER[: SLICE_LADDER.index(n) + 1])
    with pytest.raises(ValueError, match="best"):
        slices_for_error(error, target=1e-9)
