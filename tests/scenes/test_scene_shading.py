"""shading (lecture pages 97-98): Gouraud misses the highlight in the middle of a face, Phong catches it
(checked against the CPU lighting equation); one normal per polygon makes flat and Gouraud equal."""

from __future__ import annotations

import numpy as np
import pytest

from app.models import materials
from app.oracle import lighting_model
from app.scene.headless import render_scene
from scenes.shading import DISTANCE, Shading


def cell(scene: Shading, image: np.ndarray, model: str, obj: str, inset: int = 0) -> np.ndarray:
    width, height = scene.size
    x, y, w, h = scene.cells(width, height)[(model, obj)]
    return image[height - (y + h) + inset : height - y - inset, x + inset : x + w - inset, :3].astype(int)


def centre(scene: Shading, image: np.ndarray, model: str, obj: str) -> np.ndarray:
    pixels = cell(scene, image, model, obj)
    return pixels[pixels.shape[0] // 2, pixels.shape[1] // 2]


@pytest.fixture(scope="module")
def default():
    scene = Shading()
    return scene, render_scene(scene)


def expected_quad_centre(specular_form: str = "half") -> np.ndarray:
    """The lighting equation at the quad's middle: eye-space point (0, 0, -3.6), normal +z, the light
    at the eye, local viewer, the scene's material with shininess 60 (polygon centre = pixel centre
    up to half a pixel, which moves this value by far less than 1/255)."""
    m = materials.MATERIALS["polished_copper"]
    material = materials.Material(m.name, m.ambient, m.diffuse, m.specular, m.emission, 60.0)
    light = lighting_model.Light.gl_default(0, position=(0.0, 0.0, 0.0, 1.0))
    model = lighting_model.LightModel(local_viewer=True, specular_form=specular_form)
    terms = lighting_model.evaluate([(0.0, 0.0, -DISTANCE)], [(0.0, 0.0, 1.0)], [light], material, model)
    return lighting_model.quantize(terms.color)[0, :3].astype(int)


def test_phong_catches_the_highlight_in_the_quads_middle(default):
    scene, image = default
    phong = centre(scene, image, "phong", "quad")
    assert np.abs(phong - expected_quad_centre()).max() <= 2
    gouraud = centre(scene, image, "gouraud", "quad")
    assert phong[0] - gouraud[0] > 80  # no corner sees the highlight, so Gouraud has none


def test_one_normal_per_polygon_gives_flat_equal_to_gouraud(default):
    scene, image = default
    flat, gouraud = cell(scene, image, "flat", "quad"), cell(scene, image, "gouraud", "quad")
    assert np.abs(flat - gouraud).max() <= 1


def test_flat_sphere_is_faceted_and_gouraud_is_not(default):
    """Neighbouring pixels: flat shading has long runs of equal colour, Gouraud varies everywhere."""
    scene, image = default

    def distinct(model):
        return len(np.unique(cell(scene, image, model, "sphere", inset=20).reshape(-1, 3), axis=0))

    assert distinct("flat") * 10 < distinct("gouraud")


def test_reflect_form_is_the_lectures_formula():
    scene = Shading(specular="reflect")
    image = render_scene(scene)
    phong = centre(scene, image, "phong", "quad")
    assert np.abs(phong - expected_quad_centre("reflect")).max() <= 2
    # Where L = V (light at the eye) R.V = cos 2θ falls off faster than N.H = cos θ: a smaller highlight.
    half_scene = Shading()
    half = cell(half_scene, render_scene(half_scene), "phong", "sphere").sum()
    assert cell(scene, image, "phong", "sphere").sum() < half


def test_native_draws_only_what_gl_has():
    defaults = {k: p.default for k, p in Shading.params.items()}
    assert not Shading.native_can_draw(defaults)
    assert Shading.native_can_draw({**defaults, "models": "gl"})
    assert not Shading.native_can_draw({**defaults, "models": "gl", "specular": "reflect"})
