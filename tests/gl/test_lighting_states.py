"""The lighting equation against Mesa's fixed-function pipeline, one state at a time."""

from __future__ import annotations

import pytest

from tests.lighting_harness import assert_matches, camera, grid, sphere


def lit(gl, *, material=True):
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    if material:
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.2, 0.1, 0.1, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.5, 0.3, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 24.0)


def test_default_light_zero():
    def program(gl):
        lit(gl, material=False)
        gl.glEnable(gl.GL_LIGHT0)
        sphere(gl)

    assert_matches(program)


@pytest.mark.parametrize("w", [0.0, 1.0, 2.0])
def test_directional_and_positional(w):
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.9, 0.8, 0.7, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, (0.1, 0.2, 0.1, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.5 * max(w, 1), 1.0, 2.0, w))
        sphere(gl)

    assert_matches(program)


@pytest.mark.parametrize("cutoff,exponent", [(20.0, 0.0), (35.0, 8.0), (60.0, 40.0), (90.0, 2.0)])
def test_spot_cutoff_and_exponent(cutoff, exponent):
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.2, 1.5, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.2, -0.1, -1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
        grid(gl, 24)

    assert_matches(program)


def test_spot_on_a_directional_light():
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.3, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.2, -0.3, -1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
        sphere(gl)

    assert_matches(program)


@pytest.mark.parametrize("k", [(0.5, 0.0, 0.0), (1.0, 0.4, 0.0), (0.2, 0.1, 0.3)])
def test_attenuation(k):
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.5, 1.2, 1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, k[0])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, k[1])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, k[2])
        grid(gl, 16)
        sphere(gl, 0.5)

    assert_matches(program)


@pytest.mark.parametrize("local", [0, 1])
def test_local_viewer(local):
    def program(gl):
        lit(gl)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 60.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, local)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
        sphere(gl, slices=24, stacks=16)

    assert_matches(program)


def test_light_model_ambient_emission_and_separate_specular():
    def program(gl):
        lit(gl)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.1, 0.4, 1.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.1, 0.0, 0.2, 1.0))
        gl.glEnable(gl.GL_LIGHT0)
        sphere(gl)

    assert_matches(program)


def test_several_lights_of_every_kind():
    def program(gl):
        lit(gl)
        colours = [(0.6, 0.2, 0.2, 1), (0.2, 0.6, 0.2, 1), (0.2, 0.2, 0.6, 1), (0.4, 0.4, 0.1, 1)]
        positions = [(1, 1, 1, 0), (-1, 0.5, 2, 1), (0, -1, 2, 1), (0.5, 0.5, 1.5, 1)]
        for i, (colour, position) in enumerate(zip(colours, positions, strict=True)):
            light = gl.GL_LIGHT0 + 2 * i
            gl.glEnable(light)
            gl.glLightfv(light, gl.GL_DIFFUSE, colour)
            gl.glLightfv(light, gl.GL_SPECULAR, colour)
            gl.glLightfv(light, gl.GL_POSITION, position)
        gl.glLightf(gl.GL_LIGHT4, gl.GL_LINEAR_ATTENUATION, 0.3)
        gl.glLightf(gl.GL_LIGHT6, gl.GL_SPOT_CUTOFF, 40.0)
        gl.glLightfv(gl.GL_LIGHT6, gl.GL_SPOT_DIRECTION, (-0.3, -0.3, -1))
        sphere(gl)

    assert_matches(program)


def test_light_position_uses_the_modelview_at_the_call():
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glPushMatrix()
        gl.glRotatef(70.0, 0.0, 1.0, 0.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 3.0, 1.0))
        gl.glPopMatrix()
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        sphere(gl)

    assert_matches(program)


@pytest.mark.parametrize("sides", ["one", "two"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
def test_two_sided_with_front_and_back_materials(sides, front_face):
    """GL_BELYS (lecture p. 100): a quad with a green front and a blue back, turned both ways."""

    def program(gl):
        lit(gl, material=False)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(sides == "two"))
        gl.glFrontFace(getattr(gl, front_face))
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.8, 0.1, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.1, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0)
        for x, angle in ((-0.6, 30.0), (0.6, 150.0)):
            gl.glPushMatrix()
            gl.glTranslatef(x, 0.0, 0.0)
            gl.glRotatef(angle, 0.0, 1.0, 0.0)
            gl.glBegin(gl.GL_QUADS)
            gl.glNormal3f(0.0, 0.0, 1.0)
            for vx, vy in ((-0.4, -0.4), (0.4, -0.4), (0.4, 0.4), (-0.4, 0.4)):
                gl.glVertex3f(vx, vy, 0.0)
            gl.glEnd()
            gl.glPopMatrix()

    assert_matches(program)


