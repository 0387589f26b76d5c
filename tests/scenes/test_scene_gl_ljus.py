"""gl-anim and gl-ljus (lecture page 101): why the left sphere looks like an ellipsoid, measured.

The figures in gl-ljus's docstring are what `outline_aspects()` measures (not typed in); the left
sphere's visible outline is tall at short distances and round at long ones while its whole outline
stays round; the rendered pictures agree with the ray cast; the animation is the turn it claims."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from app.models import sphere_outline
from app.scene.headless import render_scene
from scenes import gl_ljus
from scenes.gl_anim import RADIUS, SPHERE_COLOURS, GlAnim
from scenes.gl_ljus import GlLjus, aspect_table, outline_aspects


@pytest.fixture(scope="module")
def aspects():
    return outline_aspects()


def test_docstring_table_is_the_measured_one(aspects):
    assert aspect_table(aspects) in gl_ljus.__doc__, "run `python -m app docs --tables` to rewrite it"


def test_docs_table_is_the_measured_one(aspects):
    docs = (Path(gl_ljus.__file__).parents[1] / "docs" / "scenes.md").read_text()
    assert aspect_table(aspects) in docs, "run `python -m app docs --tables` to rewrite it"


def test_tall_when_close_round_when_far(aspects):
    visible = [row["visible"] for row in aspects]
    assert [row["distance"] for row in aspects] == [2.0, 4.0, 8.0, 16.0, 32.0]
    assert visible[0] < 0.6  # at 2 radii the left sphere looks like a tall ellipse
    assert all(a < b for a, b in zip(visible, visible[1:], strict=False))  # rounder with distance
    assert visible[-1] == pytest.approx(1.0, abs=0.01)
    # Perspective alone is not the cause: the whole outline stays round within 1.5 % at every distance.
    assert all(abs(row["whole"] - 1.0) < 0.015 for row in aspects)
    assert aspects[0]["visible_area"] < 0.5 and aspects[-1]["visible_area"] > 0.999


def left_mask(image: np.ndarray, scene: GlAnim) -> np.ndarray:
    """Pixels of the main view in the left sphere's (unlit, flat) colour."""
    _x, _y, w, _h = scene.viewports()[0]
    colour = np.floor(np.array(SPHERE_COLOURS[0]) * 255 + 0.5)
    return np.all(np.abs(image[:, :w, :3].astype(int) - colour) <= 1, axis=-1)


@pytest.mark.parametrize("distance", [2.0, 8.0])
def test_rendered_outline_is_the_ray_cast_one(distance):
    """The tessellated, rasterised spheres (as fine as the 0.5 px tolerance asks) against exact ones."""
    scene = GlAnim(distance=distance)
    mask = left_mask(render_scene(scene), scene)
    _x, _y, w, h = scene.viewports()[0]
    cast = sphere_outline.ray_cast(scene.eye_centres(0.0), RADIUS, scene.fovy(w / h), (w, h)) == 0
    assert sphere_outline.outline_aspect(mask) == pytest.approx(sphere_outline.outline_aspect(cast), abs=0.02)
    assert mask.sum() == pytest.approx(cast.sum(), rel=0.02)


def test_lit_left_sphere_has_the_measured_outline():
    """gl-ljus: the copper sphere (red above blue, where silver and the background are not)."""
    scene = GlLjus(distance=4.0)
    image = render_scene(scene).astype(int)
    _x, _y, w, h = scene.viewports()[0]
    mask = image[:, :w, 0] > image[:, :w, 2] + 2  # copper keeps R > B even where only ambient
    cast = sphere_outline.ray_cast(scene.eye_centres(0.0), RADIUS, scene.fovy(w / h), (w, h)) == 0
    assert sphere_outline.outline_aspect(mask) == pytest.approx(sphere_outline.outline_aspect(cast), abs=0.03)


def test_animation_is_a_turn_of_the_pair():
    """--time T turns the pair by 360 T / period degrees: half a period is the fixed 180° turn."""
    turning = GlAnim(period=8.0)
    assert np.array_equal(render_scene(turning, time=4.0), render_scene(GlAnim(angle=180.0)))
    # Turned half round, the left sphere is the nearer one and nothing hides it.
    scene = GlAnim(angle=180.0)
    _x, _y, w, h = scene.viewports()[0]
    which = sphere_outline.ray_cast(scene.eye_centres(180.0), RADIUS, scene.fovy(w / h), (w, h))
    whole = sphere_outline.ray_cast(scene.eye_centres(180.0)[:1], RADIUS, scene.fovy(w / h), (w, h))
    assert (which == 0).sum() == (whole == 0).sum()


def test_tangent_points_touch_the_circle_at_right_angles():
    eye, centre = np.array([0.3, 5.0]), np.array([-1.0, -1.0])
    for touch in sphere_outline.tangent_points(eye, centre, 1.0):
        assert np.linalg.norm(touch - centre) == pytest.approx(1.0)
        assert np.dot(touch - centre, touch - eye) == pytest.approx(0.0, abs=1e-12)


def test_fitted_fov_holds_both_outlines():
    scene = GlAnim(distance=2.0)
    tx, ty = sphere_outline.image_extent(scene.eye_centres(0.0), RADIUS)
    fovy = scene.fovy(1.0)
    assert math.tan(math.radians(fovy) / 2) == pytest.approx(max(tx, ty) * 1.08)


def test_readme_table_is_the_measured_one(aspects):
    readme = (Path(gl_ljus.__file__).parents[1] / "README.md").read_text()
    assert aspect_table(aspects) in readme, "run `python -m app docs --tables` to rewrite it"


def test_tessellation_follows_the_tolerance_not_a_fixed_count():
    # "Model no more than a scene needs": a looser tolerance draws coarser spheres, visibly so at
    # 4 px, and the default 0.5 px keeps the outline within a pixel of the exact one.
    scene = GlAnim(distance=4.0)
    _x, _y, w, h = scene.viewports()[0]
    cast = sphere_outline.ray_cast(scene.eye_centres(0.0), RADIUS, scene.fovy(w / h), (w, h)) == 0
    fine = left_mask(render_scene(GlAnim(distance=4.0, tolerance=0.5)), scene)
    coarse = left_mask(render_scene(GlAnim(distance=4.0, tolerance=4.0)), scene)
    assert np.sum(fine != cast) < np.sum(coarse != cast)
    assert np.sum(fine != cast) / cast.sum() < 0.02
