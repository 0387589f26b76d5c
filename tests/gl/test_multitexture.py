"""Several texture units against Mesa's fixed-function pipeline (GL 1.3 §3.8.16): the units apply in
order, each environment taking the one before's result; each unit has its own binding, environment,
environment colour, texture matrix, glTexGen, current coordinate and coordinate array. GL_NEAREST
fetches are compared exactly."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, both, tilted_solid

SIZE = (32, 32)
RNG = np.random.default_rng(31)
IMAGES = [RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8), RNG.integers(0, 256, (4, 4, 4), dtype=np.uint8)]
CORNERS = [(2, 3), (29, 1), (30, 30), (1, 28)]
COORDS = [
    [(-0.3, -0.2), (1.4, -0.2), (1.3, 1.2), (-0.1, 1.1)],
    [(0.1, 0.9), (2.2, 0.7), (1.9, -1.1), (0.2, -0.8)],
]
COLORS = [(1.0, 0.5, 0.25, 0.5), (0.2, 0.9, 0.5, 1.0), (0.6, 0.3, 0.9, 0.8), (1.0, 1.0, 1.0, 1.0)]


def unit_texture(gl, unit: int, env: str, internal="GL_RGBA", image=None, name=None) -> None:
    """Texture `name` (10 + unit) on `unit`, enabled, with environment `env`."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name or 10 + unit)
    image = IMAGES[unit] if image is None else image
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D,
        0,
        getattr(gl, internal),
        8 if unit == 0 else 4,
        8 if unit == 0 else 4,
        0,
        gl.GL_RGBA,
        gl.GL_UNSIGNED_BYTE,
        np.ascontiguousarray(image),
    )
    for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, pname), gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glEnable(gl.GL_TEXTURE_2D)


def quad(gl, units=(0, 1), corners=CORNERS) -> None:
    gl.glBegin(gl.GL_QUADS)
    for i, (x, y) in enumerate(corners):
        gl.glColor4f(*COLORS[i])
        for unit in units:
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, *COORDS[unit][i])
        gl.glVertex2f(x, y)
    gl.glEnd()


def assert_exact(program) -> None:
    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0
    assert len(np.unique(native.image.reshape(-1, 4), axis=0)) > 8, "the textures are not visible"
    return emulated, native


PAIRS = [
    ("GL_MODULATE", "GL_ADD"),
    ("GL_REPLACE", "GL_DECAL"),
    ("GL_MODULATE", "GL_BLEND"),
    ("GL_ADD", "GL_MODULATE"),
    ("GL_DECAL", "GL_REPLACE"),
    ("GL_BLEND", "GL_BLEND"),
]


@pytest.mark.parametrize(("env0", "env1"), PAIRS, ids=[f"{a}-{b}" for a, b in PAIRS])
def test_two_units_combine_in_order(env0, env1):
    def program(gl):
        unit_texture(gl, 0, env0)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.2, 0.6, 0.3))
        unit_texture(gl, 1, env1)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.7, 0.4, 0.8))
        quad(gl)

    assert_exact(program)


@pytest.mark.parametrize("internal", ["GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_INTENSITY"])
def test_unit_one_blends_its_own_format_with_its_own_env_colour(internal):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_BLEND", internal)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.7, 0.4, 0.8))
        quad(gl)

    assert_exact(program)


def test_only_unit_one_textures():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glDisable(gl.GL_TEXTURE_2D)
        unit_texture(gl, 1, "GL_MODULATE")
        quad(gl)

    assert_exact(program)


def test_the_same_texture_on_both_units():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 10)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
        gl.glEnable(gl.GL_TEXTURE_2D)
        quad(gl)

    assert_exact(program)


def test_each_unit_has_its_own_texture_matrix():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 0.5, 1.0)  # unit 1's, the active one
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(gl)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        return np.array(gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)).ravel().tolist()

    emulated, native = assert_exact(program)
    assert np.allclose(emulated.result, native.result) and emulated.result[0] == 2.0


