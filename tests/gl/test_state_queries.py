"""glGet{Boolean,Integer,Float,Double}v and glIsEnabled against Mesa, table-driven: every pname the
emulation answers (app/gl/state_calls.py's QUERIES, app/gl/state_queries.py's NAMESPACE_QUERIES,
the capabilities) read with all four getters, and every capability with glIsEnabled, in a fresh
context and after every piece of state was changed (tests/gl/attribute_scene.py) — equal to
Mesa's answers. Then glGetString, and the errors of unknown names."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.enums import GL
from app.gl.client_arrays import ARRAYS as CLIENT_ARRAYS
from app.gl.state_calls import CAPABILITIES, QUERIES
from app.gl.state_queries import NAMESPACE_QUERIES, NORMALIZED, UNIMPLEMENTED_CAPS
from tests.gl import attribute_scene as scene

NAMES: dict[int, str] = {}
for _name, _value in GL.items():  # the shortest of a value's names: GL 1.x's, not an extension's
    if _value not in NAMES or len(_name) < len(NAMES[_value]):
        NAMES[_value] = _name
PNAMES = sorted({*QUERIES, *NAMESPACE_QUERIES, *CAPABILITIES, *CLIENT_ARRAYS})
CAPS = sorted({*CAPABILITIES, *UNIMPLEMENTED_CAPS, *CLIENT_ARRAYS})
GETTERS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")
# Mesa computes matrices and the raster position in float32, the emulation in float64.
FLOAT_TOLERANCE = 2e-6
# A normalised integer is 2^31 · x: float32's rounding of x is some hundred units of it.
NORMALIZED_TOLERANCE = 1024
# Where the emulation answers differently on purpose: (its answer, Mesa's).
KNOWN = {
    "GL_MAX_CLIP_PLANES": ([6.0], [8.0]),  # six planes emulated (app/gl/clip_planes.py)
    "GL_MAX_TEXTURE_UNITS": ([2.0], [8.0]),  # two texture units (app/gl/texture_units.py)
    "GL_MAX_TEXTURE_COORDS": ([2.0], [8.0]),
}


def queries(program, size=(8, 8), fixed_function="emulated") -> dict:
    """(pname name, getter) -> the answer as a list of floats, after `program`."""
    with app.headless(size, backend="auto", fixed_function=fixed_function) as gl:
        program(gl)
        out = {}
        for pname in PNAMES:
            for getter in GETTERS:
                value = getattr(gl, getter)(pname)
                out[NAMES[pname], getter] = np.ravel(np.asarray(value, dtype=np.float64)).tolist()
        for cap in CAPS:
            out[NAMES[cap], "glIsEnabled"] = [float(bool(gl.glIsEnabled(cap)))]
        assert gl.glGetError() == 0, f"{fixed_function}: a GL error after the queries"
    return out


def differences(emulated: dict, native: dict, known: dict | None = None) -> list[str]:
    """What differs beyond the tolerances; `known`: name -> (ours, Mesa's), a difference expected
    exactly so (glGetBooleanv may agree where the numbers differ)."""
    known = {**KNOWN, **(known or {})}
    out = []
    for key, ours in emulated.items():
        theirs = native[key]
        name, getter = key
        if name in known:
            if (ours, theirs) != known[name] and not (getter == "glGetBooleanv" and ours == theirs):
                out.append(f"{getter}({name}): {ours}, native {theirs}, known as {known[name]}")
            continue
        if len(ours) != len(theirs):
            out.append(f"{getter}({name}): {ours} != native {theirs}")
            continue
        a, b = np.array(ours), np.array(theirs)
        if getter in ("glGetFloatv", "glGetDoublev"):
            close = np.allclose(a, b, rtol=FLOAT_TOLERANCE, atol=FLOAT_TOLERANCE)
        elif getter == "glGetIntegerv" and GL[name] in NORMALIZED:
            close = bool(np.all(np.abs(a - b) <= NORMALIZED_TOLERANCE))
        else:
            close = bool(np.all(a == b))
        if not close:
            out.append(f"{getter}({name}): {ours} != native {theirs}")
    return out


def assert_queries_match(program, size=(8, 8), known: dict | None = None) -> None:
    wrong = differences(queries(program, size), queries(program, size, "native"), known)
    assert not wrong, f"{len(wrong)} answers differ from Mesa's:\n" + "\n".join(wrong)


def test_every_query_of_a_fresh_context():
    assert_queries_match(lambda gl: None, (24, 16))


def test_every_query_after_the_base_state():
    assert_queries_match(scene.base, (24, 16))


def test_every_query_after_every_state_changed():
    def program(gl):
        scene.base(gl)
        scene.disturb(gl)

    assert_queries_match(program, (24, 16))


@pytest.mark.parametrize(
    "value", [0.0, 0.25, 0.5, 1.0 / 3.0, 1.0, 1.5, 2.5, -0.5, -2.5], ids=lambda v: f"{v:g}"
)
def test_integer_conversions_of_colours_and_other_floats(value):
    """Colours and depths map onto the int range, other floats round half away from zero."""

    def program(gl):
        gl.glClearColor(value, -value, value / 2, 1.0)  # clamped to [0, 1]
        gl.glColor4f(value, -value, value / 3, 1.0)  # kept as given
        gl.glClearDepth(abs(value) / 3)
        gl.glFogf(gl.GL_FOG_START, value)
        gl.glPointSize(abs(value) + 0.5)

    assert_queries_match(program)


def test_get_string_names_version_and_extensions():
    with app.headless((8, 8), backend="auto") as gl:
        version = gl.glGetString(gl.GL_VERSION)
        major, minor = version.split()[0].split(b".")[:2]
        assert (int(major), int(minor)) == (1, 1), version
        assert b"emulated on" in version and gl.ctx.info["GL_RENDERER"].encode() in version
        assert gl.glGetString(gl.GL_VENDOR) == b"Datorgrafik"
        assert gl.ctx.info["GL_RENDERER"].encode() in gl.glGetString(gl.GL_RENDERER)
        extensions = gl.glGetString(gl.GL_EXTENSIONS).split()
        assert b"GL_EXT_rescale_normal" in extensions and b"GL_DATORGRAFIK_phong_shading" in extensions
        # Not implemented, so not listed: what lesson45 of pyopengl-demo looks for.
        assert b"GL_ARB_vertex_buffer_object" not in extensions
        assert b"GL_ARB_multitexture" in extensions  # lesson6-multi's test (app/gl/texture_units.py)
        assert gl.glGetError() == 0
        # The GLSL that program objects take (app/gl/glsl_source.py's prelude).
        assert gl.glGetString(gl.GL_SHADING_LANGUAGE_VERSION) == b"1.20"
        assert gl.glGetError() == 0


def test_listed_extensions_are_ones_mesa_has_too():
    """Each GL extension the emulation lists names features Mesa's compatibility profile has (the
    project's own aside), so a program that branches on one behaves alike on both."""
    with app.headless((8, 8), backend="auto") as gl:
        ours = set(gl.glGetString(gl.GL_EXTENSIONS).split())
    with app.headless((8, 8), backend="auto", fixed_function="native") as gl:
        theirs = set(gl.glGetString(gl.GL_EXTENSIONS).split())
    assert {e for e in ours if not e.startswith(b"GL_DATORGRAFIK_")} <= theirs


def _error_after(gl, function, *args):
    try:
        value = function(*args)
    except Exception as exc:  # natively PyOpenGL raises the error it finds
        return int(getattr(exc, "err", -1)), None
    return gl.glGetError(), value


@pytest.mark.parametrize("fixed_function", ["emulated", "native"])
def test_unknown_names_are_invalid_enum(fixed_function):
    with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
        assert _error_after(gl, gl.glIsEnabled, 0x1234)[0] == gl.GL_INVALID_ENUM
        assert _error_after(gl, gl.glGetString, 0x1234)[0] == gl.GL_INVALID_ENUM
        assert gl.glGetError() == 0


def test_unknown_pnames_of_the_getters():
    """A number that is no GL enum is GL_INVALID_ENUM (PyOpenGL refuses one before Mesa sees it,
    so this is the emulation's side alone); a GL enum the emulation does not keep is refused by
    name."""
    with app.headless((8, 8), backend="auto") as gl:
        for getter in GETTERS:
            assert getattr(gl, getter)(0x1234) is None
            assert gl.glGetError() == gl.GL_INVALID_ENUM
        with pytest.raises(NotImplementedError, match="glGetIntegerv: pname"):
            gl.glGetIntegerv(gl.GL_CURRENT_INDEX)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glRasterPos2f(0.0, 0.0)  # GL lights the raster colour: not emulated, so not answered
        with pytest.raises(NotImplementedError, match="GL_CURRENT_RASTER_COLOR"):
            gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR)


