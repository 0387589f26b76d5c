"""The matrices of glTranslate, glRotate, glScale, glOrtho and glFrustum, as the GL 1.x
specification writes them (section 2.11.2). Math convention: column vectors, M[row, col]."""

from __future__ import annotations

import numpy as np


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([float(x), float(y), float(z), 1.0])


def rotation(angle_deg: float, x: float, y: float, z: float) -> np.ndarray:
    """Rotation by angle about (x, y, z), counter-clockwise looking down the axis at the origin."""
    axis = np.array([x, y, z], dtype=np.float64)
    length = np.linalg.norm(axis)
    m = np.eye(4)
    if length == 0.0:  # GL leaves the matrix unchanged for a zero axis (Mesa does the same)
        return m
    u = axis / length
    # numpy's sin and cos of an infinite angle are NaN (math's raise): the matrix becomes NaN, as
    # Mesa's does.
    radians = np.radians(np.float64(angle_deg))
    with np.errstate(invalid="ignore"):
        c, s = float(np.cos(radians)), float(np.sin(radians))
    cross = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    m[:3, :3] = np.outer(u, u) * (1 - c) + c * np.eye(3) + s * cross
    return m


def ortho(left, right, bottom, top, near, far) -> np.ndarray:
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[:3, 3] = (
        -(right + left) / (right - left),
        -(top + bottom) / (top - bottom),
        -(far + near) / (far - near),
    )
    return m


def frustum(left, right, bottom, top, near, far) -> np.ndarray:
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * near / (right - left)
    m[1, 1] = 2.0 * near / (top - bottom)
    m[0, 2] = (right + left) / (right - left)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def from_gl(values) -> np.ndarray:
    """A matrix from GL's column-major 16 values (glLoadMatrix, glMultMatrix)."""
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    if flat.size != 16:
        raise ValueError(f"a GL matrix has 16 values, not {flat.size}")
    return flat.reshape(4, 4).T.copy()


def to_gl(m: np.ndarray, dtype=np.float32) -> np.ndarray:
    """GL's column-major layout, shaped (4, 4) as PyOpenGL returns it from glGetFloatv."""
    return np.ascontiguousarray(m.T, dtype=dtype)