def test_texgen_on_unit_one():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.043, 0.011, 0.0, 0.1))
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (-0.007, 0.037, 0.0, 0.05))
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        enabled = (gl.glIsEnabled(gl.GL_TEXTURE_GEN_S), gl.glIsEnabled(gl.GL_TEXTURE_2D))
        quad(gl, units=(0,))  # unit 1's coordinate is generated
        return enabled

    emulated, native = assert_exact(program)
    assert bool(emulated.result[0]) is bool(native.result[0]) is False
    assert bool(emulated.result[1]) is bool(native.result[1]) is True


def test_texgen_on_both_units_with_their_own_planes():
    def program(gl):
        for unit, plane in ((0, (0.031, -0.02, 0.0, 0.3)), (1, (0.05, 0.013, 0.0, -0.2))):
            unit_texture(gl, unit, "GL_MODULATE" if unit == 0 else "GL_ADD")
            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
            gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, plane)
            gl.glEnable(gl.GL_TEXTURE_GEN_S)
        quad(gl)

    assert_exact(program)


def test_coordinate_arrays_per_unit():
    coords = [np.array(c, np.float32) for c in COORDS]
    positions = np.array(CORNERS, np.float32)
    colors = np.array(COLORS, np.float32)

    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, coords[1])
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        unit0_array = gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.3, 0.6)  # unit 0 has no array: its current one
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        return bool(unit0_array)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0 and emulated.result is native.result is False


def test_coordinate_arrays_on_both_units_drawn_by_elements():
    coords = [np.array(c, np.float32) for c in COORDS]
    positions = np.array(CORNERS, np.float32)

    def program(gl):
        unit_texture(gl, 0, "GL_REPLACE")
        unit_texture(gl, 1, "GL_MODULATE")
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
        for unit in (0, 1):
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, coords[unit])
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, np.array([0, 1, 2, 0, 2, 3], np.uint32))
        gl.glBegin(gl.GL_POINTS)  # glArrayElement takes both units' coordinates too
        for i in range(4):
            gl.glArrayElement(i)
        gl.glEnd()
        return np.array(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)).tolist()  # unit 0's

    emulated, native = assert_exact(program)
    assert np.allclose(emulated.result, native.result)


@pytest.mark.parametrize("sets", ["none", "unit 0", "both"])
def test_display_lists_do_not_bake_multitexture_coordinates(sets):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        for i in (0, 1, 2):
            gl.glColor4f(*COLORS[i])
            if sets != "none":
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0, *COORDS[0][i])
            if sets == "both":
                gl.glMultiTexCoord2f(gl.GL_TEXTURE1, *COORDS[1][i])
            gl.glVertex2f(*CORNERS[i])
        gl.glEnd()
        gl.glEndList()
        for shift, (s, t) in ((0, (0.3, 0.6)), (4, (0.8, 0.1))):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, t, s)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, s, t)
            gl.glPushMatrix()
            gl.glTranslatef(shift, 0.0, 0.0)
            gl.glCallList(1)
            gl.glPopMatrix()
        return np.array(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)).tolist()

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0
    assert np.allclose(emulated.result, native.result)


def test_a_list_records_active_texture_and_the_units_state():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glEndList()
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
        gl.glCallList(2)
        quad(gl)
        return int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE))

    emulated, native = assert_exact(program)
    assert emulated.result == native.result


def test_glut_solid_takes_each_units_current_coordinate():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.3, 0.6)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.55, 0.1)
        gl.glColor3f(0.6, 0.3, 0.9)
        gl.glRectf(4.0, 4.0, 28.0, 27.0)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_queries_and_enables_are_per_unit():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE", name=3)
        unit_texture(gl, 1, "GL_ADD", name=4)
        gl.glDisable(gl.GL_TEXTURE_2D)  # unit 1's
        gl.glMultiTexCoord4f(gl.GL_TEXTURE1, 0.1, 0.2, 0.3, 0.4)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        answers = [
            int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)),
            int(gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)),
            int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)),
            bool(gl.glIsEnabled(gl.GL_TEXTURE_2D)),
            np.array(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)).tolist(),
        ]
        gl.glActiveTexture(gl.GL_TEXTURE0)
        answers += [int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)), bool(gl.glIsEnabled(gl.GL_TEXTURE_2D))]
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        return answers

    emulated, native = both(program, SIZE)
    assert emulated.result[:4] == native.result[:4] and emulated.result[5:] == native.result[5:]
    assert np.allclose(emulated.result[4], native.result[4])
    assert emulated.error == native.error == 0


