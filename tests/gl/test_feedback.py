"""GL_FEEDBACK (app/gl/render_mode.py, app/gl/render_mode_pipeline.py) against Mesa: every feedback
type, every token, clipping by the view volume and the user's planes, culling, the polygon modes
and their stipple resets, and every way of drawing (immediate mode, display lists, vertex arrays,
glRect, GLU quadrics, GLUT solids, the raster position's bitmaps and pixel rectangles)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.render_mode_harness import assert_feedback_matches

TYPES = ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"]


def shapes(gl) -> None:
    """One of each primitive, some crossing the view volume's sides."""
    rng = np.random.default_rng(7)
    gl.glTexCoord4f(0.5, 0.25, 0.0, 1.0)
    for mode in (
        "GL_TRIANGLES",
        "GL_TRIANGLE_STRIP",
        "GL_TRIANGLE_FAN",
        "GL_QUADS",
        "GL_QUAD_STRIP",
        "GL_POLYGON",
    ):
        gl.glBegin(getattr(gl, mode))
        for v in rng.uniform(-1.0, 1.0, (6, 3)):
            gl.glColor4f(*np.abs(v), 0.5)
            gl.glVertex3f(v[0] * 2.2, v[1] * 2.2, v[2])
        gl.glEnd()
        gl.glPassThrough(float(len(mode)))
    for mode in ("GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_POINTS"):
        gl.glBegin(getattr(gl, mode))
        for v in rng.uniform(-1.0, 1.0, (5, 3)):
            gl.glColor3f(*np.abs(v))
            gl.glVertex3f(v[0] * 2.5, v[1] * 2.5, v[2] * 2.0)
        gl.glEnd()


@pytest.mark.parametrize("kind", TYPES)
def test_every_type_and_primitive_with_clipping_matches_mesa(kind):
    def program(gl):
        shapes(gl)

    records = assert_feedback_matches(program, _enum(kind))
    assert len(records) > 20


def _enum(name: str) -> int:
    from app.enums import GL

    return GL[name]


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_modes_send_outlines_and_corners_with_their_resets(mode):
    def program(gl):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        shapes(gl)

    records = assert_feedback_matches(program, _enum("GL_3D_COLOR"))
    if mode == "GL_LINE":
        assert any(token == _enum("GL_LINE_RESET_TOKEN") for token, _ in records)


def test_culling_and_front_faces_and_a_mode_per_face():
    def program(gl):
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        shapes(gl)
        gl.glFrontFace(gl.GL_CW)
        gl.glCullFace(gl.GL_BACK)
        shapes(gl)
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_3D"))


