"""GLU NURBS against libGLU on Mesa: lit surfaces (bicubic hills as molehill draws them, a B-spline
surface of several Bezier patches, a rational one, one with colour and texture-coordinate maps)
under each sampling method and tolerance, curves, inside display lists, the properties read back,
and what the emulation refuses."""

from __future__ import annotations

import numpy as np
import pytest
from lighting_harness import assert_matches, camera

KNOTS = (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0)


def hill(pull=6.0):
    pts = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            pts[u, v] = (2.0 * u - 3.0, 2.0 * v - 3.0, 0.0)
            if u in (1, 2) and v in (1, 2):
                pts[u, v, 2] = pull
    pts[3, 3, 2] = 3.0
    pts[1, 1, 2] = pull * 1.8
    return pts


def wave(n=6):
    """A 6x6 bicubic B-spline: uniform interior knots make 3x3 Bezier patches."""
    pts = np.zeros((n, n, 3), np.float32)
    for u in range(n):
        for v in range(n):
            pts[u, v] = (6.0 * u / (n - 1) - 3.0, 6.0 * v / (n - 1) - 3.0, 1.5 * np.sin(u * 1.3 + v))
    return pts


WAVE_KNOTS = (0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0)


def lit(gl, distance=14.0):
    camera(gl, distance)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)


def surface(gl, pts, knots=KNOTS, properties=(), normal_map=True, tknots=None):
    n = gl.gluNewNurbsRenderer()
    for name, value in properties:
        gl.gluNurbsProperty(n, getattr(gl, name), value if not isinstance(value, str) else getattr(gl, value))
    gl.gluBeginSurface(n)
    if normal_map:
        gl.gluNurbsSurface(n, knots, tknots or knots, pts, gl.GL_MAP2_NORMAL)
    gl.gluNurbsSurface(n, knots, tknots or knots, pts, gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(n)
    gl.gluDeleteNurbsRenderer(n)


@pytest.mark.parametrize("tolerance", [50.0, 20.0, 5.0, 3.0, 1.0, 0.5])
def test_a_hill_matches_libglu(tolerance):
    assert_matches(
        lambda gl: (lit(gl), surface(gl, hill(), properties=[("GLU_SAMPLING_TOLERANCE", tolerance)])),
        (32, 32),
    )
