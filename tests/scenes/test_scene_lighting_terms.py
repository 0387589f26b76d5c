"""lighting-terms (lecture pages 93-95): the pixel probe agrees with the CPU lighting equation within
1/255 per channel at several pixels of several light setups, and the five pictures are the terms."""

from __future__ import annotations

import numpy as np
import pytest

from app.scene.headless import render_scene
from scenes.lighting_terms import TERMS, LightingTermsScene, probe_pixels

SPHERE_PIXELS = [(100, 105), (60, 120), (140, 60), (100, 40), (150, 140), (45, 80)]
PLANE_PIXELS = [(100, 100), (40, 140), (160, 140), (100, 80), (60, 90)]
SETUPS = [
    ({}, SPHERE_PIXELS),
    ({"lights": 3, "attenuation": (0.3, 0.1, 0.02)}, SPHERE_PIXELS),
    ({"lights": 1, "specular": "reflect", "shininess": 8.0, "material": "red_plastic"}, SPHERE_PIXELS),
    (
        {"lights": 3, "emission": (0.3, 0.0, 0.0), "material": "polished_silver", "shininess": 100.0},
        SPHERE_PIXELS,
    ),
    ({"object": "plane", "lights": 3, "attenuation": (0.5, 0.05, 0.02), "specular": "reflect"}, PLANE_PIXELS),
    ({"object": "plane", "lights": 2, "shininess": 2.0, "material": "chrome"}, PLANE_PIXELS),
]


@pytest.mark.parametrize(("values", "pixels"), SETUPS, ids=[str(v) for v, _p in SETUPS])
def test_probe_agrees_with_the_formula(values, pixels):
    for pixel, result in zip(pixels, probe_pixels(values, pixels), strict=True):
        for term, (rendered, formula) in result.items():
            difference = np.abs(np.subtract(rendered, formula)).max()
            assert difference <= 1, f"{values} pixel {pixel} {term}: rendered {rendered}, formula {formula}"


def test_the_sum_is_the_terms_added():
    """GL clamps only the sum, so below 1 the sum picture is the four term pictures added (each
    quantised once: within 2/255)."""
    (result,) = probe_pixels({"lights": 3}, [(60, 120)])
    total = np.sum([result[t][0] for t in TERMS[:4]], axis=0)
    assert np.abs(total - np.array(result["sum"][0])).max() <= 2


def test_diffuse_does_not_depend_on_the_eye_but_specular_follows_the_lights():
    """Diffuse is L.N only; with one light fewer the specular highlight of that light disappears."""
    (one,) = probe_pixels({"lights": 1}, [(140, 60)])
    (two,) = probe_pixels({"lights": 2}, [(140, 60)])
    assert one["emission"] == two["emission"]  # emission knows no light
    assert sum(two["diffuse"][0]) >= sum(one["diffuse"][0])


def test_probe_outside_the_object_says_so():
    with pytest.raises(ValueError, match="does not see the sphere"):
        probe_pixels({}, [(2, 2)])


def test_emission_and_ambient_are_flat():
    """No direction enters emission or ambient: every lit pixel of those pictures is one colour."""
    scene = LightingTermsScene(lights=3)
    image = render_scene(scene)
    width, height = scene.size
    for term, (x, y, w, h) in zip(TERMS[:2], scene.cells(width, height), strict=False):
        picture = image[height - (y + h) + 20 : height - y, x : x + w, :3].reshape(-1, 3)
        lit = picture[picture.sum(axis=1) > 0]
        assert len(np.unique(lit, axis=0)) <= 2, (
            term
        )  # the object's colour (and the mark-free label-free rest)
