"""GLU's matrix helpers as pure float64 numpy, numerically as libGLU (Mesa's GLU 9.0).

Matrices are numpy (4, 4) float64 in the math convention: column vectors, `clip = P @ MV @ v`,
`M[row, col]`. GL's column-major storage is `M.flatten(order="F")`; a matrix read back with
`glGetDoublev(GL_MODELVIEW_MATRIX)` is `np.reshape(values, (4, 4), order="F")`.

gluProject / gluUnProject are plain double-precision arithmetic in libGLU; they are reproduced here with
the same operations in the same order (elementwise numpy ops are IEEE float64, as C's are, so the
results agree to the last bit rather than to a tolerance). gluLookAt computes its rotation in float
(libGLU declares its vectors GLfloat); `look_at` does the same so that it is the matrix libGLU passes
to glMultMatrixf.
"""

from __future__ import annotations

import math

import numpy as np

# libGLU's own constant (`__glPi`), not math.pi, so the perspective angle rounds identically.
_GLU_PI = 3.14159265358979323846


def _c_sin(x: float) -> float:
    return math.sin(x) if math.isfinite(x) else math.nan


def _c_cos(x: float) -> float:
    return math.cos(x) if math.isfinite(x) else math.nan


def perspective(fovy_deg: float, aspect: float, z_near: float, z_far: float) -> np.ndarray:
    """The matrix gluPerspective multiplies onto the current matrix.

    libGLU returns without touching the matrix for a degenerate frustum (z_far == z_near, a zero
    sine of the half angle, aspect 0): that is the identity here, which multiplies to no change. Its
    tests are `==` on doubles, so NaN and infinity pass them and give what C's arithmetic gives
    (sin(inf) is NaN in C, where Python's math.sin raises): a matrix of NaN, as Mesa then multiplies.
    """
    radians = fovy_deg / 2 * _GLU_PI / 180
    delta_z = z_far - z_near
    sine = _c_sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return np.identity(4)
    cotangent = _c_cos(radians) / sine  # Python's float arithmetic past this point is C's
    m = np.zeros((4, 4))
    m[0, 0] = cotangent / aspect
    m[1, 1] = cotangent
    m[2, 2] = -(z_far + z_near) / delta_z
    m[3, 2] = -1.0
    m[2, 3] = -2 * z_near * z_far / delta_z
    return m


def _normalized_f32(v: np.ndarray) -> np.ndarray:
    """libGLU's normalize(): float arithmetic, left unchanged when the length is zero."""
    r = np.float32(math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
    return v if r == 0 else v / r


def _cross_f32(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]], np.float32
    )


def look_at(eye, center, up) -> np.ndarray:
    """The matrix gluLookAt multiplies onto the current matrix: a rotation, then a translation by -eye.

    Rows 0..2 of the rotation are side, up' and -forward, computed in float32 as libGLU does (its
    vectors are GLfloat); the translation is then applied in double, as glTranslated is called.
    """
    eye = np.asarray(eye, np.float64)
    center = np.asarray(center, np.float64)
    forward = _normalized_f32((center - eye).astype(np.float32))
    side = _normalized_f32(_cross_f32(forward, np.asarray(up, np.float64).astype(np.float32)))
    true_up = _cross_f32(side, forward)
    rotation = np.identity(4)
    rotation[0, :3] = side
    rotation[1, :3] = true_up
    rotation[2, :3] = -forward
    translation = np.identity(4)
    translation[:3, 3] = -eye
    return rotation @ translation