def test_units_reported_and_errors():
    import app

    with app.headless(SIZE, fixed_function="native") as gl:
        assert int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS)) == 8  # Mesa's llvmpipe
        try:  # PyOpenGL raises GL's errors
            gl.glActiveTexture(gl.GL_TEXTURE_2D)
            native_error = gl.glGetError()
        except Exception as error:  # noqa: BLE001 - PyOpenGL's GLError
            native_error = error.err
    with app.headless(SIZE) as gl:
        assert int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS)) == 2  # the emulation's
        assert int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_COORDS)) == 2
        assert gl.glInitMultitextureARB()
        gl.glActiveTexture(gl.GL_TEXTURE_2D)
        assert gl.glGetError() == native_error == gl.GL_INVALID_ENUM
        with pytest.raises(NotImplementedError, match="glActiveTexture: texture unit GL_TEXTURE2"):
            gl.glActiveTexture(gl.GL_TEXTURE2)
        with pytest.raises(NotImplementedError, match="GL_TEXTURE3"):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE3, 0.0, 0.0)
        gl.glActiveTextureARB(gl.GL_TEXTURE1)  # ARB_multitexture: the same enums
        gl.glMultiTexCoord2fvARB(gl.GL_TEXTURE1, (0.5, 0.25))
        assert np.allclose(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), (0.5, 0.25, 0.0, 1.0))
        assert int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)) == gl.GL_TEXTURE1
        assert gl.glGetError() == 0


def test_no_unit_one_code_while_it_is_off():
    import app
    from app.gl.programs import expanded

    with app.headless(SIZE) as gl:
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        quad(gl)
        gl.glDisable(gl.GL_TEXTURE_2D)
        quad(gl)
        (both_key, vertex, fragment, _), (one_key, one_vertex, one_fragment, _) = gl.generated_shaders()
        assert "u_texture1" in expanded(fragment) and "in_texcoord1" in expanded(vertex)
        assert "u_texture1" not in expanded(one_fragment) and "in_texcoord1" not in expanded(one_vertex)
        assert "ENV_ADD)" not in expanded(one_fragment)  # no unit adds: no GL_ADD code
        assert gl.glGetError() == 0


@pytest.mark.parametrize("solid", ["glutSolidCube", "glutSolidSphere"])
def test_glut_solids_take_both_current_coordinates(solid, xvfb):
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.3, 0.6)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.55, 0.1)
        tilted_solid(gl, solid)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_a_teapot_with_unit_one_texturing_is_refused():
    import app

    with app.headless(SIZE) as gl:
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glEnable(gl.GL_TEXTURE_2D)
        with pytest.raises(NotImplementedError, match="glutSolidTeapot"):
            gl.glutSolidTeapot(0.5)


def test_outlines_carry_both_coordinates():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        quad(gl, corners=[(2, 3), (29, 1), (30, 30), (1, 28)])
        quad(gl, corners=[(8, 8), (24, 9), (23, 22), (9, 23)])

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_lit_with_a_separate_specular_colour_on_two_units():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE", "GL_RGB")
        unit_texture(gl, 1, "GL_MODULATE", "GL_LUMINANCE")
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 1.0, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 8.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glNormal3f(0.0, 0.3, 1.0)
        quad(gl)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_linear_filtering_and_clamp_on_unit_one():
    from raster_harness import match_fraction

    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_MODULATE")
        for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, pname), gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
        quad(gl)

    emulated, native = both(program, SIZE)
    fraction = match_fraction(emulated.image, native.image)
    assert fraction >= 0.995, f"only {fraction:.4f} of pixels within 2/255"
    assert emulated.error == native.error == 0


