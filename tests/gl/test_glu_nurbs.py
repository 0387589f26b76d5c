"""GLU NURBS against libGLU on Mesa: lit surfaces (bicubic hills as molehill draws them, a B-spline
surface of several Bezier patches, a rational one, one with colour and texture-coordinate maps)
under each sampling method and tolerance, curves, inside display lists, the properties read back,
and what the emulation refuses."""

from __future__ import annotations

import numpy as np
import pytest
from lighting_harness import assert_matches, camera, render

import app

KNOTS = (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0)


def hill(pull=6.0):
    pts = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            pts[u, v] = (2.0 * u - 3.0, 2.0 * v - 3.0, 0.0)
            if u in (1, 2) and v in (1, 2):
                pts[u, v, 2] = pull
    pts[3, 3, 2] = 3.0
    pts[1, 1, 2] = pull * 1.8
    return pts


def wave(n=6):
    """A 6x6 bicubic B-spline: uniform interior knots make 3x3 Bezier patches."""
    pts = np.zeros((n, n, 3), np.float32)
    for u in range(n):
        for v in range(n):
            pts[u, v] = (6.0 * u / (n - 1) - 3.0, 6.0 * v / (n - 1) - 3.0, 1.5 * np.sin(u * 1.3 + v))
    return pts


WAVE_KNOTS = (0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0)


def cone():
    """A patch whose first row collapses to one point (a zero u-derivative along that edge)."""
    pts = hill()
    pts[0, :] = (-3.0, 0.0, 4.0)
    return pts


def lit(gl, distance=14.0):
    camera(gl, distance)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)


def surface(gl, pts, knots=KNOTS, properties=(), normal_map=True, tknots=None):
    n = gl.gluNewNurbsRenderer()
    for name, value in properties:
        gl.gluNurbsProperty(n, getattr(gl, name), value if not isinstance(value, str) else getattr(gl, value))
    gl.gluBeginSurface(n)
    if normal_map:
        gl.gluNurbsSurface(n, knots, tknots or knots, pts, gl.GL_MAP2_NORMAL)
    gl.gluNurbsSurface(n, knots, tknots or knots, pts, gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(n)
    gl.gluDeleteNurbsRenderer(n)


@pytest.mark.parametrize("tolerance", [50.0, 20.0, 5.0, 3.0, 1.0, 0.5])
def test_a_hill_matches_libglu(tolerance):
    assert_matches(
        lambda gl: (lit(gl), surface(gl, hill(), properties=[("GLU_SAMPLING_TOLERANCE", tolerance)])),
        (32, 32),
    )


def test_molehill_s_display_list_matches_libglu():
    """molehill's way: the surfaces compiled into a list (the tessellation is the compile time's),
    the normal map the control points themselves, GL_NORMALIZE on."""

    def program(gl):
        lit(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.0, 0.1, 1.0))
        surface(gl, hill(), properties=[("GLU_SAMPLING_TOLERANCE", 5.0)])
        gl.glEndList()
        gl.glCallList(lst)

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("tolerance", [50.0, 10.0, 2.0])
def test_a_b_spline_of_several_patches_matches_libglu(tolerance):
    props = [("GLU_SAMPLING_TOLERANCE", tolerance)]
    assert_matches(lambda gl: (lit(gl), surface(gl, wave(), WAVE_KNOTS, props)), (32, 32))


@pytest.mark.parametrize(
    "properties",
    [
        [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR")],
        [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.1)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE")],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 7.0), ("GLU_V_STEP", 3.0)],
        [("GLU_U_STEP", 5.0), ("GLU_V_STEP", 8.0), ("GLU_SAMPLING_TOLERANCE", 1.0)],
    ],
    ids=["parametric", "parametric-fine", "domain", "domain-steps", "path-steps"],
)
def test_sampling_methods_match_libglu(properties):
    assert_matches(lambda gl: (lit(gl), surface(gl, hill(), properties=properties)), (32, 32))


def test_a_rational_surface_matches_libglu():
    """GL_MAP2_VERTEX_4: homogeneous control points, weights that pull the middle up."""
    pts = np.concatenate([hill(), np.ones((4, 4, 1), np.float32)], axis=2)
    pts[1:3, 1:3] *= 2.5  # weight 2.5 on the middle points (homogeneous: x w, y w, z w, w)

    def program(gl):
        lit(gl)
        n = gl.gluNewNurbsRenderer()
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_NORMAL)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, pts, gl.GL_MAP2_VERTEX_4)
        gl.gluEndSurface(n)

    assert_matches(program, (32, 32))


