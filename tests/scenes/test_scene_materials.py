"""materials (lecture pages 96, 92): the table's spheres, and a red object under blue light is black."""

from __future__ import annotations

import numpy as np
import pytest

from app.models import materials
from app.scene.headless import render_scene
from scenes.materials_scene import MaterialsScene, values_text


def sphere_pixels(scene: MaterialsScene, image: np.ndarray, name: str) -> np.ndarray:
    """The pixels of the disc `name`'s sphere covers (radius 1 at distance 4.2, fov 30 across)."""
    width, height = scene.size
    names = [label for label, _m, _v in scene.entries()]
    x, y, w, h = scene.sphere_viewports(width, height)[names.index(name)]
    cx, cy = x + w / 2, y + h / 2
    radius = 0.9 * min(w, h) / 2 * np.tan(np.arcsin(1 / 4.2)) / np.tan(np.radians(15))
    rows, columns = np.mgrid[0:height, 0:width]
    inside = (columns + 0.5 - cx) ** 2 + (height - rows - 0.5 - cy) ** 2 < radius**2
    return image[inside][:, :3].astype(int)


@pytest.fixture(scope="module")
def white_and_blue():
    white, blue = MaterialsScene(), MaterialsScene(light_color=(0.0, 0.0, 1.0))
    return (white, render_scene(white)), (blue, render_scene(blue))


@pytest.mark.parametrize("name", ["red_plastic", "ruby"])
def test_red_object_under_blue_light_is_black(white_and_blue, name):
    (white, white_image), (blue, blue_image) = white_and_blue
    lit = sphere_pixels(white, white_image, name)
    assert lit[:, 0].mean() > 3 * lit[:, 2].mean()  # red under white light
    dark = sphere_pixels(blue, blue_image, name)
    assert dark[:, 0].max() == 0 and dark[:, 1].max() == 0  # no red, no green to reflect
    assert np.median(dark[:, 2]) < 25  # and hardly any blue: black, but for a blue highlight


def test_white_object_takes_the_light_colour(white_and_blue):
    (_white, _image), (blue, blue_image) = white_and_blue
    pixels = sphere_pixels(blue, blue_image, "white_plastic")
    assert pixels[:, 2].mean() > 60 and pixels[:, 0].max() == 0


def test_every_table_material_is_drawn():
    scene = MaterialsScene()
    assert [label for label, _m, _v in scene.entries()] == list(materials.MATERIALS)


def test_lecture_view_prints_the_lectures_values():
    scene = MaterialsScene(material="lecture")
    labels = [label for label, _m, _v in scene.entries()]
    assert labels == ["Silver (silver)", "Koppar (copper)", "Guld (gold)", "Mässing (brass)"]
    copper = values_text(materials.LECTURE_MATERIALS["copper"])
    assert (
        copper.splitlines()
        == [
            "k_a 0.19225 0.0735 0.0225",  # the lecture's printed red (a typo for 0.19125, see app.models.materials)
            "k_d 0.7038 0.27048 0.0828",
            "k_s 0.256777 0.137622 0.086014",
            "n   12.8",
        ]
    )
