"""Running one program in GL_SELECT or GL_FEEDBACK on the emulation and on Mesa, and comparing what
glRenderMode returns (app/gl/render_mode.py): hit records and feedback records as PyOpenGL gives them."""

from __future__ import annotations

import numpy as np

import app

# Where GL leaves rounding open (a vertex that clipping makes), Mesa's and ours may differ in the
# last bits of a float32: this many units of 2^-20, relative, are allowed there.
FEEDBACK_TOLERANCE = 2e-6


def camera(gl, size=(32, 32), pick=None) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if pick is not None:
        gl.gluPickMatrix(*pick, (0, 0, *size))
    gl.gluPerspective(60.0, size[0] / size[1], 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.5)


def feedback(program, kind, fixed_function: str, size=(32, 32), buffer_size=20000) -> list:
    with app.headless(size=size, fixed_function=fixed_function) as gl:
        gl.glFeedbackBuffer(buffer_size, kind)
        gl.glRenderMode(gl.GL_FEEDBACK)
        camera(gl, size)
        program(gl)
        return flattened(gl.glRenderMode(gl.GL_RENDER))


def flattened(records) -> list:
    """Each record as (token, float64 array of its values), so records compare by token and value."""
    out = []
    for record in records:
        token, rest = int(record[0]), record[1:]
        values = []
        for item in rest:
            if hasattr(item, "vertex"):
                for part in (item.vertex, item.color, item.texture):
                    if part is not None:
                        values.extend(float(v) for v in part)
            else:
                values.append(float(item))
        out.append((token, np.array(values)))
    return out


def assert_feedback_matches(program, kind, size=(32, 32)) -> list:
    ours = feedback(program, kind, "emulated", size)
    mesa = feedback(program, kind, "native", size)
    assert [t for t, _ in ours] == [t for t, _ in mesa], "the records' tokens differ"
    for (token, a), (_, b) in zip(ours, mesa, strict=True):
        assert a.shape == b.shape, f"token {token:#x}: {a} against Mesa's {b}"
        assert np.allclose(a, b, rtol=FEEDBACK_TOLERANCE, atol=FEEDBACK_TOLERANCE * 32), (
            f"token {token:#x}: {a} against Mesa's {b}"
        )
    return mesa


def selection(program, fixed_function: str, size=(32, 32), pick=None, buffer_size=4096):
    with app.headless(size=size, fixed_function=fixed_function) as gl:
        buffer = gl.glSelectBuffer(buffer_size)
        gl.glRenderMode(gl.GL_SELECT)
        camera(gl, size, pick)
        gl.glInitNames()
        program(gl)
        records = gl.glRenderMode(gl.GL_RENDER)
        used = sum(3 + len(r.names) for r in records)
        return [[int(n) for n in r.names] for r in records], np.array(buffer[:used], dtype=np.int64)


def assert_selection_matches(program, size=(32, 32), pick=None, depth_slack: int = 0):
    """Names exactly; the written depths exactly, or within `depth_slack` where clipping makes the
    vertices (GL leaves their rounding open)."""
    names, written = selection(program, "emulated", size, pick)
    mesa_names, mesa_written = selection(program, "native", size, pick)
    assert names == mesa_names
    assert written.shape == mesa_written.shape
    assert np.max(np.abs(written - mesa_written), initial=0) <= depth_slack, (written, mesa_written)
    return mesa_names, mesa_written
