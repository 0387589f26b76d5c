"""The GL error model against Mesa's: glGetError between glBegin and glEnd (measured: Mesa returns 0
there and records GL_INVALID_OPERATION for the call itself, keeping an error already pending), and
seeded random call sequences — valid and invalid calls — whose glGetError codes and resulting state
(matrices, stack depths, enables, current colour) must equal Mesa's.

PyOpenGL checks every native call and consumes the error it finds; the native side here calls
PyOpenGL's raw (unchecked) GL 1.0 entry points, so Mesa's error flag is read only by the sequence's
own glGetError, as in the emulation."""

from __future__ import annotations

import random

import numpy as np
import pytest

import app

CAPS = ("GL_LIGHTING", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_LIGHT0")
BAD_ENUM = 0x1234


# The argument types of the calls the sequences make, for the unchecked native entry points.
SIGNATURES = {
    "glEnable": "I", "glDisable": "I", "glMatrixMode": "I", "glPushMatrix": "", "glPopMatrix": "",
    "glTranslatef": "fff", "glRotatef": "ffff", "glLoadIdentity": "", "glBegin": "I", "glEnd": "",
    "glColor4f": "ffff", "glLineWidth": "f", "glEndList": "", "glShadeModel": "I", "glGetError": "",
}  # fmt: skip


def _raw(gl, fixed_function: str):
    """The calls the sequences make, unchecked on both pipelines: PyOpenGL checks every call it
    wraps (its raw modules too) and consumes the error it finds, so natively they are libGL's own
    functions through ctypes."""
    if fixed_function != "native":
        return gl
    import ctypes
    from types import SimpleNamespace

    from OpenGL.platform import PLATFORM

    kinds = {"I": ctypes.c_uint, "f": ctypes.c_float}
    functions = {}
    for name, signature in SIGNATURES.items():
        function = getattr(PLATFORM.GL, name)
        function.argtypes = [kinds[k] for k in signature]
        function.restype = ctypes.c_uint if name == "glGetError" else None
        functions[name] = function
    return SimpleNamespace(**functions)


def _operations(rng: random.Random):
    """One random call as (name, args[, times]); enum names are looked up on the namespace at the call."""
    pick = rng.random()
    if pick < 0.12:
        return "glEnable" if rng.random() < 0.5 else "glDisable", (rng.choice((*CAPS, BAD_ENUM)),)
    if pick < 0.2:
        return "glMatrixMode", (rng.choice(("GL_MODELVIEW", "GL_PROJECTION", BAD_ENUM)),)
    if pick < 0.35:  # now and then a run past the stack's depth (32 on both): GL_STACK_OVERFLOW
        return "glPushMatrix", (), 34 if rng.random() < 0.15 else 1
    if pick < 0.45:
        return "glPopMatrix", ()
    if pick < 0.55:
        return "glTranslatef", tuple(rng.choice((0.5, -1.0, 2.0)) for _ in range(3))
    if pick < 0.6:
        return "glRotatef", (rng.choice((30.0, 90.0)), 0.0, 0.0, 1.0)
    if pick < 0.63:
        return "glLoadIdentity", ()
    if pick < 0.7:
        return "glBegin", (rng.choice(("GL_TRIANGLES", "GL_LINES", BAD_ENUM)),)
    if pick < 0.76:
        return "glEnd", ()
    if pick < 0.82:
        return "glColor4f", tuple(rng.choice((0.0, 0.25, 1.0)) for _ in range(4))
    if pick < 0.86:
        return "glLineWidth", (rng.choice((1.0, 2.0, -1.0, 0.0)),)
    if pick < 0.9:
        return "glEndList", ()
    if pick < 0.93:
        return "glShadeModel", (rng.choice(("GL_FLAT", "GL_SMOOTH", BAD_ENUM)),)
    return "glGetError", ()


def _run(sequence, fixed_function: str):
    def program(gl):
        raw = _raw(gl, fixed_function)
        codes = []
        for name, args in sequence:
            values = [getattr(gl, a) if isinstance(a, str) else a for a in args]
            result = getattr(raw, name)(*values)
            if name == "glGetError":
                codes.append(int(result))
        raw.glEnd()  # closes a primitive left open (without one: GL_INVALID_OPERATION, on both)
        codes.append(int(raw.glGetError()))
        while raw.glGetError():  # the flag is one code on both, so this ends at once
            pass
        state = {
            "modelview": np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).reshape(16).tolist(),
            "projection": np.asarray(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).reshape(16).tolist(),
            "modelview depth": int(np.asarray(gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)).ravel()[0]),
            "projection depth": int(np.asarray(gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)).ravel()[0]),
            "matrix mode": int(np.asarray(gl.glGetIntegerv(gl.GL_MATRIX_MODE)).ravel()[0]),
            "enables": [bool(gl.glIsEnabled(getattr(gl, c))) for c in CAPS],
            "color": np.round(np.asarray(gl.glGetFloatv(gl.GL_CURRENT_COLOR)).ravel(), 6).tolist(),
            "line width": float(np.asarray(gl.glGetFloatv(gl.GL_LINE_WIDTH)).ravel()[0]),
        }
        assert raw.glGetError() == 0
        return codes, state

    with app.headless((8, 8), fixed_function=fixed_function) as gl:
        return program(gl)


