"""What every stability row shares: the row's shape, the finiteness checks, small lit renders."""

from __future__ import annotations

import math

import numpy as np


def entry(
    number: int,
    method: str,
    case: str,
    fails: str,
    expected: str,
    measured: str,
    ok: bool,
    finite=True,
    **figures,
) -> dict:
    """One row of the catalogue: its row number (app/stability/__init__.py), what the method is, the case, what fails and
    how (the lecture's or the literature's words), what the program must show, what it measured,
    and the verdict (ok only if it behaved that way *and* stayed finite). `figures` are the numbers."""
    return {
        "row": number,
        "method": method,
        "case": case,
        "fails": fails,
        "expected": expected,
        "measured": measured,
        "finite": bool(finite),
        "ok": bool(ok) and bool(finite),
        "verdict": "ok" if bool(ok) and bool(finite) else "FAIL",
        **{k: _plain(v) for k, v in figures.items()},
    }


def _plain(value):
    """Numbers JSON can hold (numpy scalars to Python; NaN kept, JSON writes it as NaN)."""
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def finite(*values) -> bool:
    """No NaN or infinity in any of the arrays / numbers given."""
    for value in values:
        array = np.asarray(value, dtype=np.float64)
        if not np.all(np.isfinite(array)):
            return False
    return True


def gl_state_finite(gl) -> bool:
    """The float state a lit frame depends on is finite: both matrices and light 0's position."""
    values = [gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)]
    try:
        values.append(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION))
    except (AttributeError, NotImplementedError):
        pass
    return finite(*values)


def fmt(value: float, digits: int = 3) -> str:
    if isinstance(value, float) and (math.isnan(value) or math.isinf(value)):
        return str(value)
    return f"{value:.{digits}g}"


def lit_square_view(gl, size) -> None:
    """The stability cases' set-up: the unit square filling the view, lit by light 0 from the viewer
    (a directional light along +z in eye coordinates)."""
    gl.glViewport(0, 0, *size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
