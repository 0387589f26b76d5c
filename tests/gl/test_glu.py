"""app.gl.glu against libGLU itself (PyOpenGL's GLU), plus seeded property tests."""

from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GLU

import app
from app.gl import glu


def native(size):
    """Mesa's own fixed-function pipeline, the oracle."""
    return app.headless(size, fixed_function="native")


def gl_storage(m: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(m.flatten(order="F"))


def random_setup(rng):
    """A random affine modelview, a random perspective and a viewport, as a scene would have."""
    angle = rng.uniform(0, 2 * np.pi)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    rotation = np.identity(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    mv = np.identity(4)
    mv[:3, :3] = rotation * rng.uniform(0.3, 3.0, size=3)
    mv[:3, 3] = rng.uniform(-2, 2, size=3) + (0, 0, -8)
    p = glu.perspective(rng.uniform(20, 100), rng.uniform(0.5, 2), rng.uniform(0.1, 1), rng.uniform(20, 100))
    viewport = (
        int(rng.integers(-20, 20)),
        int(rng.integers(-20, 20)),
        int(rng.integers(50, 800)),
        int(rng.integers(50, 800)),
    )
    return mv, p, viewport


@pytest.mark.parametrize("seed", range(4))
def test_project_is_bit_identical_to_libglu(seed):
    rng = np.random.default_rng(seed)
    mv, p = rng.normal(size=(4, 4)), rng.normal(size=(4, 4))  # general matrices, not only affine ones
    viewport = (3, -7, 320, 200)
    points = rng.normal(size=(20, 3)) * 5
    ours = glu.project(points, mv, p, viewport)
    theirs = [GLU.gluProject(*q, gl_storage(mv), gl_storage(p), np.array(viewport, np.int32)) for q in points]
    np.testing.assert_array_equal(ours, np.array(theirs))
    np.testing.assert_array_equal(glu.project(points[0], mv, p, viewport), theirs[0])


@pytest.mark.parametrize("seed", range(4))
def test_unproject_is_bit_identical_to_libglu(seed):
    rng = np.random.default_rng(100 + seed)
    mv, p = rng.normal(size=(4, 4)), rng.normal(size=(4, 4))
    viewport = (-5, 11, 640, 480)
    points = rng.normal(size=(20, 3)) * (300, 200, 1)
    ours = glu.unproject(points, mv, p, viewport)
    theirs = [
        GLU.gluUnProject(*q, gl_storage(mv), gl_storage(p), np.array(viewport, np.int32)) for q in points
    ]
    np.testing.assert_array_equal(ours, np.array(theirs))


def test_unproject_of_a_singular_matrix_raises_as_libglu_fails():
    mv = np.identity(4)
    mv[2] = 0.0  # flattens z: P @ MV is singular
    p = glu.perspective(60, 1, 1, 10)
    with pytest.raises(ValueError, match="singular"):
        glu.unproject((1.0, 2.0, 0.5), mv, p, (0, 0, 100, 100))
    with pytest.raises(ValueError):  # libGLU says GL_FALSE for the same input (PyOpenGL raises)
        GLU.gluUnProject(1.0, 2.0, 0.5, gl_storage(mv), gl_storage(p), np.array((0, 0, 100, 100), np.int32))


def test_project_with_zero_w_raises():
    mv = np.identity(4)
    with pytest.raises(ValueError, match="w is 0"):
        glu.project((0.0, 0.0, 0.0), mv, glu.perspective(60, 1, 1, 10), (0, 0, 10, 10))


def read_matrix(gl, setup) -> np.ndarray:
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    setup()
    values = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), np.float64).ravel()  # GL storage order
    return values.reshape((4, 4), order="F")


