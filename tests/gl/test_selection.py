"""GL_SELECT (app/gl/render_mode.py, app/gl/render_mode_pipeline.py) against Mesa: hit records (names
and the depths as Mesa writes them), gluPickMatrix, the name stack's errors, overflow, and the Red
Book's select.c and picksquare.c programs."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.enums import GL
from app.enums.gl_error import GLError
from tests.render_mode_harness import assert_selection_matches

# A depth that clipping makes may differ from Mesa's by a few float32 steps (GL leaves the rounding
# of clipped vertices open): near 1.0 a step is 2^-24, 256 once written as 0..2^32 - 1; measured up
# to 4 steps with a user clip plane, 1.5 without.
CLIPPED_DEPTH_SLACK = 1024


def triangle(gl, x1, y1, x2, y2, x3, y3, z) -> None:
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(x1, y1, z)
    gl.glVertex3f(x2, y2, z)
    gl.glVertex3f(x3, y3, z)
    gl.glEnd()


def select_c(gl) -> None:
    """The Red Book's select.c: four triangles named 1, 2, 3 (two of them), drawn in an orthographic
    view volume and selected against a smaller one (its selectObjects)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 5.0, 0.0, 5.0, 0.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPushName(0)
    gl.glLoadName(1)
    triangle(gl, 2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -5.0)
    gl.glLoadName(2)
    triangle(gl, 2.0, 7.0, 3.0, 7.0, 2.5, 8.0, -5.0)
    gl.glLoadName(3)
    triangle(gl, 2.0, 2.0, 3.0, 2.0, 2.5, 3.0, 0.0)
    triangle(gl, 2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -10.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()


def test_select_c_hits_match_mesa_exactly():
    names, written = assert_selection_matches(select_c)
    assert names == [[1], [3]]
    # A triangle on the far plane is at depth 1.0, which Mesa writes as 0 (its float32 product
    # with 2^32 - 1 rounds to 2^32): the records say so.
    assert written.tolist()[:3] == [1, 2147483648, 2147483648]


def picksquare(pick):
    """The Red Book's picksquare.c: a 3×3 board of squares named by row and column, picked with
    gluPickMatrix around the mouse."""

    def program(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPickMatrix(pick[0], pick[1], 5.0, 5.0, (0, 0, 32, 32))
        gl.gluOrtho2D(0.0, 3.0, 0.0, 3.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glPushName(0)
        for i in range(3):
            gl.glLoadName(i)
            for j in range(3):
                gl.glPushName(j)
                gl.glColor3f(i / 3.0, j / 3.0, 0.5)
                gl.glRecti(i, j, i + 1, j + 1)
                gl.glPopName()

    return program


@pytest.mark.parametrize("pick", [(5, 5), (16, 16), (10.5, 21.0), (31, 2)])
def test_picksquare_hits_match_mesa(pick):
    names, _ = assert_selection_matches(picksquare(pick), depth_slack=CLIPPED_DEPTH_SLACK)
    assert names


def test_perspective_picking_of_every_primitive_solid_quadric_and_list(xvfb):
    def program(gl):
        rng = np.random.default_rng(2)
        gl.glPushName(0)
        modes = ["GL_TRIANGLES", "GL_QUADS", "GL_POLYGON", "GL_LINES", "GL_POINTS", "GL_TRIANGLE_STRIP"]
        for k in range(36):
            gl.glLoadName(k)
            gl.glBegin(getattr(gl, modes[k % len(modes)]))
            for v in rng.uniform(-1, 1, (4, 3)):
                gl.glVertex3f(v[0] * 2, v[1] * 2, v[2] * 2)
            gl.glEnd()
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glRectf(-0.4, -0.4, 0.3, 0.5)
        gl.glEndList()
        gl.glLoadName(100)
        gl.glCallList(1)
        gl.glLoadName(101)
        gl.glutSolidSphere(0.8, 12, 8)
        gl.glLoadName(102)
        gl.glTranslatef(-0.5, -0.4, 0.5)
        gl.glutSolidTeapot(0.5)
        gl.glLoadName(103)
        quadric = gl.gluNewQuadric()
        gl.gluCylinder(quadric, 0.3, 0.1, 1.0, 8, 2)
        gl.gluDeleteQuadric(quadric)
        gl.glPushName(7)
        gl.glRasterPos3f(0.1, 0.1, 0.1)  # a valid raster position is a hit too

    names, _ = assert_selection_matches(program, pick=(12, 14, 6, 6), depth_slack=CLIPPED_DEPTH_SLACK)
    assert [100] in names and [101] in names and [103, 7] in names


def test_culling_clip_planes_and_polygon_modes_decide_hits():
    def program(gl):
        gl.glPushName(1)
        gl.glEnable(gl.GL_CULL_FACE)
        triangle(gl, -1, -1, 0, 1, 1, -1, 0.0)  # clockwise: culled, no hit
        gl.glLoadName(2)
        triangle(gl, -1, -1, 1, -1, 0, 1, 0.2)
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glLoadName(3)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.0, 0.0, -2.0))  # keeps x >= 2: nothing left
        gl.glEnable(gl.GL_CLIP_PLANE1)
        triangle(gl, -1, -1, 1, -1, 0, 1, 0.4)
        gl.glDisable(gl.GL_CLIP_PLANE1)
        gl.glLoadName(4)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        triangle(gl, -1, -1, 1, -1, 0, 1, -0.4)

    names, _ = assert_selection_matches(program)
    assert names == [[2], [4]]


def test_name_stack_errors_overflow_and_queries():
    for fixed_function in ("emulated", "native"):
        with app.headless(size=(8, 8), fixed_function=fixed_function) as gl:
            gl.glPushName(3)  # outside GL_SELECT: ignored, no error
            gl.glPopName()
            gl.glLoadName(2)
            assert gl.glGetError() == 0
            gl.glSelectBuffer(4)
            gl.glRenderMode(gl.GL_SELECT)
            assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == GL["GL_SELECT"]
            for call, args, error in (
                (gl.glLoadName, (1,), "GL_INVALID_OPERATION"),
                (gl.glPopName, (), "GL_STACK_UNDERFLOW"),
                (gl.glSelectBuffer, (4,), "GL_INVALID_OPERATION"),
            ):
                _raises_or_records(gl, call, args, error)
            for i in range(64):
                gl.glPushName(i)
            _raises_or_records(gl, gl.glPushName, (64,), "GL_STACK_OVERFLOW")
            assert gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH) == 64
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(0.0, 0.0, 0.0)
            gl.glEnd()
            with pytest.raises(GLError if fixed_function == "emulated" else Exception) as raised:
                gl.glRenderMode(gl.GL_RENDER)  # 67 values into a buffer of 4: PyOpenGL raises
            assert raised.value.err == GL["GL_STACK_OVERFLOW"]
            assert gl.glGetError() == 0


