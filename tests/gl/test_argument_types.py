"""Wrong Python types raise TypeError naming the function and the argument: at the call for the
converting spellings and the pixel calls, where the batch packs them for the hot spellings
(app/gl/argument_types.py) — and the context goes on working afterwards."""

from __future__ import annotations

import numpy as np
import pytest

import app


def _triangle(gl, vertex=None, color=None, normal=None):
    gl.glBegin(gl.GL_TRIANGLES)
    if color is not None:
        gl.glColor3f(*color)
    if normal is not None:
        gl.glNormal3f(*normal)
    gl.glVertex3f(*(vertex or (-1.0, -1.0, 0.0)))
    gl.glVertex3f(1.0, -1.0, 0.0)
    gl.glVertex3f(0.0, 1.0, 0.0)
    gl.glEnd()


@pytest.mark.parametrize(
    "kind,args,match",
    (
        ("vertex", {"vertex": (0.0, "a", 0.0)}, r"glVertex: component 2 of vertex 1 .* 'a' \(str\)"),
        ("color", {"color": (None, 0.0, 0.0)}, r"glColor: component 1 of vertex 1 .* None \(NoneType\)"),
        ("normal", {"normal": (0.0, 0.0, "z")}, r"glNormal: component 3 of vertex 1 .* 'z' \(str\)"),
    ),
)
def test_hot_spellings_are_named_where_the_batch_packs(kind, args, match):
    with app.headless((16, 16)) as gl:
        _triangle(gl, **args)
        with pytest.raises(TypeError, match=match):
            gl.glFinish()
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glNormal3f(0.0, 0.0, 1.0)
        _triangle(gl)  # the refused batch was dropped: the next draw and the close work
        pixels = np.frombuffer(gl.glReadPixels(0, 0, 16, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8)
        assert pixels.max() == 255
        assert gl.glGetError() == 0


@pytest.mark.parametrize(
    "call,match",
    (
        (lambda gl: gl.glVertex3d(0.0, "a", 0.0), r"glVertex3d: argument 2 is 'a' \(str\)"),
        (lambda gl: gl.glVertex3fv((0.0, 0.0, "1")), r"glVertex3fv: argument 3 is '1' \(str\)"),
        (lambda gl: gl.glColor3ub(255, None, 0), r"glColor3ub: argument 2 is None"),
        (lambda gl: gl.glNormal3d(0, 0, [1]), r"glNormal3d: argument 3 is \[1\] \(list\)"),
        (lambda gl: gl.glRasterPos2f("x", 0), r"glRasterPos2f: argument 1 is 'x'"),
    ),
)
def test_converting_spellings_refuse_at_the_call(call, match):
    with app.headless((16, 16)) as gl:
        gl.glBegin(gl.GL_POINTS)
        with pytest.raises(TypeError, match=match):
            call(gl)
        gl.glEnd()
        assert gl.glGetError() == 0


def test_numbers_of_every_kind_are_accepted():
    with app.headless((16, 16)) as gl:
        gl.glColor3ub(np.uint8(255), True, 0)
        gl.glVertex3d(np.float32(1.0), 2, np.int64(3))
        assert np.allclose(np.asarray(gl.glGetFloatv(gl.GL_CURRENT_COLOR)).ravel(), (1, 1 / 255, 0, 1))
        assert gl.glGetError() == 0


@pytest.mark.parametrize("data", (None, "pixels", object(), 7))
def test_draw_pixels_refuses_what_is_not_pixel_data(data):
    with app.headless((16, 16)) as gl:
        with pytest.raises(TypeError, match="glDrawPixels: the pixel data is .*; accepted: bytes"):
            gl.glDrawPixels(2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        assert gl.glGetError() == 0
