"""A mesh as GL submits it: vertex and normal arrays plus the primitives drawn from them, in order.

`draws` lists `(mode, indices)` pairs — one per glDrawElements / glBegin…glEnd the original program
issues — so that whoever draws the mesh can decompose each primitive exactly as GL does (provoking
vertex for flat shading, strip and fan winding). A vertex with two normals (a cube corner) is simply two
entries in `positions` / `normals`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# GL primitive enums (values fixed by the GL specification).
GL_POINTS = 0
GL_LINES = 1
GL_LINE_LOOP = 2
GL_LINE_STRIP = 3
GL_TRIANGLES = 4
GL_TRIANGLE_STRIP = 5
GL_TRIANGLE_FAN = 6
GL_QUADS = 7
GL_QUAD_STRIP = 8
GL_POLYGON = 9

PRIMITIVES = {
    GL_POINTS: "GL_POINTS",
    GL_LINES: "GL_LINES",
    GL_LINE_LOOP: "GL_LINE_LOOP",
    GL_LINE_STRIP: "GL_LINE_STRIP",
    GL_TRIANGLES: "GL_TRIANGLES",
    GL_TRIANGLE_STRIP: "GL_TRIANGLE_STRIP",
    GL_TRIANGLE_FAN: "GL_TRIANGLE_FAN",
    GL_QUADS: "GL_QUADS",
    GL_QUAD_STRIP: "GL_QUAD_STRIP",
    GL_POLYGON: "GL_POLYGON",
}


def _frozen(array, dtype) -> np.ndarray:
    """A read-only copy: meshes are cached and shared, so nobody may change one in place."""
    out = np.array(array, dtype=dtype)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, eq=False)
class Mesh:
    """Vertex positions and normals ((N, 3) float64) and the primitives drawn from them.

    `smooth` says whether the normals are per vertex of a curved surface (True) or per face of a
    polyhedron (False, e.g. glutSolidCube): with per-face normals flat and smooth shading look alike.
    `convex`: the triangles close a convex solid (every face plane has the whole mesh behind it), which
    lets a draw leave out the back faces the depth test must hide (app/gl/hidden_faces.py).
    """

    positions: np.ndarray
    normals: np.ndarray
    draws: tuple[tuple[int, np.ndarray], ...]
    smooth: bool = True
    name: str = field(default="")
    convex: bool = False

    def __post_init__(self):
        positions = _frozen(self.positions, np.float64).reshape(-1, 3)
        normals = _frozen(self.normals, np.float64).reshape(-1, 3)
        if positions.shape != normals.shape:
            raise ValueError(f"positions {positions.shape} and normals {normals.shape} differ in shape")
        draws = []
        for mode, indices in self.draws:
            if int(mode) not in PRIMITIVES:
                raise ValueError(f"unknown primitive mode {mode}; accepted: {', '.join(PRIMITIVES.values())}")
            indices = _frozen(indices, np.int64).ravel()
            if len(indices) and (indices.min() < 0 or indices.max() >= len(positions)):
                raise ValueError(
                    f"indices of a {PRIMITIVES[int(mode)]} draw are outside 0..{len(positions) - 1}"
                )
            draws.append((int(mode), indices))
        object.__setattr__(self, "positions", positions)
        object.__setattr__(self, "normals", normals)
        object.__setattr__(self, "draws", tuple(draws))

    @property
    def vertex_count(self) -> int:
        """How many vertices GL processes when all draws are submitted."""
        return sum(len(indices) for _, indices in self.draws)