def test_colour_and_texture_maps_match_libglu():
    """An unlit surface coloured by a GL_MAP2_COLOR_4 map, then one textured through a
    GL_MAP2_TEXTURE_COORD_2 map with GL_NEAREST (texel fetches exact)."""
    colours = np.random.default_rng(3).random((4, 4, 4)).astype(np.float32)
    texcoords = np.stack(np.meshgrid(np.linspace(0, 2, 4), np.linspace(0, 3, 4), indexing="ij"), -1)

    def program(gl):
        camera(gl, 14.0)
        gl.glColor4f(1.0, 1.0, 1.0, 1.0)  # set once: Mesa's fresh context slips (see below)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        n = gl.gluNewNurbsRenderer()
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, colours, gl.GL_MAP2_COLOR_4)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(2.0), gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)
        image = (np.indices((4, 4)).sum(0) % 2 * 255).astype(np.uint8).repeat(3).reshape(4, 4, 3)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTranslatef(0.0, 0.0, -4.0)
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, texcoords.astype(np.float32), gl.GL_MAP2_TEXTURE_COORD_2)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(-2.0), gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)
        gl.glDisable(gl.GL_TEXTURE_2D)

    assert_matches(program, (32, 32))


def curve_scene(gl, properties=(), knots=(0, 0, 0, 0, 1, 2, 3, 3, 3, 3)):
    camera(gl, 6.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1.0, 0.8, 0.2)
    pts = np.array(
        [[-2, -1.5, 0], [-1.5, 2, 0], [0, -2, 0], [0.5, 2, 0], [1.5, -1, 0], [2, 1.5, 0]], np.float32
    )
    n = gl.gluNewNurbsRenderer()
    for name, value in properties:
        gl.gluNurbsProperty(n, getattr(gl, name), value if not isinstance(value, str) else getattr(gl, value))
    gl.gluBeginCurve(n)
    gl.gluNurbsCurve(n, np.array(knots, np.float32), pts, gl.GL_MAP1_VERTEX_3)
    gl.gluEndCurve(n)


@pytest.mark.parametrize(
    "properties",
    [
        [],
        [("GLU_SAMPLING_TOLERANCE", 5.0)],
        [("GLU_SAMPLING_TOLERANCE", 0.5)],
        [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR")],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 4.0)],
    ],
    ids=["default", "tolerance-5", "subdivided", "parametric", "domain"],
)
def test_curves_match_libglu(properties):
    assert_matches(lambda gl: curve_scene(gl, properties), (32, 32))


def test_culling_drops_a_surface_outside_the_view():
    def program(gl):
        lit(gl)
        surface(gl, hill(), properties=[("GLU_CULLING", 1.0)])  # inside: drawn
        gl.glTranslatef(40.0, 0.0, 0.0)
        surface(gl, hill(), properties=[("GLU_CULLING", 1.0)])  # outside: culled

    assert_matches(program, (32, 32))


def test_sampling_matrices_loaded_by_hand_match_libglu():
    """GLU_AUTO_LOAD_MATRIX off and gluLoadSamplingMatrices with a viewport four times the
    window's: a finer tessellation than the window's own would give."""

    def program(gl):
        lit(gl)
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_AUTO_LOAD_MATRIX, 0.0)
        model = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        projection = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.gluLoadSamplingMatrices(n, model, projection, (0, 0, 128, 128))
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_NORMAL)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)

    assert_matches(program, (32, 32))


