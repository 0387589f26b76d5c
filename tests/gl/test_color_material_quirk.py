"""Where the emulation differs from Mesa 22.3 on purpose: glMaterial of a property that colour
material then tracks, glEnable(GL_COLOR_MATERIAL), and a draw whose colour is constant (set
outside glBegin/glEnd, or not changed since): Mesa draws with the glMaterial value, as if the
enable had not taken the current colour (its vertex buffer writes the material it holds back at
the next flush — the same family as the current colour a glPopAttrib restores coming back,
tests/gl/test_attribute_stacks.py). GL 2.1 §2.14.3 says the tracked property follows the current
colour from the enable on; the emulation does. A colour given per vertex, or the enable before
glMaterial, draws alike on both. If the first test fails natively, Mesa has fixed it."""

from __future__ import annotations

import pytest

from tests.lighting_harness import match

ORANGE, GREY = (0.8, 0.5, 0.3, 1.0), (0.8, 0.8, 0.8)


def program(order: str):
    def draw(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glColor3f(*GREY)
        if order == "material, enable":
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, ORANGE)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        else:  # "enable, material, colour": the colour changes after the glMaterial
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, ORANGE)
            gl.glColor3f(0.5, 0.5, 0.5)
            gl.glColor3f(*GREY)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)

    return draw


def test_mesa_keeps_the_material_given_before_the_enable():
    fraction, emulated, native = match(program("material, enable"), (8, 8))
    assert tuple(emulated[4, 4, :3]) == (245, 245, 245)  # grey: the colour is the diffuse
    assert tuple(native[4, 4, :3]) == (245, 168, 117)  # orange: glMaterial's diffuse


@pytest.mark.parametrize("order", ["enable, material, colour"])
def test_alike_when_the_colour_changes_after_the_enable(order):
    fraction, emulated, native = match(program(order), (8, 8))
    assert fraction == 1.0 and tuple(native[4, 4, :3]) == (245, 245, 245)
