"""A draw whose primitives each carry one colour takes the colour as a flat input (the key's
`constant_color`, app/gl/constant_color.py): the same picture as Mesa's smooth shading, which
interpolates equal values, with less per-fragment work. These tests hold both halves: which draws
get the flat colour, and that their pictures are Mesa's."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.gl.constant_color import PER_PRIMITIVE_LIMIT
from tests.lighting_harness import assert_matches, camera, render

SIZE = (64, 64)


def perspective(gl) -> None:
    camera(gl, distance=0.0)  # the frustum alone: the eye at the origin


def random_triangles(seed: int, count: int = 24):
    """Corners at depths 1.5 to 8 (so w differs across each triangle) inside the view, and one
    colour a triangle: half of the channels tenths (0.3 · 255 = 76.5 sits on a rounding tie), half
    any value."""
    rng = np.random.default_rng(seed)
    z = rng.uniform(-8.0, -1.5, (count, 3))
    xy = rng.uniform(-0.9, 0.9, (count, 3, 2)) * (-z[..., None]) * 0.5
    corners = np.concatenate([xy, z[..., None]], axis=2)
    tenths = rng.integers(0, 11, (count, 4)) / 10.0
    colors = np.where(rng.random((count, 4)) < 0.5, tenths, rng.random((count, 4)))
    return corners, colors


def triangles_program(corners, colors, blend: bool):
    def program(gl) -> None:
        perspective(gl)
        if blend:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glClearColor(0.2, 0.3, 0.4, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        for triangle, color in zip(corners, colors, strict=True):
            gl.glColor4f(*color)
            for corner in triangle:
                gl.glVertex3f(*corner)
        gl.glEnd()

    return program


def drawn_key(program):
    """The shader key of the program's last draw, and its picture."""
    with app.headless(SIZE) as gl:
        program(gl)
        image = gl.read_image()
        return gl.draw.selection.last[0], image


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("blend", [False, True], ids=["opaque", "blended"])
def test_triangles_of_one_colour_each_are_drawn_flat_as_mesa_draws_them_smooth(seed, blend):
    program = triangles_program(*random_triangles(seed), blend)
    key, _ = drawn_key(program)
    assert key.constant_color and key.shading == "smooth"
    assert_matches(program, SIZE)


def test_byte_exact_colours_give_mesa_s_pixels_exactly():
    """Colours that are whole steps of an 8-bit channel leave no rounding to either pipeline."""
    corners, _ = random_triangles(7)
    rng = np.random.default_rng(8)
    colors = rng.integers(0, 256, (len(corners), 4)) / 255.0
    colors[:, 3] = 1.0
    program = triangles_program(corners, colors, blend=False)
    assert drawn_key(program)[0].constant_color
    emulated, native = render(program, SIZE), render(program, SIZE, "native")
    assert np.array_equal(emulated, native)


def gradient_quad(gl) -> None:
    perspective(gl)
    gl.glBegin(gl.GL_QUADS)
    corners = ((-1, -1), (1, -1), (1, 1), (-1, 1))
    for (x, y), color in zip(corners, ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)), strict=True):
        gl.glColor3f(*color)
        gl.glVertex3f(x, y, -2.5)
    gl.glEnd()


def test_a_colour_that_changes_inside_a_primitive_is_interpolated():
    key, image = drawn_key(gradient_quad)
    assert not key.constant_color
    assert len(np.unique(image[..., :3].reshape(-1, 3), axis=0)) > 100  # a gradient, not flat
    assert_matches(gradient_quad, SIZE)


def test_lit_vertices_keep_their_interpolated_colours():
    def program(gl) -> None:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        triangles_program(*random_triangles(3), blend=False)(gl)

    key, _ = drawn_key(program)
    assert key.lighting and not key.constant_color


def test_flat_shading_stays_flat_shading():
    def program(gl) -> None:
        gl.glShadeModel(gl.GL_FLAT)
        gradient_quad(gl)

    key, _ = drawn_key(program)
    assert key.shading == "flat" and not key.constant_color
    assert_matches(program, SIZE)


def test_a_display_list_of_one_colour_a_quad_is_drawn_flat():
    def program(gl) -> None:
        perspective(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        for k in range(4):
            gl.glColor4f(0.1 * k, 0.8 - 0.1 * k, 0.5, 1.0)
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((-1, -1), (0, -1), (0, 0), (-1, 0)):
                gl.glVertex3f(x + 0.5 * k, y + 0.3 * k, -2.0 - k)
            gl.glEnd()
        gl.glEndList()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glCallList(1)

    key, _ = drawn_key(program)
    assert key.constant_color
    assert_matches(program, SIZE)


def test_vertex_arrays_of_one_colour_a_triangle_are_drawn_flat():
    corners, colors = random_triangles(5)
    positions = np.ascontiguousarray(corners.reshape(-1, 3), np.float32)
    per_vertex = np.ascontiguousarray(np.repeat(colors, 3, axis=0), np.float32)

    def program(gl) -> None:
        perspective(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, per_vertex)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(positions))

    key, _ = drawn_key(program)
    assert key.constant_color
    assert_matches(program, SIZE)


@pytest.mark.parametrize("colors, flat", [(1, True), (2, False)], ids=["one colour", "two colours"])
def test_a_large_draw_is_flat_only_with_one_colour_throughout(colors, flat):
    """Past PER_PRIMITIVE_LIMIT vertices only the whole draw's colours are compared: looking at each
    primitive would cost more than the interpolation it saves."""
    quads = PER_PRIMITIVE_LIMIT // 4 + 1

    def program(gl) -> None:
        perspective(gl)
        gl.glBegin(gl.GL_QUADS)
        for q in range(quads):
            gl.glColor3f(0.2, 0.4 + 0.4 * (q % colors), 0.6)
            x = -1.0 + 2.0 * q / quads
            for dx, dy in ((0, -1), (1, -1), (1, 1), (0, 1)):
                gl.glVertex3f(x + dx * 2.0 / quads, dy, -2.5)
        gl.glEnd()

    key, _ = drawn_key(program)
    assert key.constant_color is flat