COLOR_MODES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"]


MESA_BACK_ONLY_BUG = pytest.mark.xfail(
    strict=True,
    reason="Mesa bug: with glColorMaterial(GL_BACK, ...) a glColor after the first primitive (or between "
    "glBegin and glEnd) reaches the back material with wrong g, b (0 or >= 1); the emulation follows "
    "the specification. GL_FRONT_AND_BACK is unaffected.",
)
CASES = [
    pytest.param(face, mode, marks=MESA_BACK_ONLY_BUG if face == "GL_BACK" and mode != "GL_EMISSION" else ())
    for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
    for mode in COLOR_MODES
]


@pytest.mark.parametrize("face,mode", CASES)
def test_color_material_modes(mode, face):
    def program(gl):
        lit(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.5, 1.0, 0.0))
        gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glColor3f(0.9, 0.2, 0.1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(-1.0, -1.0, 0.0)
        gl.glVertex3f(0.0, -1.0, 0.0)
        gl.glVertex3f(-0.5, 0.5, 0.0)
        gl.glEnd()
        # A triangle wound the other way: its back face shows.
        gl.glColor3f(0.8, 0.7, 0.1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(0.2, -1.0, 0.0)
        gl.glVertex3f(0.7, 0.5, 0.0)
        gl.glVertex3f(1.0, -1.0, 0.0)
        gl.glEnd()
        # Disabling keeps the last colour in the tracked material.
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glTranslatef(0.0, 0.8, 0.0)
        sphere(gl, 0.3, 10, 8)

    assert_matches(program)


@pytest.mark.parametrize(
    "face", ["GL_FRONT", "GL_FRONT_AND_BACK", pytest.param("GL_BACK", marks=MESA_BACK_ONLY_BUG)]
)
def test_color_material_per_vertex_colours(face):
    def program(gl):
        lit(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.5, -1.0, 0.0))
        gl.glColorMaterial(getattr(gl, face), gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        for x0, x1 in ((-1.0, 0.0), (1.0, 0.1)):  # one front-facing, one back-facing
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glColor3f(0.9, 0.2, 0.1)
            gl.glVertex3f(x0, -1.0, 0.0)
            gl.glColor3f(0.1, 0.9, 0.2)
            gl.glVertex3f(x1, -1.0, 0.0)
            gl.glColor3f(0.2, 0.1, 0.9)
            gl.glVertex3f((x0 + x1) / 2, 0.8, 0.0)
            gl.glEnd()

    assert_matches(program)


@pytest.mark.parametrize("normals", ["none", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])
@pytest.mark.parametrize("scale", [(1.0, 0.5, 2.0), (0.6, 0.6, 0.6)])
def test_normals_under_scaling(normals, scale):
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
        if normals != "none":
            gl.glEnable(getattr(gl, normals))
        gl.glScalef(*scale)
        sphere(gl)

    assert_matches(program)


def test_material_inside_begin_end():
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(-1.0, -1.0, 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.9, 0.1, 1.0))
        gl.glVertex3f(1.0, -1.0, 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.5, 1.0))
        gl.glVertex3f(1.0, 1.0, 0.0)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0)
        gl.glVertex3f(-1.0, 1.0, 0.0)
        gl.glEnd()
        sphere(gl, 0.4, 10, 8)  # the material set inside stays current after glEnd

    assert_matches(program)


PRIMITIVES = [
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
    "GL_LINES",
    "GL_LINE_STRIP",
    "GL_LINE_LOOP",
    "GL_POINTS",
]


@pytest.mark.parametrize("primitive", PRIMITIVES)
@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
def test_flat_and_smooth_on_every_primitive(primitive, shade):
    import math

    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
        gl.glShadeModel(getattr(gl, shade))
        gl.glPointSize(3.0)
        gl.glBegin(getattr(gl, primitive))
        for i in range(8):
            a = 2 * math.pi * i / 8
            gl.glNormal3f(math.cos(a) * 0.8, math.sin(a) * 0.8, 0.6)
            if primitive == "GL_QUAD_STRIP":  # a convex strip (GL leaves non-convex quads undefined)
                gl.glVertex3f(-1.0 + (i // 2) * 0.6, 0.9 if i % 2 else -0.8 + 0.1 * i, 0.0)
            else:
                r = 1.0 if i % 2 else 0.6
                gl.glVertex3f(r * math.cos(a), r * math.sin(a), 0.0)
        gl.glEnd()

    assert_matches(program)
