"""GLU quadrics against libGLU on Mesa: gluSphere, gluCylinder, gluDisk and gluPartialDisk with every
normal mode and orientation, lit (so each normal shows) and smooth or flat shaded, inside display
lists, and what the emulation refuses."""

from __future__ import annotations

import pytest
from lighting_harness import assert_matches, camera

import app

SHAPES = {
    "sphere": lambda gl, q: gl.gluSphere(q, 1.0, 12, 9),
    "sphere-fine": lambda gl, q: gl.gluSphere(q, 0.8, 31, 17),
    "cylinder": lambda gl, q: gl.gluCylinder(q, 0.9, 0.4, 1.2, 10, 3),
    "cone": lambda gl, q: gl.gluCylinder(q, 0.9, 0.0, 1.5, 13, 2),
    "disk": lambda gl, q: gl.gluDisk(q, 0.0, 1.0, 14, 3),
    "annulus": lambda gl, q: gl.gluDisk(q, 0.4, 1.1, 9, 2),
    "partial-disk": lambda gl, q: gl.gluPartialDisk(q, 0.3, 1.0, 10, 3, 30.0, 200.0),
    "partial-disk-negative": lambda gl, q: gl.gluPartialDisk(q, 0.0, 1.0, 7, 2, 100.0, -120.0),
    "ring": lambda gl, q: gl.gluDisk(q, 0.7, 0.7, 12, 1),  # inner = outer: one circle in GLU_LINE
}


def scene(
    gl,
    shape,
    normals="GLU_SMOOTH",
    orientation="GLU_OUTSIDE",
    shade="GL_SMOOTH",
    texture=False,
    style="GLU_FILL",
):
    camera(gl, 4.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glShadeModel(getattr(gl, shade))
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glNormal3f(0.3, 0.3, 0.9)  # what GLU_NONE (and a flat fan's first vertices) leave in place
    q = gl.gluNewQuadric()
    gl.gluQuadricNormals(q, getattr(gl, normals))
    gl.gluQuadricOrientation(q, getattr(gl, orientation))
    gl.gluQuadricDrawStyle(q, getattr(gl, style))
    if texture:
        gl.gluQuadricTexture(q, gl.GL_TRUE)
    SHAPES[shape](gl, q)
    gl.gluDeleteQuadric(q)


@pytest.mark.parametrize("shape", [s for s in SHAPES if s != "ring"])
@pytest.mark.parametrize("normals", ["GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"])
@pytest.mark.parametrize("orientation", ["GLU_OUTSIDE", "GLU_INSIDE"])
def test_quadrics_match_libglu(shape, normals, orientation):
    assert_matches(lambda gl: scene(gl, shape, normals, orientation), (32, 32))


@pytest.mark.parametrize("shape", ["sphere", "cone", "disk"])
@pytest.mark.parametrize("normals", ["GLU_SMOOTH", "GLU_FLAT"])
def test_flat_shaded_quadrics_match_libglu(shape, normals):
    assert_matches(lambda gl: scene(gl, shape, normals, shade="GL_FLAT"), (32, 32))


def _drawn_in_line_styles():
    """(shape, normals, style): every line-style case but those the emulation refuses (the
    cylinder's silhouette, the flat-normal sphere's: test_draw_styles_the_emulation_refuses_are_named)."""
    for shape in [*SHAPES, "ring"]:
        for normals in ("GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"):
            for style in ("GLU_LINE", "GLU_SILHOUETTE"):
                refused = shape in ("cylinder", "cone") or (
                    shape.startswith("sphere") and normals == "GLU_FLAT"
                )
                if style == "GLU_LINE" or not refused:
                    yield shape, normals, style


@pytest.mark.parametrize(("shape", "normals", "style"), list(_drawn_in_line_styles()))
def test_line_style_quadrics_match_libglu(shape, normals, style):
    assert_matches(lambda gl: scene(gl, shape, normals, style=style), (32, 32))


@pytest.mark.parametrize("orientation", ["GLU_OUTSIDE", "GLU_INSIDE"])
def test_a_textured_sphere_has_no_fans_at_its_poles(orientation):
    assert_matches(lambda gl: scene(gl, "sphere", orientation=orientation, texture=True), (32, 32))


def test_quadrics_in_a_display_list_match_libglu():
    def program(gl):
        camera(gl, 4.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        q = gl.gluNewQuadric()
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.gluSphere(q, 0.5, 16, 12)
        gl.glTranslatef(0.0, 0.0, -1.0)
        gl.gluCylinder(q, 0.3, 0.3, 1.0, 12, 1)
        gl.glEndList()
        gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)
        gl.gluDeleteQuadric(q)

    assert_matches(program, (32, 32))


def test_draw_styles_the_emulation_refuses_are_named():
    with app.headless((16, 16), backend="auto") as gl:
        q = gl.gluNewQuadric()
        gl.gluQuadricDrawStyle(q, gl.GLU_POINT)
        with pytest.raises(NotImplementedError, match="gluSphere: draw style GLU_POINT"):
            gl.gluSphere(q, 1.0, 8, 8)
        gl.gluQuadricDrawStyle(q, gl.GLU_SILHOUETTE)
        with pytest.raises(NotImplementedError, match="gluCylinder: draw style GLU_SILHOUETTE"):
            gl.gluCylinder(q, 1.0, 1.0, 1.0, 8, 1)
        gl.gluQuadricNormals(q, gl.GLU_FLAT)
        with pytest.raises(NotImplementedError, match="gluSphere: GLU_SILHOUETTE with GLU_FLAT"):
            gl.gluSphere(q, 1.0, 8, 8)
        with pytest.raises(TypeError, match="gluCylinder: 3 is not a quadric"):
            gl.gluCylinder(3, 1.0, 1.0, 1.0, 8, 1)
        gl.gluQuadricDrawStyle(q, gl.GLU_FILL)
        gl.gluSphere(q, 1.0, 1, 8)  # too few slices: libGLU draws nothing, no GL error
        assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk"])
def test_the_current_normal_after_a_quadric_is_libglus_last(shape):
    def program(gl):
        scene(gl, shape)
        gl.glBegin(gl.GL_TRIANGLES)  # no glNormal: lit with the normal libGLU left current
        gl.glVertex3f(-1.0, -1.0, 0.5)
        gl.glVertex3f(1.0, -1.0, 0.5)
        gl.glVertex3f(0.0, 1.0, 0.5)
        gl.glEnd()

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("shape", ["sphere", "cylinder"])
def test_a_lit_quadric_under_texturing_keeps_its_normals_and_the_current_texcoord(shape):
    """Texturing on, gluQuadricTexture off: the vertices carry the current texture coordinate after
    their normals (the lit+tex layout), so the normals light and the texel is the current one's."""

    def program(gl):
        texels = bytes([255, 40, 40, 255, 40, 255, 40, 255, 40, 40, 255, 255, 255, 255, 40, 255])
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexCoord2f(0.75, 0.25)
        scene(gl, shape)

    assert_matches(program, (32, 32))
