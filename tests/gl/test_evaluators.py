"""Evaluators (app/gl/evaluator_calls.py, app/gl/evaluation.py, app/gl/evaluator_math.py) against
Mesa's: the Red Book's bezcurve, bezsurf, bezmesh and textured-surface programs in small, every map
kind, GL_AUTO_NORMAL over every order pairing of Mesa's de Casteljau branches (and a degenerate
patch edge, and a rational map), the current values after an evaluation, display lists, the
queries and the errors."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.lighting_harness import assert_matches, camera, render

# The Red Book's bezcurve.c control points, and a 4x4 patch in the spirit of bezsurf.c.
CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]
HEIGHTS = [4.0, 2.0, -1.0, 2.0, 1.0, 3.0, 0.0, -1.0, 4.0, 0.0, 3.0, 4.0, -2.0, -2.0, 0.0, -1.0]


def patch(uorder=4, vorder=4, dim=3):
    """A wavy patch over [-1.5, 1.5]^2 of the given orders (and w = 1 + a bump for dim 4)."""
    points = []
    for i in range(uorder):
        row = []
        for j in range(vorder):
            x, y = -1.5 + 3.0 * i / (uorder - 1), -1.5 + 3.0 * j / (vorder - 1)
            z = 0.3 * HEIGHTS[(i * 5 + j * 3) % 16]
            row.append([x, y, z] + ([1.0 + 0.5 * ((i + j) % 2)] if dim == 4 else []))
        points.append(row)
    if dim == 4:  # homogeneous control points: x, y, z scaled by w
        points = [[[c * p[3] for c in p[:3]] + [p[3]] for p in row] for row in points]
    return points


def scene(gl, lit=True, rotate=-60.0, distance=6.0):
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera(gl, distance)
    gl.glRotatef(rotate, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    gl.glColor3f(1.0, 0.6, 0.2)


# --- curves ---------------------------------------------------------------------------------
def bezcurve(gl, how="coord"):
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    if how == "coord":
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord1f(i / 30.0)
        gl.glEnd()
    elif how == "point":
        gl.glMapGrid1f(30, 0.0, 1.0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalPoint1(i)
        gl.glEnd()
    else:
        gl.glMapGrid1d(30, 0.0, 1.0)
        gl.glEvalMesh1(getattr(gl, how), 0, 30)
    gl.glPointSize(3.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for point in CURVE:
        gl.glVertex3fv(point)
    gl.glEnd()


@pytest.mark.parametrize("how", ["coord", "point", "GL_LINE", "GL_POINT"])
def test_bezcurve(how):
    assert assert_matches(lambda gl: bezcurve(gl, how), (32, 32)) == 1.0


def test_a_curve_with_a_colour_map_and_a_rational_vertex_map():
    def program(gl):
        bezcurve(gl, "GL_POINT")
        gl.glMap1d(gl.GL_MAP1_VERTEX_4, -1.0, 2.0, [[-4, 0, 0, 1], [0, 8, 0, 2], [4, 0, 0, 1]])
        gl.glMap1f(gl.GL_MAP1_COLOR_4, -1.0, 2.0, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
        gl.glEnable(gl.GL_MAP1_VERTEX_4)  # before VERTEX_3, which stays enabled
        gl.glEnable(gl.GL_MAP1_COLOR_4)
        gl.glMapGrid1f(20, -1.0, 2.0)
        gl.glEvalMesh1(gl.GL_LINE, 0, 20)

    assert_matches(program, (32, 32), at_least=1.0)


# --- surfaces ------------------------------------------------------------------------------------
def bezsurf(gl, mode="GL_FILL", lit=True, auto=True, orders=(4, 4), dim=3, n=8):
    scene(gl, lit)
    if auto:
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_NORMALIZE)
    target = gl.GL_MAP2_VERTEX_4 if dim == 4 else gl.GL_MAP2_VERTEX_3
    gl.glMap2f(target, 0.0, 1.0, 0.0, 1.0, patch(*orders, dim))
    gl.glEnable(target)
    gl.glMapGrid2f(n, 0.0, 1.0, n, 0.0, 1.0)
    gl.glEvalMesh2(getattr(gl, mode), 0, n, 0, n)


@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_bezsurf_unlit(mode):
    assert assert_matches(lambda gl: bezsurf(gl, mode, lit=False, auto=False), (32, 32)) == 1.0


@pytest.mark.parametrize(
    "orders", [(4, 4), (2, 2), (2, 4), (4, 2), (3, 3), (3, 5), (5, 3), (6, 6), (2, 6), (6, 2)]
)
def test_bezmesh_lit_with_auto_normal_every_de_casteljau_branch(orders):
    assert_matches(lambda gl: bezsurf(gl, orders=orders), (40, 40), at_least=1.0)


def test_a_rational_surface_with_auto_normal():
    assert_matches(lambda gl: bezsurf(gl, dim=4, orders=(3, 4)), (40, 40), at_least=1.0)


def test_a_degenerate_edge_leaves_a_zero_normal():
    """A patch whose first row of control points is one point (a pole, as the teapot's lid has):
    du is zero along it, and Mesa's normal there stays zero (it is not normalised to a NaN)."""

    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        points = patch()
        points[0] = [[0.0, 0.0, 1.0]] * 4
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, points)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 6, 0, 6)

    assert_matches(program, (40, 40))