def test_properties_read_back_as_libglu_reports_them():
    with app.headless((8, 8), backend="auto", fixed_function="emulated") as gl:
        n = gl.gluNewNurbsRenderer()
        assert gl.gluGetNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE) == 50.0
        assert gl.gluGetNurbsProperty(n, gl.GLU_SAMPLING_METHOD) == gl.GLU_PATH_LENGTH
        assert gl.gluGetNurbsProperty(n, gl.GLU_DISPLAY_MODE) == gl.GLU_FILL
        assert gl.gluGetNurbsProperty(n, gl.GLU_U_STEP) == 100.0
        assert gl.gluGetNurbsProperty(n, gl.GLU_AUTO_LOAD_MATRIX) == 1.0
        assert gl.gluGetNurbsProperty(n, gl.GLU_CULLING) == 0.0
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE, 7.5)
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_METHOD, gl.GLU_DOMAIN_DISTANCE)
        gl.gluNurbsProperty(n, gl.GLU_V_STEP, 12.0)
        gl.gluNurbsProperty(n, gl.GLU_CULLING, 1.0)
        assert gl.gluGetNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE) == 7.5
        assert gl.gluGetNurbsProperty(n, gl.GLU_SAMPLING_METHOD) == gl.GLU_DOMAIN_DISTANCE
        assert gl.gluGetNurbsProperty(n, gl.GLU_V_STEP) == 12.0
        assert gl.gluGetNurbsProperty(n, gl.GLU_CULLING) == 1.0
        gl.gluDeleteNurbsRenderer(n)
        assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize(
    "call, named",
    [
        (lambda gl, n: gl.gluBeginTrim(n), "gluBeginTrim"),
        (lambda gl, n: gl.gluPwlCurve(n, np.zeros((3, 2), np.float32), gl.GLU_MAP1_TRIM_2), "gluPwlCurve"),
    ],
    ids=["trim", "pwl"],
)
def test_what_the_emulation_refuses_is_named(call, named):
    with app.headless((8, 8), backend="auto", fixed_function="emulated") as gl:
        n = gl.gluNewNurbsRenderer()
        with pytest.raises(NotImplementedError, match=named):
            call(gl, n)


def surface_on(gl, n):
    gl.gluBeginSurface(n)
    gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(n)


@pytest.mark.parametrize(
    "properties",
    [
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"), ("GLU_SAMPLING_TOLERANCE", 2.0)],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_SAMPLING_TOLERANCE", 5.0)],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_SAMPLING_TOLERANCE", 1.0)],
        [
            ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
            ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
            ("GLU_U_STEP", 6.0),
            ("GLU_V_STEP", 4.0),
        ],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"), ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE")],
    ],
    ids=[
        "patch",
        "patch-fine",
        "polygon-coarse",
        "polygon",
        "polygon-subdivided",
        "polygon-domain",
        "patch-domain",
    ],
)
def test_outline_display_modes_match_libglu(properties):
    def program(gl):
        lit(gl)
        surface(gl, hill(), properties=properties)
        surface(gl, wave(), WAVE_KNOTS, properties)

    assert_matches(program, (32, 32))


def test_a_surface_is_filled_whatever_the_polygon_mode_and_the_mode_comes_back():
    """libGLU sets GL_FILL on both faces for the surface and restores what it read: the line mode
    the program set applies to the quad after it, in immediate mode and from a list."""

    def program(gl):
        lit(gl)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        surface(gl, hill(), properties=[("GLU_SAMPLING_TOLERANCE", 5.0)])
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glCallList(lst)  # back to (GL_LINE, GL_FILL), the modes at compile time
        gl.glNormal3f(0.0, 0.0, 1.0)  # Mesa's normal after a normal map slips (see below)
        gl.glRectf(-3.0, -3.0, 3.0, -1.0)
        gl.glTranslatef(0.0, 0.0, 2.0)
        surface(gl, hill(-2.0))

    assert_matches(program, (32, 32))


def test_the_current_colour_after_a_colour_map_is_the_one_before():
    """GL's evaluators leave the current values alone (Mesa saves and restores its vertex around
    each glEvalCoord). Mesa slips where its vertex layout changes: with a normal map its current
    normal becomes the colour's red, green and blue, and a colour map after a three-component
    colour (or none) leaves zeros; the emulation keeps what GL specifies (README)."""
    colours = np.random.default_rng(3).random((4, 4, 4)).astype(np.float32)
    seen = {}
    for pipeline in ("emulated", "native"):
        with app.headless((8, 8), backend="auto", fixed_function=pipeline) as gl:
            camera(gl, 14.0)
            gl.glColor4f(0.2, 0.4, 0.6, 1.0)  # four components: Mesa's layout unchanged
            gl.glNormal3f(0.0, 0.6, 0.8)
            n = gl.gluNewNurbsRenderer()
            gl.gluBeginSurface(n)
            gl.gluNurbsSurface(n, KNOTS, KNOTS, colours, gl.GL_MAP2_COLOR_4)
            gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
            gl.gluEndSurface(n)
            seen[pipeline] = np.concatenate(
                [gl.glGetFloatv(gl.GL_CURRENT_NORMAL), gl.glGetFloatv(gl.GL_CURRENT_COLOR)]
            )
            assert gl.glGetError() == gl.GL_NO_ERROR
    np.testing.assert_allclose(seen["emulated"], seen["native"], atol=1e-6)
    np.testing.assert_allclose(seen["emulated"], [0.0, 0.6, 0.8, 0.2, 0.4, 0.6, 1.0], atol=1e-6)


