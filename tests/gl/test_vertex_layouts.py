"""The immediate-mode vertex layouts against Mesa: lit primitives leave the colour out of their
vertices (app/gl/assembly.py, app/gl/current.py), which must not show — not when glMaterial inside
glBegin switches to the material layout, not in a display list compiled lit and played back unlit —
and glTranslate and glScale, which change the matrix top in place, leave the stack as GL leaves it."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.oracle.compare import compare_images

SQUARE = [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)]


def _lit(gl) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))


def material_inside_begin(gl) -> None:
    _lit(gl)
    gl.glBegin(gl.GL_QUADS)
    for i, (x, y) in enumerate(SQUARE):
        if i == 2:
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.9, 0.2, 1.0))
        gl.glColor3f(1.0, 0.0, 1.0)  # read by nothing: lighting on, no colour material
        gl.glNormal3f(0.2 * x, 0.2 * y, 1.0)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def list_compiled_lit_played_unlit(gl) -> None:
    _lit(gl)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), colour in zip(SQUARE[:3], ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), strict=True):
        gl.glColor3f(*colour)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glEndList()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glCallList(1)


def lit_then_coloured(gl) -> None:
    """A lit primitive, then an unlit one in the same frame: the layouts alternate in one batch."""
    _lit(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in SQUARE[:3]:
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), colour in zip(SQUARE[1:], ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), strict=True):
        gl.glColor3f(*colour)
        gl.glVertex3f(x, y, 0.1)
    gl.glEnd()


@pytest.mark.parametrize("scene", [material_inside_begin, list_compiled_lit_played_unlit, lit_then_coloured])
def test_layouts_match_mesa(scene):
    images = []
    for fixed_function in ("emulated", "native"):
        with app.headless((48, 48), fixed_function=fixed_function) as gl:
            gl.glClearColor(0.0, 0.0, 0.0, 1.0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            scene(gl)
            images.append(gl.read_image())
    metrics = compare_images(*images)
    assert images[1][..., :3].max() > 0, "the scene draws something"
    assert metrics["match"] >= 0.99 and metrics["max"] <= 2, metrics


def test_translate_and_scale_in_place_keep_the_stack():
    def matrices(gl):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotatef(30.0, 0.2, 1.0, 0.3)
        gl.glTranslatef(0.5, -1.0, 2.0)
        gl.glPushMatrix()
        gl.glScalef(2.0, 0.5, 3.0)
        gl.glTranslatef(1.0, 2.0, -3.0)
        inner = np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), dtype=np.float64)
        gl.glPopMatrix()
        outer = np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), dtype=np.float64)
        return inner, outer

    with app.headless((8, 8), fixed_function="emulated") as gl:
        emulated = matrices(gl)
    with app.headless((8, 8), fixed_function="native") as gl:
        native = matrices(gl)
    for ours, mesa in zip(emulated, native, strict=True):
        np.testing.assert_allclose(ours.reshape(4, 4), mesa.reshape(4, 4), atol=1e-6)
    assert not np.allclose(emulated[0], emulated[1])