def test_a_normal_map_a_colour_map_and_part_of_a_grid():
    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, -1.0, 1.0, 2.0, 4.0, patch(3, 3))
        normals = [[[0.3 * i - 0.3, 0.3 * j - 0.3, 1.0] for j in range(2)] for i in range(3)]
        gl.glMap2d(gl.GL_MAP2_NORMAL, -1.0, 1.0, 2.0, 4.0, normals)
        colors = [[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]], [[0.0, 0.0, 1.0, 1.0], [1, 1, 1, 1.0]]]
        gl.glMap2f(gl.GL_MAP2_COLOR_4, -1.0, 1.0, 2.0, 4.0, colors)
        for cap in ("GL_MAP2_VERTEX_3", "GL_MAP2_NORMAL", "GL_MAP2_COLOR_4"):
            gl.glEnable(getattr(gl, cap))
        gl.glMapGrid2d(10, -1.0, 1.0, 10, 2.0, 4.0)
        gl.glEvalMesh2(gl.GL_FILL, 2, 9, 1, 10)

    assert_matches(program, (40, 40))


def test_eval_coord2_and_eval_point2_strips_in_begin_end():
    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch())
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
        for j in range(3):  # half by glEvalCoord2f, half by glEvalPoint2
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(7):
                gl.glEvalCoord2f(i / 6.0, j / 6.0)
                gl.glEvalCoord2fv((i / 6.0, (j + 1) / 6.0))
            gl.glEnd()
        for j in range(3, 6):
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            for i in range(7):
                gl.glEvalPoint2(i, j)
                gl.glEvalPoint2(i, j + 1)
            gl.glEnd()

    assert_matches(program, (40, 40))


def textured_surface(gl, texcoord_map="GL_MAP2_TEXTURE_COORD_2"):
    scene(gl, lit=False, rotate=-30.0)
    checker = np.zeros((8, 8, 3), dtype=np.uint8)
    checker[(np.indices((8, 8)).sum(axis=0) % 2) == 0] = (255, 200, 40)
    checker[..., 2] += 60
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, checker)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch())
    if texcoord_map == "GL_MAP2_TEXTURE_COORD_2":
        texpts = [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]]
    elif texcoord_map == "GL_MAP2_TEXTURE_COORD_1":  # t is 0: the checker's first row
        texpts = [[[0.0], [0.5]], [[1.5], [2.0]]]
    elif texcoord_map == "GL_MAP2_TEXTURE_COORD_3":
        texpts = [[[0.0, 0.0, 0.3], [0.0, 1.5, 0.3]], [[1.5, 0.0, 0.3], [1.5, 1.5, 0.3]]]
    else:  # four components: q = 1 everywhere, r ignored
        texpts = [[[0.0, 0.0, 0.5, 1.0], [0.0, 2.0, 0.5, 1.0]], [[2.0, 0.0, 0.5, 1.0], [2.0, 2.0, 0.5, 1.0]]]
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)  # the four-component map wins over it
    gl.glMap2f(getattr(gl, texcoord_map), 0.0, 1.0, 0.0, 1.0, texpts)
    gl.glEnable(getattr(gl, texcoord_map))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 12)


@pytest.mark.parametrize("texcoord_map", [f"GL_MAP2_TEXTURE_COORD_{n}" for n in (1, 2, 3, 4)])
def test_texturing_a_bezier_surface(texcoord_map):
    assert_matches(lambda gl: textured_surface(gl, texcoord_map), (40, 40))