def test_user_clip_planes_clip_and_their_edges_are_outlined():
    def program(gl):
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glClipPlane(gl.GL_CLIP_PLANE2, (0.0, -1.0, 0.2, 0.5))
        gl.glEnable(gl.GL_CLIP_PLANE2)
        shapes(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_4D_COLOR_TEXTURE"))


def test_flat_shading_and_an_incomplete_texture_which_leaves_the_coordinates_as_given():
    def program(gl):
        gl.glShadeModel(gl.GL_FLAT)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glScalef(2.0, 1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        tex = np.full((2, 2, 4), 200, np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_TRIANGLES)
        for i, (x, y) in enumerate(((-1, -1), (1, -1), (0, 1))):
            gl.glColor3f(0.2 * i, 0.5, 1.0 - 0.3 * i)
            gl.glTexCoord2f(x * 0.5, y)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_2D)
        # Flat shading on clipped vertices: Mesa's clipper leaves their colour unset (read as
        # garbage), so the shapes that cross the view volume are smooth.
        gl.glShadeModel(gl.GL_SMOOTH)
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_3D_COLOR_TEXTURE"))


def test_display_lists_vertex_arrays_rects_quadrics_and_solids(xvfb):
    def program(gl):
        # One primitive a list: Mesa 22.3's feedback of a list holding several glBegin/glEnd
        # drops or crashes on some of them (measured), so each list holds one.
        for name, (mode, corners) in enumerate(
            ((gl.GL_TRIANGLE_FAN, 5), (gl.GL_QUADS, 8), (gl.GL_LINE_STRIP, 4))
        ):
            gl.glNewList(name + 1, gl.GL_COMPILE)
            gl.glBegin(mode)
            for i in range(corners):
                gl.glColor3f(0.1 * i, 0.5, 0.9 - 0.1 * i)
                gl.glVertex3f(2.4 * np.cos(i * 1.3), 1.5 * np.sin(i * 1.3), 0.3 * i - 1.0)
            gl.glEnd()
            gl.glEndList()
        gl.glColor3f(0.3, 0.6, 0.9)
        for name in (1, 2, 3):
            gl.glCallList(name)
        points = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([0, 2, 3], np.uint32))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glRectf(-0.5, -0.5, 0.5, 0.25)
        quadric = gl.gluNewQuadric()
        gl.gluSphere(quadric, 0.8, 6, 4)
        gl.gluDeleteQuadric(quadric)
        gl.glTranslatef(0.5, 0.0, 0.0)
        gl.glutSolidCube(0.7)
        gl.glutWireCube(1.2)

    assert_feedback_matches(program, _enum("GL_3D_COLOR"))


def test_raster_position_tokens_and_pass_through():
    def program(gl):
        gl.glColor3f(0.1, 0.2, 0.3)
        gl.glRasterPos3f(0.25, 0.0, 0.5)
        gl.glBitmap(0, 0, 0.0, 0.0, 3.0, 1.0, None)
        gl.glBitmap(8, 1, 0.0, 0.0, 1.0, 0.0, np.full(1, 0xFF, np.uint8))
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
        gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
        gl.glPassThrough(42.0)
        gl.glRasterPos3f(0.25, 0.0, 9.0)  # behind the eye: invalid, no tokens
        gl.glBitmap(0, 0, 0.0, 0.0, 3.0, 1.0, None)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))

    records = assert_feedback_matches(program, _enum("GL_4D_COLOR_TEXTURE"))
    assert [t for t, _ in records] == [_enum(n) for n in ("GL_BITMAP_TOKEN",) * 2] + [
        _enum("GL_DRAW_PIXEL_TOKEN"),
        _enum("GL_COPY_PIXEL_TOKEN"),
        _enum("GL_PASS_THROUGH_TOKEN"),
    ]


@pytest.mark.parametrize("local_viewer", [False, True])
def test_lit_colours_are_the_lighting_equation(local_viewer, xvfb):
    def program(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1.0, 0.5, 1.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.8, 0.2, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.3)
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 50.0)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (1.0, -0.2, -1.0))
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 3.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.7, 0.5, 0.3, 0.6))
        gl.glRotatef(25.0, 1.0, 0.5, 0.0)
        gl.glutSolidSphere(0.9, 8, 6)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glScalef(1.5, 1.0, 1.0)
        gl.glutSolidTorus(0.2, 0.6, 6, 8)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.2, 0.9, 0.4)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.3, 1.0)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glVertex3f(x, y, 0.2)
        gl.glEnd()

    records = assert_feedback_matches(program, _enum("GL_3D_COLOR"))
    assert len(records) > 50


@pytest.mark.parametrize("case", ["two-sided", "separate specular", "glMaterial in glBegin"])
def test_two_sided_lighting_the_separate_specular_and_materials_per_vertex(case):
    def program(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.3, 0.9, 1.0))
        if case == "two-sided":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if case == "separate specular":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (x, y) in enumerate(((-1, -1), (1, -1), (0, 1), (-1, -1), (0, 1), (1, -1))):
            if case == "glMaterial in glBegin":
                gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2 * k, 0.9 - 0.1 * k, 0.5, 1.0))
            gl.glNormal3f(0.2 * x, 0.3, 1.0)
            gl.glVertex3f(x * 2.0, y, 0.3 * x)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glRotatef(180.0, 0.0, 1.0, 0.0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x * 2.5, y, 0.5)
        gl.glEnd()

    assert_feedback_matches(program, _enum("GL_3D_COLOR"))


