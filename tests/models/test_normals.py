"""Face and vertex normals (lecture page 98): exact cases, weightings, crease splitting, and native GL."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.models.normals import face_normals, vertex_normals

CUBE_VERTICES = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])
# Counter-clockwise seen from outside; vertex index = 4*(x>0) + 2*(y>0) + (z>0).
CUBE_QUADS = np.array(
    [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
)  # -x, +x, -y, +y, -z, +z
CUBE_TRIANGLES = np.concatenate([CUBE_QUADS[:, [0, 1, 2]], CUBE_QUADS[:, [0, 2, 3]]])


def native(size):
    """Mesa's own fixed-function pipeline, the oracle."""
    return app.headless(size, fixed_function="native")


def lat_long_sphere(slices=12, stacks=8):
    """Quads between latitude rings, counter-clockwise from outside; poles as single vertices."""
    vertices = [(0.0, 0.0, -1.0)]
    for i in range(1, stacks):
        phi = -np.pi / 2 + np.pi * i / stacks
        for j in range(slices):
            theta = 2 * np.pi * j / slices
            vertices.append((np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta), np.sin(phi)))
    vertices.append((0.0, 0.0, 1.0))

    def ring(i, j):
        return 1 + (i - 1) * slices + j % slices

    faces = [[0, ring(1, j + 1), ring(1, j)] for j in range(slices)]
    for i in range(1, stacks - 1):
        faces += [[ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)] for j in range(slices)]
    top = len(vertices) - 1
    faces += [[ring(stacks - 1, j), ring(stacks - 1, j + 1), top] for j in range(slices)]
    return np.array(vertices), faces


def test_face_normals_point_out_of_the_counter_clockwise_side():
    expected = np.array([[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]], np.float64)
    np.testing.assert_allclose(face_normals(CUBE_VERTICES, CUBE_QUADS), expected, atol=1e-15)
    np.testing.assert_allclose(face_normals(CUBE_VERTICES, CUBE_TRIANGLES), np.tile(expected, (2, 1)))
    np.testing.assert_allclose(face_normals(CUBE_VERTICES, CUBE_QUADS[:, ::-1]), -expected, atol=1e-15)
    degenerate = face_normals([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 1, 2]])
    np.testing.assert_array_equal(degenerate, np.zeros((1, 3)))


@pytest.mark.parametrize("weighting", ["area", "angle", "uniform"])
def test_cube_corners_get_the_diagonal_from_quads(weighting):
    normals = vertex_normals(CUBE_VERTICES, CUBE_QUADS, weighting)
    np.testing.assert_allclose(normals, CUBE_VERTICES / np.sqrt(3), atol=1e-15)


def test_angle_weighting_is_independent_of_triangulation_and_uniform_is_not():
    angle = vertex_normals(CUBE_VERTICES, CUBE_TRIANGLES, "angle")
    np.testing.assert_allclose(angle, CUBE_VERTICES / np.sqrt(3), atol=1e-15)
    uniform = vertex_normals(CUBE_VERTICES, CUBE_TRIANGLES, "uniform")
    assert np.abs(uniform - CUBE_VERTICES / np.sqrt(3)).max() > 0.05  # counted twice where a face was split


def test_area_weighting_favours_the_large_face():
    # Two faces meet at an edge: a large one in the xy plane and a small one tilted up.
    vertices = np.array([[0, 0, 0], [0, 1, 0], [-10, 0, 0], [-10, 1, 0], [1, 0, 1], [1, 1, 1]], np.float64)
    faces = [[2, 0, 1, 3], [0, 4, 5, 1]]
    area = vertex_normals(vertices, faces, "area")[0]
    uniform = vertex_normals(vertices, faces, "uniform")[0]
    assert area[2] > uniform[2]  # pulled towards the big face's +z
    np.testing.assert_allclose(
        uniform, np.array([-1, 0, 1 + np.sqrt(2)]) / np.linalg.norm([-1, 0, 1 + np.sqrt(2)])
    )