def ortho_2d(left: float, right: float, bottom: float, top: float) -> np.ndarray:
    """The matrix gluOrtho2D multiplies: glOrtho(left, right, bottom, top, -1, 1)."""
    if left == right or bottom == top:
        raise ValueError(f"gluOrtho2D({left}, {right}, {bottom}, {top}) is degenerate (GL_INVALID_VALUE)")
    m = np.identity(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -1.0
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    return m


def _transform(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """libGLU's __gluMultMatrixVecd: out_i = v0*M[i,0] + v1*M[i,1] + v2*M[i,2] + v3*M[i,3], summed in
    that order (a matmul could reorder the sums or fuse them and lose bit-equality). v is (N, 4)."""
    return np.stack(
        [v[:, 0] * m[i, 0] + v[:, 1] * m[i, 1] + v[:, 2] * m[i, 2] + v[:, 3] * m[i, 3] for i in range(4)],
        axis=1,
    )


def _product(p: np.ndarray, mv: np.ndarray) -> np.ndarray:
    """libGLU's __gluMultMatricesd(modelview, projection): P @ MV with each sum taken in k order."""
    r = np.empty((4, 4))
    for row in range(4):
        for col in range(4):
            r[row, col] = (
                p[row, 0] * mv[0, col]
                + p[row, 1] * mv[1, col]
                + p[row, 2] * mv[2, col]
                + p[row, 3] * mv[3, col]
            )
    return r


def _cofactor(m: np.ndarray, row: int, col: int) -> float:
    """The (row, col) cofactor of m, with its six products in the order libGLU's inverse writes them.

    libGLU (David Moore's inverse, Mesa bug 6748) expands each 3×3 minor along its first remaining
    row: for each remaining column a (in increasing order, alternating sign), m[r0,a] times the 2×2
    determinant of the other two columns b < c, written m[r1,b]*m[r2,c] - m[r2,b]*m[r1,c] and
    multiplied left to right.
    """
    r0, r1, r2 = (r for r in range(4) if r != row)
    cols = [c for c in range(4) if c != col]
    negate = (row + col) % 2 == 1
    total = 0.0
    first = True
    for k, a in enumerate(cols):
        b, c = (x for x in cols if x != a)
        sign = -1.0 if (k % 2 == 1) != negate else 1.0
        lead = sign * m[r0, a]  # the C source's unary minus binds to the first factor: exact either way
        terms = (lead * m[r1, b] * m[r2, c], -lead * m[r2, b] * m[r1, c])
        for term in terms:
            total = term if first else total + term
            first = False
    return total


def _invert(m: np.ndarray) -> np.ndarray:
    """libGLU's __gluInvertMatrixd: adjugate times 1/det, det by the first column; ValueError if det is 0."""
    # Inverse entry (i, j) is the (j, i) cofactor of m.
    adjugate = np.array([[_cofactor(m, j, i) for j in range(4)] for i in range(4)])
    det = (
        m[0, 0] * adjugate[0, 0]
        + m[1, 0] * adjugate[0, 1]
        + m[2, 0] * adjugate[0, 2]
        + m[3, 0] * adjugate[0, 3]
    )
    if det == 0:
        raise ValueError("gluUnProject: projection @ modelview is singular (libGLU returns GL_FALSE)")
    return adjugate * (1.0 / det)


def _points(values) -> tuple[np.ndarray, bool]:
    array = np.asarray(values, np.float64)
    if array.shape == (3,):
        return array[None, :], True
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"points must have shape (3,) or (N, 3), not {array.shape}")
    return array, False


def project(obj, modelview, projection, viewport) -> np.ndarray:
    """gluProject: object coordinates to window coordinates (x, y in pixels, z in 0..1).

    ValueError where the clip w is 0 (libGLU returns GL_FALSE).
    """
    points, single = _points(obj)
    mv, p = np.asarray(modelview, np.float64), np.asarray(projection, np.float64)
    vx, vy, vw, vh = (float(int(v)) for v in viewport)  # libGLU takes GLint viewport values
    v = np.concatenate([points, np.ones((len(points), 1))], axis=1)
    clip = _transform(p, _transform(mv, v))
    if np.any(clip[:, 3] == 0.0):
        raise ValueError("gluProject: clip w is 0 (libGLU returns GL_FALSE)")
    ndc = clip[:, :3] / clip[:, 3:4]
    unit = ndc * 0.5 + 0.5
    win = np.stack([unit[:, 0] * vw + vx, unit[:, 1] * vh + vy, unit[:, 2]], axis=1)
    return win[0] if single else win


def unproject(win, modelview, projection, viewport) -> np.ndarray:
    """gluUnProject: window coordinates back to object coordinates, inverting P @ MV as libGLU does.

    ValueError for a singular P @ MV or a w of 0 (libGLU returns GL_FALSE).
    """
    points, single = _points(win)
    mv, p = np.asarray(modelview, np.float64), np.asarray(projection, np.float64)
    vx, vy, vw, vh = (float(int(v)) for v in viewport)
    inverse = _invert(_product(p, mv))
    x = (points[:, 0] - vx) / vw
    y = (points[:, 1] - vy) / vh
    ndc = np.stack([x * 2 - 1, y * 2 - 1, points[:, 2] * 2 - 1, np.ones(len(points))], axis=1)
    out = _transform(inverse, ndc)
    if np.any(out[:, 3] == 0.0):
        raise ValueError("gluUnProject: w is 0 (libGLU returns GL_FALSE)")
    obj = out[:, :3] / out[:, 3:4]
    return obj[0] if single else obj
