"""Unit quaternions as numpy arrays ``(w, x, y, z)``, float64, shape ``(..., 4)``.

Written out here (a dozen lines) rather than borrowed from pyrr, whose matrices follow the row-vector
convention (translation in the last row, so that `m.astype("f4").tobytes()` is GLSL's column-major
layout): every function below uses column vectors, ``M[row, col]``,
and broadcasts over leading axes so that the property tests can run many chains at once through the
very code the arcball uses.
"""

from __future__ import annotations

import numpy as np

IDENTITY = (1.0, 0.0, 0.0, 0.0)

# Below this a cross product is treated as zero: the two directions are parallel or antiparallel.
PARALLEL_EPS = 1e-12


def identity() -> np.ndarray:
    return np.array(IDENTITY, dtype=np.float64)


def multiply(a, b) -> np.ndarray:
    """Hamilton product ``a * b``: the rotation ``b`` followed by ``a``."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ],
        axis=-1,
    )


def normalize(q) -> np.ndarray:
    """Back onto the unit sphere; a zero or non-finite quaternion becomes the identity.

    Renormalizing after every composition keeps rounding from accumulating into a scale or shear.
    The sign is fixed to ``w >= 0`` (q and -q are the same rotation) so that equal rotations compare
    equal as arrays.
    """
    q = np.asarray(q, dtype=np.float64)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    good = np.isfinite(n) & (n > 0.0)
    q = np.where(good, q / np.where(good, n, 1.0), np.array(IDENTITY))
    return np.where(q[..., :1] < 0.0, -q, q)


def conjugate(q) -> np.ndarray:
    """The inverse rotation of a unit quaternion."""
    q = np.asarray(q, dtype=np.float64)
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def compose(delta, orientation) -> np.ndarray:
    """``delta`` applied after ``orientation`` (both in the ball's frame), renormalized."""
    return normalize(multiply(delta, orientation))


def from_axis_angle(axis, angle) -> np.ndarray:
    """Rotation by ``angle`` radians about the unit vector ``axis`` (right-hand rule)."""
    axis = np.asarray(axis, dtype=np.float64)
    half = 0.5 * np.asarray(angle, dtype=np.float64)[..., None]
    return np.concatenate([np.cos(half), np.sin(half) * axis], axis=-1)


def to_axis_angle(q) -> tuple[np.ndarray, float]:
    """Unit axis and angle in ``[0, pi]``; the identity gives axis (0, 0, 1) and angle 0."""
    q = normalize(q)
    s = float(np.linalg.norm(q[1:]))
    angle = 2.0 * float(np.arctan2(s, q[0]))
    if s < PARALLEL_EPS:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return q[1:] / s, angle


def angle_of(q) -> np.ndarray:
    """Rotation angle in radians, ``[0, pi]``; robust near 0 (atan2, not acos)."""
    q = normalize(q)
    return 2.0 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), np.abs(q[..., 0]))


def to_matrix3(q) -> np.ndarray:
    """(..., 3, 3) rotation matrix, column vectors: ``v' = R @ v``."""
    w, x, y, z = np.moveaxis(normalize(q), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
        ],
        axis=-2,
    )


def to_matrix4(q) -> np.ndarray:
    """(4, 4) homogeneous rotation, column vectors; ``glMultMatrixd`` wants ``M.T.ravel()``."""
    m = np.eye(4)
    m[:3, :3] = to_matrix3(q)
    return m


def between(u, v, gain=1.0, fallback_axis=None) -> np.ndarray:
    """The rotation about the normal of the plane (0, u, v) by ``gain`` times the angle from u to v.

    ``u`` and ``v`` are directions from the ball's centre (any length > 0). The angle comes from
    ``atan2(|u x v|, u . v)``, accurate for tiny and for nearly opposite directions alike. Where the
    plane is undefined: identical directions give the identity; opposite ones rotate about
    ``fallback_axis`` (a unit vector perpendicular to u, chosen by the caller from the view), or about
    an arbitrary perpendicular when none is given. Broadcasts over leading axes.
    """
    u = np.asarray(u, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    v = v / np.linalg.norm(v, axis=-1, keepdims=True)
    cross = np.cross(u, v)
    s = np.linalg.norm(cross, axis=-1, keepdims=True)
    c = np.sum(u * v, axis=-1, keepdims=True)
    angle = gain * np.arctan2(s[..., 0], c[..., 0])
    if fallback_axis is None:
        fallback_axis = any_perpendicular(u)
    fallback_axis = np.broadcast_to(np.asarray(fallback_axis, dtype=np.float64), u.shape)
    parallel = s < PARALLEL_EPS
    axis = np.where(parallel, fallback_axis, cross / np.where(parallel, 1.0, s))
    # Identical directions: atan2(0, +1) = 0 already; opposite ones: atan2(0, -1) = pi about the fallback.
    return normalize(from_axis_angle(axis, angle))


def any_perpendicular(u) -> np.ndarray:
    """A unit vector perpendicular to ``u``: crossed with the coordinate axis least aligned with it."""
    u = np.asarray(u, dtype=np.float64)
    pick = np.argmin(np.abs(u), axis=-1)
    e = np.eye(3)[pick]
    p = np.cross(u, e)
    return p / np.linalg.norm(p, axis=-1, keepdims=True)