def _sequence(seed: int, length: int = 60):
    rng = random.Random(seed)
    sequence = []
    for _ in range(length):
        name, args, *repeat = _operations(rng)
        sequence += [(name, args)] * (repeat[0] if repeat else 1)
    return sequence


@pytest.mark.parametrize("seed", range(12))
def test_random_call_sequences_give_mesas_errors_and_state(seed):
    sequence = _sequence(seed)
    emulated_codes, emulated_state = _run(sequence, "emulated")
    native_codes, native_state = _run(sequence, "native")
    assert emulated_codes == native_codes, sequence
    for name in ("modelview", "projection"):  # Mesa keeps float32 matrices, the emulation float64
        np.testing.assert_allclose(emulated_state.pop(name), native_state.pop(name), atol=1e-5)
    assert emulated_state == native_state, sequence


def test_the_sequences_meet_every_error():
    """The seeds above do reach each error the sequences can make (not only valid calls)."""
    codes = set()
    for seed in range(12):
        codes.update(_run(_sequence(seed), "emulated")[0])
    assert {0x0500, 0x0501, 0x0502, 0x0503, 0x0504} <= codes  # enum, value, operation, over/underflow


@pytest.mark.parametrize("fixed_function", ("emulated", "native"))
def test_get_error_between_begin_and_end_answers_zero_and_records_the_call(fixed_function):
    def program(gl):
        raw = _raw(gl, fixed_function)
        raw.glBegin(gl.GL_TRIANGLES)
        inside = [int(raw.glGetError()) for _ in range(3)]
        raw.glEnd()
        after = [int(raw.glGetError()), int(raw.glGetError())]
        raw.glEnable(BAD_ENUM)  # pending before glBegin: kept, not replaced
        raw.glBegin(gl.GL_TRIANGLES)
        inside_pending = int(raw.glGetError())
        raw.glEnd()
        return inside, after, inside_pending, int(raw.glGetError()), int(raw.glGetError())

    with app.headless((8, 8), fixed_function=fixed_function) as gl:
        result = program(gl)
    assert result == ([0, 0, 0], [gl.GL_INVALID_OPERATION, 0], 0, gl.GL_INVALID_ENUM, 0)


def test_while_get_error_ends_inside_begin():
    with app.headless((8, 8)) as gl:
        gl.glBegin(gl.GL_TRIANGLES)
        for _ in range(3):
            if not gl.glGetError():
                break
        else:
            raise AssertionError("glGetError never answered 0 between glBegin and glEnd")
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        assert gl.glGetError() == 0
