"""The table of generated spellings (app/gl/entry_points.py): every name is one PyOpenGL has, and each
spelling does on the emulation what it does on Mesa — the current colour, normal and raster position
it leaves, and the point a glVertex spelling draws."""

from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL as PYOPENGL

import app
from app.gl.emulator import EmulatedGL
from app.gl.entry_points import ENTRY_POINTS

# Arguments in range for each type suffix (integer colours and normals are normalised).
VALUES = {
    "b": (100, -50, 25, 127),
    "ub": (200, 50, 25, 255),
    "s": (20000, -9000, 3000, 32767),
    "us": (40000, 9000, 3000, 65535),
    "i": (1500000000, -600000000, 70000000, 2147483647),
    "ui": (3000000000, 900000000, 70000000, 4294967295),
    "f": (0.75, -0.25, 0.5, 1.0),
    "d": (0.75, -0.25, 0.5, 1.0),
}
POSITIONS = {"s": (2, 3, 0, 1), "i": (5, 7, 0, 1), "f": (9.5, 4.25, 0.25, 1.0), "d": (12.5, 11.25, -0.5, 1.0)}
QUERY = {"color": "GL_CURRENT_COLOR", "normal": "GL_CURRENT_NORMAL", "raster_pos": "GL_CURRENT_RASTER_POSITION",
         "window_pos": "GL_CURRENT_RASTER_POSITION"}  # fmt: skip


def arguments(name: str) -> tuple:
    spelling = ENTRY_POINTS[name]
    table = VALUES if spelling.family in ("color", "normal") else POSITIONS
    values = table[spelling.suffix][: spelling.components]
    return (list(values),) if spelling.vector else values


def test_every_name_is_pyopengls_and_on_the_class():
    for name in ENTRY_POINTS:
        assert hasattr(PYOPENGL, name), name
        assert callable(getattr(EmulatedGL, name)), name


def run(fixed_function: str, program):
    with app.headless((16, 16), fixed_function=fixed_function) as gl:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 16, 0, 16, -1, 1)  # integer positions land inside the window
        gl.glMatrixMode(gl.GL_MODELVIEW)
        result = program(gl)
        assert gl.glGetError() == 0
        return result


@pytest.mark.parametrize("family", ["color", "normal", "raster_pos", "window_pos"])
def test_each_spelling_leaves_what_mesa_leaves(family):
    names = [name for name, spelling in ENTRY_POINTS.items() if spelling.family == family]

    def program(gl):
        out = {}
        for name in names:
            getattr(gl, name)(*arguments(name))
            out[name] = np.asarray(gl.glGetFloatv(getattr(gl, QUERY[family]))).reshape(-1).round(4).tolist()
        return out

    emulated, native = run("emulated", program), run("native", program)
    assert emulated == native


def test_each_vertex_spelling_draws_where_mesa_draws():
    names = [name for name, spelling in ENTRY_POINTS.items() if spelling.family == "vertex"]

    def program(gl):
        pictures = []
        for name in names:
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            gl.glBegin(gl.GL_POINTS)
            getattr(gl, name)(*arguments(name))
            gl.glEnd()
            pictures.append(gl.read_image())
        return np.stack(pictures)

    emulated, native = run("emulated", program), run("native", program)
    assert (native[..., :3] > 0).any(axis=(1, 2, 3)).all(), "a spelling drew nothing natively"
    assert np.array_equal(emulated, native)