def test_a_material_change_inside_begin_keeps_both_coordinates():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glBegin(gl.GL_TRIANGLES)
        for i in (0, 1, 2):
            if i == 2:  # the vertices so far gain a colour and the materials (app/gl/assembly.py)
                gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.4, 1.0))
            for unit in (0, 1):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, *COORDS[unit][i])
            gl.glVertex2f(*CORNERS[i])
        gl.glEnd()

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_interleaved_arrays_fill_the_client_active_unit():
    records = np.array(
        [(*COORDS[1][i], *COLORS[i][:3], float(x), float(y), 0.0) for i, (x, y) in enumerate(CORNERS)],
        np.float32,
    )

    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glInterleavedArrays(gl.GL_T2F_C3F_V3F, 0, records)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.3, 0.6)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        return bool(gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY))

    emulated, native = assert_exact(program)
    assert emulated.result is native.result is False


def test_sphere_map_on_unit_one_over_a_lit_sphere(xvfb):
    from raster_harness import match_fraction

    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.3, 0.6)
        tilted_solid(gl, "glutSolidSphere", 25.0, (1.0, 0.5, 0.0), (0.9, 16, 12))

    emulated, native = both(program, SIZE)
    fraction = match_fraction(emulated.image, native.image)
    assert fraction >= 0.995, f"only {fraction:.4f} of pixels within 2/255"
    assert emulated.error == native.error == 0


def test_compile_and_execute_keeps_both_units_current():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glNewList(3, gl.GL_COMPILE_AND_EXECUTE)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.7, 0.2)
        # Triangles: Mesa splits a list's smooth quad on another diagonal while it compiles and
        # executes than when it plays the list back, with or without texturing.
        gl.glBegin(gl.GL_TRIANGLES)
        for i in (0, 1, 2):
            gl.glColor4f(*COLORS[i])
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, *COORDS[0][i])
            gl.glVertex2f(*[(2, 3), (15, 3), (15, 28)][i])
        gl.glEnd()
        gl.glEndList()
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.1, 0.9)
        # drawn again in place: with unit 1's coordinate of the list, not (0.1, 0.9), it looks the same
        gl.glCallList(3)  # the list sets unit 1's coordinate again
        gl.glActiveTexture(gl.GL_TEXTURE1)
        return np.array(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)).tolist()

    emulated, native = assert_exact(program)
    assert np.allclose(emulated.result, native.result)


def test_deleting_a_texture_unbinds_it_from_every_unit():
    def program(gl):
        unit_texture(gl, 0, "GL_MODULATE", name=7)
        unit_texture(gl, 1, "GL_ADD", name=7)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glDeleteTextures([7])
        gl.glActiveTexture(gl.GL_TEXTURE1)
        bound = int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D))
        quad(gl)  # both units now have the default texture, which has no image: untextured
        return bound

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0 and emulated.result == native.result == 0


def test_get_tex_env_answers_the_active_units():
    def program(gl):
        unit_texture(gl, 1, "GL_COMBINE")
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.7, 0.4, 1.0))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_DOT3_RGB)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND2_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 4.0)
        env = gl.GL_TEXTURE_ENV
        answers = [
            int(gl.glGetTexEnviv(env, gl.GL_TEXTURE_ENV_MODE)),
            np.array(gl.glGetTexEnvfv(env, gl.GL_TEXTURE_ENV_COLOR)).tolist(),
            np.array(gl.glGetTexEnviv(env, gl.GL_TEXTURE_ENV_COLOR)).tolist(),
            int(gl.glGetTexEnviv(env, gl.GL_COMBINE_RGB)),
            int(gl.glGetTexEnviv(env, gl.GL_COMBINE_ALPHA)),
            int(gl.glGetTexEnviv(env, gl.GL_SOURCE2_RGB)),
            int(gl.glGetTexEnviv(env, gl.GL_OPERAND2_ALPHA)),
            float(gl.glGetTexEnvfv(env, gl.GL_ALPHA_SCALE)),
            float(gl.glGetTexEnvfv(env, gl.GL_RGB_SCALE)),
        ]
        gl.glActiveTexture(gl.GL_TEXTURE0)
        answers.append(int(gl.glGetTexEnviv(env, gl.GL_TEXTURE_ENV_MODE)))
        return answers

    emulated, native = both(program, SIZE)
    assert emulated.result[0] == native.result[0] == 0x8570  # GL_COMBINE
    assert np.allclose(emulated.result[1], native.result[1])
    assert emulated.result[2:] == native.result[2:]
    assert emulated.error == native.error == 0