def ribbon(nu, nv):
    pts = np.zeros((nu, nv, 3), np.float32)
    for u in range(nu):
        for v in range(nv):
            pts[u, v] = (6.0 * u / (nu - 1) - 3.0, 6.0 * v / (nv - 1) - 3.0, 2.0 * np.cos(u + 0.7 * v))
    return pts


@pytest.mark.parametrize(
    "so, to, tolerance",
    [(3, 4, 50.0), (3, 4, 4.0), (2, 4, 50.0), (2, 4, 3.0), (4, 2, 50.0), (4, 2, 3.0), (2, 2, 10.0)],
)
def test_orders_and_linear_directions_match_libglu(so, to, tolerance):
    """Quadratic and linear directions (libGLU's slicer picks its rectangle split by linearity)."""
    nu, nv = so + 1, to + 2
    s_knots = tuple([0.0] * so + [1.0] * (nu - so) + [2.0] * so)
    t_knots = tuple([0.0] * to + [1.0, 2.0] + [3.0] * to)

    def program(gl):
        lit(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE, tolerance)
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, s_knots, t_knots, ribbon(nu, nv), gl.GL_MAP2_VERTEX_3)
        gl.gluNurbsSurface(n, s_knots, t_knots, ribbon(nu, nv), gl.GL_MAP2_NORMAL)
        gl.gluEndSurface(n)

    assert_matches(program, (32, 32))


def test_uniform_unclamped_knots_match_libglu():
    knots = tuple(float(k) for k in range(9))  # 5 points, order 4: the valid range [3, 5]
    pts = ribbon(5, 5)
    assert_matches(lambda gl: (lit(gl), surface(gl, pts, knots, [("GLU_SAMPLING_TOLERANCE", 4.0)])), (32, 32))


def test_a_fine_multi_patch_surface_in_a_larger_window_matches_libglu():
    props = [("GLU_SAMPLING_TOLERANCE", 1.5)]
    assert_matches(lambda gl: (lit(gl), surface(gl, wave(), WAVE_KNOTS, props)), (64, 64))


def test_coloured_and_rational_curves_match_libglu():
    knots = np.array((0, 0, 0, 1, 1, 1), np.float32)  # quadratic: a rational arc
    arc = np.array([[1, 0, 0, 1], [1, 1, 0, 1], [0, 2, 0, 2]], np.float32) * np.array(
        [[1], [0.7071], [1]], np.float32
    )
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)

    def program(gl):
        camera(gl, 4.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE, 2.0)
        gl.gluBeginCurve(n)
        gl.gluNurbsCurve(n, knots, colours, gl.GL_MAP1_COLOR_4)
        gl.gluNurbsCurve(n, knots, arc, gl.GL_MAP1_VERTEX_4)
        gl.gluEndCurve(n)
        gl.glColor4f(1.0, 1.0, 0.0, 1.0)
        gl.glTranslatef(-1.0, -0.5, 0.0)
        gl.gluNurbsCurve(n, knots, arc[:, :3] / arc[:, 3:], gl.GL_MAP1_VERTEX_3)  # outside begin/end

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("normal_map", [False, True])
def test_auto_normal_surfaces_match_libglu(rational, normal_map):
    """GL_AUTO_NORMAL: Mesa's normals from the vertex map's partial derivatives (replacing a normal
    map's), for a polynomial and a rational surface."""

    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        pts = hill()
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE, 5.0)
        gl.gluBeginSurface(n)
        if normal_map:
            gl.gluNurbsSurface(n, KNOTS, KNOTS, wave(4), gl.GL_MAP2_NORMAL)
        if rational:
            h = np.concatenate([pts, np.ones((4, 4, 1), np.float32)], axis=2)
            h[1:3, 1:3] *= 2.0
            gl.gluNurbsSurface(n, KNOTS, KNOTS, h, gl.GL_MAP2_VERTEX_4)
        else:
            gl.gluNurbsSurface(n, KNOTS, KNOTS, pts, gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)
        gl.glDisable(gl.GL_AUTO_NORMAL)

    assert_matches(program, (32, 32))


