"""One shader key, one stamp (app/gl/shader_key.py, app/gl/program_selection.py): every state that
shapes the key selects another program when it changes, a state that shapes nothing keeps the
program, and the cached answer is always the key built afresh from the state."""

from __future__ import annotations

import pytest

import app
from app.gl.shader_key import DrawShape, shader_key


def triangle(gl, mode=None) -> None:
    gl.glBegin(gl.GL_TRIANGLES if mode is None else mode)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-0.5, -0.5, 0.0)
    gl.glVertex3f(0.5, -0.5, 0.0)
    gl.glVertex3f(0.0, 0.5, 0.0)
    gl.glEnd()


def quad(gl) -> None:
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def base(gl) -> None:
    """Lit by one directional light, smooth, shininess 10 (so the shininess-0 quirk is off)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0)


def material_inside(gl) -> None:
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.5, -0.5, 0.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    gl.glVertex3f(0.5, -0.5, 0.0)
    gl.glVertex3f(0.0, 0.5, 0.0)
    gl.glEnd()


def spot_with_shininess_zero(gl) -> None:
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40.0)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 0.0)


def textured(internal="GL_RGBA", env="GL_MODULATE"):
    """Texture 1, a complete 2×2 image in `internal` format, enabled under `env`."""

    def setup(gl):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        image = bytes(range(16))
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
        )
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
        gl.glEnable(gl.GL_TEXTURE_2D)

    return setup


def on_unit_one(env="GL_ADD"):
    """Texture 1 also on texture unit 1, under `env` there."""

    def setup(gl):
        gl.glActiveTexture(gl.GL_TEXTURE1)
        textured(env=env)(gl)
        gl.glActiveTexture(gl.GL_TEXTURE0)

    return setup


def textured_change(change):
    """Texturing on first, then `change`: the key's texture field must follow the change."""

    def setup(gl):
        textured()(gl)
        change(gl)

    return setup


# Each: (the change, what it draws with; None = the triangle), the key field that must follow.
SHAPING = {
    "flat shading": (lambda gl: gl.glShadeModel(gl.GL_FLAT), None, "shading"),
    "Phong shading": (lambda gl: gl.glShadeModel(gl.PHONG), None, "shading"),
    "lighting off": (lambda gl: gl.glDisable(gl.GL_LIGHTING), None, "lighting"),
    "a second light": (lambda gl: gl.glEnable(gl.GL_LIGHT1), None, "lights"),
    "a positional light": (
        lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 2, 1)),
        None,
        "lights",
    ),
    "a spotlight": (lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40.0), None, "lights"),
    "attenuation": (
        lambda gl: (
            gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0, 0, 2, 1)),
            gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.5),
            gl.glEnable(gl.GL_LIGHT1),
        ),
        None,
        "lights",
    ),
    "two-sided": (lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1), None, "two_side"),
    "local viewer": (lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1), None, "local_viewer"),
    "separate specular": (
        lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR),
        None,
        "separate_specular",
    ),
    "reflection specular": (
        lambda gl: gl.glLightModeli(gl.LIGHT_MODEL_SPECULAR, gl.SPECULAR_REFLECT),
        None,
        "specular",
    ),
    "GL_NORMALIZE": (lambda gl: gl.glEnable(gl.GL_NORMALIZE), None, "normals"),
    "GL_RESCALE_NORMAL": (lambda gl: gl.glEnable(gl.GL_RESCALE_NORMAL), None, "normals"),
    "colour material": (lambda gl: gl.glEnable(gl.GL_COLOR_MATERIAL), None, "color_material"),
    "colour material mode": (
        lambda gl: (gl.glEnable(gl.GL_COLOR_MATERIAL), gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)),
        None,
        "color_material",
    ),
    "shininess 0 under a spotlight": (spot_with_shininess_zero, None, "shininess_zero_quirk"),
    "glMaterial inside glBegin": (lambda gl: None, material_inside, "material_per_vertex"),
    "a GLUT solid": (lambda gl: None, lambda gl: gl.glutSolidCube(0.5), "color_uniform"),
    "points": (lambda gl: None, lambda gl: triangle(gl, gl.GL_POINTS), "point_snap"),
    "polygons in line mode": (
        lambda gl: gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE),
        quad,
        "polygon_lines",
    ),
    "texturing": (textured(), triangle, "texture"),
    "texture environment": (textured(env="GL_REPLACE"), triangle, "texture"),
    "texture base format": (textured(internal="GL_LUMINANCE"), triangle, "texture"),
    "GL_CLAMP under GL_LINEAR": (
        textured_change(
            lambda gl: (
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP),
            )
        ),
        triangle,
        "texture",
    ),
    "glTexGen": (
        textured_change(
            lambda gl: (
                gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
                gl.glEnable(gl.GL_TEXTURE_GEN_S),
            )
        ),
        triangle,
        "texture",
    ),
    "a 1D texture": (
        lambda gl: (
            gl.glBindTexture(gl.GL_TEXTURE_1D, 2),
            gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(8)),
            gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST),
            gl.glEnable(gl.GL_TEXTURE_1D),
        ),
        triangle,
        "texture",
    ),
    "a mipmap filter (the LOD block)": (
        textured_change(
            lambda gl: (
                gl.glTexImage2D(
                    gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4)
                ),
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR),
            )
        ),
        triangle,
        "texture",
    ),
    "texturing a GLUT solid": (
        textured(),
        lambda gl: gl.glutSolidCube(0.5),
        "texture",
    ),
    "texturing on unit 1 only": (on_unit_one(), triangle, "texture"),
    "texturing on both units": (textured_change(on_unit_one()), triangle, "texture"),
    "unit 1's environment": (textured_change(on_unit_one("GL_BLEND")), triangle, "texture"),
    "GL_COMBINE's function": (
        textured_change(
            lambda gl: (
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE),
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_INTERPOLATE),
            )
        ),
        triangle,
        "texture",
    ),
    "fog": (lambda gl: gl.glEnable(gl.GL_FOG), None, "fog"),
    "alpha test": (
        lambda gl: (gl.glEnable(gl.GL_ALPHA_TEST), gl.glAlphaFunc(gl.GL_LESS, 0.5)),
        None,
        "alpha_test",
    ),
    "a clip plane": (lambda gl: gl.glEnable(gl.GL_CLIP_PLANE3), None, "clip_planes"),
    "polygon stipple": (lambda gl: gl.glEnable(gl.GL_POLYGON_STIPPLE), None, "polygon_stipple"),
    "fog mode": (lambda gl: (gl.glEnable(gl.GL_FOG), gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP2)), None, "fog"),
}
# States that are values, not code: the program stays.
NOT_SHAPING = {
    "light colour": lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.2, 0.1, 1.0)),
    "light direction": lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0)),
    "material colour": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.9, 0.1, 1.0)),
    "shininess 10 to 50": lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0),
    "current colour": lambda gl: gl.glColor3f(0.3, 0.2, 0.1),
    "modelview": lambda gl: gl.glRotatef(30.0, 0.0, 1.0, 0.0),
    "depth test": lambda gl: gl.glEnable(gl.GL_DEPTH_TEST),
    "culling": lambda gl: gl.glEnable(gl.GL_CULL_FACE),
    "point size": lambda gl: gl.glPointSize(3.0),
    "model ambient": lambda gl: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0)),
    "texture coordinate": lambda gl: gl.glTexCoord2f(0.3, 0.7),
    "texture matrix": lambda gl: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glRotatef(30.0, 0.0, 0.0, 1.0)),
    "a texture bound, texturing off": textured_change(lambda gl: gl.glDisable(gl.GL_TEXTURE_2D)),
    "the active texture unit": lambda gl: gl.glActiveTexture(gl.GL_TEXTURE1),
    "unit 1's coordinate": lambda gl: gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.3, 0.7),
    "unit 1's texture matrix and env colour": lambda gl: (
        gl.glActiveTexture(gl.GL_TEXTURE1),
        gl.glMatrixMode(gl.GL_TEXTURE),
        gl.glRotatef(30.0, 0.0, 0.0, 1.0),
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.5, 0.2, 0.1, 1.0)),
    ),
    "GL_COMBINE's scales": lambda gl: (
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 2.0),
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 4.0),
    ),
    "the border colour": lambda gl: gl.glTexParameterfv(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.5, 0.25, 1.0, 1.0)
    ),
    "a texgen plane": lambda gl: gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.0, 0.0, 0.0)),
    "blending and masks": lambda gl: (
        gl.glEnable(gl.GL_BLEND),
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE),
        gl.glColorMask(1, 0, 1, 1),
        gl.glEnable(gl.GL_SCISSOR_TEST),
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL),
    ),
    "clip plane equation": lambda gl: gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 2.0, 3.0, 4.0)),
    "stipple pattern": lambda gl: gl.glPolygonStipple(bytes(range(128))),
    "alpha reference": lambda gl: gl.glAlphaFunc(gl.GL_ALWAYS, 0.3),
    "fog values": lambda gl: (
        gl.glFogf(gl.GL_FOG_DENSITY, 0.5),
        gl.glFogf(gl.GL_FOG_END, 9.0),
        gl.glFogfv(gl.GL_FOG_COLOR, (1.0, 0.0, 0.0, 1.0)),
        gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST),
    ),
    "evaluator maps and the automatic normal": lambda gl: (  # CPU work: no shader code
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]),
        gl.glEnable(gl.GL_MAP2_VERTEX_3),
        gl.glEnable(gl.GL_AUTO_NORMAL),
        gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0),
    ),
}


