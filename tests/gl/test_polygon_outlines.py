"""glPolygonMode(GL_LINE) on quads, quad strips and polygons: their outlines, not their triangles
(app/gl/polygon_edges.py and the geometry stage in shaders/fixed_function.glsl), against Mesa.

Corners sit off pixel centres: a line starting exactly on one is a tie that Mesa, drawing into an
upside-down buffer, breaks the other way (the same for plain GL_LINES; see the README)."""

from __future__ import annotations

import numpy as np
import pytest
from lighting_harness import assert_matches, camera

from app.enums import GL
from app.gl.polygon_edges import boundary_flags
from app.gl.primitives import _quads, _smooth_quads, assemble

# --- which edges are the polygon's -------------------------------------------------------------


def drawn_edges(triangles: np.ndarray, flags: np.ndarray) -> list[frozenset]:
    return [
        frozenset((int(t[k]), int(t[(k + 1) % 3])))
        for t, f in zip(triangles, flags, strict=True)
        for k in range(3)
        if f[k]
    ]


def outline(cycle) -> set[frozenset]:
    return {frozenset((cycle[i], cycle[(i + 1) % len(cycle)])) for i in range(len(cycle))}


@pytest.mark.parametrize("split", [_quads, _smooth_quads])
def test_quads_keep_their_four_sides_and_drop_the_diagonal(split):
    triangles = split(8)
    edges = drawn_edges(triangles, boundary_flags(GL["GL_QUADS"], 8, triangles))
    assert sorted(edges, key=sorted) == sorted(outline((0, 1, 2, 3)) | outline((4, 5, 6, 7)), key=sorted)
    assert len(edges) == 8  # each side once


def test_a_quad_strip_keeps_each_quads_outline():
    _, triangles = assemble(GL["GL_QUAD_STRIP"], 6)
    edges = drawn_edges(triangles, boundary_flags(GL["GL_QUAD_STRIP"], 6, triangles))
    assert set(edges) == outline((0, 1, 3, 2)) | outline((2, 3, 5, 4))
    assert len(edges) == 8  # the shared side 2–3 once for each quad, as GL draws it


@pytest.mark.parametrize("n", [3, 4, 5, 7])
def test_a_polygon_keeps_its_outline(n):
    _, triangles = assemble(GL["GL_POLYGON"], n)
    edges = drawn_edges(triangles, boundary_flags(GL["GL_POLYGON"], n, triangles))
    assert sorted(edges, key=sorted) == sorted(outline(tuple(range(n))), key=sorted)


def test_other_primitives_have_no_hidden_edges():
    for mode in ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN"):
        _, triangles = assemble(GL[mode], 6)
        assert boundary_flags(GL[mode], 6, triangles) is None


# --- the pictures, against Mesa ------------------------------------------------------------------
QUAD = [(-0.83, -0.79), (0.81, -0.74), (0.86, 0.77), (-0.78, 0.82)]
POLYGON = [(-0.83, -0.79), (0.61, -0.84), (0.88, 0.13), (0.07, 0.86), (-0.77, 0.52)]
STRIP = [(-0.87, -0.81), (-0.84, 0.79), (-0.03, -0.76), (0.02, 0.83), (0.84, -0.72), (0.87, 0.81)]
SHAPES = {"GL_QUADS": QUAD, "GL_POLYGON": POLYGON, "GL_QUAD_STRIP": STRIP}
COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (1, 1, 0), (0, 1, 1)]


def outlined(mode, shade="GL_SMOOTH", faces=("GL_LINE", "GL_LINE"), lit=False, turned=False, extra=None):
    def program(gl):
        camera(gl, distance=2.2)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, faces[0]))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, faces[1]))
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.2, 0.3, 1.0, 1.0))
        if turned:
            gl.glRotatef(180.0, 0.0, 1.0, 0.0)  # show the back
        if extra:
            extra(gl)
        gl.glBegin(getattr(gl, mode))
        for colour, (x, y) in zip(COLOURS, SHAPES[mode], strict=False):
            gl.glColor3f(*colour)
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    return program


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", SHAPES)
def test_outlines_match_mesa(mode, shade):
    assert_matches(outlined(mode, shade), size=(64, 64), at_least=1.0)


@pytest.mark.parametrize("turned", [False, True])
@pytest.mark.parametrize("mode", SHAPES)
def test_lit_two_sided_outlines_take_their_faces_colour(mode, turned):
    assert_matches(outlined(mode, "GL_SMOOTH", lit=True, turned=turned), size=(64, 64), at_least=1.0)


@pytest.mark.parametrize(
    "faces,turned",
    [(("GL_LINE", "GL_FILL"), False), (("GL_LINE", "GL_FILL"), True), (("GL_FILL", "GL_LINE"), True)],
)
def test_one_face_outlined_the_other_filled(faces, turned):
    assert_matches(
        outlined("GL_QUADS", "GL_SMOOTH", faces, lit=True, turned=turned), size=(64, 64), at_least=1.0
    )


def test_culled_faces_draw_no_outline():
    def cull_front(gl):
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)

    fraction = assert_matches(
        outlined("GL_POLYGON", extra=cull_front), size=(64, 64), at_least=1.0, lit_pixels=False
    )
    assert fraction == 1.0


def test_a_display_list_compiled_filled_plays_back_outlined():
    def program(gl):
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        outlined("GL_QUAD_STRIP", faces=("GL_FILL", "GL_FILL"))(gl)
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glCallList(name)

    assert_matches(program, size=(64, 64), at_least=1.0)


def plain_lit(mode, shade, turned):
    """One material a side (orange front, blue back), one light, two-sided, no colour material: a
    flat polygon then has one colour a side, per fragment or per corner alike."""

    def program(gl):
        camera(gl, distance=2.2)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.5, 0.1, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.1, 0.3, 0.9, 1.0))
        if turned:
            gl.glRotatef(180.0, 0.0, 1.0, 0.0)
        gl.glBegin(getattr(gl, mode))
        for x, y in SHAPES[mode]:
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    return program


def covered(image) -> np.ndarray:
    return (image[..., :3] > 0).any(axis=-1)


@pytest.mark.parametrize("turned", [False, True])
@pytest.mark.parametrize("mode", SHAPES)
def test_phong_outlines_are_the_gouraud_ones(mode, turned):
    """Mesa has no Phong to compare with: Phong's outline must cover exactly the pixels of the
    Gouraud one (which is Mesa's, diagonals absent) in the same colour — from behind the back
    material's, which Phong's fragments get only through the face the geometry stage passes on."""
    import app

    images = {}
    for shade in ("GL_SMOOTH", "PHONG"):
        with app.headless((64, 64)) as gl:
            plain_lit(mode, shade, turned)(gl)
            images[shade] = gl.read_image().astype(int)
            assert gl.glGetError() == 0
    phong, gouraud = images["PHONG"], images["GL_SMOOTH"]
    lit = covered(gouraud)
    assert np.array_equal(covered(phong), lit) and lit.sum() > 50
    assert np.abs(phong[lit] - gouraud[lit]).max() <= 2
    clockwise = mode == "GL_QUAD_STRIP"  # STRIP's corners run clockwise: it shows its back unturned
    blue_back = (phong[lit][:, 2] > phong[lit][:, 0]).all()
    assert blue_back == (turned != clockwise)


def test_per_vertex_materials_outline_like_mesa():
    def material_inside(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)

    def program(gl):
        camera(gl, distance=2.2)
        material_inside(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for i, (x, y) in enumerate(QUAD):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (*COLOURS[i], 1.0))
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    assert_matches(program, size=(64, 64), at_least=1.0)