def test_flat_and_ruled_patches_under_parametric_error_match_libglu():
    """The parametric-error branches where a second derivative vanishes: a flat cubic patch (all
    of them: only the twist decides) and one curved in u only."""
    flat = np.zeros((4, 4, 3), np.float32)
    ruled = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            flat[u, v] = (2.0 * u - 3.0, 2.0 * v - 3.0 + 0.4 * u * v, 0.0)
            ruled[u, v] = (2.0 * u - 3.0, 2.0 * v - 3.0, 3.0 * (u in (1, 2)))
    props = [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.2)]

    def program(gl):
        lit(gl)
        gl.glNormal3f(0.0, 0.3, 0.95)
        surface(gl, flat, properties=props, normal_map=False)
        gl.glTranslatef(0.0, 0.0, 2.0)
        surface(gl, ruled, properties=props, normal_map=False)

    assert_matches(program, (32, 32))


def test_a_surface_reaching_behind_the_eye_matches_libglu():
    """Control points on both sides of the eye: their w's signs differ, so libGLU samples by the
    U/V step counts instead (GL clips what is behind)."""
    pts = hill()
    pts[3, :, 2] = 20.0  # the far row pulled past the eye (the camera sits at z = 14)

    def program(gl):
        lit(gl)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -14.0)
        gl.glNormal3f(0.0, 0.0, 1.0)
        surface(gl, pts, properties=[("GLU_U_STEP", 6.0), ("GLU_V_STEP", 5.0)], normal_map=False)

    assert_matches(program, (32, 32))


@pytest.mark.parametrize(
    "knots",
    [
        (0.0, 0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0),  # decreasing
        (0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0),  # multiplicity 5 > order 4
        (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0),  # empty valid range
    ],
    ids=["decreasing", "multiplicity", "empty-range"],
)
def test_invalid_knots_drop_the_map_as_libglu(knots):
    def program(gl):
        lit(gl)
        surface(gl, hill(), knots=KNOTS)  # drawn
        gl.glTranslatef(0.0, 0.0, 3.0)
        surface(gl, hill(), knots=knots)  # both maps dropped: nothing drawn
        gl.glTranslatef(0.0, 0.0, -6.0)
        gl.glNormal3f(0.0, 0.6, 0.8)  # Mesa's normal after a normal map slips (README)
        n = gl.gluNewNurbsRenderer()
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, knots, KNOTS, hill(), gl.GL_MAP2_NORMAL)  # dropped: no normals
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)

    assert_matches(program, (32, 32))


def test_the_error_callback_gets_libglu_s_knot_errors():
    errors = []
    with app.headless((8, 8), backend="auto", fixed_function="emulated") as gl:
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsCallback(n, gl.GLU_NURBS_ERROR, errors.append)
        gl.gluNurbsSurface(n, (0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 1.0), KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
        gl.gluNurbsCurve(n, np.zeros(4, np.float32), np.zeros((1, 3), np.float32), gl.GL_MAP1_VERTEX_3)
        assert gl.glGetError() == gl.GL_NO_ERROR
    assert errors == [100254, 100252]  # GLU_NURBS_ERROR4 (decreasing), GLU_NURBS_ERROR2 (too few knots)


def test_auto_load_off_without_matrices_samples_in_object_space_as_libglu():
    """GLU_AUTO_LOAD_MATRIX off and no gluLoadSamplingMatrices: libnurbs' identity matrices, the
    tolerance in object units (and culling against the unit cube)."""

    def program(gl):
        lit(gl)
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_AUTO_LOAD_MATRIX, 0.0)
        gl.gluNurbsProperty(n, gl.GLU_SAMPLING_TOLERANCE, 0.5)
        gl.gluBeginSurface(n)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_NORMAL)
        gl.gluNurbsSurface(n, KNOTS, KNOTS, hill(), gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)

    assert_matches(program, (32, 32))