def test_a_list_played_in_line_mode_resets_per_triangle_and_wide_points_stay_points():
    def program(gl):
        gl.glPointSize(5.0)
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.2, 0.1, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(0.2, 0.1, 0.0)
        gl.glVertex3f(-0.5, 0.3, 0.2)
        gl.glEnd()
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (0, 1), (-1, 0), (1, 0), (0, 0.5)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glCallList(1)

    records = assert_feedback_matches(program, _enum("GL_2D"))
    assert [t for t, _ in records].count(_enum("GL_LINE_RESET_TOKEN")) == 2


def test_the_red_book_feedback_c_program():
    """feedback.c: a lit line strip, a point clipped away and a lit point, with pass-through markers,
    in GL_3D_COLOR under glOrtho(0, 100, 0, 100, 0, 1) on a 100×100 window."""

    def program(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(30.0, 30.0, 0.0)
        gl.glVertex3f(50.0, 60.0, 0.0)
        gl.glVertex3f(70.0, 40.0, 0.0)
        gl.glEnd()
        gl.glPassThrough(1.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(-100.0, -100.0, -100.0)  # clipped
        gl.glEnd()
        gl.glPassThrough(2.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(50.0, 50.0, 0.0)
        gl.glEnd()

    records = assert_feedback_matches(program, _enum("GL_3D_COLOR"), size=(100, 100))
    tokens = [_enum(n) for n in ("GL_LINE_TOKEN", "GL_LINE_TOKEN", "GL_PASS_THROUGH_TOKEN")]
    tokens += [_enum(n) for n in ("GL_PASS_THROUGH_TOKEN", "GL_POINT_TOKEN")]
    assert [t for t, _ in records] == tokens
    assert records[-1][1][:3].tolist() == [50.0, 50.0, 0.0]


def test_the_current_texture_coordinate_is_the_one_of_each_primitive():
    def program(gl):
        for k in range(3):
            gl.glTexCoord2f(0.25 * k, 1.0 - 0.25 * k)
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(0.3 * k, 0.1, 0.0)
            gl.glEnd()

    records = assert_feedback_matches(program, _enum("GL_3D_COLOR_TEXTURE"))
    assert [r[1][7] for r in records] == [0.0, 0.25, 0.5]


def test_a_raster_position_keeps_its_colour_and_texture_coordinate_through_the_texture_matrix():
    def program(gl):
        gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
        gl.glColor3f(0.5, 0.6, 0.7)
        gl.glRasterPos3f(0.1, 0.1, 0.0)
        gl.glTexCoord4f(0.9, 0.8, 0.7, 0.6)  # after the raster position: not its own
        gl.glColor3f(0.1, 0.1, 0.1)
        gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 2.0, 2.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRasterPos3f(0.1, 0.1, 0.0)
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
        gl.glWindowPos2f(5.0, 6.0)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))

    records = assert_feedback_matches(program, _enum("GL_4D_COLOR_TEXTURE"))
    assert records[1][1][8:].tolist() == pytest.approx([1.8, 1.6, 1.4, 0.6])


@pytest.mark.parametrize("complete", [False, True])
@pytest.mark.parametrize("enabled", [False, True])
@pytest.mark.parametrize("generated", ["", "object", "eye"])
def test_texture_coordinates_go_through_texgen_and_the_matrix_where_the_texture_is_complete(
    complete, enabled, generated
):
    def program(gl):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 3.0, 1.0)
        gl.glTranslatef(0.1, 0.0, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        tex = np.full((2, 2, 4), 200, np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
        if complete:
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        if enabled:
            gl.glEnable(gl.GL_TEXTURE_2D)
        if generated:
            mode = gl.GL_OBJECT_LINEAR if generated == "object" else gl.GL_EYE_LINEAR
            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (0.2, 1.0, 0.5, 0.1))
            gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glEnable(gl.GL_TEXTURE_GEN_S)
            gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glRotatef(20.0, 0.0, 1.0, 0.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for i, (x, y) in enumerate(((-0.5, -0.5), (0.5, 0.2), (0.0, 0.8))):
            gl.glTexCoord2f(0.1 + i, 0.2 * i)
            gl.glVertex3f(x, y, 0.1 * i)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_GEN_S)
        gl.glDisable(gl.GL_TEXTURE_GEN_T)
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_3D_COLOR_TEXTURE"))


@pytest.mark.parametrize(
    "factor, caps, front, back, cull",
    [
        (1.0, ["FILL"], "GL_FILL", "GL_FILL", False),
        (-1.5, ["POINT"], "GL_POINT", "GL_POINT", False),
        (2.5, ["FILL", "LINE"], "GL_LINE", "GL_LINE", False),
        (1.5, ["POINT"], "GL_POINT", "GL_FILL", True),
        (2.0, ["FILL"], "GL_FILL", "GL_LINE", True),
        (3.0, ["LINE"], "GL_FILL", "GL_LINE", True),
    ],
)
def test_polygon_offset_moves_each_triangle_by_its_slope(factor, caps, front, back, cull):
    def program(gl):
        gl.glPolygonOffset(factor, 1.0)  # the units: nothing in Mesa's feedback (measured)
        for cap in caps:
            gl.glEnable(getattr(gl, f"GL_POLYGON_OFFSET_{cap}"))
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_FRONT)
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_3D"))