def drawn_with(gl, draw=None):
    """(key, program) of the draw `draw` makes (the triangle by default)."""
    (draw or triangle)(gl)
    gl.finish()
    return gl.draw.selection.last


@pytest.mark.parametrize("change", list(SHAPING))
def test_each_shaping_state_selects_another_program(change):
    setup, draw, field = SHAPING[change]
    with app.headless((8, 8)) as gl:
        base(gl)
        key_before, program_before = drawn_with(gl)
        setup(gl)
        key_after, program_after = drawn_with(gl, draw)
        assert program_after is not program_before
        assert getattr(key_after, field) != getattr(key_before, field), (key_before, key_after)
        if draw is None:  # the key the cache handed out is the one the state makes
            # the triangle's vertices share the current colour: unlit, the draw says so
            one_color = gl.GL_LIGHTING not in gl.state.enabled
            assert key_after == shader_key(gl.state, DrawShape("triangles", constant_color=one_color))
        setup(gl)  # the same change again: nothing new to select
        assert drawn_with(gl, draw)[1] is program_after
        assert gl.glGetError() == 0


@pytest.mark.parametrize("change", list(NOT_SHAPING))
def test_a_value_keeps_the_program(change):
    with app.headless((8, 8)) as gl:
        base(gl)
        key_before, program_before = drawn_with(gl)
        compiled = len(gl.programs)
        NOT_SHAPING[change](gl)
        key_after, program_after = drawn_with(gl)
        assert program_after is program_before and key_after == key_before
        assert len(gl.programs) == compiled
        assert gl.glGetError() == 0


def test_going_back_finds_the_first_program():
    with app.headless((8, 8)) as gl:
        base(gl)
        first = drawn_with(gl)[1]
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_LIGHT2)
        assert drawn_with(gl)[1] is not first
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glDisable(gl.GL_LIGHT2)
        assert drawn_with(gl)[1] is first
        assert gl.glGetError() == 0
