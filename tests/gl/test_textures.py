"""2D textures against Mesa's fixed-function pipeline: every environment mode on every base format,
filters and wrap modes, unpacking, perspective, lighting, display lists and texture objects.
GL_NEAREST fetches are compared exactly; GL_LINEAR within 2/255 on 99.5 % of the pixels."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, both, match_fraction, tilted_solid

SIZE = (32, 32)
RNG = np.random.default_rng(13)
IMAGE = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)  # row 0 is the bottom (t = 0), as GL has it
COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_ALPHA": 1}
# (format of the data, internal format): every base format
BASES = [
    ("GL_RGBA", "GL_RGBA"),
    ("GL_RGB", "GL_RGB"),
    ("GL_LUMINANCE", "GL_LUMINANCE"),
    ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA"),
    ("GL_ALPHA", "GL_ALPHA"),
    ("GL_RGBA", "GL_INTENSITY"),
    ("GL_RGB", "GL_LUMINANCE"),  # converted: L is the red component
    ("GL_LUMINANCE", "GL_RGBA"),
    ("GL_RGBA", 3),  # GL 1.0's component count
]


def image_data(fmt: str, image=IMAGE) -> np.ndarray:
    return np.ascontiguousarray(image[..., : COMPONENTS[fmt]])


def load_texture(gl, fmt="GL_RGBA", internal="GL_RGBA", filt="GL_NEAREST", wrap="GL_REPEAT", image=IMAGE):
    internal = getattr(gl, internal) if isinstance(internal, str) else internal
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    height, width = image.shape[:2]
    data = image_data(fmt, image)
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, internal, width, height, 0, getattr(gl, fmt), gl.GL_UNSIGNED_BYTE, data
    )
    set_parameters(gl, filt, wrap)


def set_parameters(gl, filt="GL_NEAREST", wrap="GL_REPEAT") -> None:
    for pname, value in (
        ("GL_TEXTURE_MIN_FILTER", filt),
        ("GL_TEXTURE_MAG_FILTER", filt),
        ("GL_TEXTURE_WRAP_S", wrap),
        ("GL_TEXTURE_WRAP_T", wrap),
    ):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, pname), getattr(gl, value))


CORNERS = [(2, 3), (29, 1), (30, 30), (1, 28)]
TEXCOORDS = [(-0.3, -0.2), (1.4, -0.2), (1.3, 1.2), (-0.1, 1.1)]
COLORS = [(1.0, 0.5, 0.25, 0.5), (0.2, 0.9, 0.5, 1.0), (0.6, 0.3, 0.9, 0.8), (1.0, 1.0, 1.0, 1.0)]


def textured_quad(gl, corners=CORNERS, texcoords=TEXCOORDS, colors=COLORS) -> None:
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t), color in zip(corners, texcoords, colors, strict=True):
        gl.glColor4f(*color)
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


def assert_exact(program) -> None:
    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0
    assert len(np.unique(native.image.reshape(-1, 4), axis=0)) > 8, "the texture is not visible"


def assert_close(program, at_least=0.995) -> float:
    emulated, native = both(program, SIZE)
    fraction = match_fraction(emulated.image, native.image)
    assert fraction >= at_least, f"only {fraction:.4f} of pixels within 2/255"
    assert emulated.error == native.error == 0
    return fraction


# GL_DECAL is defined on RGB and RGBA textures only (test_decal_undefined_on_luminance_is_refused).
CASES = [
    (env, fmt, internal)
    for env in ("GL_MODULATE", "GL_REPLACE", "GL_ADD", "GL_BLEND")
    for fmt, internal in BASES
] + [("GL_DECAL", fmt, internal) for fmt, internal in BASES if internal in ("GL_RGB", "GL_RGBA", 3)]


@pytest.mark.parametrize(("env", "fmt", "internal"), CASES, ids=[f"{e}-{f}-{i}" for e, f, i in CASES])
def test_environment_on_every_base_format(env, fmt, internal):
    def program(gl):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
        load_texture(gl, fmt, internal)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.2, 0.6, 0.3))
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)

    assert_exact(program)


def test_decal_undefined_on_luminance_is_refused():
    import app

    with app.headless(SIZE) as gl:
        load_texture(gl, "GL_LUMINANCE", "GL_LUMINANCE")
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glEnable(gl.GL_TEXTURE_2D)
        with pytest.raises(NotImplementedError, match="GL_DECAL"):
            textured_quad(gl)
            gl.finish()


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
def test_nearest_fetches_are_exact_in_every_wrap_mode(wrap):
    def program(gl):
        load_texture(gl, wrap=wrap)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)

    assert_exact(program)


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
def test_linear_filtering_in_every_wrap_mode(wrap):
    def program(gl):
        load_texture(gl, filt="GL_LINEAR", wrap=wrap)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)

    assert_close(program)


@pytest.mark.parametrize(
    "store",
    [
        (("GL_UNPACK_ALIGNMENT", 4),),
        (("GL_UNPACK_ROW_LENGTH", 7), ("GL_UNPACK_SKIP_PIXELS", 2), ("GL_UNPACK_SKIP_ROWS", 1)),
    ],
    ids=["alignment 4", "row length and skips"],
)
def test_unpacking_as_gl_drawpixels_unpacks(store):
    data = RNG.integers(0, 256, 7 * 9 * 4, dtype=np.uint8)

    def program(gl):
        for pname, value in store:
            gl.glPixelStorei(getattr(gl, pname), value)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 5, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        set_parameters(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl, texcoords=[(0.02, 0.02), (0.98, 0.02), (0.98, 0.98), (0.02, 0.98)])

    assert_exact(program)


def perspective_floor(gl) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(60.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.0, -1.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for (x, y), (s, t) in zip(
        [(-2, -1), (2, -1), (2, 6), (-2, 6)], [(0, 0), (2, 0), (2, 4), (0, 4)], strict=True
    ):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def test_perspective_correct_coordinates():
    def program(gl):
        load_texture(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        perspective_floor(gl)

    assert_close(program)


def test_lit_and_modulated():
    def program(gl):
        load_texture(gl, "GL_RGB", "GL_RGB")
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        perspective_floor(gl)

    assert_close(program)


def test_texture_matrix():
    def program(gl):
        load_texture(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.5, 0.25, 0.0)
        gl.glRotatef(20.0, 0.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        textured_quad(gl)

    assert_close(program)


def test_objects_switch_delete_and_query():
    other = RNG.integers(0, 256, (4, 4, 4), dtype=np.uint8)

    def program(gl):
        first, second = (int(n) for n in gl.glGenTextures(2))
        before = bool(gl.glIsTexture(first))
        gl.glBindTexture(gl.GL_TEXTURE_2D, first)
        load_texture(gl)
        gl.glBindTexture(gl.GL_TEXTURE_2D, second)
        load_texture(gl, image=other)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, first)
        textured_quad(gl, corners=[(1.3, 1.1), (15.2, 1.7), (14.6, 15.4), (1.1, 14.8)])
        gl.glBindTexture(gl.GL_TEXTURE_2D, second)
        textured_quad(gl, corners=[(16.3, 1.1), (31.2, 1.7), (30.6, 15.4), (16.1, 14.8)])
        bound = int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D))
        gl.glDeleteTextures(1, [second])  # bound: texture 0 (no image, so no texturing) takes its place
        textured_quad(gl, corners=[(1.3, 16.1), (31.2, 16.7), (30.6, 31.4), (1.1, 30.8)])
        after = int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D))
        return before, bool(gl.glIsTexture(first)), bool(gl.glIsTexture(second)), bound - second, after

    emulated, native = both(program, SIZE)
    assert match_fraction(emulated.image, native.image, tolerance=0) >= 0.995  # texel for texel
    assert match_fraction(emulated.image, native.image) == 1.0
    assert emulated.result == native.result == (False, True, False, 0, 0)
    assert emulated.error == native.error == 0


def test_incomplete_texture_draws_untextured():
    def program(gl):
        load_texture(gl)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def list_quad(gl, sets_texcoords: bool) -> None:
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(CORNERS, TEXCOORDS, strict=True):
        if sets_texcoords:
            gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("sets", [True, False], ids=["list sets texcoords", "list leaves them to the call"])
def test_display_lists_do_not_bake_the_texture_coordinate(sets):
    def program(gl):
        load_texture(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glNewList(1, gl.GL_COMPILE)  # compiled with texturing off: played back with it on
        list_quad(gl, sets)
        gl.glEndList()
        gl.glEnable(gl.GL_TEXTURE_2D)
        for s in (0.1, 0.6):
            gl.glTexCoord2f(s, 0.3)
            gl.glCallList(1)
            gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glBegin(gl.GL_POINTS)  # the coordinate a list leaves current
        gl.glVertex2f(0.5, 31.5)
        gl.glEnd()

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_errors_are_the_ones_gl_names():
    def program(gl):
        errors = []
        gl.glBindTexture(gl.GL_TEXTURE_ENV, 1)
        errors.append(gl.glGetError())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT)
        errors.append(gl.glGetError())
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_LINEAR)
        errors.append(gl.glGetError())
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, -1, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        errors.append(gl.glGetError())
        gl.glBegin(gl.GL_POINTS)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glEnd()
        errors.append(gl.glGetError())
        return errors

    import app

    # PyOpenGL raises on the native pipeline's errors where its error checking is on (it is turned on
    # by other tests of the session), so the codes are those GL 1.1 names (as Mesa gives them).
    with app.headless(SIZE) as gl:
        errors = program(gl)
        assert gl.glGetError() == 0
    assert errors == [0x0500, 0x0500, 0x0500, 0x0501, 0x0502]


def test_unsupported_modes_name_the_function():
    import app

    with app.headless(SIZE) as gl:
        with pytest.raises(NotImplementedError, match="glTexEnv"):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_LOD_BIAS, 1)
        with pytest.raises(NotImplementedError, match="glTexImage2D"):  # no level 0 yet
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        with pytest.raises(NotImplementedError, match="gluBuild2DMipmaps"):
            gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 3, 5, gl.GL_RGB, gl.GL_FLOAT, bytes(256))
        assert gl.glGetError() == 0


@pytest.mark.parametrize("solid", ["glutSolidCube", "glutSolidSphere"])
def test_glut_solids_take_the_current_coordinate(solid, xvfb):
    def program(gl):
        load_texture(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexCoord2f(0.3, 0.6)
        tilted_solid(gl, solid)

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_a_textured_teapot_is_refused():
    import app

    with app.headless(SIZE) as gl:
        gl.glEnable(gl.GL_TEXTURE_2D)
        with pytest.raises(NotImplementedError, match="glutSolidTeapot"):
            gl.glutSolidTeapot(0.5)


def test_sub_image_replaces_a_rectangle():
    patch = RNG.integers(0, 256, (3, 5, 3), dtype=np.uint8)

    def program(gl):
        load_texture(gl, "GL_RGB", "GL_RGB")
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 4, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, patch)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)

    assert_exact(program)


@pytest.mark.parametrize("internal", ["GL_RGB", "GL_LUMINANCE"])
def test_copy_from_the_framebuffer(internal):
    def program(gl):
        textured_quad(gl, texcoords=[(0, 0)] * 4)  # a smooth-shaded quad to copy
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 4, 6, 8, 8, 0)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 20, 18, 3, 2)
        set_parameters(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl, corners=[(1.3, 1.1), (15.2, 1.7), (14.6, 15.4), (1.1, 14.8)])

    emulated, native = both(program, SIZE)
    assert match_fraction(emulated.image, native.image) >= 0.995
    assert emulated.error == native.error == 0


MIPMAP_FILTERS = [
    "GL_NEAREST_MIPMAP_NEAREST",
    "GL_LINEAR_MIPMAP_NEAREST",
    "GL_NEAREST_MIPMAP_LINEAR",
    "GL_LINEAR_MIPMAP_LINEAR",
]


def minified_floor(gl, min_filter: str) -> None:
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(6.0, 6.0, 1.0)  # many texels a pixel far off: every level shows
    gl.glMatrixMode(gl.GL_MODELVIEW)
    perspective_floor(gl)


@pytest.mark.parametrize("min_filter", MIPMAP_FILTERS)
def test_mipmap_levels_given_one_by_one(min_filter):
    images = [RNG.integers(0, 256, (size, size, 3), dtype=np.uint8) for size in (8, 4, 2, 1)]

    def program(gl):
        for level, level_image in enumerate(images):
            size = len(level_image)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, level, gl.GL_RGB, size, size, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, level_image
            )
        minified_floor(gl, min_filter)

    assert_close(program)


# Non-square textures too (their LOD: tests/gl/test_texture_lod.py).
GLU_CASES = [
    ((16, 16), "GL_NEAREST_MIPMAP_NEAREST"),
    ((16, 16), "GL_LINEAR_MIPMAP_LINEAR"),
    ((4, 16), "GL_NEAREST_MIPMAP_NEAREST"),
    ((4, 16), "GL_LINEAR_MIPMAP_NEAREST"),
    ((4, 16), "GL_LINEAR_MIPMAP_LINEAR"),
    ((16, 4), "GL_NEAREST_MIPMAP_LINEAR"),
]


@pytest.mark.parametrize(("shape", "min_filter"), GLU_CASES, ids=[f"{s[1]}x{s[0]}-{f}" for s, f in GLU_CASES])
def test_glu_build_2d_mipmaps_halves_as_libglu(shape, min_filter):
    image = RNG.integers(0, 256, (*shape, 4), dtype=np.uint8)

    def program(gl):
        gl.gluBuild2DMipmaps(
            gl.GL_TEXTURE_2D, gl.GL_RGBA, shape[1], shape[0], gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
        )
        minified_floor(gl, min_filter)

    assert_close(program)


def test_a_missing_level_leaves_the_texture_incomplete():
    images = [RNG.integers(0, 256, (size, size, 3), dtype=np.uint8) for size in (8, 4, 1)]  # no 2×2

    def program(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for level, data in enumerate(images):
            size = len(data)
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, level, gl.GL_RGB, size, size, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data
            )
        minified_floor(gl, "GL_NEAREST_MIPMAP_NEAREST")

    emulated, native = both(program, SIZE)
    assert_images_equal(emulated.image, native.image)
    assert emulated.error == native.error == 0


def test_the_listed_shader_has_the_texture_block_only_when_texturing():
    import app
    from app.gl.programs import expanded

    with app.headless(SIZE) as gl:
        textured_quad(gl)
        load_texture(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        textured_quad(gl)
        (plain_key, _, plain, _), (key, _, fragment, _) = gl.generated_shaders()
        assert "texture=()" in plain_key and "texture=((('modulate', 'rgba'" in key
        assert "u_texture" not in expanded(plain) and "u_texture0" in expanded(fragment)
        assert "u_texture1" not in expanded(fragment)  # unit 1 is off: none of its code
        assert gl.glGetError() == 0


def separate_specular_floor(gl, two_side=False, phong=False) -> None:
    load_texture(gl, "GL_RGB", "GL_RGB", filt="GL_LINEAR")
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 1.0, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 8.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    if phong:
        gl.glShadeModel(gl.PHONG)
    perspective_floor(gl)


@pytest.mark.parametrize("two_side", [False, True])
def test_separate_specular_is_added_after_texturing(two_side):
    assert_close(lambda gl: separate_specular_floor(gl, two_side))


def test_phong_adds_the_specular_after_texturing_too():
    """Mesa has no per-fragment lighting: the Phong variant's own secondary colour, which texturing
    must leave out, is what makes its picture brighter than the texture-modulated primary alone."""
    import app
    from app.scene.window_coordinates import window_coordinates

    pictures = []
    for control in ("GL_SEPARATE_SPECULAR_COLOR", "GL_SINGLE_COLOR"):
        with app.headless(SIZE) as gl:
            window_coordinates(gl, *SIZE)
            separate_specular_floor(gl, phong=True)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, getattr(gl, control))
            perspective_floor(gl)
            pictures.append(gl.read_image().astype(int))
            assert gl.glGetError() == 0
    separate, single = pictures
    assert (separate[..., :3] >= single[..., :3] - 2).all()  # the specular is added, not modulated
    assert (separate[..., :3] > single[..., :3] + 8).any()


def plain_quad(gl) -> None:
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in CORNERS:
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_linear_texgen(mode):
    plane = "GL_OBJECT_PLANE" if mode == "GL_OBJECT_LINEAR" else "GL_EYE_PLANE"

    def program(gl):
        load_texture(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTranslatef(3.3, 1.7, 0.0)  # the eye plane is taken through this modelview's inverse
        for coord, values in (("GL_S", (0.043, 0.011, 0.0, 0.1)), ("GL_T", (-0.007, 0.037, 0.0, 0.05))):
            gl.glTexGeni(getattr(gl, coord), gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
            gl.glTexGenfv(getattr(gl, coord), getattr(gl, plane), values)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glLoadIdentity()
        gl.glRotatef(4.0, 0.0, 0.0, 1.0)
        plain_quad(gl)

    assert_close(program)


@pytest.mark.parametrize("normalize", [False, True])
def test_sphere_map(normalize):
    from tests.lighting_harness import camera, sphere

    def program(gl):
        load_texture(gl, filt="GL_LINEAR")
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        if normalize:
            gl.glEnable(gl.GL_NORMALIZE)
        gl.glEnable(gl.GL_DEPTH_TEST)
        camera(gl)
        gl.glRotatef(25.0, 1.0, 0.5, 0.0)
        sphere(gl, 1.2)

    assert_close(program)