def _raises_or_records(gl, call, args, error) -> None:
    """The error, whether the namespace raises it (checked) or records it."""
    try:
        call(*args)
    except Exception as raised:  # the checked namespaces raise GL errors at once
        assert raised.err == GL[error]
        return
    assert gl.glGetError() == GL[error]


def test_the_clipper_for_many_triangles_at_once_equals_the_one_for_each(xvfb, monkeypatch):
    """Selection clips the triangles that cross a plane all at once (`_select_clipped`); the
    per-triangle clipper that feedback uses gives the very same hit records."""
    from app.gl import render_mode_pipeline
    from app.gl.primitives import TRIANGLES
    from tests.render_mode_harness import selection

    def program(gl):
        rng = np.random.default_rng(5)
        gl.glPushName(0)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        for k in range(200):
            gl.glLoadName(k)
            if k == 100:
                gl.glEnable(gl.GL_CULL_FACE)
            triangle_corners = rng.uniform(-3.0, 3.0, (3, 3))
            gl.glBegin(gl.GL_TRIANGLES)
            for v in triangle_corners:
                gl.glVertex3f(*v)
            gl.glEnd()
        gl.glLoadName(999)
        gl.glutSolidSphere(1.0, 16, 8)

    at_once = selection(program, "emulated", pick=(12, 14, 6, 6))

    def one_by_one(self, corners):
        n = len(corners)
        rows = corners.reshape(-1, corners.shape[2])
        self._one_by_one(TRIANGLES, rows, np.arange(3 * n).reshape(n, 3), None, None)

    monkeypatch.setattr(render_mode_pipeline.RenderModePipeline, "_select_clipped", one_by_one)
    each = selection(program, "emulated", pick=(12, 14, 6, 6))
    assert at_once[0] == each[0] and len(at_once[0]) > 20
    assert np.array_equal(at_once[1], each[1])
    names, written = selection(program, "native", pick=(12, 14, 6, 6))
    assert names == at_once[0]
    assert np.max(np.abs(written - at_once[1])) <= CLIPPED_DEPTH_SLACK


def test_raster_positions_hit_and_clears_do_nothing_outside_render_mode():
    def run(fixed_function):
        with app.headless(size=(16, 16), fixed_function=fixed_function) as gl:
            gl.glClearColor(1.0, 0.0, 0.0, 1.0)
            gl.glSelectBuffer(32)
            gl.glRenderMode(gl.GL_SELECT)
            gl.glPushName(5)
            gl.glWindowPos2f(3.0, 4.0)
            gl.glLoadName(6)
            gl.glRasterPos3f(0.5, 0.5, 0.25)
            gl.glLoadName(7)
            gl.glRasterPos3f(0.5, 0.5, 3.0)  # outside the view volume: no hit
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # Mesa clears in GL_RENDER only
            hits = [([int(n) for n in r.names], r.near, r.far) for r in gl.glRenderMode(gl.GL_RENDER)]
            return hits, gl.read_image()[0, 0].tolist()

    ours, mesa = run("emulated"), run("native")
    assert ours == mesa
    assert [names for names, _, _ in mesa[0]] == [[5], [6]] and mesa[1] == [0, 0, 0, 0]


def test_entering_a_mode_without_its_buffer_is_an_invalid_operation():
    with app.headless(size=(8, 8)) as gl:
        gl.glRenderMode(gl.GL_SELECT)
        assert gl.glGetError() == GL["GL_INVALID_OPERATION"]
        assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == GL["GL_SELECT"]  # entered all the same, as in Mesa
        assert gl.glRenderMode(gl.GL_RENDER) == []
        gl.glRenderMode(0x1234)
        assert gl.glGetError() == GL["GL_INVALID_ENUM"]


def test_polygon_offset_moves_the_hit_depths():
    def program(gl):
        gl.glPushName(1)
        gl.glPolygonOffset(2.0, 1.0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y, z in (
            (-1, -1, 0.0),
            (1, -1, -0.5),
            (0, 1, 0.3),
            (-0.5, 0, 0.2),
            (0.5, 0.1, 0.1),
            (0, 0.5, -0.4),
        ):
            gl.glVertex3f(x, y, z)
        gl.glEnd()

    assert_selection_matches(program)