@pytest.mark.parametrize("weighting", ["area", "angle", "uniform"])
def test_sphere_vertex_normals_approach_the_true_normals(weighting):
    errors = []
    for slices, stacks in ((12, 8), (48, 32)):
        vertices, faces = lat_long_sphere(slices, stacks)
        normals = vertex_normals(vertices, faces, weighting)
        np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-12)
        errors.append(np.degrees(np.arccos(np.clip((normals * vertices).sum(axis=1), -1, 1))).max())
    assert errors[1] < errors[0] / 2 and errors[1] < 1.5


def test_crease_angle_keeps_a_cube_flat_and_a_sphere_smooth():
    vertices, normals, faces = vertex_normals(CUBE_VERTICES, CUBE_QUADS, crease_angle_deg=30)
    assert len(vertices) == 24 and faces.shape == (6, 4)
    face = face_normals(CUBE_VERTICES, CUBE_QUADS)
    for f in range(6):
        np.testing.assert_allclose(normals[faces[f]], np.tile(face[f], (4, 1)), atol=1e-15)
        np.testing.assert_array_equal(vertices[faces[f]], CUBE_VERTICES[CUBE_QUADS[f]])
    # Above 90 degrees the cube's faces no longer count as creased: 8 smooth corners again.
    vertices, normals, faces = vertex_normals(CUBE_VERTICES, CUBE_QUADS, crease_angle_deg=100)
    assert len(vertices) == 8
    np.testing.assert_allclose(normals[faces[0]], vertices[faces[0]] / np.sqrt(3), atol=1e-15)
    sphere, sphere_faces = lat_long_sphere(16, 8)
    smooth_vertices, _, _ = vertex_normals(sphere, sphere_faces, crease_angle_deg=60)
    assert len(smooth_vertices) == len(sphere)


def test_crease_splits_only_along_the_sharp_edge():
    # A folded strip: two faces meeting at 90 degrees (creased), continued by a gentle 10 degree bend.
    bend = np.radians(10)
    vertices = np.array(
        [
            [-1, 0, 0],
            [-1, 1, 0],
            [0, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
            [0, 1, 1],
            [np.sin(bend), 0, 1 + np.cos(bend)],
        ]
        + [[np.sin(bend), 1, 1 + np.cos(bend)]],
        np.float64,
    )
    faces = [[0, 2, 3, 1], [2, 4, 5, 3], [4, 6, 7, 5]]
    new_vertices, normals, new_faces = vertex_normals(vertices, faces, "angle", crease_angle_deg=45)
    assert len(new_vertices) == 10  # vertices 2 and 3 are split, the gentle bend is not
    assert new_faces[1][1] == new_faces[2][0]  # vertex 4 shared across the gentle bend


def test_unknown_weighting_is_refused():
    with pytest.raises(ValueError, match="accepted: area, angle, uniform"):
        vertex_normals(CUBE_VERTICES, CUBE_QUADS, "median")


def draw_faces(gl, vertices, normals, faces, shade_model):
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glShadeModel(shade_model)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))  # in eye coordinates
    gl.gluLookAt(1.5, 2.0, 3.5, 0, 0, 0, 0, 1, 0)
    for face in faces:
        gl.glBegin(gl.GL_POLYGON)
        for index in face:
            gl.glNormal3dv(normals[index])
            gl.glVertex3dv(vertices[index])
        gl.glEnd()
    return gl.read_image()


def test_creased_normals_give_flat_pictures_and_smooth_ones_do_not_in_native_gl():
    """Page 98: with one normal per polygon, flat and Gouraud shading give the same picture."""
    sphere, faces = lat_long_sphere(10, 6)
    split = vertex_normals(sphere, faces, crease_angle_deg=1)
    with native((64, 64)) as gl:
        flat = draw_faces(gl, *split, gl.GL_FLAT).astype(int)
        smooth = draw_faces(gl, *split, gl.GL_SMOOTH).astype(int)
        averaged = vertex_normals(sphere, faces, "angle")
        gouraud = draw_faces(gl, sphere, averaged, faces, gl.GL_SMOOTH).astype(int)
    lit = flat[..., :3].sum(axis=2) > 0
    assert lit.mean() > 0.2
    same = (np.abs(flat - smooth) <= 2).all(axis=2).mean()
    assert same >= 0.999, same
    assert (np.abs(flat - gouraud) > 2).any(axis=2).mean() > 0.1