# --- what an evaluation leaves current, display lists -----------------------------------------
def _current_after_evaluation(fixed_function: str):
    with app.headless((16, 16), backend="auto", fixed_function=fixed_function) as gl:
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glNormal3f(0.0, 1.0, 0.0)
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 1, 0, 0.5]])
        gl.glMap1f(gl.GL_MAP1_NORMAL, 0.0, 1.0, [[1, 0, 0], [0, 0, 1]])
        for cap in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_COLOR_4, gl.GL_MAP1_NORMAL):
            gl.glEnable(cap)
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalCoord1f(0.3)
        gl.glEnd()
        gl.glEvalCoord1d(0.6)  # outside glBegin/glEnd: nothing
        values = [
            np.asarray(gl.glGetFloatv(p), dtype=float) for p in (gl.GL_CURRENT_COLOR, gl.GL_CURRENT_NORMAL)
        ]
        assert gl.glGetError() == 0
        return values


def test_evaluated_attributes_do_not_become_current():
    emulated, native = _current_after_evaluation("emulated"), _current_after_evaluation("native")
    for e, n in zip(emulated, native, strict=True):
        np.testing.assert_allclose(e, n, atol=1e-6)
    np.testing.assert_allclose(emulated[0], (0.25, 0.5, 0.75, 1.0), atol=1e-6)


def _normal_after_evaluating_one(fixed_function: str):
    with app.headless((16, 16), backend="auto", fixed_function=fixed_function) as gl:
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        gl.glMap1f(gl.GL_MAP1_NORMAL, 0.0, 1.0, [[1, 0, 0], [1, 0, 0]])
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
        gl.glEnable(gl.GL_MAP1_NORMAL)
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 1.0, 0.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalCoord1f(0.5)
        gl.glEnd()
        gl.glPopMatrix()  # Mesa draws its vertex buffer here, before the glGet writes current values
        normal = np.asarray(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), dtype=float)
        assert gl.glGetError() == 0
        return normal


def test_where_mesa_differs_an_evaluated_attribute_the_program_never_set():
    """GL keeps the current values across an evaluation, and Mesa does where the program had set
    the attribute (test above). Where it had not (since Mesa last wrote its current values back,
    e.g. at a glGet), Mesa's vertex buffer gains the attribute without its value
    (src/mesa/vbo/vbo_exec_api.c, vbo_exec_wrap_upgrade_vertex), and, depending on how the buffer
    is flushed afterwards, the slot's old contents become the current value: zero in a fresh
    context, here where matrix calls come before and after. Later unlit-normal vertices are then dark on
    Mesa. The emulation keeps GL's value."""
    np.testing.assert_allclose(_normal_after_evaluating_one("emulated"), (0.0, 0.0, 1.0))
    np.testing.assert_allclose(_normal_after_evaluating_one("native"), (0.0, 0.0, 0.0))


def test_display_lists_record_maps_and_evaluate_meshes_when_called():
    """A list records its glMap (a copy of the points) and its glEvalMesh2, which evaluates at
    glCallList with the grid and maps current then: the second list, holding only the mesh, draws
    with the map the first list set and the grid set after it was compiled."""

    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        points = patch()
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, points)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEndList()
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glEvalMesh2(gl.GL_FILL, 0, 5, 0, 5)
        gl.glEndList()
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(3, 3))  # replaced by list 1
        gl.glCallList(1)
        gl.glMapGrid2f(5, 0.0, 1.0, 5, 0.0, 1.0)
        gl.glCallList(2)
        gl.glTranslatef(0.0, 0.0, -1.0)
        gl.glMapGrid2f(5, 0.0, 0.5, 5, 0.0, 0.5)
        gl.glCallList(2)
        gl.glNewList(3, gl.GL_COMPILE)  # a mesh, then a state change in the same list
        gl.glEvalMesh2(gl.GL_LINE, 0, 5, 0, 5)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEvalMesh2(gl.GL_POINT, 0, 5, 0, 5)
        gl.glEndList()
        gl.glTranslatef(0.0, 0.0, 2.0)
        gl.glCallList(3)

    assert_matches(program, (40, 40))


def test_eval_coord_in_a_list_evaluates_when_the_list_plays():
    """glEvalCoord1f and glEvalPoint2 inside glBegin/glEnd of a list compiled before any map exists:
    at glCallList they evaluate with the maps, grid and current colour of that moment, between
    plain vertices the list holds as compiled."""

    def program(gl):
        scene(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glDisable(gl.GL_LIGHTING)  # the line unlit: Mesa leaves a stale normal after evaluating one
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glVertex3f(-1.5, -1.5, 0.0)
        for i in range(11):
            gl.glEvalCoord1f(i / 10.0)
        gl.glEnd()
        gl.glEnable(gl.GL_LIGHTING)
        for j in range(4):
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(5):
                gl.glEvalPoint2(i, j)
                gl.glEvalPoint2(i, j + 1)
            gl.glEnd()
        gl.glEndList()
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[-1.5, 1.5, 1.0], [0.0, -3.0, 1.0], [1.5, 1.5, 1.0]])
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch())
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
        gl.glCallList(1)
        gl.glMapGrid2f(4, 0.0, 0.5, 4, 0.5, 1.0)  # another part of the surface, another colour
        gl.glColor3f(0.2, 0.9, 0.3)
        gl.glTranslatef(0.0, 0.0, 0.8)
        gl.glCallList(1)

    assert_matches(program, (40, 40))