@pytest.mark.parametrize("dither", [True, False])
def test_dither_is_kept_and_changes_no_pixel(dither):
    """GL_DITHER starts on and is accepted both ways; at 8 bits a channel Mesa's picture is the
    same with it on or off, and so is the emulation's: a smooth ramp, exactly equal."""
    from tests.lighting_harness import assert_matches

    def program(gl):
        assert gl.glIsEnabled(gl.GL_DITHER)
        (gl.glEnable if dither else gl.glDisable)(gl.GL_DITHER)
        assert bool(gl.glIsEnabled(gl.GL_DITHER)) == dither
        gl.glBegin(gl.GL_QUADS)
        for x, y, c in ((-1, -1, 0.0), (1, -1, 1.0), (1, 1, 1.0), (-1, 1, 0.0)):
            gl.glColor3f(0.3 * c, 0.6 * c, c)
            gl.glVertex2f(x, y)
        gl.glEnd()

    assert_matches(program, (64, 8), at_least=1.0)


def _getter_answers(gl) -> dict:
    out = {}
    for function in ("glGetTexEnvfv", "glGetTexEnviv"):
        for pname in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR"):
            out[function, pname] = getattr(gl, function)(gl.GL_TEXTURE_ENV, getattr(gl, pname))
    for function in ("glGetTexGenfv", "glGetTexGeniv", "glGetTexGendv"):
        for coord in ("GL_S", "GL_T"):
            for pname in ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE"):
                out[function, coord, pname] = getattr(gl, function)(getattr(gl, coord), getattr(gl, pname))
    out["glGetPolygonStipple"] = gl.glGetPolygonStipple()
    return out


