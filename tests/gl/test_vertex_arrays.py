"""Vertex arrays against Mesa: glDrawArrays, glDrawElements, glDrawRangeElements, glArrayElement and
glInterleavedArrays, with arrays given as numpy arrays, ctypes arrays, lists and bytes, lit and
unlit, strided, inside display lists (the data copied when the list compiles), and their errors."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest
from lighting_harness import assert_matches, camera

import app


def grid_arrays(n=6):
    """A lit, coloured square grid as a triangle list: positions, normals, colours (float32)."""
    positions, normals, colors = [], [], []
    step = 2.0 / n
    for i in range(n):
        for j in range(n):
            x0, y0 = -1 + j * step, -1 + i * step
            corners = [(x0, y0), (x0 + step, y0), (x0 + step, y0 + step), (x0, y0 + step)]
            for a, b, c in ((0, 1, 2), (0, 2, 3)):
                for k in (a, b, c):
                    x, y = corners[k]
                    positions.append((x, y, 0.3 * math.sin(2 * x) * math.cos(2 * y)))
                    normals.append((-0.3 * x, -0.3 * y, 1.0))
                    colors.append(((x + 1) / 2, (y + 1) / 2, 0.5, 1.0))
    return (np.array(v, np.float32) for v in (positions, normals, colors))


POSITIONS, NORMALS, COLORS = grid_arrays()


def lit(gl) -> None:
    camera(gl, 3.5)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def unlit(gl) -> None:
    camera(gl, 3.5)


def arrays_on(gl, positions=POSITIONS, normals=NORMALS, colors=COLORS) -> None:
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(positions.shape[1], gl.GL_FLOAT, 0, positions)
    if normals is not None:
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if colors is not None:
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(colors.shape[1], gl.GL_FLOAT, 0, colors)


def arrays_off(gl) -> None:
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glDisableClientState(array)


@pytest.mark.parametrize("setup", [lit, unlit], ids=["lit", "unlit"])
@pytest.mark.parametrize("colour_material", [False, True], ids=["", "colour-material"])
def test_draw_arrays_matches_native(setup, colour_material):
    def program(gl):
        setup(gl)
        if colour_material:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        arrays_on(gl)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(POSITIONS))
        arrays_off(gl)

    assert_matches(program, (32, 32))


def test_disabled_arrays_take_the_current_colour_and_normal():
    def program(gl):
        lit(gl)
        gl.glNormal3f(0.3, 0.2, 1.0)
        arrays_on(gl, normals=None, colors=None)
        gl.glDrawArrays(gl.GL_TRIANGLES, 6, len(POSITIONS) - 12)
        arrays_off(gl)

    assert_matches(program, (32, 32))


SQUARE = [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8), (0.0, 0.0)]
SQUARE_COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 255, 255)]


@pytest.mark.parametrize("kind", ["numpy-double", "list", "ctypes", "bytes", "numpy-short-normalised-colour"])
def test_array_sources_as_pyopengl_accepts_them(kind):
    def program(gl):
        unlit(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        if kind == "numpy-double":
            gl.glVertexPointer(2, gl.GL_DOUBLE, 0, np.array(SQUARE, np.float64))
            gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.array(SQUARE_COLOURS, np.uint8))
        elif kind == "list":
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, [c for p in SQUARE for c in p])
            gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, [c for p in SQUARE_COLOURS for c in p])
        elif kind == "ctypes":
            flat = [c for p in SQUARE for c in p]
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, (ctypes.c_float * len(flat))(*flat))
            colours = [c for p in SQUARE_COLOURS for c in p]
            gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, (ctypes.c_ubyte * len(colours))(*colours))
        elif kind == "bytes":
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array(SQUARE, np.float32).tobytes())
            gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.array(SQUARE_COLOURS, np.uint8).tobytes())
        else:
            gl.glVertexPointer(2, gl.GL_SHORT, 0, (np.array(SQUARE) * 10).astype(np.int16))
            gl.glScalef(0.1, 0.1, 1.0)
            gl.glColorPointer(
                4,
                gl.GL_SHORT,
                0,
                np.array([(c[0] * 128, c[1] * 128, c[2] * 128, 32767) for c in SQUARE_COLOURS], np.int16),
            )
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("mode", ["GL_TRIANGLE_FAN", "GL_QUADS", "GL_POLYGON", "GL_LINE_LOOP", "GL_POINTS"])
@pytest.mark.parametrize("call", ["glDrawElements", "glDrawRangeElements", "glArrayElement"])
def test_indexed_draws_match_native(mode, call):
    indices = np.array([4, 0, 1, 2, 3, 0] if mode == "GL_TRIANGLE_FAN" else [0, 1, 2, 3], np.uint16)

    def program(gl):
        unlit(gl)
        gl.glPointSize(3.0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array(SQUARE, np.float32))
        gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.array(SQUARE_COLOURS, np.uint8))
        gl_mode = getattr(gl, mode)
        if call == "glDrawElements":
            gl.glDrawElements(gl_mode, len(indices), gl.GL_UNSIGNED_SHORT, indices)
        elif call == "glDrawRangeElements":
            gl.glDrawRangeElements(gl_mode, 0, 4, len(indices), gl.GL_UNSIGNED_INT, indices.astype(np.uint32))
        else:
            gl.glBegin(gl_mode)
            for i in indices:
                gl.glArrayElement(int(i))
            gl.glEnd()
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert_matches(program, (32, 32))


INTERLEAVED = {
    "GL_V2F": lambda p, c, n: p[:, :2],
    "GL_V3F": lambda p, c, n: p,
    "GL_C3F_V3F": lambda p, c, n: np.hstack([c[:, :3], p]),
    "GL_N3F_V3F": lambda p, c, n: np.hstack([n, p]),
    "GL_C4F_N3F_V3F": lambda p, c, n: np.hstack([c, n, p]),
    "GL_T2F_C3F_V3F": lambda p, c, n: np.hstack([p[:, :2], c[:, :3], p]),
    "GL_T2F_N3F_V3F": lambda p, c, n: np.hstack([p[:, :2], n, p]),
    "GL_T2F_C4F_N3F_V3F": lambda p, c, n: np.hstack([p[:, :2], c, n, p]),
    "GL_T4F_C4F_N3F_V4F": lambda p, c, n: np.hstack([p, p[:, :1], c, n, p, np.ones((len(p), 1))]),
}


def _with_ubyte_colour(positions, colors, texture: bool) -> bytes:
    """Records of [t2f] c4ub v3f as bytes."""
    records = []
    for p, c in zip(positions, colors, strict=True):
        record = np.array(p[:2], np.float32).tobytes() if texture else b""
        record += np.array(np.round(c * 255), np.uint8).tobytes()
        records.append(record + np.array(p, np.float32).tobytes())
    return b"".join(records)


@pytest.mark.parametrize("fmt", [*INTERLEAVED, "GL_C4UB_V3F", "GL_T2F_C4UB_V3F", "GL_C3F_V3F-strided"])
def test_interleaved_arrays_match_native(fmt):
    if fmt == "GL_C4UB_V3F":
        data, stride = _with_ubyte_colour(POSITIONS, COLORS, False), 0
    elif fmt == "GL_T2F_C4UB_V3F":
        data, stride = _with_ubyte_colour(POSITIONS, COLORS, True), 0
    elif fmt == "GL_C3F_V3F-strided":  # a stride with a float of padding after each record
        data = np.hstack([COLORS[:, :3], POSITIONS, np.zeros((len(POSITIONS), 1))]).astype(np.float32)
        stride = 7 * 4
    else:
        data, stride = INTERLEAVED[fmt](POSITIONS, COLORS, NORMALS).astype(np.float32), 0
    name = fmt.split("-")[0]

    def program(gl):
        lit(gl) if "N3F" in name else unlit(gl)
        gl.glInterleavedArrays(getattr(gl, name), stride, data)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(POSITIONS))
        arrays_off(gl)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)

    assert_matches(program, (32, 32))


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_display_lists_copy_the_arrays_when_they_compile(mode):
    # The list is compiled from one array, which then changes: playback draws the compiled data.
    def program(gl):
        lit(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        positions = POSITIONS.copy()
        arrays_on(gl, positions=positions)
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(positions))
        gl.glEndList()
        positions[:, 0] *= 0.3  # after the list: only immediate draws see it
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glPushMatrix()
        gl.glTranslatef(0.4, 0.0, -1.0)
        gl.glCallList(name)
        gl.glPopMatrix()
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(positions))
        arrays_off(gl)
        gl.glDeleteLists(name, 1)

    assert_matches(program, (32, 32))


def test_display_list_leaves_disabled_arrays_attributes_to_the_caller():
    def program(gl):
        unlit(gl)
        arrays_on(gl, normals=None, colors=None)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(POSITIONS))
        gl.glEndList()
        arrays_off(gl)
        gl.glColor3f(0.9, 0.3, 0.1)
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    assert_matches(program, (32, 32))


def test_errors_and_refusals():
    with app.headless((16, 16), backend="auto") as gl:
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glDrawArrays(0x1234, 0, 3)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glVertexPointer(5, gl.GL_FLOAT, 0, [0.0] * 10)
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        gl.glVertexPointer(3, gl.GL_UNSIGNED_BYTE, 0, [0] * 9)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glEnableClientState(gl.GL_LIGHTING)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, [0, 1, 2])
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        gl.glDrawRangeElements(gl.GL_TRIANGLES, 3, 1, 3, gl.GL_UNSIGNED_INT, [0, 1, 2])
        assert gl.glGetError() == gl.GL_INVALID_VALUE
        with pytest.raises(NotImplementedError, match="glEnableClientState: GL_INDEX_ARRAY"):
            gl.glEnableClientState(gl.GL_INDEX_ARRAY)
        with pytest.raises(NotImplementedError, match="glVertexPointer: a buffer-object offset"):
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, [0.0] * 9)
        with pytest.raises(ValueError, match="glDrawArrays: the array holds 3 elements"):
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("call", ["glDrawArrays", "glDrawElements"])
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_POLYGON"])
def test_polygons_in_line_mode_draw_their_outlines(call, mode):
    def program(gl):
        unlit(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array(SQUARE, np.float32))
        gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.array(SQUARE_COLOURS, np.uint8))
        if call == "glDrawArrays":
            gl.glDrawArrays(getattr(gl, mode), 0, 4)
        else:
            gl.glDrawElements(getattr(gl, mode), 4, gl.GL_UNSIGNED_BYTE, np.array([0, 1, 2, 3], np.uint8))
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert_matches(program, (32, 32))


def test_array_draws_between_immediate_primitives_keep_their_order():
    # The batch draws an array alone: the immediate triangles before and after it stay in order.
    def program(gl):
        unlit(gl)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1.0, -1.0)
        gl.glVertex2f(0.5, -1.0)
        gl.glVertex2f(-1.0, 0.5)
        gl.glEnd()
        arrays_on(gl, normals=None)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 24)
        gl.glDrawArrays(gl.GL_TRIANGLES, 48, 24)
        arrays_off(gl)
        gl.glColor3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(1.0, 1.0)
        gl.glVertex2f(-0.5, 1.0)
        gl.glVertex2f(1.0, -0.5)
        gl.glEnd()

    assert_matches(program, (32, 32))


def test_pyopengls_typed_spellings_match_native():
    def program(gl):
        unlit(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointerd(np.array(SQUARE, np.float64))
        gl.glColorPointerub(np.array(SQUARE_COLOURS, np.uint8))
        gl.glDrawElementsui(gl.GL_TRIANGLE_FAN, [4, 0, 1, 2, 3, 0])
        gl.glVertexPointerf(np.array(SQUARE, np.float32) * 0.5)
        gl.glColorPointerf(np.ones((5, 4), np.float32))
        gl.glDrawElementsus(gl.GL_LINE_LOOP, [0, 1, 2, 3])
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    assert_matches(program, (32, 32))


def test_is_enabled_reports_the_client_arrays():
    with app.headless((16, 16), backend="auto") as gl:
        assert not gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glInterleavedArrays(gl.GL_N3F_V3F, 0, np.zeros(12, np.float32))
        assert gl.glIsEnabled(gl.GL_VERTEX_ARRAY) and gl.glIsEnabled(gl.GL_NORMAL_ARRAY)
        assert not gl.glIsEnabled(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        assert not gl.glIsEnabled(gl.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("call", ["glDrawArrays", "glDrawElements"])
def test_arrays_changed_in_place_between_draws_draw_their_new_values(call):
    """The emulation reuses what a draw built while the arrays' bytes are unchanged
    (app/gl/array_draw_cache.py): the same objects changed in place, an index array rewritten and
    the current colour standing in for a disabled colour array must each draw anew."""

    def program(gl):
        positions = (POSITIONS * 0.4).copy()  # made here: each pipeline runs the program afresh
        colors = COLORS.copy()
        indices = np.arange(len(positions), dtype=np.uint16)

        def draw(gl):
            if call == "glDrawArrays":
                gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(positions))
            else:
                gl.glDrawElements(gl.GL_TRIANGLES, len(indices), gl.GL_UNSIGNED_SHORT, indices)

        unlit(gl)
        arrays_on(gl, positions, None, colors)
        positions[:, 0] -= 0.5
        draw(gl)
        draw(gl)  # unchanged: the same picture again
        positions[:, 0] += 1.0  # the same object, moved right
        colors[:, 1] = 1.0 - colors[:, 1]
        draw(gl)
        positions[:, 1] -= 0.55
        indices[: len(indices) // 2] = indices[len(indices) // 2 :]  # half the grid, twice
        draw(gl)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        for colour in ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)):  # the current colour changes
            gl.glColor3f(*colour)
            positions[:, 1] += 0.5
            draw(gl)
        arrays_off(gl)

    assert_matches(program, (32, 32))