def test_a_list_primitive_setting_an_attribute_after_an_evaluation_is_refused_by_name():
    with app.headless((16, 16), backend="auto") as gl:
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glEvalCoord1f(0.5)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glEvalCoord1f(0.7)
        with pytest.raises(NotImplementedError, match="glEvalCoord"):
            gl.glEnd()
        gl.glEndList()
        assert gl.glGetError() == 0


# --- queries and errors ---------------------------------------------------------------------
def _queries(fixed_function: str):
    with app.headless((16, 16), backend="auto", fixed_function=fixed_function) as gl:
        gl.glMap2d(gl.GL_MAP2_VERTEX_3, 0.5, 2.0, -1.0, 3.0, patch(3, 2))
        gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 1.0, 3.0, [[0.25, 1.5], [2.0, 3.7], [1.0, 1.0]])
        gl.glMapGrid2f(7, 0.0, 2.0, 3, -1.0, 1.0)
        gl.glMapGrid1f(5, 0.25, 0.75)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        out = []
        for target in (
            gl.GL_MAP2_VERTEX_3,
            gl.GL_MAP1_TEXTURE_COORD_2,
            gl.GL_MAP1_COLOR_4,
            gl.GL_MAP2_NORMAL,
        ):
            for query in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
                answer = np.full(24, -99.0, dtype=np.float32)  # PyOpenGL's form: into an array
                gl.glGetMapfv(target, query, answer)
                out.append(answer.astype(float))
        answer = np.full(8, -99, dtype=np.int32)
        gl.glGetMapiv(gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF, answer)
        out.append(answer.astype(float))
        for pname in (
            "GL_MAP1_GRID_DOMAIN",
            "GL_MAP1_GRID_SEGMENTS",
            "GL_MAP2_GRID_DOMAIN",
            "GL_MAP2_GRID_SEGMENTS",
            "GL_MAX_EVAL_ORDER",
        ):
            out.append(np.asarray(gl.glGetFloatv(getattr(gl, pname)), dtype=float).reshape(-1))
        out.append(
            np.array([gl.glIsEnabled(gl.GL_AUTO_NORMAL), gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)], dtype=float)
        )
        assert gl.glGetError() == 0
        return out


def test_queries_match_mesa():
    emulated, native = _queries("emulated"), _queries("native")
    assert len(emulated) == len(native)
    for e, n in zip(emulated, native, strict=True):
        np.testing.assert_allclose(e, n, rtol=1e-6)


def _errors(fixed_function: str):
    with app.headless((16, 16), backend="auto", fixed_function=fixed_function) as gl:
        calls = [
            lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 1.0, 1.0, CURVE),  # u1 == u2
            lambda: gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 2.0, 2.0, patch(2, 2, 4)),  # v1 == v2
            lambda: gl.glMapGrid1f(0, 0.0, 1.0),
            lambda: gl.glMapGrid2f(3, 0.0, 1.0, 0, 0.0, 1.0),
            lambda: gl.glEvalMesh1(gl.GL_FILL, 0, 3),
            lambda: gl.glEvalMesh2(gl.GL_LINE_STRIP, 0, 3, 0, 3),
            lambda: gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_LINE, np.zeros(4, dtype=np.float32)),
        ]
        codes = []
        for call in calls:
            try:
                call()
                codes.append(gl.glGetError())
            except Exception as error:  # PyOpenGL raises the error it finds (and consumes it)
                codes.append(getattr(error, "err", repr(error)))
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalMesh1(gl.GL_POINT, 0, 3)  # GL_INVALID_OPERATION, which PyOpenGL finds at glEnd
        try:
            gl.glEnd()
            codes.append(gl.glGetError())
        except Exception as error:
            codes.append(getattr(error, "err", repr(error)))
        return codes


def test_errors_match_mesa():
    assert _errors("emulated") == _errors("native")