@pytest.mark.parametrize("changed", [False, True], ids=["initial", "changed"])
def test_tex_env_tex_gen_and_stipple_getters(changed):
    """Each answer's type, shape and value as PyOpenGL's on Mesa (a scalar where GL gives one
    value; the environment colour as integers on the int range; planes truncated)."""
    import struct

    answers = {}
    for fixed_function in ("emulated", "native"):
        with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
            if changed:
                gl.glTranslatef(0.5, -1.0, 0.0)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
                gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 1.0))
                gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
                gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (2.4, -3.5, 0.25, 1.0))
                gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, (1.0, 2.0, 0.5, 0.0))
                gl.glPolygonStipple(struct.pack("32I", *(0x80000001 + i * 0x01010100 for i in range(32))))
            answers[fixed_function] = _getter_answers(gl)
            assert gl.glGetError() == 0
    for key, theirs in answers["native"].items():
        ours = answers["emulated"][key]
        assert type(ours) is type(theirs) and np.shape(ours) == np.shape(theirs), key
        assert np.asarray(ours).dtype == np.asarray(theirs).dtype, key
        np.testing.assert_allclose(ours, theirs, rtol=1e-6, err_msg=str(key))


def test_list_index_and_mode_while_compiling():
    for fixed_function in ("emulated", "native"):
        with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
            seen = [(gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE))]
            for name, mode in ((7, gl.GL_COMPILE), (9, gl.GL_COMPILE_AND_EXECUTE)):
                gl.glNewList(name, mode)
                seen.append((gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)))
                gl.glEndList()
            seen.append((gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)))
            assert seen == [(0, 0), (7, gl.GL_COMPILE), (9, gl.GL_COMPILE_AND_EXECUTE), (0, 0)], (
                fixed_function
            )
            assert gl.glGetError() == 0


def test_raster_distance_after_raster_pos_window_pos_and_bitmaps():
    from tests.gl.attribute_scene import BITMAP

    def program(gl):
        gl.glTranslatef(0.3, 0.4, -0.5)
        gl.glRasterPos3f(0.5, 0.0, 0.5)
        gl.glBitmap(8, 8, 0.0, 0.0, 3.0, 1.0, BITMAP)  # moves the position, keeps the distance
        gl.glRasterPos3f(0.0, 0.0, 9.0)  # clipped: invalid, the distance as it was

    assert_queries_match(program)
    assert_queries_match(lambda gl: (gl.glRasterPos2f(0.2, 0.1), gl.glWindowPos2f(3.0, 3.0)))


def test_raster_texture_coordinates_through_the_texture_matrix():
    def program(gl):
        gl.glTexCoord4f(0.2, 0.4, 0.6, 2.0)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.5, 0.0, 0.0)
        gl.glScalef(2.0, 3.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRasterPos2f(0.0, 0.0)

    assert_queries_match(program)
    assert_queries_match(lambda gl: (program(gl), gl.glWindowPos2f(1.0, 1.0)))  # untransformed
    assert_queries_match(lambda gl: (program(gl), gl.glRasterPos3f(0.0, 0.0, 9.0)))  # kept
    with app.headless((8, 8), backend="auto") as gl:
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glRasterPos2f(0.0, 0.0)
        with pytest.raises(NotImplementedError, match="GL_CURRENT_RASTER_TEXTURE_COORDS"):
            gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)