def test_culling_drops_the_subdivided_halves_outside_the_view_as_libglu():
    """A finely sampled hill half out of the view: libGLU drops the halves its sampling split
    leaves outside, as the emulation does; what is culled lies outside the view, so the picture
    is the same either way and this pins that the culling loses nothing inside it."""

    def program(gl):
        lit(gl)
        gl.glTranslatef(2.5, 1.0, 0.0)
        surface(gl, hill(), properties=[("GLU_CULLING", 1.0), ("GLU_SAMPLING_TOLERANCE", 0.7)])

    assert_matches(program, (32, 32))


def test_the_nurbs_constants_are_glu_s():
    from OpenGL import GLU

    from app.gl.glu_nurbs_calls import NURBS_CONSTANTS

    for name, value in NURBS_CONSTANTS.items():
        assert int(getattr(GLU, name)) == value, name


def _listed_surface(mode, replay):
    def program(gl):
        lit(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, getattr(gl, mode))
        surface(gl, wave(), WAVE_KNOTS, [("GLU_SAMPLING_TOLERANCE", 8.0)])
        gl.glEndList()
        if replay:
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glTranslatef(0.0, 0.0, -3.0)
            gl.glRotatef(30.0, 0.0, 0.0, 1.0)
            gl.glCallList(lst)  # the tessellation of compile time, under the new matrices

    return program


def test_a_surface_in_a_compile_and_execute_list_matches_libglu_and_replays_as_compiled():
    """Executed while compiling it matches Mesa; called again it draws what GL_COMPILE's list
    draws (GL: the same list). Mesa's replay of a GL_COMPILE_AND_EXECUTE list with a normal map
    differs from its GL_COMPILE one (about 4 % of the pixels here, its evaluator's vertex-layout
    slip recorded into the list); the emulation keeps GL's (README)."""
    assert_matches(_listed_surface("GL_COMPILE_AND_EXECUTE", False), (32, 32))
    assert_matches(_listed_surface("GL_COMPILE", True), (32, 32))
    compiled = render(_listed_surface("GL_COMPILE", True), (32, 32))
    executed = render(_listed_surface("GL_COMPILE_AND_EXECUTE", True), (32, 32))
    assert np.array_equal(compiled, executed)


