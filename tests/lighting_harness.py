"""Shared by the lighting tests: draw one program on the emulation and on Mesa's own fixed-function
pipeline, one context after the other, and measure how many pixels agree within 2/255.

Each render also checks GL's error flag after the program, on both pipelines."""

from __future__ import annotations

import math

import numpy as np

import app
from app.oracle.compare import compare_images

TOLERANCE = 2  # /255 on every channel, the project's match criterion


def render(program, size=(48, 48), fixed_function="emulated") -> np.ndarray:
    with app.headless(size, backend="auto", fixed_function=fixed_function) as gl:
        program(gl)
        image = gl.read_image()
        error = gl.glGetError()
        assert error == 0, f"{fixed_function}: GL error {error:#x} after the program"
        return image


def match(program, size=(48, 48)) -> tuple[float, np.ndarray, np.ndarray]:
    emulated = render(program, size, "emulated")
    native = render(program, size, "native")
    return compare_images(emulated, native)["match"], emulated, native


def assert_matches(program, size=(48, 48), at_least=0.995, lit_pixels=True) -> float:
    fraction, emulated, native = match(program, size)
    worst = int(np.abs(emulated.astype(int) - native.astype(int)).max())
    assert fraction >= at_least, f"only {fraction:.4f} of pixels within 2/255 (max diff {worst})"
    if lit_pixels:  # a blank picture would match trivially
        assert (native[..., :3] > 0).any(), "the native picture is black: the test draws nothing"
    return fraction


def camera(gl, distance=4.0) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -distance)


def sphere(gl, radius=1.0, slices=16, stacks=12, stacks_drawn=None) -> None:
    """A quad-strip sphere with unit normals, in immediate mode (the lecture's way); with
    `stacks_drawn`, only that many strips from the bottom (an open bowl)."""
    for i in range(stacks if stacks_drawn is None else stacks_drawn):
        lat0 = math.pi * (-0.5 + i / stacks)
        lat1 = math.pi * (-0.5 + (i + 1) / stacks)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            lon = 2 * math.pi * j / slices
            for lat in (lat1, lat0):
                x, y, z = math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def grid(gl, n=8, size=2.0, z=0.0) -> None:
    """A finely divided square facing +z (spot cones and attenuation need vertices to sample)."""
    step = size / n
    for i in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(n + 1):
            for k in (i + 1, i):
                gl.glNormal3f(0.0, 0.0, 1.0)
                gl.glVertex3f(-size / 2 + j * step, -size / 2 + k * step, z)
        gl.glEnd()
