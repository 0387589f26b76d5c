"""Models as plain polygons — vertices and counter-clockwise faces — whose normals the program must
average itself (lecture page 98: "detta steg måste du själv göra"), unlike GLUT's solids.

`uv_sphere` is the usual latitude/longitude sphere: quads between the stacks, triangles at the poles.
`cube` has 8 shared corners, so plain averaging rounds it off; a crease angle keeps it a cube.
`quad` is one large square facing +z.
"""

from __future__ import annotations

import math

import numpy as np


def uv_sphere(slices: int, stacks: int, radius: float = 1.0) -> tuple[np.ndarray, list[list[int]]]:
    """(vertices, faces): poles at ±y, `slices` around, `stacks` from pole to pole."""
    vertices = [(0.0, radius, 0.0)]
    for i in range(1, stacks):
        theta = math.pi * i / stacks
        for j in range(slices):
            phi = 2.0 * math.pi * j / slices
            vertices.append(
                (
                    radius * math.sin(theta) * math.sin(phi),
                    radius * math.cos(theta),
                    radius * math.sin(theta) * math.cos(phi),
                )
            )
    vertices.append((0.0, -radius, 0.0))
    bottom = len(vertices) - 1

    def ring(i: int, j: int) -> int:  # vertex j of ring i (1 … stacks − 1)
        return 1 + (i - 1) * slices + j % slices

    faces = [[0, ring(1, j), ring(1, j + 1)] for j in range(slices)]
    for i in range(1, stacks - 1):
        faces += [[ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)] for j in range(slices)]
    faces += [[ring(stacks - 1, j), bottom, ring(stacks - 1, j + 1)] for j in range(slices)]
    return np.array(vertices), faces


def cube(size: float = 1.0) -> tuple[np.ndarray, list[list[int]]]:
    """(vertices, faces) of an axis-aligned cube centred at the origin, 8 corners shared by 6 quads."""
    h = size / 2.0
    vertices = np.array([(x, y, z) for x in (-h, h) for y in (-h, h) for z in (-h, h)])
    faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    return vertices, faces


def quad(size: float = 1.0) -> tuple[np.ndarray, list[list[int]]]:
    """(vertices, faces): one square of side `size` in the xy-plane, facing +z."""
    h = size / 2.0
    return np.array([(-h, -h, 0.0), (h, -h, 0.0), (h, h, 0.0), (-h, h, 0.0)]), [[0, 1, 2, 3]]