def _random_surface(seed):
    """A seeded random B-spline surface: orders 2 to 4 each way, random interior knots (repeated
    ones included), heights, sampling method, tolerances, step counts, display mode and view."""
    rng = np.random.default_rng(seed)
    so, to = (int(x) for x in rng.integers(2, 5, 2))
    nu, nv = so + int(rng.integers(0, 3)), to + int(rng.integers(0, 3))

    def knots(order, n):
        inner = sorted(rng.choice([0.5, 1.0, 1.5, 2.0, 2.5], n - order)) if n > order else []
        return tuple([0.0] * order + [float(k) for k in inner] + [3.0] * order)

    sk, tk = knots(so, nu), knots(to, nv)
    pts = np.zeros((nu, nv, 3), np.float32)
    for i in range(nu):
        for j in range(nv):
            pts[i, j] = (6 * i / (nu - 1) - 3, 6 * j / (nv - 1) - 3, rng.uniform(-2, 3))
    props = [
        (
            "GLU_SAMPLING_METHOD",
            str(rng.choice(["GLU_PATH_LENGTH", "GLU_PARAMETRIC_ERROR", "GLU_DOMAIN_DISTANCE"])),
        ),
        (
            "GLU_DISPLAY_MODE",
            str(rng.choice(["GLU_FILL", "GLU_FILL", "GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])),
        ),
        ("GLU_SAMPLING_TOLERANCE", float(rng.choice([50, 10, 3, 1]))),
        ("GLU_PARAMETRIC_TOLERANCE", float(rng.choice([0.5, 0.1]))),
        ("GLU_U_STEP", float(rng.integers(2, 12))),
        ("GLU_V_STEP", float(rng.integers(2, 12))),
    ]
    rx, ry = rng.uniform(-80, 80, 2)

    def program(gl):
        lit(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glRotatef(rx, 1.0, 0.0, 0.0)
        gl.glRotatef(ry, 0.0, 1.0, 0.0)
        surface(gl, pts, sk, props, tknots=tk)

    return program


@pytest.mark.parametrize("seed", range(12))
def test_random_surfaces_match_libglu(seed):
    assert_matches(_random_surface(seed), (32, 32))


def _random_curve(seed):
    """A seeded random curve: order 2 to 5, random interior knots, polynomial or rational, each
    sampling method at a random tolerance and step count."""
    rng = np.random.default_rng(seed)
    order = int(rng.integers(2, 6))
    n = order + int(rng.integers(0, 5))
    inner = sorted(rng.choice([0.5, 1.0, 1.5, 2.0, 2.5], n - order)) if n > order else []
    knots = np.array([0.0] * order + [float(k) for k in inner] + [3.0] * order, np.float32)
    rational = bool(rng.random() < 0.4)
    pts = rng.uniform(-2, 2, (n, 4)).astype(np.float32)
    pts[:, 2] = rng.uniform(-1, 1, n)
    pts[:, 3] = rng.uniform(0.5, 2.0, n) if rational else 1.0
    pts[:, :3] *= pts[:, 3:]
    method = str(rng.choice(["GLU_PATH_LENGTH", "GLU_PARAMETRIC_ERROR", "GLU_DOMAIN_DISTANCE"]))
    tolerance, u_step = float(rng.choice([50, 10, 2, 0.5])), float(rng.integers(1, 20))

    def program(gl):
        camera(gl, 5.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1.0, 1.0, 0.5)
        nurb = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_METHOD, getattr(gl, method))
        gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, tolerance)
        gl.gluNurbsProperty(nurb, gl.GLU_U_STEP, u_step)
        gl.gluBeginCurve(nurb)
        if rational:
            gl.gluNurbsCurve(nurb, knots, pts, gl.GL_MAP1_VERTEX_4)
        else:
            gl.gluNurbsCurve(nurb, knots, pts[:, :3].copy(), gl.GL_MAP1_VERTEX_3)
        gl.gluEndCurve(nurb)

    return program


@pytest.mark.parametrize("seed", range(8))
def test_random_curves_match_libglu(seed):
    assert_matches(_random_curve(seed), (32, 32))


def _callbacks(pipeline, draw, data=False):
    """The GLU_NURBS_TESSELLATOR callbacks' sequence for `draw` on one pipeline: ("begin", mode),
    ("vertex" | "normal" | "color" | "texture_coord", values) and ("end",)."""
    events = []

    def record(kind):
        def callback(*args):
            if data:
                assert args[-1] == "the data"
                args = args[:-1]
            events.append((kind, *(np.array(a[:4] if kind == "color" else a[:3], np.float64) for a in args)))

        return callback

    with app.headless((32, 32), backend="auto", fixed_function=pipeline) as gl:
        lit(gl)
        n = gl.gluNewNurbsRenderer()
        gl.gluNurbsProperty(n, gl.GLU_NURBS_MODE, gl.GLU_NURBS_TESSELLATOR)
        suffix = "_DATA" if data else ""
        if data:
            gl.gluNurbsCallbackData(n, "the data")
        gl.gluNurbsCallback(
            n, getattr(gl, f"GLU_NURBS_BEGIN{suffix}"), lambda m, *d: events.append(("begin", int(m)))
        )
        gl.gluNurbsCallback(n, getattr(gl, f"GLU_NURBS_END{suffix}"), lambda *d: events.append(("end",)))
        for kind in ("VERTEX", "NORMAL", "COLOR"):
            gl.gluNurbsCallback(n, getattr(gl, f"GLU_NURBS_{kind}{suffix}"), record(kind.lower()))
        draw(gl, n)
        assert gl.glGetError() == gl.GL_NO_ERROR
        assert not gl.read_image()[..., :3].any()  # nothing drawn
    return events


def _surface_calls(pts, knots=KNOTS, properties=(), maps=("vertex3",)):
    def draw(gl, n):
        for name, value in properties:
            gl.gluNurbsProperty(
                n, getattr(gl, name), value if not isinstance(value, str) else getattr(gl, value)
            )
        gl.gluBeginSurface(n)
        if "normal" in maps:
            gl.gluNurbsSurface(n, knots, knots, pts, gl.GL_MAP2_NORMAL)
        if "color" in maps:
            colours = np.random.default_rng(5).random(pts.shape[:2] + (4,)).astype(np.float32)
            gl.gluNurbsSurface(n, knots, knots, colours, gl.GL_MAP2_COLOR_4)
        if "vertex4" in maps:
            h = np.concatenate([pts, np.ones(pts.shape[:2] + (1,), np.float32)], axis=2)
            h[1:3, 1:3] *= 2.0
            gl.gluNurbsSurface(n, knots, knots, h, gl.GL_MAP2_VERTEX_4)
        else:
            gl.gluNurbsSurface(n, knots, knots, pts, gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(n)

    return draw


TESSELLATOR_CASES = {
    "hill": _surface_calls(hill()),
    "hill-fine": _surface_calls(hill(), properties=[("GLU_SAMPLING_TOLERANCE", 4.0)]),
    "hill-subdivided": _surface_calls(hill(), properties=[("GLU_SAMPLING_TOLERANCE", 0.8)]),
    "normal-map": _surface_calls(hill(), properties=[("GLU_SAMPLING_TOLERANCE", 5.0)], maps=("normal",)),
    "colour-map": _surface_calls(hill(), maps=("color",)),
    "rational": _surface_calls(hill(), properties=[("GLU_SAMPLING_TOLERANCE", 5.0)], maps=("vertex4",)),
    "wave": _surface_calls(wave(), WAVE_KNOTS, [("GLU_SAMPLING_TOLERANCE", 6.0)]),
    "domain": _surface_calls(
        hill(),
        properties=[("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 3.0), ("GLU_V_STEP", 7.0)],
    ),
    "outline-patch": _surface_calls(hill(), properties=[("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]),
    "wave-subdivided": _surface_calls(wave(), WAVE_KNOTS, [("GLU_SAMPLING_TOLERANCE", 0.6)]),
    "collapsed-edge": _surface_calls(cone(), properties=[("GLU_SAMPLING_TOLERANCE", 5.0)]),
    "curve": lambda gl, n: (
        gl.gluBeginCurve(n),
        gl.gluNurbsCurve(
            n, np.array((0, 0, 0, 0, 1, 2, 3, 3, 3, 3), np.float32), wave()[:, 2], gl.GL_MAP1_VERTEX_3
        ),
        gl.gluEndCurve(n),
    ),
}


@pytest.mark.parametrize("case", TESSELLATOR_CASES)
def test_the_tessellator_calls_back_what_libglu_does(case):
    """GLU_NURBS_TESSELLATOR: the same callbacks in the same order with the same values (within
    float rounding): libGLU's own strips, the patches last to first, derivative normals when a
    normal callback is set and no normal map, a surface's vertices divided by w."""
    emulated = _callbacks("emulated", TESSELLATOR_CASES[case])
    native = _callbacks("native", TESSELLATOR_CASES[case])
    assert [e[0] for e in emulated] == [e[0] for e in native]
    for a, b in zip(emulated, native, strict=True):
        for x, y in zip(a[1:], b[1:], strict=True):
            np.testing.assert_allclose(x, y, atol=2e-4)


def test_the_tessellator_s_data_callbacks_get_the_user_data():
    draw = TESSELLATOR_CASES["normal-map"]
    emulated = _callbacks("emulated", draw, data=True)
    native = _callbacks("native", draw, data=True)
    assert [e[0] for e in emulated] == [e[0] for e in native]


def _strips(events):
    strips, current = [], None
    for e in events:
        if e[0] == "begin":
            current = [e[1]]
        elif e[0] == "vertex":
            current.append(tuple(np.round(e[1], 3)))
        elif e[0] == "end":
            strips.append(tuple(current))
    return strips


def test_the_tessellator_s_outline_patch_of_several_patches_calls_back_libglu_s_strips():
    """GLU_OUTLINE_PATCH over a 3 x 3 patch B-spline: per patch the same four border strips as
    libGLU, patch by patch in its order; which side a patch's four start from follows libnurbs'
    bin history (its splits at the breakpoints), which the emulation does not replay (README)."""
    draw = _surface_calls(wave(), WAVE_KNOTS, [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")])
    emulated, native = _strips(_callbacks("emulated", draw)), _strips(_callbacks("native", draw))
    assert len(emulated) == len(native) == 36
    for k in range(0, 36, 4):
        assert sorted(emulated[k : k + 4]) == sorted(native[k : k + 4])
