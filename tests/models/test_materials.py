"""Materials: the lecture's printed values (page 96), the published table, and `apply` on native GL."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.models import materials

# The lecture's table as printed on page 96: (k_a, k_d, k_s) per R, G, B, and n. Silver has one row,
# meaning the same value for R, G and B.
LECTURE_PRINT = {
    "silver": ((0.19225,) * 3, (0.50754,) * 3, (0.508273,) * 3, 51.2),
    "copper": ((0.19225, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828), (0.256777, 0.137622, 0.086014), 12.8),
    "gold": ((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 51.2),
    "brass": (
        (0.329412, 0.223529, 0.027451),
        (0.780392, 0.568627, 0.113725),
        (0.992157, 0.941176, 0.807843),
        27.8974,
    ),
}


def native(size):
    """Mesa's own fixed-function pipeline, the oracle."""
    return app.headless(size, fixed_function="native")


STANDARD_NAMES = (
    "emerald jade obsidian pearl ruby turquoise brass bronze chrome copper gold silver "
    "black_plastic cyan_plastic green_plastic red_plastic white_plastic yellow_plastic "
    "black_rubber cyan_rubber green_rubber red_rubber white_rubber yellow_rubber"
).split()


@pytest.mark.parametrize("name", sorted(LECTURE_PRINT))
def test_lecture_materials_are_the_lecture_print(name):
    ambient, diffuse, specular, shininess = LECTURE_PRINT[name]
    material = materials.LECTURE_MATERIALS[name]
    assert material.ambient[:3] == pytest.approx(ambient, abs=1e-12)
    assert material.diffuse[:3] == pytest.approx(diffuse, abs=1e-12)
    assert material.specular[:3] == pytest.approx(specular, abs=1e-12)
    assert material.shininess == pytest.approx(shininess, abs=1e-4)


@pytest.mark.parametrize("name", sorted(LECTURE_PRINT))
def test_lecture_and_published_differ_only_in_coppers_ambient_red(name):
    lecture, published = materials.LECTURE_MATERIALS[name], materials.MATERIALS[name]
    fields = ("ambient", "diffuse", "specular", "emission")
    differing = [
        (field, i)
        for field in fields
        for i in range(4)
        if abs(getattr(lecture, field)[i] - getattr(published, field)[i]) > 1e-9
    ]
    assert differing == ([("ambient", 0)] if name == "copper" else [])
    assert lecture.shininess == pytest.approx(published.shininess, abs=1e-4)


def test_published_table_is_complete_and_in_gl_units():
    for name in STANDARD_NAMES:
        material = materials.MATERIALS[name]
        assert material.name == name
        for field in (material.ambient, material.diffuse, material.specular, material.emission):
            assert len(field) == 4 and all(0.0 <= c <= 1.0 for c in field)
        assert 0.0 < material.shininess <= 128.0
    # Spot checks of the published values (shininess fraction × 128).
    assert materials.MATERIALS["copper"].ambient[:3] == (0.19125, 0.0735, 0.0225)
    assert materials.MATERIALS["chrome"].shininess == pytest.approx(76.8)
    assert materials.MATERIALS["pearl"].shininess == pytest.approx(11.264)
    assert materials.MATERIALS["black_rubber"].shininess == pytest.approx(10.0)


@pytest.mark.parametrize("face_name", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
def test_apply_sets_native_material_state(face_name):
    ruby = materials.MATERIALS["ruby"]
    with native((8, 8)) as gl:
        face = getattr(gl, face_name)
        materials.apply(gl, ruby, face)
        read_faces = {"GL_FRONT": [gl.GL_FRONT], "GL_BACK": [gl.GL_BACK]}.get(
            face_name, [gl.GL_FRONT, gl.GL_BACK]
        )
        for read_face in read_faces:
            for pname, value in (
                (gl.GL_AMBIENT, ruby.ambient),
                (gl.GL_DIFFUSE, ruby.diffuse),
                (gl.GL_SPECULAR, ruby.specular),
                (gl.GL_EMISSION, ruby.emission),
            ):
                np.testing.assert_allclose(gl.glGetMaterialfv(read_face, pname), value, atol=1e-6)
            assert float(np.ravel(gl.glGetMaterialfv(read_face, gl.GL_SHININESS))[0]) == pytest.approx(76.8)
        untouched = {gl.GL_FRONT: gl.GL_BACK, gl.GL_BACK: gl.GL_FRONT}.get(face)
        if untouched is not None:  # GL's default diffuse stays on the other face
            np.testing.assert_allclose(gl.glGetMaterialfv(untouched, gl.GL_DIFFUSE), (0.8, 0.8, 0.8, 1.0))
        assert gl.glGetError() == gl.GL_NO_ERROR