def test_polygon_offset_is_decided_once_a_draw_by_its_first_triangle():
    """Without culling a draw holds both faces; Mesa's offset stage decides at the draw's first
    triangle, by that face's mode, whether the draw's triangles are offset."""

    def program(gl):
        gl.glPolygonOffset(2.0, 0.0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        corners = ((-1, -1, 0.0), (1, -1, -0.5), (0, 1, 0.3))
        for order in (corners, corners[::-1]):  # a front face first, then a back one first
            gl.glBegin(gl.GL_TRIANGLES)
            for triangle in (order, order[::-1]):
                for corner in triangle:
                    gl.glVertex3f(*corner)
            gl.glEnd()
            gl.glPassThrough(1.0)  # a command: the next primitives are another draw
        shapes(gl)

    assert_feedback_matches(program, _enum("GL_3D"))


@pytest.mark.parametrize("offset", [False, True])
def test_glut_solids_with_back_faces_outlined_and_zero_area_pole_triangles(offset, xvfb):
    """freeglut's sphere repeats its poles: zero-area triangles, which Mesa's unfilled stage takes
    as back faces, and whose polygon offset (0 × ∞) puts them at depth 0."""

    def program(gl):
        if offset:
            gl.glPolygonOffset(2.0, 0.0)
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glRotatef(30.0, 1.0, 0.3, 0.0)
        gl.glutSolidSphere(1.0, 6, 4)
        gl.glutSolidTorus(0.2, 0.6, 4, 6)
        gl.glutSolidCube(1.0)

    assert_feedback_matches(program, _enum("GL_3D"))


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_a_line_wholly_outside_one_plane_leaves_nothing_and_no_warning():
    """A line parallel to the view volume's top plane, both ends equally far outside it, is clipped
    away (no division by its zero-length crossing); the line across the view is reported as Mesa does."""

    def program(gl):
        gl.glBegin(gl.GL_LINES)
        for y in (5.0, -0.2):
            gl.glVertex3f(-1.0, y, 0.0)
            gl.glVertex3f(1.0, y, 0.0)
        gl.glEnd()

    records = assert_feedback_matches(program, _enum("GL_3D"))
    assert len(records) == 1
