"""The GL 1.x core without lighting, emulated against native: matrices and their stacks, every
primitive type smooth and flat (GL's provoking vertex), points and lines, and the errors GL
reports — glGetError gives the same codes, in the same order, on both."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.oracle.compare import compare_images

SIZE = (64, 48)
PRIMITIVES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
              "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]  # fmt: skip


def both(program, size=SIZE):
    """Run `program(gl)` on each pipeline; (emulated, native) of whatever it returns."""
    results = []
    for fixed_function in ("emulated", "native"):
        with app.headless(size, fixed_function=fixed_function) as gl:
            results.append(program(gl))
    return results


def ring_vertices(count: int, seed: int):
    """Points around an ellipse (convex, counter-clockwise) with a random colour each."""
    rng = np.random.default_rng(seed)
    angles = np.sort(rng.uniform(0, 2 * np.pi, count))
    xy = np.stack([0.8 * np.cos(angles), 0.7 * np.sin(angles)], axis=1)
    return xy, rng.uniform(0, 1, (count, 3))


def strip_vertices(count: int, seed: int):
    """A zig-zag strip of vertices for strips and quads, random colours."""
    rng = np.random.default_rng(seed)
    x = np.repeat(np.linspace(-0.9, 0.9, (count + 1) // 2), 2)[:count]
    y = np.tile([-0.6, 0.6], count)[:count] + rng.uniform(-0.1, 0.1, count)
    return np.stack([x, y], axis=1), rng.uniform(0, 1, (count, 3))


@pytest.mark.parametrize("primitive", PRIMITIVES)
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_every_primitive_smooth_and_flat(primitive, shade):
    ring = primitive in ("GL_TRIANGLE_FAN", "GL_POLYGON", "GL_LINE_LOOP", "GL_POINTS")
    xy, colors = ring_vertices(7, 3) if ring else strip_vertices(8, 5)

    def program(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPointSize(3.0)
        gl.glBegin(getattr(gl, primitive))
        for (x, y), (r, g, b) in zip(xy, colors, strict=True):
            gl.glColor3f(r, g, b)
            gl.glVertex2f(x, y)
        gl.glEnd()
        return gl.read_image()

    emulated, native = both(program)
    metrics = compare_images(emulated, native)
    assert (native[:, :, :3] > 30).any(axis=2).mean() > 0.001, "nothing was drawn natively"
    assert metrics["match"] >= 0.995, (
        f"{primitive} {shade}: match {metrics['match']:.4%} max {metrics['max']}"
    )


def test_integer_colour_forms_map_as_mesa_maps_them():
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        forms = [("glColor3ub", (255, 128, 7)), ("glColor3b", (127, 64, -5)), ("glColor4us", (65535, 30000, 1, 65535)),
                 ("glColor3s", (32767, 16384, 100)), ("glColor3i", (2147483647, 1073741824, 0)), ("glColor3d", (0.25, 0.5, 1.5))]  # fmt: skip
        out = []
        for name, values in forms:
            getattr(gl, name)(*values)
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                gl.glVertex2f(x, y)
            gl.glEnd()
            out.append(gl.read_image()[10, 10].tolist())
        return out

    emulated, native = both(program, (16, 16))
    assert emulated == native


def test_matrices_agree_with_native():
    def program(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-1, 1.5, -0.75, 1, 1.5, 40)
        gl.glOrtho(-2, 3, -1, 4, -5, 6)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(1, -2, -7)
        gl.glRotatef(33, 1, 2, 3)
        gl.glScaled(2, 0.5, -1)
        gl.glPushMatrix()
        gl.glRotated(-120, 0, 0, 1)
        gl.glMultMatrixf([1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 3, 2, 1, 1])
        inner = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
        gl.glPopMatrix()
        gl.glViewport(3, 4, 50, 30)
        return (np.array(inner), np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)),
                np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)), list(gl.glGetIntegerv(gl.GL_VIEWPORT)),
                int(gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)))  # fmt: skip

    emulated, native = both(program)
    for ours, mesa in zip(emulated[:3], native[:3], strict=True):
        np.testing.assert_allclose(ours, mesa, rtol=1e-5, atol=1e-5)  # Mesa keeps matrices in float32
    assert emulated[3:] == native[3:]


class RawNative:
    """The native namespace asked the C way: PyOpenGL turns each GL error into an exception (and
    has already read it with glGetError); this keeps the first one for the next glGetError, as
    GL's own error flag would."""

    def __init__(self, gl):
        self._gl = gl
        self._pending = 0

    def glGetError(self):
        code, self._pending = self._pending, 0
        return code or self._gl.glGetError()

    def __getattr__(self, name):
        from OpenGL.error import GLError

        value = getattr(self._gl, name)
        if not callable(value):
            return value

        def call(*args):
            try:
                return value(*args)
            except GLError as exc:
                self._pending = self._pending or exc.err

        return call


def both_raw(program, size=(8, 8)):
    with app.headless(size) as gl:
        emulated = program(gl)
    with app.headless(size, fixed_function="native") as gl:
        native = program(RawNative(gl))
    return emulated, native


def test_stack_overflow_and_underflow_are_gl_errors():
    def program(gl):
        codes = []
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopMatrix()
        codes.append(int(gl.glGetError()))
        for _ in range(40):
            gl.glPushMatrix()
        codes.append(int(gl.glGetError()))
        codes.append(int(gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)))
        for _ in range(40):
            gl.glPopMatrix()
        codes.append(int(gl.glGetError()))
        codes.append(int(gl.glGetError()))
        return codes

    emulated, native = both_raw(program)
    assert emulated == native
    assert emulated[0] == 0x0504 and emulated[1] == 0x0503  # GL_STACK_UNDERFLOW, GL_STACK_OVERFLOW


def test_begin_end_rules_are_reported_not_raised():
    def program(gl):
        codes = []
        gl.glEnd()
        codes.append(int(gl.glGetError()))
        gl.glBegin(0x7777)
        codes.append(int(gl.glGetError()))
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0, 0)
        gl.glPushMatrix()  # not allowed between glBegin and glEnd
        gl.glEnd()
        codes.append(int(gl.glGetError()))
        codes.append(int(gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)))
        gl.glMatrixMode(0x1234)
        codes.append(int(gl.glGetError()))
        gl.glShadeModel(gl.GL_TRIANGLES)
        codes.append(int(gl.glGetError()))
        gl.glLineWidth(-1)
        codes.append(int(gl.glGetError()))
        return codes

    emulated, native = both_raw(program)
    assert emulated == native
    assert emulated[:3] == [0x0502, 0x0500, 0x0502]  # INVALID_OPERATION, INVALID_ENUM, INVALID_OPERATION


def test_unsupported_calls_name_themselves():
    with app.headless((8, 8)) as gl:
        with pytest.raises(NotImplementedError, match="glEnable"):
            gl.glEnable(gl.GL_TEXTURE_3D)
        with pytest.raises(NotImplementedError, match="glPixelTransfer"):
            gl.glPixelTransferf(gl.GL_RED_SCALE, 2.0)


def test_flush_and_finish_are_harmless_anywhere_outside_begin():
    with app.headless((8, 8)) as gl:
        gl.glFlush()
        gl.glFinish()
        assert gl.glGetError() == 0