def test_glut_teapot_under_auto_normal(xvfb):
    """freeglut's teapot (as redbook/teapots.py draws it, GL_AUTO_NORMAL on) computes its own
    normals and issues no evaluator, so GL_AUTO_NORMAL changes nothing there, on Mesa as here."""

    def program(gl):
        scene(gl, rotate=20.0)
        gl.glFrontFace(gl.GL_CW)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glutSolidTeapot(1.2)

    assert_matches(program, (40, 40))


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
def test_compile_and_execute_flat_shading_and_polygon_outlines(shade):
    """GL_COMPILE_AND_EXECUTE draws the mesh as it records it; the strips' provoking vertices (flat
    shading) and their edges in GL_LINE polygon mode are GL_TRIANGLE_STRIP's, as Mesa issues them."""

    def program(gl):
        scene(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch())
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4)
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glTranslatef(0.0, 0.0, 0.5)
        gl.glCallList(1)

    assert_matches(program, (40, 40))


def test_the_c_spelling_with_strides_reads_what_pyopengls_does():
    """C's glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points) over a flat
    array with padding between points (strides beyond the components) gives the map PyOpenGL's
    spelling gives from the shaped array (PyOpenGL itself accepts only its own)."""
    net = np.asarray(patch(3, 2), dtype=np.float64)
    padded = np.concatenate([net, np.full((3, 2, 2), 7.0)], axis=2)  # 5 values a point
    with app.headless((8, 8), backend="auto") as gl:
        gl.glMap2d(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 10, 3, 0.0, 1.0, 5, 2, padded.reshape(-1))
        c_spelling = gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF)
        gl.glMap2d(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, net)
        np.testing.assert_array_equal(c_spelling, gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF))
        gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, 6, 2, [1, 0, 0, 1, 9, 9, 0, 1, 0, 1, 9, 9])
        np.testing.assert_array_equal(
            gl.glGetMapfv(gl.GL_MAP1_COLOR_4, gl.GL_COEFF), [1, 0, 0, 1, 0, 1, 0, 1]
        )
        with pytest.raises(ValueError, match="glMap1f: the control points are too few"):
            gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, 6, 3, [1, 0, 0, 1])
        assert gl.glGetError() == 0


def test_the_same_calls_after_a_new_map_or_enable_draw_the_new_surface():
    """Evaluations are cached by the maps, enables and parameters they read: a new glMap of the
    same target, or GL_AUTO_NORMAL switched, is evaluated anew, in meshes and in glEvalCoord."""

    def draw(gl):
        gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(9):
            gl.glEvalCoord2f(i / 8.0, 0.5)
        gl.glEnd()

    def program(gl):
        scene(gl)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch())
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
        draw(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glTranslatef(0.0, 0.0, 0.7)
        draw(gl)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(3, 3))
        gl.glTranslatef(0.0, 0.0, 0.7)
        draw(gl)

    assert_matches(program, (40, 40))


def test_auto_normal_on_a_map_of_order_one_is_refused_by_name():
    with app.headless((8, 8), backend="auto") as gl:
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, [[[0, 0, 0]], [[1, 0, 0]]])  # vorder 1
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        with pytest.raises(NotImplementedError, match="GL_AUTO_NORMAL with a map of order 1"):
            gl.glEvalMesh2(gl.GL_FILL, 0, 1, 0, 1)
        gl.glDisable(gl.GL_AUTO_NORMAL)
        gl.glEvalMesh2(gl.GL_LINE, 0, 1, 0, 1)  # a line, without the normal: drawn
        assert gl.glGetError() == 0


def test_push_attrib_eval_bit_restores_the_grid_and_enables_not_the_maps():
    """GL_EVAL_BIT saves the grid and the map and GL_AUTO_NORMAL enables, but not the maps' points
    (GL 2.1's table 6.39 puts them in no group): after the pop the grid and enables are back and
    the new map stays, as Mesa draws it."""

    def program(gl, disturb):
        bezsurf(gl, "GL_FILL")
        if disturb:
            gl.glPushAttrib(gl.GL_EVAL_BIT)
            gl.glMapGrid2f(3, 0.0, 1.0, 2, 0.0, 1.0)
            gl.glDisable(gl.GL_AUTO_NORMAL)
            gl.glDisable(gl.GL_MAP2_VERTEX_3)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(3, 3))
        if disturb:
            gl.glPopAttrib()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)

    assert assert_matches(lambda gl: program(gl, True), (32, 32)) == 1.0
    popped = render(lambda gl: program(gl, True), (32, 32))
    assert np.array_equal(popped, render(lambda gl: program(gl, False), (32, 32)))