def test_every_spelling_sets_the_units_coordinate():
    import app

    with app.headless(SIZE) as gl:
        gl.glActiveTexture(gl.GL_TEXTURE1)
        for name, args, expected in (
            ("glMultiTexCoord1s", (3,), (3.0, 0.0, 0.0, 1.0)),
            ("glMultiTexCoord2iv", ((1, 2),), (1.0, 2.0, 0.0, 1.0)),
            ("glMultiTexCoord3d", (0.5, 0.25, 0.125), (0.5, 0.25, 0.125, 1.0)),
            ("glMultiTexCoord4fvARB", ((0.1, 0.2, 0.3, 0.4),), (0.1, 0.2, 0.3, 0.4)),
        ):
            getattr(gl, name)(gl.GL_TEXTURE1, *args)
            assert np.allclose(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), expected), name
        with pytest.raises(TypeError, match="glMultiTexCoord2f: 2 coordinates, not 3"):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.1, 0.2, 0.3)
        with pytest.raises(TypeError, match="glMultiTexCoord2f"):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, "0.1", 0.2)
        # Mesa takes such a target's low 3 bits as the unit and records nothing (measured); the
        # emulation records GL_INVALID_ENUM, as GL does for a target that is no GL_TEXTUREi.
        gl.glMultiTexCoord2f(gl.GL_TEXTURE_2D, 0.1, 0.2)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert gl.glGetError() == 0


def test_push_attrib_saves_and_restores_every_units_texture_state_and_enables():
    """GL_TEXTURE_BIT saves each unit's binding, environment and the active unit, GL_ENABLE_BIT each
    unit's enables (GL 1.3 §6.1.14): after the pop the quad is the one of never having changed
    them, on both pipelines."""

    def setup(gl):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.7, 0.4, 0.8))

    def disturbed(gl):
        setup(gl)
        gl.glPushAttrib(gl.GL_TEXTURE_BIT | gl.GL_ENABLE_BIT)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 10)  # unit 1 now shows unit 0's texture
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glPopAttrib()
        assert gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE) == gl.GL_TEXTURE1
        quad(gl, units=(0,))  # unit 1 takes its current coordinate, which the pop put back

    def undisturbed(gl):
        setup(gl)
        quad(gl, units=(0,))

    emulated, _native = assert_exact(disturbed)
    assert_images_equal(emulated.image, both(undisturbed, SIZE)[0].image)


def test_push_attrib_current_bit_restores_every_units_current_coordinate():
    """GL_CURRENT_BIT holds each unit's current texture coordinate: unit 1's, changed inside, is
    back after the pop (nothing else changed between, where Mesa 22.3 would put the inner value
    back: tests/gl/test_attribute_stacks.py pins that)."""

    def program(gl, disturb):
        unit_texture(gl, 0, "GL_MODULATE")
        unit_texture(gl, 1, "GL_ADD")
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.3, 0.6)
        if disturb:
            gl.glPushAttrib(gl.GL_CURRENT_BIT)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.9, 0.1)
            gl.glPopAttrib()
        quad(gl, units=(0,))

    emulated, _native = assert_exact(lambda gl: program(gl, True))
    assert_images_equal(emulated.image, both(lambda gl: program(gl, False), SIZE)[0].image)
