"""Beyond GL: per-fragment Phong shading and the lecture's (R·V)^n specular, checked against the
analytic lit sphere (exact point and normal per pixel, app/oracle/lighting_model.py's float64 equation).

Native Mesa has neither, so the reference is the mathematics itself."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.oracle import lighting_model as lm
from app.oracle.lighting_model import apply_light
from tests.lighting_harness import sphere

SIZE = 64
HALF = 1.25  # glOrtho half-width; the unit sphere sits at eye z = -5
LIGHTS = [
    lm.Light(diffuse=(0.9, 0.9, 0.8, 1), specular=(1, 1, 1, 1), position=(0.6, 0.8, 1.0, 0.0)),
    lm.Light(diffuse=(0.3, 0.3, 0.6, 1), specular=(0.5, 0.5, 1, 1), position=(-2.0, -1.0, -2.0, 1.0)),
]
MATERIAL = lm.gl_default_material()
MATERIAL.ambient, MATERIAL.diffuse = (0.1, 0.1, 0.1, 1.0), (0.6, 0.3, 0.2, 1.0)
MATERIAL.specular, MATERIAL.shininess = (0.8, 0.8, 0.8, 1.0), 40.0


def render(shade_model, specular_form: str, local_viewer: bool) -> np.ndarray:
    with app.headless((SIZE, SIZE)) as gl:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-HALF, HALF, -HALF, HALF, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_LIGHTING)
        for i, light in enumerate(LIGHTS):
            gl.glEnable(gl.GL_LIGHT0 + i)
            apply_light(gl, i, light)  # eye space: identity modelview
        for pname in ("ambient", "diffuse", "specular"):
            gl.glMaterialfv(gl.GL_FRONT, getattr(gl, f"GL_{pname.upper()}"), getattr(MATERIAL, pname))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, MATERIAL.shininess)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
        forms = {"half": gl.SPECULAR_HALF_VECTOR, "reflect": gl.SPECULAR_REFLECT}
        gl.glLightModeli(gl.LIGHT_MODEL_SPECULAR, forms[specular_form])
        gl.glShadeModel(shade_model(gl))
        gl.glTranslatef(0.0, 0.0, -5.0)
        sphere(gl, 1.0, 96, 64)
        image = gl.read_image()
        assert gl.glGetError() == 0
        return image


def reference(specular_form: str, local_viewer: bool):
    """The exact sphere's colour at every pixel centre, and the mask of pixels well inside it."""
    centres = (np.arange(SIZE) + 0.5) / SIZE * 2 * HALF - HALF
    x, y = np.meshgrid(centres, centres[::-1])
    r2 = x * x + y * y
    inside = r2 < 0.9**2  # away from the polygonal silhouette
    z = np.sqrt(np.clip(1.0 - r2, 0.0, None))
    normals = np.stack([x, y, z], axis=-1)[inside]
    points = normals + np.array([0.0, 0.0, -5.0])
    model = lm.LightModel(local_viewer=local_viewer, specular_form=specular_form)
    colour = lm.evaluate(points, normals, LIGHTS, MATERIAL, model).color
    return lm.quantize(colour)[:, :3].astype(int), inside


@pytest.mark.parametrize("specular_form", ["half", "reflect"])
@pytest.mark.parametrize("local_viewer", [False, True])
def test_phong_shading_matches_the_analytic_sphere(specular_form, local_viewer):
    expected, inside = reference(specular_form, local_viewer)
    phong = render(lambda gl: gl.PHONG, specular_form, local_viewer)[inside][:, :3].astype(int)
    error = np.abs(phong - expected).max(axis=-1)
    assert (error <= 2).mean() >= 0.99, f"{(error <= 2).mean():.4f} within 2/255, max {error.max()}"


def test_phong_beats_gouraud_on_the_highlight():
    """Lecture p. 97: Gouraud misses highlights that fall between vertices; Phong does not."""
    expected, inside = reference("reflect", False)
    errors = {}
    for name, mode in (("phong", lambda gl: gl.PHONG), ("gouraud", lambda gl: gl.GL_SMOOTH)):
        image = render(mode, "reflect", False)[inside][:, :3].astype(int)
        errors[name] = np.abs(image - expected).max()
    assert errors["phong"] < errors["gouraud"]


def test_reflect_differs_from_half_vector():
    """(R·V)^n and (N·H)^n with the same n: the R·V highlight is smaller (about n/4 equivalence)."""
    half = render(lambda gl: gl.PHONG, "half", False).astype(int)
    reflect = render(lambda gl: gl.PHONG, "reflect", False).astype(int)
    assert (np.abs(half - reflect).max(axis=-1) > 10).sum() > 20