PERSPECTIVES = [
    (45.0, 1.0, 0.1, 100.0),
    (60.0, 4 / 3, 1.0, 10.0),
    (90.0, 0.5, 2.5, 3.0),
    (10.0, 2.0, 0.01, 1e4),
]
LOOK_ATS = [
    ((0, 0, 5), (0, 0, 0), (0, 1, 0)),
    ((3.0, 4.0, 5.0), (0.5, -0.25, 1.0), (0.0, 0.0, 1.0)),
    ((-2.0, 7.0, 0.3), (1.0, 1.0, 1.0), (0.3, 1.0, -0.2)),
    ((1e-3, 2e-3, 1.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
]
ORTHOS = [(0, 400, 0, 300), (-1.5, 2.5, 3.0, -1.0), (-100, 100, -0.5, 0.5)]


def test_matrices_are_what_libglu_multiplies_in_a_native_context():
    with native((4, 4)) as gl:
        for args in PERSPECTIVES:
            mesa = read_matrix(gl, lambda args=args: gl.gluPerspective(*args))
            # Mesa stores float32; ours is the double matrix libGLU passes to glMultMatrixd.
            np.testing.assert_array_equal(mesa, glu.perspective(*args).astype(np.float32))
        for eye, center, up in LOOK_ATS:
            mesa = read_matrix(gl, lambda e=eye, c=center, u=up: gl.gluLookAt(*e, *c, *u))
            ours = glu.look_at(eye, center, up)
            # The rotation is libGLU's float computation, bit for bit; the translation Mesa sums in float.
            np.testing.assert_array_equal(mesa[:3, :3], ours[:3, :3])
            np.testing.assert_allclose(mesa, ours, rtol=1e-6, atol=1e-6 * np.linalg.norm(eye))
        for args in ORTHOS:
            mesa = read_matrix(gl, lambda args=args: gl.gluOrtho2D(*args))
            np.testing.assert_array_equal(mesa, glu.ortho_2d(*args).astype(np.float32))
        assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("seed", range(5))
def test_unproject_inverts_project(seed):
    rng = np.random.default_rng(seed)
    for _ in range(20):
        mv, p, viewport = random_setup(rng)
        points = rng.uniform(-1.5, 1.5, size=(50, 3))
        back = glu.unproject(glu.project(points, mv, p, viewport), mv, p, viewport)
        error = np.abs(back - points).max() / np.abs(points).max()
        assert error < 1e-9


@pytest.mark.parametrize("seed", range(5))
def test_look_at_is_orthonormal_and_puts_the_eye_at_the_origin(seed):
    rng = np.random.default_rng(seed)
    for _ in range(50):
        eye, center = rng.uniform(-10, 10, size=3), rng.uniform(-10, 10, size=3)
        up = rng.normal(size=3)
        m = glu.look_at(eye, center, up)
        rotation = m[:3, :3]
        # float32 vectors as in libGLU: orthonormal to float precision, a proper rotation.
        np.testing.assert_allclose(rotation @ rotation.T, np.identity(3), atol=1e-6)
        assert np.linalg.det(rotation) == pytest.approx(1.0, abs=1e-5)
        np.testing.assert_allclose(
            m @ np.append(eye, 1.0), (0, 0, 0, 1), atol=1e-12 * np.abs(eye).max() + 1e-12
        )
        ahead = m @ np.append(center, 1.0)  # the centre lies on the view direction, -z
        distance = np.linalg.norm(center - eye)
        np.testing.assert_allclose(ahead[:3], (0, 0, -distance), atol=1e-5 * max(distance, 1.0))
        # up stays in the plane spanned by the view's y and z axes, on the +y side
        up_view = rotation @ up
        assert abs(up_view[0]) < 1e-5 * np.linalg.norm(up) and up_view[1] > 0


def test_degenerate_inputs_raise():
    with pytest.raises(ValueError):
        glu.ortho_2d(1, 1, 0, 1)
    with pytest.raises(ValueError, match="shape"):
        glu.project(np.zeros((2, 2)), np.identity(4), np.identity(4), (0, 0, 1, 1))


# Degenerate and non-finite arguments: libGLU's own answer, read back from Mesa's matrix stack.
DEGENERATE_PERSPECTIVES = [
    (40.0, 0.0, 1.0, 10.0),  # aspect 0: a viewport of no width
    (40.0, -0.0, 1.0, 10.0),
    (0.0, 1.0, 1.0, 10.0),  # no angle
    (360.0, 1.0, 1.0, 10.0),  # sin(180°) is not exactly 0 in double: a huge but finite matrix
    (40.0, 1.0, 5.0, 5.0),  # near == far
    (float("nan"), 1.0, 1.0, 10.0),
    (40.0, float("inf"), 1.0, 10.0),
    (float("inf"), 1.0, 1.0, 10.0),
    (40.0, 1.0, float("-inf"), float("inf")),
    (40.0, -1.5, -1.0, 10.0),  # a negative aspect and near: libGLU computes them without a check
]


def libglu_matrix(call, args):
    """The projection matrix libGLU leaves after `call(*args)` on a matrix that was not the identity."""
    from OpenGL import GL

    with native((4, 4)) as gl:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glScaled(2.0, 3.0, 4.0)  # so that "left the matrix alone" is not the identity
        call(*args)
        values = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)
        gl.glLoadIdentity()
        assert GL.glGetError() == 0  # a degenerate gluPerspective is not a GL error
    return np.reshape(np.asarray(values, np.float64).ravel(), (4, 4), order="F")


def scaled_in_float(m):
    """diag(2, 3, 4, 1) @ m as Mesa multiplies it: stored and multiplied in single precision."""
    return (np.diag(np.float32([2.0, 3.0, 4.0, 1.0])) @ m.astype(np.float32)).astype(np.float64)


@pytest.mark.parametrize("args", DEGENERATE_PERSPECTIVES, ids=str)
def test_degenerate_perspective_does_what_libglu_does(args):
    theirs = libglu_matrix(GLU.gluPerspective, args)
    with np.errstate(all="ignore"):
        ours = scaled_in_float(glu.perspective(*args))
    np.testing.assert_array_equal(ours, theirs)  # NaN where libGLU gives NaN, the scale where it returns


@pytest.mark.parametrize(
    "eye, centre, up",
    [
        ((0.0, 0.0, 5.0), (0.0, 0.0, 5.0), (0.0, 1.0, 0.0)),  # eye == centre
        ((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),  # up along the view
        ((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),  # no up at all
        ((float("nan"), 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    ],
    ids=str,
)
def test_degenerate_look_at_does_what_libglu_does(eye, centre, up):
    theirs = libglu_matrix(GLU.gluLookAt, (*eye, *centre, *up))
    with np.errstate(all="ignore"):
        ours = scaled_in_float(glu.look_at(eye, centre, up))
    np.testing.assert_allclose(ours, theirs, rtol=1e-6, atol=1e-6)  # libGLU multiplies in float
